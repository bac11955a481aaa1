// One scene of a scenario with every random choice made: the vehicle and its jitter seed, its
// pose, the ground's slope, the clutter, the sensor placements and the seeds of every capture.
// A scene depends only on the scenario and its index, so scene 7 is the same scene whether the
// batch runs it first, last, on another worker or in another shard.
#ifndef INGRESS_SCENARIOS_SCENE_PLAN_H_
#define INGRESS_SCENARIOS_SCENE_PLAN_H_

#include <Eigen/Geometry>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "models/mjcf.h"
#include "models/vehicle_truth.h"
#include "perception/config.h"
#include "scenarios/scenario.h"
#include "sensors_sim/simulation_settings.h"

namespace ingress::scenarios {

// Where a view is taken from: a paper preset, or a placement drawn around the vehicle. Both are
// posed from the vehicle's truth when the scene is built (RandomViewPose), so they fit every size.
struct PlannedView {
  std::string name;  // "PassengerMid", "Random3"
  std::optional<sensors_sim::ViewPreset> preset;
  // Random: a point on the footprint's outline, as the fraction of its perimeter walked
  // counter-clockwise from the front-left corner, pushed out by `standoff`; the head at `height`
  // looks at the floor's centre.
  double perimeter = 0;
  double standoff = 0, height = 0;  // m
};

struct ScenePlan {
  int index = 0;
  std::string id;          // "scene_0007": the scene's folder
  std::uint64_t seed = 0;  // every draw of the scene's capture derives from it
  std::string vehicle;     // catalog name or vehicle file
  DriveChoice drive = DriveChoice::kCatalog;
  bool right_hand_drive = false;  // resolved for kLeft / kRight / kRandom
  double jitter = 0;
  std::vector<ValueDraw> figures, features;  // the scenario's (Scenario::figures, features)
  models::WorldPlacement placement;
  // The ground's slope: the world is tilted by this rotation against gravity (see scene_run.h).
  double tilt = 0, tilt_direction = 0;  // rad
  GroundKind ground = GroundKind::kFlat;
  Scenario::Ground ground_spec;
  int clutter = 0;
  std::vector<sim::ClutterKind> clutter_kinds;
  sensors_sim::SimulationSettings simulation;  // the scenario's (Scenario::simulation)
  std::string head;  // sensors_sim::FindHead's name; every sensor is on it
  std::vector<SensorKind> sensors;
  SensorKind walkaround_camera = SensorKind::kXtion;  // Scenario::walkaround_camera
  std::vector<PlannedView> views;
  sensors_sim::HeadReportError head_error;
};

// The scene `index` of the scenario (0 <= index < scenario.count). `catalog_names` is what
// "random" draws from (the catalog's vehicle names, sorted).
ScenePlan PlanScene(const Scenario& scenario, int index,
                    const std::vector<std::string>& catalog_names);

// The perception seed of the scene: its seed within the configuration's range, so that
// `ingress perceive --set seed=N` on the scene's clouds reproduces what the runner found.
std::uint64_t PerceptionSeed(const ScenePlan& plan);

// The indices of shard `shard` (0-based) of `shards`: every index i with i mod shards == shard,
// so shards have sizes within one of each other and their union is the whole scenario.
std::vector<int> ShardIndices(int count, int shard, int shards);

// The world pose of a random view's head for the vehicle's truth and placement.
Eigen::Isometry3d RandomViewPose(const PlannedView& view, const models::VehicleTruth& truth,
                                 const models::WorldPlacement& placement);

// "scene_0007" (at least four digits, more for big scenarios).
std::string SceneId(int index);

}  // namespace ingress::scenarios

#endif  // INGRESS_SCENARIOS_SCENE_PLAN_H_
