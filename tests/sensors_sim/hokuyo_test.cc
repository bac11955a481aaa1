// The tilting Hokuyo against the datasheet and closed-form geometry.
#include "sensors_sim/hokuyo.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <set>

#include "models/vehicle_geometry.h"
#include "tests/support/catalog.h"

namespace ingress::sensors_sim {
namespace {

using models::PartLabel;
constexpr double kDeg = std::numbers::pi / 180;

// A tall, wide wall whose face is at x = 2 m, the golf cart far behind the head.
std::unique_ptr<sim::SimWorld> WallWorld(bool with_post) {
  sim::SceneDescription scene;
  scene.vehicle = models::BuildVehicle(testing::CatalogSpec("golf_cart"));
  scene.placement.x = -25;
  scene.clutter.push_back({models::Shape::kBox, 2.05, 0, 0, {0.05, 4.0, 3.0}});
  if (with_post) scene.clutter.push_back({models::Shape::kBox, 1.0, 0.3, 0, {0.05, 0.1, 3.0}});
  auto world = sim::SimWorld::Create(scene);
  EXPECT_TRUE(world.ok()) << world.error().Message();
  return std::move(world).value();
}

HokuyoConfig Ideal() {
  HokuyoConfig config;
  config.range_noise = false;
  config.mixed_pixels = false;
  return config;
}

const Eigen::Isometry3d kHead(Eigen::Translation3d(0, 0, 1.3));

TEST(HokuyoTest, BeamAnglesAndTimingAsTheDatasheetSays) {
  const HokuyoConfig c;
  EXPECT_DOUBLE_EQ(BeamAngle(c, 540), 0.0);
  EXPECT_NEAR(BeamAngle(c, 0), -135 * kDeg, 1e-12);
  EXPECT_NEAR(BeamAngle(c, 1080), 135 * kDeg, 1e-12);
  EXPECT_NEAR(BeamAngle(c, 541) - BeamAngle(c, 540), 0.25 * kDeg, 1e-12);
  // Sinusoid over [-45, 45] deg with a peak speed of 10 deg/s: half a period is pi 45 / 10 s.
  EXPECT_NEAR(SweepDuration(c), std::numbers::pi * 4.5, 1e-12);
  EXPECT_NEAR(TiltAt(c, 0), -45 * kDeg, 1e-12);
  EXPECT_NEAR(TiltAt(c, SweepDuration(c)), 45 * kDeg, 1e-12);
  double fastest = 0;
  for (double t = 0; t < SweepDuration(c); t += 0.001) {
    fastest = std::max(fastest, std::abs(TiltAt(c, t + 0.001) - TiltAt(c, t)) / 0.001);
  }
  EXPECT_LE(fastest, 10 * kDeg + 1e-6);
  EXPECT_GE(fastest, 9.99 * kDeg);
}

TEST(HokuyoTest, RangeToAKnownWallBeforeNoise) {
  auto world = WallWorld(false);
  const HokuyoSimulator hokuyo(Ideal());
  const HokuyoSweep sweep = hokuyo.Sweep(*world, kHead, 1);
  int on_wall = 0;
  for (std::size_t i = 0; i < sweep.cloud.size(); ++i) {
    if (sweep.labels[i] != PartLabel::kClutter) continue;
    ++on_wall;
    ASSERT_NEAR(sweep.cloud[i].x, 2.0, 1e-3) << i;
    EXPECT_NEAR(sweep.cloud[i].x, sweep.ideal_cloud[i].x, 1e-9);
  }
  EXPECT_GT(on_wall, 10000);
}

TEST(HokuyoTest, CoverageFollowsTheTiltScheduleAndTheKeptFieldOfView) {
  auto world = WallWorld(false);
  const HokuyoConfig config = Ideal();
  const HokuyoSweep sweep = HokuyoSimulator(config).Sweep(*world, kHead, 1);
  double max_elevation = -1, max_azimuth = 0;
  for (const auto& p : sweep.cloud) {
    max_elevation = std::max(max_elevation, double(std::atan2(p.z, std::hypot(p.x, p.y))));
    max_azimuth = std::max(max_azimuth, double(std::abs(std::atan2(p.y, p.x))));
    EXPECT_LE(p.getVector3fMap().norm(), 4.0f + 1e-4f) << "kept within 4 m";
  }
  EXPECT_NEAR(max_elevation, 45 * kDeg, 0.3 * kDeg) << "the sweep reaches the top of its tilt";
  EXPECT_LE(max_azimuth, 90 * kDeg + 1e-6) << "front 180 deg only";
  const int scans = static_cast<int>(std::floor(SweepDuration(config) / 0.025)) + 1;
  EXPECT_EQ(sweep.beams_cast, static_cast<std::size_t>(scans) * 721) << "721 beams in 180 deg";
}

TEST(HokuyoTest, RangeNoiseHasTheDatasheetSigmaAndBound) {
  auto world = WallWorld(false);
  HokuyoConfig config = Ideal();
  config.range_noise = true;
  const HokuyoSweep sweep = HokuyoSimulator(config).Sweep(*world, kHead, 7);
  double sum = 0, sum_sq = 0, worst = 0;
  int n = 0;
  for (std::size_t i = 0; i < sweep.cloud.size(); ++i) {
    const double e =
        sweep.cloud[i].getVector3fMap().norm() - sweep.ideal_cloud[i].getVector3fMap().norm();
    sum += e, sum_sq += e * e, worst = std::max(worst, std::abs(e)), ++n;
  }
  ASSERT_GT(n, 10000);
  EXPECT_NEAR(std::sqrt(sum_sq / n - (sum / n) * (sum / n)), 0.010, 0.001);
  EXPECT_LE(worst, 0.030 + 1e-6);
}

// A post 1 m in front of the wall: with mixed pixels some returns fall between the two.
TEST(HokuyoTest, MixedPixelsAtADepthEdge) {
  auto world = WallWorld(true);
  HokuyoConfig config = Ideal();
  config.mixed_pixels = true;
  const HokuyoSweep sweep = HokuyoSimulator(config).Sweep(*world, kHead, 3);
  int between = 0;
  // Above the ground (the head is 1.3 m up), between the post (x <= 1.05) and the wall (x = 2).
  auto off_surface = [](const pcl::PointXYZI& p) {
    return p.z > -1.0f && p.x > 1.05f && p.x < 1.95f;
  };
  for (const auto& p : sweep.cloud) between += off_surface(p);
  EXPECT_GT(between, 50);
  const HokuyoSweep clean = HokuyoSimulator(Ideal()).Sweep(*world, kHead, 3);
  int clean_between = 0;
  for (const auto& p : clean.cloud) clean_between += off_surface(p);
  EXPECT_EQ(clean_between, 0) << "without mixing every return is on a surface";
}

TEST(HokuyoTest, IntensityFollowsIncidence) {
  auto world = WallWorld(false);
  const HokuyoSweep sweep = HokuyoSimulator(Ideal()).Sweep(*world, kHead, 1);
  for (std::size_t i = 0; i < sweep.cloud.size(); ++i) {
    if (sweep.labels[i] != PartLabel::kClutter) continue;
    const auto& p = sweep.cloud[i];
    const double cos_incidence = p.x / p.getVector3fMap().norm();  // wall normal is -x
    EXPECT_NEAR(p.intensity, 4000 * 0.5 * cos_incidence, 1.0);
  }
}

TEST(HokuyoTest, SweepOfTheGolfCartSeesItsParts) {
  sim::SceneDescription scene;
  scene.vehicle = models::BuildVehicle(testing::CatalogSpec("golf_cart"));
  auto world = sim::SimWorld::Create(scene);
  ASSERT_TRUE(world.ok());
  const Eigen::Isometry3d head = Eigen::Translation3d(0.2, -1.8, 1.3) *
                                 Eigen::AngleAxisd(std::numbers::pi / 2, Eigen::Vector3d::UnitZ());
  const HokuyoSweep a = HokuyoSimulator(HokuyoConfig{}).Sweep(*world.value(), head, 5);
  const HokuyoSweep b = HokuyoSimulator(HokuyoConfig{}).Sweep(*world.value(), head, 5);
  std::set<PartLabel> seen(a.labels.begin(), a.labels.end());
  EXPECT_TRUE(seen.count(PartLabel::kFloor));
  EXPECT_TRUE(seen.count(PartLabel::kSeatCushion));
  EXPECT_TRUE(seen.count(PartLabel::kGround));
  ASSERT_EQ(a.cloud.size(), b.cloud.size());
  for (std::size_t i = 0; i < a.cloud.size(); ++i) ASSERT_EQ(a.cloud[i].x, b.cloud[i].x);
  EXPECT_TRUE(a.cloud.sensor_origin_.head<3>().isApprox(Eigen::Vector3f(0.2f, -1.8f, 1.3f)));
}

}  // namespace
}  // namespace ingress::sensors_sim
