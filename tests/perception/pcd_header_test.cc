// Bad PCD files: each must give an Error naming the file and the problem, never a crash or a
// giant allocation.
#include "perception/internal/pcd_header.h"

#include <gtest/gtest.h>

#include <string>

#include "perception/cloud_io.h"
#include "tests/support/temp_dir.h"

namespace ingress::perception {
namespace {

using testing::TempDir;

std::string Header(const std::string& points, const std::string& data) {
  return "VERSION 0.7\nFIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nCOUNT 1 1 1\nWIDTH " + points +
         "\nHEIGHT 1\nVIEWPOINT 0 0 0 1 0 0 0\nPOINTS " + points + "\nDATA " + data + "\n";
}

struct BadFile {
  const char* name;
  std::string contents;
  const char* expected;  // a fragment of the error
};

// Names the case in test listings instead of dumping its bytes.
void PrintTo(const BadFile& file, std::ostream* out) { *out << file.name; }

class BadPcdTest : public ::testing::TestWithParam<BadFile> {};

TEST_P(BadPcdTest, IsRefusedWithAReason) {
  TempDir dir;
  const BadFile& bad = GetParam();
  const std::string path = dir.Write(std::string(bad.name) + ".pcd", bad.contents);
  Result<PcdHeader> header = ReadPcdHeader(path);
  ASSERT_FALSE(header.ok()) << bad.name;
  EXPECT_NE(header.error().what.find(bad.expected), std::string::npos)
      << bad.name << ": " << header.error().Message();
  EXPECT_EQ(header.error().where.rfind(path, 0), 0u) << "the error names the file";
  // The cloud reader refuses it the same way.
  auto cloud = ReadPcdXyz(path);
  ASSERT_FALSE(cloud.ok());
  EXPECT_EQ(cloud.error().Message(), header.error().Message());
}

INSTANTIATE_TEST_SUITE_P(
    Files, BadPcdTest,
    ::testing::Values(
        BadFile{"empty", "", "the file is empty"},
        BadFile{"not_pcd", "ply\nformat ascii 1.0\nend_header\n", "not a PCD file"},
        BadFile{"binary_junk", std::string("\x89PNG\r\n\x1a\n\0\0\0\rIHDR", 16), "not a PCD file"},
        BadFile{"no_data_line", "VERSION 0.7\nFIELDS x y z\nSIZE 4 4 4\n", "without a DATA line"},
        BadFile{"huge_binary", Header("2000000000", "binary") + "abc", "truncated"},
        BadFile{"huge_ascii", Header("2000000000", "ascii") + "1 2 3\n", "truncated"},
        BadFile{
            "overflowing",
            Header("4294967295", "binary")
                .replace(Header("4294967295", "binary").find("HEIGHT 1"), 8, "HEIGHT 4294967295"),
            "POINTS"},
        BadFile{"truncated_binary", Header("3", "binary") + "abcdefgh", "truncated: 3 points"},
        BadFile{"points_mismatch",
                "VERSION 0.7\nFIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nWIDTH 4\nHEIGHT 1\n"
                "POINTS 3\nDATA ascii\n1 2 3\n",
                "is not WIDTH x HEIGHT"},
        BadFile{"bad_size", "VERSION 0.7\nFIELDS x y z\nSIZE 4 3 4\n", "SIZE '3'"},
        BadFile{"bad_type", "VERSION 0.7\nFIELDS x y z\nSIZE 4 4 4\nTYPE F Q F\n", "TYPE 'Q'"},
        BadFile{"negative_width", "VERSION 0.7\nFIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nWIDTH -5\n",
                "WIDTH must be one whole number"},
        BadFile{"field_count_mismatch",
                "VERSION 0.7\nFIELDS x y z\nSIZE 4 4\nTYPE F F F\nWIDTH 1\nHEIGHT 1\n"
                "POINTS 1\nDATA ascii\n1 2 3\n",
                "different numbers of fields"},
        BadFile{"unknown_encoding", Header("1", "zip") + "x", "unknown DATA encoding 'zip'"},
        BadFile{"unknown_keyword", "VERSION 0.7\nFIELDS x y z\nCOLOR red\n",
                "unknown header keyword 'COLOR'"},
        // PCL stops reading a header at such lines and then crashes on the missing fields.
        BadFile{"form_feed_line", "VERSION 0.7\n\f\n" + Header("4", "binary").substr(12),
                "control character 0x0c"},
        BadFile{"indented_line", "VERSION 0.7\n  FIELDS x y z\n", "starts with white space"},
        BadFile{"body_read_as_header",
                Header("1", "binary") + std::string("\n#x\nFIELDS\n", 11) + std::string(1, '\0'),
                "one more header line (FIELDS)"},
        BadFile{"carriage_return_line",
                "VERSION 0.7\n\r\n" + Header("1", "ascii").substr(12) + "1 2 3\n",
                "starts with white space"},
        BadFile{"blank_looking_line",
                "VERSION 0.7\n \n" + Header("1", "ascii").substr(12) + "1 2 3\n",
                "starts with white space"},
        BadFile{"compressed_truncated", Header("10", "binary_compressed") + "abc",
                "no size prefix"},
        BadFile{"compressed_lies",
                Header("10", "binary_compressed") + std::string("\x04\0\0\0\x10\0\0\0abcd", 12),
                "unpacks to 16 bytes"}),
    [](const ::testing::TestParamInfo<BadFile>& param_info) {
      return std::string(param_info.param.name);
    });

TEST(PcdHeaderTest, MissingFileAndDirectory) {
  TempDir dir;
  Result<PcdHeader> missing = ReadPcdHeader(dir.File("absent.pcd"));
  ASSERT_FALSE(missing.ok());
  EXPECT_EQ(missing.error().Message(), dir.File("absent.pcd") + ": no such file");
  Result<PcdHeader> folder = ReadPcdHeader(dir.path().string());
  ASSERT_FALSE(folder.ok());
  EXPECT_NE(folder.error().what.find("is a directory"), std::string::npos);
}

TEST(PcdHeaderTest, ReadsAGoodHeader) {
  TempDir dir;
  const std::string path = dir.Write("good.pcd", Header("2", "ascii") + "1 2 3\n4 5 6\n");
  Result<PcdHeader> header = ReadPcdHeader(path);
  ASSERT_TRUE(header.ok()) << header.error().Message();
  EXPECT_EQ(header.value().points, 2u);
  EXPECT_EQ(header.value().point_step, 12u);
  EXPECT_EQ(header.value().encoding, PcdEncoding::kAscii);
  ASSERT_NE(header.value().Find("y"), nullptr);
  EXPECT_EQ(header.value().Find("intensity"), nullptr);
}

// Windows line ends are what PCL reads too: the header and the cloud come out as with LF.
TEST(PcdHeaderTest, ACrlfFileIsRead) {
  TempDir dir;
  std::string text = Header("2", "ascii") + "1 2 3\n4 5 6\n";
  for (std::size_t at = text.find('\n'); at != std::string::npos; at = text.find('\n', at + 2)) {
    text.insert(at, "\r");
  }
  const std::string path = dir.Write("crlf.pcd", text);
  Result<PcdHeader> header = ReadPcdHeader(path);
  ASSERT_TRUE(header.ok()) << header.error().Message();
  EXPECT_EQ(header.value().points, 2u);
  auto cloud = ReadPcdXyz(path);
  ASSERT_TRUE(cloud.ok()) << cloud.error().Message();
  ASSERT_EQ(cloud.value().cloud.size(), 2u);
  EXPECT_EQ(cloud.value().cloud[1].z, 6.0f);
}

// Binary data that starts with a line feed or a '#' is ordinary data, as for PCL.
TEST(PcdHeaderTest, ABinaryBodyStartingWithALineFeedIsData) {
  TempDir dir;
  const float xyz[3] = {0, 0, 0};
  std::string body(reinterpret_cast<const char*>(xyz), sizeof xyz);
  body[0] = '\n';
  body[1] = '#';
  const std::string path = dir.Write("lf.pcd", Header("1", "binary") + body);
  ASSERT_TRUE(ReadPcdHeader(path).ok()) << ReadPcdHeader(path).error().Message();
  auto cloud = ReadPcdXyz(path);
  ASSERT_TRUE(cloud.ok()) << cloud.error().Message();
  EXPECT_EQ(cloud.value().cloud.size(), 1u);
}

TEST(PcdHeaderTest, AnEmptyCloudIsValid) {
  TempDir dir;
  const std::string path = dir.Write("zero.pcd", Header("0", "binary"));
  Result<PcdHeader> header = ReadPcdHeader(path);
  ASSERT_TRUE(header.ok()) << header.error().Message();
  EXPECT_EQ(header.value().points, 0u);
}

}  // namespace
}  // namespace ingress::perception
