// How the process's allocator treats large buffers: a setting for programs (the ingress command,
// the test and benchmark programs), called once at the start of main, never from a library.
#ifndef INGRESS_CORE_ALLOCATOR_H_
#define INGRESS_CORE_ALLOCATOR_H_

#include <cstdlib>  // defines __GLIBC__ on glibc

namespace ingress {

// Whether this build's allocator is glibc's, which has the setting below: not under
// AddressSanitizer, whose own allocator replaces it (its mallopt does nothing).
#if defined(__SANITIZE_ADDRESS__)  // GCC, and clang with -fsanitize=address
#define INGRESS_ALLOCATOR_IS_ASAN 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define INGRESS_ALLOCATOR_IS_ASAN 1
#endif
#endif
#if defined(__GLIBC__) && !defined(INGRESS_ALLOCATOR_IS_ASAN)
inline constexpr bool kAllocatorKeepsFreedMemory = true;
#else
inline constexpr bool kAllocatorKeepsFreedMemory = false;
#endif
#undef INGRESS_ALLOCATOR_IS_ASAN

// Keeps freed large buffers in the process for the next allocation instead of returning them to
// the system. The simulators and the perception allocate and free frame-sized buffers (a depth
// image, a cloud, a fused surface: 1 to 10 MB) many times a second. glibc's defaults map each one
// afresh with mmap and unmap it when freed, or trim the heap's free top, so every frame pays a
// page fault per 4 kB touched: measured on the golf cart's 100-frame walkaround, 21 s with the
// defaults and 14 s with this (kernel time 6.1 s -> 2.4 s), at the same peak memory (174 MB vs
// 177 MB). Returns false where the allocator has no such setting (kAllocatorKeepsFreedMemory;
// then nothing changes).
bool KeepFreedMemoryForReuse();

}  // namespace ingress

#endif  // INGRESS_CORE_ALLOCATOR_H_
