#include "core/check.h"

#include <cstdio>
#include <cstdlib>

namespace ingress::internal {

void CheckFailed(const char* condition, const char* file, int line, const char* message) {
  std::fprintf(stderr, "ingress: contract broken at %s:%d: %s (%s)\n", file, line, message,
               condition);
  std::fflush(stderr);
  std::abort();
}

}  // namespace ingress::internal
