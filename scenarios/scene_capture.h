// One scene's capture (DESIGN.md, One scene end to end): the vehicle built from its plan, the
// MuJoCo world with its clutter, the fused walkaround model and every planned view taken with the
// simulated sensors, each written into the scene folder as it is taken. `ingress run` perceives
// what this returns; `ingress capture` is this alone, so the same plan gives the same bytes from
// both.
//
// Every random draw comes from the plan's seed, one stream per kind of draw (jitter, clutter,
// bumps, walkaround, views), so adding a view does not change the walkaround.
#ifndef INGRESS_SCENARIOS_SCENE_CAPTURE_H_
#define INGRESS_SCENARIOS_SCENE_CAPTURE_H_

#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include <Eigen/Geometry>
#include <atomic>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "core/result.h"
#include "models/part_label.h"
#include "models/vehicle_truth.h"
#include "perception/ground.h"
#include "scenarios/catalog_config.h"
#include "scenarios/scene_plan.h"
#include "sensors_sim/walkaround.h"

namespace ingress::scenarios {

struct CaptureOptions {
  std::string catalog_directory;  // where catalog names are looked up
  bool walkaround = true;         // the fused model (ingress run always needs it)
  bool ideal_clouds = false;      // also VIEW_SENSOR_ideal.pcd: the same rays without noise
  // Called as the walkaround's frames are fused (done, total); may be empty.
  std::function<void(int, int)> walkaround_progress;
  // Checked between the steps; when set the capture stops and returns nothing.
  const std::atomic<bool>* stop = nullptr;
};

// Everything one scene captured, before perception, and what grading needs of the truth.
struct SceneCapture {
  models::VehicleTruth truth;
  std::string vehicle;  // the spec's name
  // The frame the robot knows (its IMU's gravity) against the simulated world (scene_run.h).
  Eigen::Isometry3d gravity_from_world = Eigen::Isometry3d::Identity();
  struct View {
    std::string name;  // "PassengerMid_xtion"
    SensorKind sensor;
    Eigen::Isometry3d world_from_sensor;   // the head's pose with the sensor's mount
    perception::HeadReport report;         // the sensor's own (sensors_sim/heads.h)
    pcl::PointCloud<pcl::PointXYZ> cloud;  // the sensor's body frame; the Xtion's organized
    std::vector<models::PartLabel> labels;
  };
  pcl::PointCloud<pcl::PointXYZ> model;  // the fused walkaround, gravity frame
  // The walkaround's frames and pose graph (its cloud is `model`); when options.walkaround.
  std::optional<sensors_sim::WalkaroundModel> walkaround;
  std::vector<View> views;
};

// The plan's vehicle and its truth as the capture builds it: the catalog vehicle jittered, its
// figures and features drawn (scenarios/vehicle_draw.h), or the model file imported.
Result<SceneVehicle> PlannedVehicle(const ScenePlan& plan, const std::string& catalog_directory);

// Builds, simulates and captures the plan into `folder`:
//   scene.json, truth.json, world.xml, vehicle.urdf, meshes/
//   clouds/walkaround.pcd (gravity frame), clouds/VIEW.json (true head pose and head report),
//   clouds/VIEW_SENSOR.pcd (sensor body frame, VIEWPOINT set), VIEW_SENSOR_labels.pcd,
//   and for a RealSense VIEW_SENSOR_depth.png (its z16 image: 16-bit grey, mm, 0 no data)
//   capture.json          last, when options.walkaround: the capture is whole
// Nothing when stopped by options.stop.
Result<std::optional<SceneCapture>> CaptureScene(const ScenePlan& plan, const std::string& folder,
                                                 const CaptureOptions& options);

// Whether `folder` holds a whole capture of `plan`: its capture.json, and a scene.json that is
// this plan's (a folder captured for another scenario, or by an older ingress, is not).
bool CaptureComplete(const ScenePlan& plan, const std::string& folder);

// The capture CaptureScene returned, read back from `folder` (without `walkaround`): the clouds
// and labels from clouds/, bit for bit, and what follows from the plan (the truth, the head poses
// and reports) derived from it again, which is cheap and exact. So perceiving the loaded capture
// gives what perceiving the one taken gave: a tuning sweep perceives one capture in many tasks.
// Nothing when the folder holds no whole capture of the plan; an error naming the file when a
// whole capture cannot be read.
Result<std::optional<SceneCapture>> LoadSceneCapture(const ScenePlan& plan,
                                                     const std::string& folder,
                                                     const std::string& catalog_directory);

}  // namespace ingress::scenarios

#endif  // INGRESS_SCENARIOS_SCENE_CAPTURE_H_
