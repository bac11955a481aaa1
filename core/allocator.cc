#include "core/allocator.h"

#if defined(__GLIBC__)
#include <malloc.h>
#endif

namespace ingress {

bool KeepFreedMemoryForReuse() {
  if constexpr (!kAllocatorKeepsFreedMemory) return false;
#if defined(__GLIBC__)
  // glibc's largest mmap threshold on 64-bit (DEFAULT_MMAP_THRESHOLD_MAX, mallopt(3)): blocks up
  // to 32 MiB come from the heap. Setting it also stops glibc moving the threshold on its own.
  constexpr int kMmapThreshold = 32 << 20;
  // The heap's free top is given back only past 1 GiB.
  constexpr int kTrimThreshold = 1 << 30;
  return mallopt(M_MMAP_THRESHOLD, kMmapThreshold) == 1 &&
         mallopt(M_TRIM_THRESHOLD, kTrimThreshold) == 1;
#else
  return false;
#endif
}

}  // namespace ingress
