// The Livox Mid-360 model against the sheet: its field (no ray outside -7..+52 deg), its point
// rate, its coverage growing over 0.1, 0.5 and 1 s, a pattern that does not repeat within a
// second, its range noise, its blind zone, the motion distortion of a moving head, and its PCD
// fields.
#include "sensors_sim/mid360.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <set>
#include <utility>

#include "perception/cloud_io.h"
#include "tests/support/catalog.h"
#include "tests/support/temp_dir.h"

namespace ingress::sensors_sim {
namespace {

using models::PartLabel;
constexpr double kDegree = std::numbers::pi / 180;

// The share of the field's 1 x 1 deg cells that the first `seconds` of the pattern hit.
double Coverage(const Mid360Config& config, double seconds) {
  std::set<std::pair<int, int>> cells;
  const auto count = static_cast<std::int64_t>(seconds * config.point_rate);
  for (std::int64_t k = 0; k < count; ++k) {
    const Mid360Ray ray = Mid360PatternRay(config, k);
    const double azimuth = ray.azimuth / kDegree + 360;  // (0, 360]
    cells.insert({static_cast<int>(azimuth) % 360,
                  static_cast<int>((ray.elevation - config.min_elevation) / kDegree)});
  }
  return static_cast<double>(cells.size()) / (360.0 * 59.0);
}

// The golf cart, and a lidar beside its driver's door at the G1's head height, mounted upside
// down as on the G1: its field then looks 52 deg down to 7 deg up.
struct Scene {
  std::unique_ptr<sim::SimWorld> world;
  Eigen::Isometry3d lidar =
      Eigen::Translation3d(0.3, 1.5, 1.2) * Eigen::AngleAxisd(M_PI, Eigen::Vector3d::UnitX());
};
Scene GolfCart() {
  sim::SceneDescription description;
  description.vehicle = models::BuildVehicle(testing::CatalogSpec("golf_cart"));
  auto world = sim::SimWorld::Create(description);
  EXPECT_TRUE(world.ok());
  return {std::move(world).value()};
}

TEST(Mid360Test, NoRayLeavesTheFieldAndEveryAzimuthIsSwept) {
  const Mid360Config config;
  double lowest = 1, highest = -1;
  std::set<int> azimuths;
  for (std::int64_t k = 0; k < 200000; ++k) {
    const Mid360Ray ray = Mid360PatternRay(config, k);
    lowest = std::min(lowest, ray.elevation), highest = std::max(highest, ray.elevation);
    azimuths.insert(static_cast<int>(ray.azimuth / kDegree + 360) % 360);
    ASSERT_EQ(ray.laser, k % 4);
    ASSERT_NEAR(ray.time, static_cast<double>(k) / 200000.0, 1e-12);
  }
  EXPECT_GE(lowest, -7 * kDegree - 1e-12);
  EXPECT_LE(highest, 52 * kDegree + 1e-12);
  EXPECT_LT(lowest, -6 * kDegree);  // the whole field is used
  EXPECT_GT(highest, 51 * kDegree);
  EXPECT_EQ(azimuths.size(), 360u);
  // Starting at the top, as the table: the fan spans 43.6-52 deg at t = 0.
  EXPECT_NEAR(Mid360PatternRay(config, 0).elevation / kDegree, 52, 0.01);
  EXPECT_NEAR(Mid360PatternRay(config, 3).elevation / kDegree, 43.6, 0.01);
}

TEST(Mid360Test, CoverageGrowsWithIntegrationTime) {
  const Mid360Config config;
  const double c01 = Coverage(config, 0.1), c05 = Coverage(config, 0.5), c1 = Coverage(config, 1);
  EXPECT_GT(c01, 0.4);
  EXPECT_GT(c05, c01 + 0.3);
  EXPECT_GT(c1, c05);
  EXPECT_GT(c1, 0.97);
}

TEST(Mid360Test, ThePatternDoesNotRepeatWithinASecond) {
  // Frame 0's rays in 0.05 deg cells; the other nine frames of the second hit few of them (a
  // pattern that repeated every frame, or every few, would hit nearly all).
  const Mid360Config config;
  auto cell = [](const Mid360Ray& ray) {
    return std::pair{static_cast<long>(std::floor(ray.azimuth / (0.05 * kDegree))),
                     static_cast<long>(std::floor(ray.elevation / (0.05 * kDegree)))};
  };
  std::set<std::pair<long, long>> first;
  for (std::int64_t k = 0; k < 20000; ++k) first.insert(cell(Mid360PatternRay(config, k)));
  for (int frame = 1; frame < 10; ++frame) {
    int again = 0;
    for (std::int64_t k = 0; k < 20000; ++k) {
      again += first.count(cell(Mid360PatternRay(config, frame * 20000 + k))) > 0;
    }
    EXPECT_LT(again, 0.05 * 20000) << "frame " << frame;
  }
}

TEST(Mid360Test, PointRateAndBlindZoneAndRangeLimits) {
  Scene scene = GolfCart();
  for (const double seconds : {0.1, 0.5}) {
    Mid360Config config;
    config.integration_time = seconds;
    const Mid360Scan scan = Mid360Simulator(config).Scan(*scene.world, MovingPose{scene.lidar}, 7);
    EXPECT_EQ(scan.rays_cast, static_cast<std::size_t>(std::lround(200000 * seconds)));
    EXPECT_GT(static_cast<double>(scan.cloud.size()), 0.3 * static_cast<double>(scan.rays_cast));
    EXPECT_EQ(scan.labels.size(), scan.cloud.size());
    for (const LivoxPoint& p : scan.ideal_cloud) {
      ASSERT_GE(p.position().norm(), 0.1f - 1e-6f);
      ASSERT_LE(p.timestamp, seconds);
    }
  }
  const Mid360Config config;
  EXPECT_DOUBLE_EQ(Mid360MaxRange(config, 0.1), 40);
  EXPECT_DOUBLE_EQ(Mid360MaxRange(config, 0.8), 70);
}

TEST(Mid360Test, RangeNoiseFollowsTheSheet) {
  Mid360Config config;
  EXPECT_NEAR(Mid360RangeSigma(config, 0.2), 0.03, 1e-12);
  EXPECT_NEAR(Mid360RangeSigma(config, 10), 0.02, 1e-12);
  EXPECT_NEAR(Mid360RangeSigma(config, 20), 0.04, 1e-12);
  // The measured ranges against the true ones, in units of the sheet's sigma at each range: one.
  config.angular_noise = false;
  config.integration_time = 0.5;
  Scene scene = GolfCart();
  const Mid360Scan scan = Mid360Simulator(config).Scan(*scene.world, MovingPose{scene.lidar}, 3);
  double sum = 0, sum_sq = 0;
  for (std::size_t i = 0; i < scan.cloud.size(); ++i) {
    const double truth = scan.ideal_cloud[i].position().cast<double>().norm();
    const double e =
        (scan.cloud[i].position().cast<double>().norm() - truth) / Mid360RangeSigma(config, truth);
    sum += e, sum_sq += e * e;
  }
  const double n = static_cast<double>(scan.cloud.size());
  ASSERT_GT(n, 10000);
  EXPECT_NEAR(sum / n, 0, 0.03);
  EXPECT_NEAR(std::sqrt(sum_sq / n), 1, 0.05);
  // The angular noise: directions off by 0.15 deg on each axis.
  config.angular_noise = true, config.range_noise = false;
  const Mid360Scan turned = Mid360Simulator(config).Scan(*scene.world, MovingPose{scene.lidar}, 3);
  double angle_sq = 0;
  for (std::size_t i = 0; i < turned.cloud.size(); ++i) {
    const Eigen::Vector3d a = turned.cloud[i].position().cast<double>().normalized();
    const Eigen::Vector3d b = turned.ideal_cloud[i].position().cast<double>().normalized();
    angle_sq += std::pow(std::acos(std::min(1.0, a.dot(b))), 2);
  }
  // Two axes of sigma each: the angle's RMS is sqrt(2) sigma.
  EXPECT_NEAR(std::sqrt(angle_sq / static_cast<double>(turned.cloud.size())),
              std::sqrt(2.0) * 0.15 * kDegree, 0.1 * std::sqrt(2.0) * 0.15 * kDegree);
}

TEST(Mid360Test, AMovingHeadDistortsTheScanAndTheTimesUndoIt) {
  // Pitching at 0.5 rad/s and walking at 1 m/s: each ground point lies on the ground (z = 0)
  // seen from the pose of its own time, and far off it seen from the start pose.
  Scene scene = GolfCart();
  Mid360Config config;
  config.range_noise = config.angular_noise = false;
  const MovingPose motion{scene.lidar, Eigen::Vector3d(1, 0, 0), Eigen::Vector3d(0, 0.5, 0)};
  const Mid360Scan scan = Mid360Simulator(config).Scan(*scene.world, motion, 11);
  int ground = 0, off_from_start = 0;
  double last = -1;
  for (std::size_t i = 0; i < scan.cloud.size(); ++i) {
    const LivoxPoint& p = scan.ideal_cloud[i];
    ASSERT_GE(p.timestamp, last);
    last = p.timestamp;
    if (scan.labels[i] != PartLabel::kGround) continue;
    ++ground;
    const Eigen::Vector3d local = p.position().cast<double>();
    EXPECT_NEAR((motion.At(p.timestamp) * local).z(), 0, 2e-3);
    off_from_start += std::abs((motion.start * local).z()) > 0.01;
  }
  ASSERT_GT(ground, 1000);
  EXPECT_GT(off_from_start, ground / 2);
  EXPECT_GT(last, 0.099);
}

TEST(Mid360Test, ItsPcdHasTheDriversFieldsAndPerceptionReadsIt) {
  Scene scene = GolfCart();
  const Mid360Scan scan = Mid360Simulator(Mid360Config{}).Scan(*scene.world, {scene.lidar}, 2);
  testing::TempDir dir;
  const std::string path = dir.File("mid360.pcd");
  ASSERT_TRUE(WriteLivoxPcd(path, scan.cloud).ok());
  EXPECT_NE(testing::ReadFile(path).find("FIELDS x y z intensity tag line timestamp"),
            std::string::npos);
  auto read = perception::ReadPcdXyz(path);
  ASSERT_TRUE(read.ok()) << read.error().Message();
  ASSERT_GT(scan.cloud.size(), 1000u);
  ASSERT_EQ(read.value().cloud.size(), scan.cloud.size());
  EXPECT_EQ(read.value().cloud[10].x, scan.cloud[10].x);
  EXPECT_TRUE(WriteLivoxPcd(dir.File("empty.pcd"), {}).ok());
  EXPECT_TRUE(perception::ReadPcdXyz(dir.File("empty.pcd")).ok());
}

}  // namespace
}  // namespace ingress::sensors_sim
