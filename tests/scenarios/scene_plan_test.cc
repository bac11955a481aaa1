// Scene plans: a scene depends only on (scenario, index), every draw stays in its range, shards
// partition the scenario, and a random head stands where its plan says.
#include "scenarios/scene_plan.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <set>

#include "models/vehicle_geometry.h"
#include "tests/support/catalog.h"

namespace ingress::scenarios {
namespace {

const std::vector<std::string> kNames = {"a", "b", "c"};

Scenario Ranged() {
  Scenario s;
  s.name = "ranged";
  s.count = 300;
  s.vehicles = {"random"};
  s.drive = DriveChoice::kRandom;
  s.x = {-1, 2}, s.y = {0.5, 0.5}, s.yaw = {0, 1};
  s.ground.kind = GroundKind::kTilted;
  s.ground.tilt = {0.02, 0.05};
  s.clutter.min = 2, s.clutter.max = 5;
  s.views.random = 2;
  s.views.standoff = {0.5, 0.8};
  s.views.height = {1.1, 1.4};
  return s;
}

TEST(ScenePlanTest, ASceneDependsOnlyOnTheScenarioAndItsIndex) {
  Scenario small = Ranged(), big = Ranged();
  small.count = 5, big.count = 50;
  for (int i = 0; i < 5; ++i) {
    const ScenePlan a = PlanScene(small, i, kNames), b = PlanScene(big, i, kNames);
    EXPECT_EQ(a.seed, b.seed);
    EXPECT_EQ(a.vehicle, b.vehicle);
    EXPECT_EQ(a.placement.x, b.placement.x);
    EXPECT_EQ(a.clutter, b.clutter);
    EXPECT_EQ(a.views.back().perimeter, b.views.back().perimeter);
  }
  std::set<std::uint64_t> seeds;
  for (int i = 0; i < big.count; ++i) seeds.insert(PlanScene(big, i, kNames).seed);
  EXPECT_EQ(seeds.size(), 50u);
  Scenario other = big;
  other.seed = 2;
  EXPECT_NE(PlanScene(other, 0, kNames).seed, PlanScene(big, 0, kNames).seed);
}

TEST(ScenePlanTest, EveryDrawStaysInItsRangeAndCoversIt) {
  const Scenario s = Ranged();
  std::set<std::string> vehicles;
  std::set<int> clutter;
  std::set<bool> drives;
  double x_min = INFINITY, x_max = -INFINITY;
  for (int i = 0; i < s.count; ++i) {
    const ScenePlan p = PlanScene(s, i, kNames);
    EXPECT_EQ(p.id, SceneId(i));
    EXPECT_GE(p.placement.x, -1);
    EXPECT_LE(p.placement.x, 2);
    EXPECT_EQ(p.placement.y, 0.5);
    EXPECT_GE(p.placement.yaw, 0);
    EXPECT_LE(p.placement.yaw, 1);
    EXPECT_GE(p.tilt, 0.02);
    EXPECT_LE(p.tilt, 0.05);
    EXPECT_GE(p.clutter, 2);
    EXPECT_LE(p.clutter, 5);
    ASSERT_EQ(p.views.size(), 6u);  // four presets, two random
    for (std::size_t v = 4; v < 6; ++v) {
      EXPECT_FALSE(p.views[v].preset);
      EXPECT_GE(p.views[v].standoff, 0.5);
      EXPECT_LE(p.views[v].standoff, 0.8);
      EXPECT_GE(p.views[v].height, 1.1);
      EXPECT_LE(p.views[v].height, 1.4);
    }
    vehicles.insert(p.vehicle);
    clutter.insert(p.clutter);
    drives.insert(p.right_hand_drive);
    x_min = std::min(x_min, p.placement.x), x_max = std::max(x_max, p.placement.x);
  }
  EXPECT_EQ(vehicles, (std::set<std::string>{"a", "b", "c"}));
  EXPECT_EQ(clutter, (std::set<int>{2, 3, 4, 5}));
  EXPECT_EQ(drives.size(), 2u);
  EXPECT_LT(x_min, -0.9);
  EXPECT_GT(x_max, 1.9);
}

TEST(ScenePlanTest, ThePerceptionSeedIsOneTheConfigurationAccepts) {
  const Scenario s = Ranged();
  for (int i = 0; i < 50; ++i) {
    const std::uint64_t seed = PerceptionSeed(PlanScene(s, i, kNames));
    perception::Config config;
    EXPECT_TRUE(perception::ApplyConfigAssignment("seed=" + std::to_string(seed), config).ok());
    EXPECT_EQ(config.seed, seed);
  }
}

TEST(ScenePlanTest, AListOfVehiclesIsSweptInOrder) {
  Scenario s;
  s.count = 7;
  s.vehicles = {"x", "y", "z"};
  for (int i = 0; i < s.count; ++i) EXPECT_EQ(PlanScene(s, i, kNames).vehicle, s.vehicles[i % 3]);
}

TEST(ScenePlanTest, ShardsPartitionTheScenario) {
  for (int count = 0; count <= 40; ++count) {
    for (int shards = 1; shards <= 7; ++shards) {
      std::multiset<int> all;
      std::size_t smallest = SIZE_MAX, largest = 0;
      for (int shard = 0; shard < shards; ++shard) {
        const std::vector<int> indices = ShardIndices(count, shard, shards);
        all.insert(indices.begin(), indices.end());
        smallest = std::min(smallest, indices.size()), largest = std::max(largest, indices.size());
      }
      ASSERT_EQ(all.size(), static_cast<std::size_t>(count));
      for (int i = 0; i < count; ++i) ASSERT_EQ(all.count(i), 1u) << count << " " << shards;
      EXPECT_LE(largest - smallest, 1u);
    }
  }
}

// The distance from a point to the footprint rectangle's outline, by sampling the outline.
double DistanceToOutline(const Eigen::Vector2d& p, double l, double w) {
  double best = INFINITY;
  const int n = 4000;
  for (int k = 0; k < n; ++k) {
    const double t = static_cast<double>(k) / n * 2 * (l + w);
    Eigen::Vector2d q;
    if (t < l) {
      q = {l / 2 - t, w / 2};
    } else if (t < l + w) {
      q = {-l / 2, w / 2 - (t - l)};
    } else if (t < 2 * l + w) {
      q = {-l / 2 + (t - l - w), -w / 2};
    } else {
      q = {l / 2, -w / 2 + (t - 2 * l - w)};
    }
    best = std::min(best, (p - q).norm());
  }
  return best;
}

TEST(ScenePlanTest, ARandomHeadStandsOffTheFootprintAndLooksAtTheFloor) {
  const models::VehicleTruth truth =
      models::ComputeTruth(models::BuildVehicle(testing::CatalogSpec("golf_cart")).spec);
  const models::WorldPlacement placement{0.3, -0.2, 0.7};
  const double l = truth.footprint.length, w = truth.footprint.width;
  for (const double perimeter : {0.0, 0.1, 0.3, 0.45, 0.6, 0.8, 0.99}) {
    PlannedView view;
    view.perimeter = perimeter, view.standoff = 0.7, view.height = 1.3;
    const Eigen::Isometry3d head =
        placement.WorldFromVehicle().inverse() * RandomViewPose(view, truth, placement);
    const Eigen::Vector3d eye = head.translation();
    EXPECT_NEAR(eye.z(), 1.3, 1e-9);
    // Outside the footprint, at the standoff from its outline (corners sit on an edge's normal).
    EXPECT_TRUE(std::abs(eye.x()) > l / 2 || std::abs(eye.y()) > w / 2);
    EXPECT_NEAR(DistanceToOutline(eye.head<2>(), l, w), 0.7, 2e-3) << perimeter;
    const Eigen::Vector3d floor((truth.floor.x_min + truth.floor.x_max) / 2, 0, truth.floor.height);
    const Eigen::Vector3d forward = head.linear().col(0);
    EXPECT_NEAR(forward.dot((floor - eye).normalized()), 1, 1e-9);
  }
}

}  // namespace
}  // namespace ingress::scenarios
