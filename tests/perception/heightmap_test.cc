#include "perception/heightmap.h"

#include <gtest/gtest.h>
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include <cmath>
#include <limits>

#include "tests/support/random_cloud.h"

namespace ingress::perception {
namespace {

// The oracle: for one cell, the highest finite z of the points whose (x, y) lies in the cell's
// half-open square, found by looking at every point.
float BruteForceCellMax(const pcl::PointCloud<pcl::PointXYZ>& cloud, const Heightmap& map, int col,
                        int row) {
  const double x0 = map.origin().x() + col * map.resolution();
  const double y0 = map.origin().y() + row * map.resolution();
  float best = Heightmap::kNoData;
  for (const pcl::PointXYZ& p : cloud.points) {
    if (std::isfinite(p.z) && p.x >= x0 && p.x < x0 + map.resolution() && p.y >= y0 &&
        p.y < y0 + map.resolution()) {
      best = std::max(best, p.z);
    }
  }
  return best;
}

void ExpectMatchesOracle(const pcl::PointCloud<pcl::PointXYZ>& cloud, const Heightmap& map) {
  for (int row = 0; row < map.rows(); ++row) {
    for (int col = 0; col < map.cols(); ++col) {
      ASSERT_EQ(map.at(col, row), BruteForceCellMax(cloud, map, col, row))
          << "cell " << col << ", " << row;
    }
  }
}

TEST(HeightmapTest, MatchesBruteForceOnRandomClouds) {
  for (std::uint32_t seed = 1; seed <= 5; ++seed) {
    auto cloud = testing::RandomCloud(2000, {-0.3f, 0.1f, 0.0f, 0.2f, 0.45f, 1.5f}, seed);
    HeightmapConfig config;
    config.resolution = 0.02;
    auto built = BuildHeightmap(cloud, config);
    ASSERT_TRUE(built.ok()) << built.error().Message();
    const Heightmap& map = built.value().heightmap;
    EXPECT_EQ(built.value().points_used, cloud.size()) << "the bounding box holds every point";
    ExpectMatchesOracle(cloud, map);
  }
}

TEST(HeightmapTest, BoundingBoxGridCoversThePointsTightly) {
  pcl::PointCloud<pcl::PointXYZ> cloud;
  cloud.push_back({1.0f, 2.0f, 0.5f});
  cloud.push_back({1.255f, 2.031f, 0.7f});
  auto built = BuildHeightmap(cloud, HeightmapConfig{});
  ASSERT_TRUE(built.ok());
  const Heightmap& map = built.value().heightmap;
  EXPECT_DOUBLE_EQ(map.origin().x(), 1.0);
  EXPECT_DOUBLE_EQ(map.origin().y(), 2.0);
  EXPECT_EQ(map.cols(), 26);  // 0.255 m at 0.01 m: cells 0..25
  EXPECT_EQ(map.rows(), 4);   // 0.031 m: cells 0..3
  EXPECT_FLOAT_EQ(map.at(0, 0), 0.5f);
  EXPECT_FLOAT_EQ(map.at(25, 3), 0.7f);
  EXPECT_FALSE(map.has_data(1, 1));
}

TEST(HeightmapTest, GivenRegionSkipsAndCountsOutsidePoints) {
  auto cloud = testing::RandomCloud(3000, {-1, -1, 0, 1, 1, 1}, 9);
  cloud.push_back({NAN, 0.0f, 0.3f});
  cloud.push_back({0.0f, 0.0f, std::numeric_limits<float>::infinity()});
  const GroundBox region{-0.5, -0.25, 0.5, 0.75};
  HeightmapConfig config;
  config.resolution = 0.05;
  auto built = BuildHeightmap(cloud, config, region);
  ASSERT_TRUE(built.ok()) << built.error().Message();
  const Heightmap& map = built.value().heightmap;
  EXPECT_EQ(map.cols(), 20);
  EXPECT_EQ(map.rows(), 20);
  std::size_t inside = 0;
  for (std::size_t i = 0; i < 3000; ++i) {
    const auto& p = cloud[i];
    inside += p.x >= -0.5f && p.x < 0.5f && p.y >= -0.25f && p.y < 0.75f;
  }
  EXPECT_EQ(built.value().points_used, inside);
  EXPECT_EQ(built.value().points_non_finite, 2u);
  EXPECT_EQ(built.value().points_outside, 3000 - inside);
  ExpectMatchesOracle(cloud, map);
}

TEST(HeightmapTest, CellConversionsAgree) {
  Heightmap map(Eigen::Vector2d(-2.0, 3.0), 0.01, 400, 300);
  for (int row = 0; row < map.rows(); row += 37) {
    for (int col = 0; col < map.cols(); col += 41) {
      const Eigen::Vector2d centre = map.CellCenter(col, row);
      const auto cell = map.CellAt(centre.x(), centre.y());
      ASSERT_TRUE(cell.has_value());
      EXPECT_EQ(*cell, (CellIndex{col, row}));
    }
  }
  EXPECT_FALSE(map.CellAt(-2.0001, 3.5).has_value());
  EXPECT_FALSE(map.CellAt(2.0, 3.5).has_value()) << "the upper edge is outside (half-open)";
  EXPECT_FALSE(map.CellAt(NAN, 3.5).has_value());
  const GroundBox extent = map.Extent();
  EXPECT_DOUBLE_EQ(extent.max_x, 2.0);
  EXPECT_DOUBLE_EQ(extent.max_y, 6.0);
}

TEST(HeightmapTest, EmptyAndAllNanCloudsSayWhy) {
  pcl::PointCloud<pcl::PointXYZ> empty;
  auto built = BuildHeightmap(empty, HeightmapConfig{});
  ASSERT_FALSE(built.ok());
  EXPECT_EQ(built.error().what, "the cloud is empty");
  pcl::PointCloud<pcl::PointXYZ> nan_cloud;
  nan_cloud.push_back({NAN, NAN, NAN});
  built = BuildHeightmap(nan_cloud, HeightmapConfig{});
  ASSERT_FALSE(built.ok());
  EXPECT_EQ(built.error().what, "the cloud has no finite point");
}

TEST(HeightmapTest, RefusesAGridLargerThanTheLimit) {
  // A cloud in millimetres: 3000 "m" across at 0.01 m cells is 9e10 cells (the grid adds one cell
  // so the far edge is inside).
  pcl::PointCloud<pcl::PointXYZ> cloud;
  cloud.push_back({0, 0, 0});
  cloud.push_back({3000, 3000, 1000});
  auto built = BuildHeightmap(cloud, HeightmapConfig{});
  ASSERT_FALSE(built.ok());
  EXPECT_NE(built.error().what.find("heightmap.max_cells"), std::string::npos);
  EXPECT_NE(built.error().what.find("3000.010 m x 3000.010 m"), std::string::npos)
      << built.error().what;
}

}  // namespace
}  // namespace ingress::perception
