// One fuzz target: `INGRESS_FUZZ_TARGET(Name) { ... }` defines ingress::fuzz::Name(data, size),
// which the corpus replay test calls on every file of tests/robustness/corpus/NAME/, and, in a
// libFuzzer build (INGRESS_FUZZ_ENTRY defined, clang's -fsanitize=fuzzer), also the
// LLVMFuzzerTestOneInput entry that calls it. A target returns normally on any input: whatever
// it is given, the code under test must return a result, not crash, hang or leak.
#ifndef INGRESS_TESTS_ROBUSTNESS_FUZZ_FUZZ_TARGET_H_
#define INGRESS_TESTS_ROBUSTNESS_FUZZ_FUZZ_TARGET_H_

#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <set>
#include <string>
#include <system_error>

namespace ingress::fuzz {

// The files InputAsFile wrote, removed when the process ends (a replay or a fuzzing run leaves
// nothing behind in the temporary folder).
class InputFiles {
 public:
  ~InputFiles() {
    for (const std::string& path : paths_) {
      std::error_code ignored;
      std::filesystem::remove(path, ignored);
    }
  }
  void Add(const std::string& path) { paths_.insert(path); }

 private:
  std::set<std::string> paths_;
};

// The input as a file, for readers that take a path: one file per process and extension,
// rewritten per input.
inline std::string InputAsFile(const std::uint8_t* data, std::size_t size, const char* extension) {
  static InputFiles written;
  const std::string path = (std::filesystem::temp_directory_path() /
                            ("ingress_fuzz_" + std::to_string(::getpid()) + extension))
                               .string();
  written.Add(path);
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  return path;
}

inline std::string InputAsText(const std::uint8_t* data, std::size_t size) {
  return {reinterpret_cast<const char*>(data), size};
}

}  // namespace ingress::fuzz

#ifdef INGRESS_FUZZ_ENTRY
#define INGRESS_FUZZ_TARGET(name)                                                     \
  namespace ingress::fuzz {                                                           \
  void name(const std::uint8_t* data, std::size_t size);                              \
  }                                                                                   \
  extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) { \
    ingress::fuzz::name(data, size);                                                  \
    return 0;                                                                         \
  }                                                                                   \
  void ingress::fuzz::name(const std::uint8_t* data, std::size_t size)
#else
#define INGRESS_FUZZ_TARGET(name)                        \
  namespace ingress::fuzz {                              \
  void name(const std::uint8_t* data, std::size_t size); \
  }                                                      \
  void ingress::fuzz::name(const std::uint8_t* data, std::size_t size)
#endif

#endif  // INGRESS_TESTS_ROBUSTNESS_FUZZ_FUZZ_TARGET_H_
