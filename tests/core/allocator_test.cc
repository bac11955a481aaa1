#include "core/allocator.h"

#include <gtest/gtest.h>

#include <cstdlib>
#include <cstring>
#include <memory>

namespace ingress {
namespace {

// On glibc the setting takes (mallopt accepts both values); buffers then still allocate, fill
// and free as before.
TEST(AllocatorTest, FreedLargeBuffersAreKeptForReuseOnGlibc) {
#if defined(__GLIBC__)
  EXPECT_TRUE(KeepFreedMemoryForReuse());
#else
  EXPECT_FALSE(KeepFreedMemoryForReuse());
#endif
  for (int round = 0; round < 3; ++round) {
    constexpr std::size_t kSize = 8 << 20;  // a frame-sized buffer
    std::unique_ptr<char[]> buffer(new char[kSize]);
    std::memset(buffer.get(), round + 1, kSize);
    EXPECT_EQ(buffer[kSize - 1], round + 1);
  }
}

}  // namespace
}  // namespace ingress
