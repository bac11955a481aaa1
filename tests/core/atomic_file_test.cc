#include "core/atomic_file.h"

#include <gtest/gtest.h>

#include <filesystem>

#include "tests/support/temp_dir.h"

namespace ingress {
namespace {

using testing::TempDir;

int FileCount(const std::filesystem::path& dir) {
  int count = 0;
  for ([[maybe_unused]] const auto& entry : std::filesystem::directory_iterator(dir)) ++count;
  return count;
}

TEST(AtomicFileTest, WritesAndReplaces) {
  TempDir dir;
  const std::string path = dir.File("out.txt");
  ASSERT_TRUE(WriteTextFileAtomically(path, "first").ok());
  ASSERT_TRUE(WriteTextFileAtomically(path, "second").ok());
  EXPECT_EQ(testing::ReadFile(path), "second");
  EXPECT_EQ(FileCount(dir.path()), 1);
}

TEST(AtomicFileTest, AFailedWriteKeepsTheOldFileAndLeavesNoTemporary) {
  TempDir dir;
  const std::string path = dir.File("out.txt");
  ASSERT_TRUE(WriteTextFileAtomically(path, "kept").ok());
  Status failed = WriteFileAtomically(path, [](const std::string& temporary) -> Status {
    std::ofstream(temporary) << "half";  // a half-written temporary, then a failure
    return Error{"test", "simulated failure"};
  });
  ASSERT_FALSE(failed.ok());
  EXPECT_EQ(failed.error().what, "simulated failure");
  EXPECT_EQ(testing::ReadFile(path), "kept");
  EXPECT_EQ(FileCount(dir.path()), 1);
}

TEST(AtomicFileTest, MissingFolderAndDirectoryTargetAreErrors) {
  TempDir dir;
  Status status = WriteTextFileAtomically(dir.File("a/b.txt"), "x");
  ASSERT_FALSE(status.ok());
  EXPECT_NE(status.error().what.find("does not exist"), std::string::npos);
  status = WriteTextFileAtomically(dir.path().string(), "x");
  ASSERT_FALSE(status.ok());
  EXPECT_NE(status.error().what.find("is a directory"), std::string::npos);
}

}  // namespace
}  // namespace ingress
