// The main of every test program: GoogleTest's, with the allocator set as the ingress command
// sets it (core/allocator.h), so the tests run the code as the command does.
#include <gtest/gtest.h>

#include "core/allocator.h"

int main(int argc, char** argv) {
  ingress::KeepFreedMemoryForReuse();
  ::testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
