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

// `ingress ARGS` through the shell, stdin empty; -1 as the exit code when it did not exit. With a
// time limit, a command still running after it is killed (coreutils' timeout: exit code 124, or
// 137 when it ignored SIGTERM), so a hang fails the test instead of stalling the suite.
inline CommandRun Ingress(const std::string& args, int time_limit_seconds = 0) {
  TempDir dir;
  const std::string limit =
      time_limit_seconds > 0 ? "timeout -k 5 " + std::to_string(time_limit_seconds) + " " : "";
  const std::string command = limit + std::string(INGRESS_BINARY) + " " + args + " >" +
                              dir.File("out") + " 2>" + dir.File("err") + " </dev/null";
  const int status = std::system(command.c_str());
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, ReadFile(dir.File("out")),
          ReadFile(dir.File("err"))};
}

}  // namespace ingress::testing

#endif  // INGRESS_TESTS_SUPPORT_INGRESS_COMMAND_H_
