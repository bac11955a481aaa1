#include "perception/cloud_io.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "tests/support/random_cloud.h"
#include "tests/support/temp_dir.h"

namespace ingress::perception {
namespace {

using testing::TempDir;

pcl::PointCloud<pcl::PointXYZ> CloudWithViewpoint() {
  auto cloud = testing::RandomCloud(500, {-3, -2, 0, 3, 2, 2}, 42);
  cloud.sensor_origin_ = Eigen::Vector4f(1.5f, -0.25f, 1.3f, 0.0f);
  cloud.sensor_orientation_ = Eigen::Quaternionf(Eigen::AngleAxisf(0.7f, Eigen::Vector3f::UnitZ()) *
                                                 Eigen::AngleAxisf(0.3f, Eigen::Vector3f::UnitY()));
  return cloud;
}

void ExpectSameCloud(const pcl::PointCloud<pcl::PointXYZ>& a,
                     const pcl::PointCloud<pcl::PointXYZ>& b, float tolerance) {
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_NEAR(a[i].x, b[i].x, tolerance);
    EXPECT_NEAR(a[i].y, b[i].y, tolerance);
    EXPECT_NEAR(a[i].z, b[i].z, tolerance);
  }
  EXPECT_TRUE(a.sensor_origin_.head<3>().isApprox(b.sensor_origin_.head<3>(), 1e-6f));
  EXPECT_TRUE(a.sensor_orientation_.coeffs().isApprox(b.sensor_orientation_.coeffs(), 1e-6f));
}

class CloudRoundTripTest : public ::testing::TestWithParam<PcdEncoding> {};

TEST_P(CloudRoundTripTest, KeepsPointsAndViewpoint) {
  TempDir dir;
  const auto cloud = CloudWithViewpoint();
  const std::string path = dir.File("cloud.pcd");
  ASSERT_TRUE(WritePcd(path, cloud, GetParam()).ok());
  auto loaded = ReadPcdXyz(path);
  ASSERT_TRUE(loaded.ok()) << loaded.error().Message();
  EXPECT_EQ(loaded.value().encoding, GetParam());
  EXPECT_EQ(loaded.value().dropped_non_finite, 0u);
  // PCL writes ASCII floats with 8 significant digits; binary is exact.
  ExpectSameCloud(cloud, loaded.value().cloud, GetParam() == PcdEncoding::kAscii ? 1e-6f : 0.0f);
}

TEST_P(CloudRoundTripTest, KeepsIntensity) {
  TempDir dir;
  pcl::PointCloud<pcl::PointXYZI> cloud;
  for (int i = 0; i < 100; ++i) {
    pcl::PointXYZI p;
    const auto f = static_cast<float>(i);
    p.x = 0.1f * f, p.y = -0.05f * f, p.z = 1.0f, p.intensity = 10.0f * f;
    cloud.push_back(p);
  }
  const std::string path = dir.File("laser.pcd");
  ASSERT_TRUE(WritePcd(path, cloud, GetParam()).ok());
  auto loaded = ReadPcdXyzi(path);
  ASSERT_TRUE(loaded.ok()) << loaded.error().Message();
  ASSERT_EQ(loaded.value().cloud.size(), cloud.size());
  for (std::size_t i = 0; i < cloud.size(); ++i) {
    EXPECT_NEAR(loaded.value().cloud[i].intensity, cloud[i].intensity, 1e-3f);
    EXPECT_NEAR(loaded.value().cloud[i].x, cloud[i].x, 1e-6f);
  }
}

INSTANTIATE_TEST_SUITE_P(Encodings, CloudRoundTripTest,
                         ::testing::Values(PcdEncoding::kBinary, PcdEncoding::kAscii,
                                           PcdEncoding::kBinaryCompressed),
                         [](const ::testing::TestParamInfo<PcdEncoding>& param_info) {
                           switch (param_info.param) {
                             case PcdEncoding::kAscii:
                               return "ascii";
                             case PcdEncoding::kBinary:
                               return "binary";
                             case PcdEncoding::kBinaryCompressed:
                               return "binary_compressed";
                           }
                           return "unknown";
                         });

TEST(CloudIoTest, DropsNanAndInfAndCountsThem) {
  TempDir dir;
  const float nan = std::numeric_limits<float>::quiet_NaN();
  const float inf = std::numeric_limits<float>::infinity();
  pcl::PointCloud<pcl::PointXYZ> cloud(3, 2);  // organized, as a depth camera writes
  cloud.at(0, 0) = {1, 2, 3};
  cloud.at(1, 0) = {nan, nan, nan};
  cloud.at(2, 0) = {4, 5, 6};
  cloud.at(0, 1) = {inf, 0, 0};
  cloud.at(1, 1) = {7, 8, -inf};
  cloud.at(2, 1) = {9, 10, 11};
  cloud.is_dense = false;
  const std::string path = dir.File("organized.pcd");
  ASSERT_TRUE(WritePcd(path, cloud).ok());

  auto dropped = ReadPcdXyz(path);
  ASSERT_TRUE(dropped.ok()) << dropped.error().Message();
  EXPECT_EQ(dropped.value().dropped_non_finite, 3u);
  ASSERT_EQ(dropped.value().cloud.size(), 3u);
  EXPECT_EQ(dropped.value().cloud.height, 1u);
  EXPECT_FLOAT_EQ(dropped.value().cloud[1].x, 4);
  EXPECT_FLOAT_EQ(dropped.value().cloud[2].z, 11);

  auto kept = ReadPcdXyz(path, {.drop_non_finite = false});
  ASSERT_TRUE(kept.ok());
  EXPECT_EQ(kept.value().dropped_non_finite, 0u);
  EXPECT_EQ(kept.value().cloud.width, 3u);
  EXPECT_EQ(kept.value().cloud.height, 2u);
  EXPECT_TRUE(std::isnan(kept.value().cloud.at(1, 0).x));
}

TEST(CloudIoTest, ReadsAHandWrittenAsciiFile) {
  TempDir dir;
  const std::string path = dir.Write("hand.pcd",
                                     "# .PCD v0.7 - Point Cloud Data file format\n"
                                     "VERSION 0.7\nFIELDS x y z\nSIZE 4 4 4\nTYPE F F F\n"
                                     "COUNT 1 1 1\nWIDTH 2\nHEIGHT 1\nVIEWPOINT 1 2 3 1 0 0 0\n"
                                     "POINTS 2\nDATA ascii\n0.5 0.25 1\n-1 2 3\n");
  auto loaded = ReadPcdXyz(path);
  ASSERT_TRUE(loaded.ok()) << loaded.error().Message();
  ASSERT_EQ(loaded.value().cloud.size(), 2u);
  EXPECT_FLOAT_EQ(loaded.value().cloud[0].y, 0.25f);
  EXPECT_FLOAT_EQ(loaded.value().cloud.sensor_origin_.z(), 3.0f);
}

TEST_P(CloudRoundTripTest, KeepsLabels) {
  TempDir dir;
  pcl::PointCloud<pcl::PointXYZL> cloud(4, 2);
  for (std::uint32_t i = 0; i < cloud.size(); ++i) {
    cloud[i].x = 0.5f * static_cast<float>(i), cloud[i].y = 1, cloud[i].z = 2;
    cloud[i].label = 10 + i;
  }
  const std::string path = dir.File("labels.pcd");
  ASSERT_TRUE(WritePcd(path, cloud, GetParam()).ok());
  auto loaded = ReadPcdXyzl(path);
  ASSERT_TRUE(loaded.ok()) << loaded.error().Message();
  ASSERT_EQ(loaded.value().cloud.size(), 8u);
  EXPECT_EQ(loaded.value().cloud.height, 2u);
  for (std::uint32_t i = 0; i < 8; ++i) EXPECT_EQ(loaded.value().cloud[i].label, 10 + i);
  auto as_xyzi = ReadPcdXyzi(path);
  ASSERT_FALSE(as_xyzi.ok());
}

TEST(CloudIoTest, MissingIntensityIsAnError) {
  TempDir dir;
  const std::string path = dir.File("xyz.pcd");
  ASSERT_TRUE(WritePcd(path, CloudWithViewpoint()).ok());
  auto loaded = ReadPcdXyzi(path);
  ASSERT_FALSE(loaded.ok());
  EXPECT_EQ(loaded.error().Message(), path + ": the cloud has no 'intensity' field");
}

TEST(CloudIoTest, DoubleFieldsAreRefusedNotZeroed) {
  TempDir dir;
  const std::string path =
      dir.Write("double.pcd",
                "VERSION 0.7\nFIELDS x y z\nSIZE 8 8 8\nTYPE F F F\n"
                "COUNT 1 1 1\nWIDTH 1\nHEIGHT 1\nPOINTS 1\nDATA ascii\n1 2 3\n");
  auto loaded = ReadPcdXyz(path);
  ASSERT_FALSE(loaded.ok());
  EXPECT_NE(loaded.error().what.find("field 'x' is F 8 x 1; ingress reads F 4 x 1"),
            std::string::npos);
}

TEST(CloudIoTest, MalformedAsciiBodyIsAnError) {
  TempDir dir;
  const std::string path = dir.Write("short_row.pcd",
                                     "VERSION 0.7\nFIELDS x y z\nSIZE 4 4 4\nTYPE F F F\n"
                                     "COUNT 1 1 1\nWIDTH 3\nHEIGHT 1\nPOINTS 3\nDATA ascii\n"
                                     "1 2 3\n4 5\n6 7 8 9 10\n");
  auto loaded = ReadPcdXyz(path);
  ASSERT_FALSE(loaded.ok());
  EXPECT_EQ(loaded.error().Message(), path + ":11: point 2 has 2 values; the header declares 3");
}

TEST(CloudIoTest, AsciiBodyWithTooFewRowsOrAWordIsAnError) {
  TempDir dir;
  const std::string head =
      "VERSION 0.7\nFIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nCOUNT 1 1 1\nWIDTH 3\nHEIGHT 1\n"
      "POINTS 3\nDATA ascii\n";
  const std::string short_file = dir.Write("short.pcd", head + "1.5 2.5 3.5\n4.5 5.5 6.5\n");
  auto loaded = ReadPcdXyz(short_file);
  ASSERT_FALSE(loaded.ok());
  EXPECT_NE(loaded.error().what.find("truncated: 2 rows of the 3 points"), std::string::npos);
  const std::string word_file = dir.Write("word.pcd", head + "1 2 3\n4 five 6\n7 8 9\n");
  loaded = ReadPcdXyz(word_file);
  ASSERT_FALSE(loaded.ok());
  EXPECT_EQ(loaded.error().Message(), word_file + ":11: 'five' is not a number");
  const std::string nan_file = dir.Write("nan.pcd", head + "1 2 3\nnan nan nan\n7 8 9\n");
  loaded = ReadPcdXyz(nan_file);
  ASSERT_TRUE(loaded.ok()) << loaded.error().Message();
  EXPECT_EQ(loaded.value().dropped_non_finite, 1u);
}

TEST_P(CloudRoundTripTest, EmptyCloudRoundTrips) {
  TempDir dir;
  pcl::PointCloud<pcl::PointXYZ> empty;
  empty.sensor_origin_ = Eigen::Vector4f(0.0f, 0.0f, 1.2f, 0.0f);
  const std::string path = dir.File("empty.pcd");
  Status written = WritePcd(path, empty, GetParam());
  ASSERT_TRUE(written.ok()) << written.error().Message();
  auto loaded = ReadPcdXyz(path);
  ASSERT_TRUE(loaded.ok()) << loaded.error().Message();
  EXPECT_TRUE(loaded.value().cloud.empty());
  EXPECT_FLOAT_EQ(loaded.value().cloud.sensor_origin_.z(), 1.2f);
}

TEST(CloudIoTest, WriteIntoAMissingFolderFails) {
  TempDir dir;
  const std::string path = dir.File("no/such/folder/c.pcd");
  Status status = WritePcd(path, CloudWithViewpoint());
  ASSERT_FALSE(status.ok());
  EXPECT_NE(status.error().what.find("does not exist"), std::string::npos);
}

TEST(CloudIoTest, WriteLeavesNoTemporaryFiles) {
  TempDir dir;
  ASSERT_TRUE(WritePcd(dir.File("c.pcd"), CloudWithViewpoint()).ok());
  int files = 0;
  for ([[maybe_unused]] const auto& entry : std::filesystem::directory_iterator(dir.path()))
    ++files;
  EXPECT_EQ(files, 1);
}

}  // namespace
}  // namespace ingress::perception
