#include "core/allocator.h"

#include <gtest/gtest.h>

#include <cstdlib>
#include <cstring>
#include <memory>

namespace ingress {
namespace {

// With glibc's allocator the setting takes (mallopt accepts both values); under AddressSanitizer
// (the sanitizer pass) it says it does not. Buffers then allocate, fill and free as before.
TEST(AllocatorTest, FreedLargeBuffersAreKeptForReuseOnGlibc) {
  EXPECT_EQ(KeepFreedMemoryForReuse(), kAllocatorKeepsFreedMemory);
  for (int round = 0; round < 3; ++round) {
    constexpr std::size_t kSize = 8 << 20;  // a frame-sized buffer
    std::unique_ptr<char[]> buffer(new char[kSize]);
    std::memset(buffer.get(), round + 1, kSize);
    EXPECT_EQ(buffer[kSize - 1], round + 1);
  }
}

}  // namespace
}  // namespace ingress
