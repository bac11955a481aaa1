#include "scenarios/scene_plan.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <random>

#include "core/check.h"

namespace ingress::scenarios {
namespace {

// SplitMix64's finalizer (Steele, Lea and Flood 2014): neighbouring (seed, index) pairs give
// unrelated streams, which seed + index fed to mt19937_64 would not guarantee.
std::uint64_t Mix(std::uint64_t x) {
  x += 0x9e3779b97f4a7c15ULL;
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ULL;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebULL;
  return x ^ (x >> 31);
}

double Draw(const Interval& range, std::mt19937_64& rng) {
  if (range.min == range.max) return range.min;
  return std::uniform_real_distribution<double>(range.min, range.max)(rng);
}

}  // namespace

std::string SceneId(int index) {
  char id[32];
  std::snprintf(id, sizeof(id), "scene_%04d", index);
  return id;
}

ScenePlan PlanScene(const Scenario& scenario, int index,
                    const std::vector<std::string>& catalog_names) {
  INGRESS_CHECK(index >= 0 && index < scenario.count, "a scene index within the scenario's count");
  ScenePlan plan;
  plan.index = index;
  plan.id = SceneId(index);
  plan.seed = Mix(scenario.seed * 0x100000001b3ULL + static_cast<std::uint64_t>(index));
  std::mt19937_64 rng(plan.seed);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  // Every draw happens whether or not the scenario uses it, in a fixed order, so changing one
  // setting (say, the clutter count) does not move every other draw of the scene.
  const double vehicle_draw = unit(rng);
  const double drive_draw = unit(rng);
  plan.vehicle = scenario.vehicles[static_cast<std::size_t>(index) % scenario.vehicles.size()];
  if (plan.vehicle == "random" && !catalog_names.empty()) {
    const auto pick = std::min(
        catalog_names.size() - 1,
        static_cast<std::size_t>(vehicle_draw * static_cast<double>(catalog_names.size())));
    plan.vehicle = catalog_names[pick];
  }
  plan.drive = scenario.drive;
  plan.right_hand_drive = scenario.drive == DriveChoice::kRight ||
                          (scenario.drive == DriveChoice::kRandom && drive_draw < 0.5);
  plan.jitter = scenario.jitter;
  plan.figures = scenario.figures;
  plan.features = scenario.features;
  plan.placement.x = Draw(scenario.x, rng);
  plan.placement.y = Draw(scenario.y, rng);
  plan.placement.yaw = Draw(scenario.yaw, rng);
  const double tilt = Draw(scenario.ground.tilt, rng);
  const double tilt_direction = 2 * std::numbers::pi * unit(rng);
  plan.ground = scenario.ground.kind;
  plan.ground_spec = scenario.ground;
  if (plan.ground == GroundKind::kTilted) plan.tilt = tilt, plan.tilt_direction = tilt_direction;
  const double clutter_draw = unit(rng);
  plan.clutter =
      scenario.clutter.min +
      std::min(scenario.clutter.max - scenario.clutter.min,
               static_cast<int>(clutter_draw * (scenario.clutter.max - scenario.clutter.min + 1)));
  plan.clutter_kinds = scenario.clutter.kinds;
  plan.simulation = scenario.simulation;
  plan.head = scenario.head;
  plan.sensors = scenario.sensors;
  plan.walkaround_camera = scenario.walkaround_camera;
  plan.head_error = scenario.head_error;
  for (const sensors_sim::ViewPreset preset : scenario.views.presets) {
    plan.views.push_back({std::string(sensors_sim::ViewName(preset)), preset});
  }
  for (int k = 0; k < scenario.views.random; ++k) {
    PlannedView view;
    view.name = "Random" + std::to_string(k);
    view.perimeter = unit(rng);
    view.standoff = Draw(scenario.views.standoff, rng);
    view.height = Draw(scenario.views.height, rng);
    plan.views.push_back(view);
  }
  return plan;
}

Eigen::Isometry3d RandomViewPose(const PlannedView& view, const models::VehicleTruth& truth,
                                 const models::WorldPlacement& placement) {
  const double l = truth.footprint.length, w = truth.footprint.width;
  // Walk the outline counter-clockwise from the front-left corner: left side, back, right, front.
  double s = view.perimeter * 2 * (l + w);
  Eigen::Vector2d point, outward;
  if (s < l) {
    point = {l / 2 - s, w / 2}, outward = {0, 1};
  } else if ((s -= l) < w) {
    point = {-l / 2, w / 2 - s}, outward = {-1, 0};
  } else if ((s -= w) < l) {
    point = {-l / 2 + s, -w / 2}, outward = {0, -1};
  } else {
    s -= l;
    point = {l / 2, -w / 2 + std::min(s, w)}, outward = {1, 0};
  }
  // The footprint's own centre and heading (a brush guard or an open tailgate moves the centre).
  const auto& f = truth.footprint;
  const Eigen::Vector2d eye =
      Eigen::Vector2d(f.x, f.y) + Eigen::Rotation2Dd(f.theta) * (point + outward * view.standoff);
  const Eigen::Vector3d target((truth.floor.x_min + truth.floor.x_max) / 2, 0, truth.floor.height);
  return placement.WorldFromVehicle() *
         sensors_sim::LookAt(Eigen::Vector3d(eye.x(), eye.y(), view.height), target);
}

std::uint64_t PerceptionSeed(const ScenePlan& plan) {
  return plan.seed % perception::kMaxConfigSeed;
}

std::vector<int> ShardIndices(int count, int shard, int shards) {
  INGRESS_CHECK(shards >= 1 && shard >= 0 && shard < shards, "shard K of N with 0 <= K < N");
  std::vector<int> indices;
  for (int i = shard; i < count; i += shards) indices.push_back(i);
  return indices;
}

}  // namespace ingress::scenarios
