// The ingress command as a script runs it: exit code, stdout and stderr, for the tests of the
// command line. The test target defines INGRESS_BINARY (tests/CMakeLists.txt).
#ifndef INGRESS_TESTS_SUPPORT_INGRESS_COMMAND_H_
#define INGRESS_TESTS_SUPPORT_INGRESS_COMMAND_H_

#include <sys/wait.h>

#include <cstdlib>
#include <string>

#include "tests/support/temp_dir.h"

#ifndef INGRESS_BINARY
#error "a test that runs the ingress command defines INGRESS_BINARY"
#endif

namespace ingress::testing {

struct CommandRun {
  int exit_code;
  std::string out;
  std::string err;
};

// `ingress ARGS` through the shell, stdin empty; -1 as the exit code when it did not exit.
inline CommandRun Ingress(const std::string& args) {
  TempDir dir;
  const std::string command = std::string(INGRESS_BINARY) + " " + args + " >" + dir.File("out") +
                              " 2>" + dir.File("err") + " </dev/null";
  const int status = std::system(command.c_str());
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, ReadFile(dir.File("out")),
          ReadFile(dir.File("err"))};
}

}  // namespace ingress::testing

#endif  // INGRESS_TESTS_SUPPORT_INGRESS_COMMAND_H_
