// INGRESS_CHECK: a contract that holds in every build, release included.
//
// For programming errors only (a caller broke a documented precondition, an index the code itself
// computed is out of range): data that is merely bad comes back as a Result (core/result.h). A
// failed check prints the condition, the file and line and a message, then aborts, so that a
// broken contract stops at its cause instead of corrupting memory later. `assert` is compiled out
// of release builds, which is where such bugs cost most; this is not.
#ifndef INGRESS_CORE_CHECK_H_
#define INGRESS_CORE_CHECK_H_

namespace ingress::internal {

[[noreturn]] void CheckFailed(const char* condition, const char* file, int line,
                              const char* message);

}  // namespace ingress::internal

// INGRESS_CHECK(condition, "message"): aborts with both when the condition is false.
#define INGRESS_CHECK(condition, message)                                          \
  do {                                                                             \
    if (!(condition)) [[unlikely]] {                                               \
      ::ingress::internal::CheckFailed(#condition, __FILE__, __LINE__, (message)); \
    }                                                                              \
  } while (false)

#endif  // INGRESS_CORE_CHECK_H_
