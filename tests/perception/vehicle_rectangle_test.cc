// The vehicle rectangle search on synthetic heightmaps whose rectangle is known: the particle
// filter against the exhaustive oracle, the binned score against the exact count, the bounds, the
// seed, and the outputs (H_veh, the trimmed cloud).
#include "perception/vehicle_rectangle.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

#include "perception/internal/rectangle_scorer.h"

namespace ingress::perception {
namespace {

constexpr double kDeg = std::numbers::pi / 180;

// Heading error modulo 180 deg (front and back are not resolved by this stage).
double HeadingError(double a, double b) {
  const double d = std::fmod(std::abs(a - b), std::numbers::pi);
  return std::min(d, std::numbers::pi - d);
}

bool Inside(const VehicleRectangle& r, const Eigen::Vector2d& p) {
  const Eigen::Vector2d d = Eigen::Rotation2Dd(-r.theta) * (p - Eigen::Vector2d(r.x, r.y));
  return std::abs(d.x()) <= r.length / 2 && std::abs(d.y()) <= r.width / 2;
}

// A 6 x 5 m scene at 0.01 m: the vehicle rectangle filled with heights 0.3 to 1.5 m with
// `holes` of its cells missing (ragged coverage), and `clutter` boxes of 0.2 to 0.5 m kept at
// least 0.4 m from the vehicle.
Heightmap Scene(const VehicleRectangle& truth, double holes, int clutter, std::uint32_t seed) {
  Heightmap map({-3.0, -2.5}, 0.01, 600, 500);
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (int r = 0; r < map.rows(); ++r) {
    for (int c = 0; c < map.cols(); ++c) {
      if (Inside(truth, map.CellCenter(c, r)) && u(rng) >= holes) {
        map.at(c, r) = static_cast<float>(0.3 + 1.2 * u(rng));
      }
    }
  }
  VehicleRectangle grown = truth;
  grown.length += 0.8, grown.width += 0.8;
  for (int placed = 0; placed < clutter;) {
    const Eigen::Vector2d centre(-2.7 + 5.4 * u(rng), -2.2 + 4.4 * u(rng));
    const double half = 0.1 + 0.15 * u(rng);
    bool clear = true;
    for (const double dx : {-half, half}) {
      for (const double dy : {-half, half}) {
        clear = clear && !Inside(grown, centre + Eigen::Vector2d(dx, dy));
      }
    }
    if (!clear) continue;
    ++placed;
    for (int r = 0; r < map.rows(); ++r) {
      for (int c = 0; c < map.cols(); ++c) {
        const Eigen::Vector2d d = map.CellCenter(c, r) - centre;
        if (std::abs(d.x()) <= half && std::abs(d.y()) <= half) map.at(c, r) = 0.8f;
      }
    }
  }
  return map;
}

const VehicleRectangle kCart{0.31, -0.22, 0.47, 2.40, 1.22};  // a golf cart, rotated 27 deg

TEST(VehicleRectangleTest, BinnedScoreMatchesTheExactCountAtBinAngles) {
  const Heightmap map = Scene(kCart, 0.1, 4, 1);
  auto scorer = RectangleScorer::Build(map, VehicleConfig{});
  ASSERT_TRUE(scorer.ok()) << scorer.error().Message();
  for (const int bin : {0, 13, 27, 44, 89}) {
    for (const double length : {2.2, 2.4, 2.9}) {
      VehicleRectangle r = kCart;
      r.theta = scorer.value().BinAngle(bin);
      r.length = length;
      const double binned = scorer.value().Score(r), exact = scorer.value().ExactScore(r);
      // The two disagree only at the edges: the binned score resamples pooled cells onto the
      // rotated grid, the exact one places each at the mean of its data. Half a 3 cm cell on
      // each side of a 2.4 x 1.2 m rectangle moves about 4 % of its area, weighted 1.5.
      EXPECT_NEAR(binned, exact, 0.06 * r.length * r.width) << bin << " " << length;
      // A rectangle at theta + 90 deg with length and width swapped is the same rectangle.
      VehicleRectangle turned = r;
      turned.theta += std::numbers::pi / 2;
      std::swap(turned.length, turned.width);
      EXPECT_DOUBLE_EQ(scorer.value().Score(turned), binned);
    }
  }
}

TEST(VehicleRectangleTest, ParticleFilterReachesTheExhaustiveOptimumAndTheTruth) {
  for (const std::uint32_t seed : {1u, 2u, 3u}) {
    VehicleRectangle truth = kCart;
    truth.theta = (17.0 + 41.0 * seed) * kDeg;
    truth.x = -0.3 + 0.25 * seed;
    const Heightmap map = Scene(truth, 0.15, 6, seed);
    auto found = FindVehicleRectangle(map, VehicleConfig{}, seed);
    ASSERT_TRUE(found.ok()) << found.error().Message();
    auto oracle = ExhaustiveVehicleSearch(map, VehicleConfig{}, {0.1, 2, 0.05});
    ASSERT_TRUE(oracle.ok());
    // The particle filter's best binned score is at least 98 % of the exhaustive optimum.
    EXPECT_GE(found.value().particle_filter_score, 0.98 * oracle.value().score) << seed;
    const VehicleRectangle& r = found.value().rectangle;
    EXPECT_NEAR(r.x, truth.x, 0.03) << seed;
    EXPECT_NEAR(r.y, truth.y, 0.03) << seed;
    EXPECT_LT(HeadingError(r.theta, truth.theta), 0.5 * kDeg) << seed;
    EXPECT_NEAR(r.length, truth.length, 0.03) << seed;
    EXPECT_NEAR(r.width, truth.width, 0.03) << seed;
    EXPECT_GE(found.value().score, found.value().particle_filter_score - 0.05);
  }
}

TEST(VehicleRectangleTest, BoundsAreHonouredAndTheSeedDecides) {
  VehicleConfig config;
  config.length_max = 2.2;  // shorter than the vehicle in the scene
  config.aspect_max = 2.0;
  const Heightmap map = Scene(kCart, 0.1, 3, 4);
  auto a = FindVehicleRectangle(map, config, 8);
  auto b = FindVehicleRectangle(map, config, 8);
  ASSERT_TRUE(a.ok() && b.ok());
  EXPECT_TRUE(WithinBounds(a.value().rectangle, config));
  EXPECT_TRUE(WithinBounds(a.value().particle_filter, config));
  EXPECT_LE(a.value().rectangle.length, 2.2);
  EXPECT_EQ(a.value().rectangle.x, b.value().rectangle.x);
  EXPECT_EQ(a.value().rectangle.theta, b.value().rectangle.theta);
  EXPECT_EQ(a.value().score, b.value().score);
}

TEST(VehicleRectangleTest, ImpossibleBoundsAndEmptyScenesAreErrors) {
  VehicleConfig config;
  config.aspect_min = 5;  // no l / w in the bounds reaches 5
  const Heightmap map = Scene(kCart, 0, 0, 1);
  auto result = FindVehicleRectangle(map, config, 1);
  ASSERT_FALSE(result.ok());
  EXPECT_NE(result.error().what.find("no rectangle satisfies the bounds"), std::string::npos);
  result = FindVehicleRectangle(Heightmap({0, 0}, 0.01, 100, 100), VehicleConfig{}, 1);
  ASSERT_FALSE(result.ok());
  EXPECT_NE(result.error().what.find("no data"), std::string::npos);
}

TEST(VehicleRectangleTest, VehicleHeightmapAndTrimmedCloudAreInTheRectangle) {
  const Heightmap map = Scene(kCart, 0, 0, 1);
  const Heightmap vehicle = VehicleHeightmap(map, kCart);
  EXPECT_EQ(vehicle.cols(), 240);
  EXPECT_EQ(vehicle.rows(), 122);
  // Every vehicle cell samples the scene cell under its centre.
  const Eigen::Isometry3d rectified_from_vehicle = RectifiedFromVehicle(kCart);
  for (int r = 0; r < vehicle.rows(); r += 7) {
    for (int c = 0; c < vehicle.cols(); c += 7) {
      const Eigen::Vector2d local = vehicle.CellCenter(c, r);
      const Eigen::Vector3d p = rectified_from_vehicle * Eigen::Vector3d(local.x(), local.y(), 0);
      const auto cell = map.CellAt(p.x(), p.y());
      ASSERT_TRUE(cell.has_value());
      EXPECT_EQ(vehicle.at(c, r), map.at(cell->col, cell->row));
    }
  }
  pcl::PointCloud<pcl::PointXYZ> cloud;
  std::mt19937 rng(2);
  std::uniform_real_distribution<float> u(-3.0f, 3.0f);
  std::size_t inside = 0;
  for (int i = 0; i < 5000; ++i) {
    const pcl::PointXYZ p(u(rng), u(rng), 0.5f);
    inside += Inside(kCart, Eigen::Vector2d(p.x, p.y)) ? 1 : 0;
    cloud.push_back(p);
  }
  const auto trimmed = TrimToRectangle(cloud, kCart);
  EXPECT_EQ(trimmed.size(), inside);
  for (const auto& p : trimmed) EXPECT_TRUE(Inside(kCart, Eigen::Vector2d(p.x, p.y)));
}

}  // namespace
}  // namespace ingress::perception
