// How the process's allocator treats large buffers: a setting for programs (the ingress command,
// the test and benchmark programs), called once at the start of main, never from a library.
#ifndef INGRESS_CORE_ALLOCATOR_H_
#define INGRESS_CORE_ALLOCATOR_H_

namespace ingress {

// Keeps freed large buffers in the process for the next allocation instead of returning them to
// the system. The simulators and the perception allocate and free frame-sized buffers (a depth
// image, a cloud, a fused surface: 1 to 10 MB) many times a second. glibc's defaults map each one
// afresh with mmap and unmap it when freed, or trim the heap's free top, so every frame pays a
// page fault per 4 kB touched: measured on the golf cart's 100-frame walkaround, 21 s with the
// defaults and 14 s with this (kernel time 6.1 s -> 2.4 s), at the same peak memory (174 MB vs
// 177 MB). Returns false where the C library has no such setting (then nothing changes).
bool KeepFreedMemoryForReuse();

}  // namespace ingress

#endif  // INGRESS_CORE_ALLOCATOR_H_
