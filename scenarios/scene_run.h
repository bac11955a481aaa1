// One scene, end to end (DESIGN.md, One scene end to end): the vehicle built from its spec, the
// MuJoCo world with its clutter, the walkaround model and every view captured with the simulated
// sensors, the whole perception run on those clouds as a robot would (clouds, the reported head
// pose and the configuration, nothing else), and every estimate graded against the truth.
//
// A tilted ground is simulated as a vehicle on a slope: MuJoCo's world stays flat, and the
// frame the robot knows (its IMU's gravity) is tilted against it. The model cloud is written in
// that gravity frame and the head reports its pitch and roll against gravity, so perception meets
// a ground that is not level, as on a real slope. A rough ground is the flat ground with low
// boxes scattered on it, below the perception's ground-removal height or not, as drawn.
#ifndef INGRESS_SCENARIOS_SCENE_RUN_H_
#define INGRESS_SCENARIOS_SCENE_RUN_H_

#include <atomic>
#include <string>
#include <vector>

#include "core/result.h"
#include "perception/config.h"
#include "scenarios/grading.h"
#include "scenarios/scene_plan.h"

namespace ingress::scenarios {

struct SceneCapture;  // scenarios/scene_capture.h

struct SceneRunOptions {
  std::string catalog_directory;  // where catalog names are looked up
  bool figures = true;            // figures/*.png in the scene folder
  // Checked between the steps of a scene; when set the scene stops and writes no results.json.
  const std::atomic<bool>* stop = nullptr;
};

// Every output of one scene, in the scene's folder (results.json and figures/ in each variant's):
//   scene.json            the plan: every random choice made
//   truth.json, world.xml, vehicle.urdf
//   clouds/walkaround.pcd the fused model (gravity frame), clouds/VIEW_SENSOR.pcd (sensor body
//                         frame, VIEWPOINT set), VIEW_SENSOR_labels.pcd, VIEW.json (head report)
//   figures/model.png     the model's heightmap, truth in blue, its estimates in orange
//   figures/VIEW_SENSOR.png  each registered view's, with its own estimates (scene_figure.h)
//   results.json          last, atomically: the graded rows and the estimates
// A scene whose results.json exists is finished (a resumed batch skips it).
struct SceneOutcome {
  std::vector<MetricRow> rows;  // the model's row, then one per view and sensor
  bool interrupted = false;     // stopped by options.stop; nothing graded
  bool capture_read = false;    // the capture was read back (LoadSceneCapture), not taken
};

// One perception configuration and the scene folder its results.json goes to. Several variants
// share one capture: `ingress tune` perceives the same clouds with every value swept.
struct SceneVariant {
  const perception::Config* config;
  std::string folder;
};

// Perceives and grades `capture` once per variant (the returned rows are the last variant's).
Result<SceneOutcome> PerceiveScene(const ScenePlan& plan, const SceneCapture& capture,
                                   const std::vector<SceneVariant>& variants,
                                   const SceneRunOptions& options);

// Reads the scene's capture back from `capture_folder` when it holds a whole one (a scene whose
// results were deleted, a sweep perceiving scenes captured before), else captures into it; then
// PerceiveScene.
Result<SceneOutcome> RunScene(const ScenePlan& plan, const std::vector<SceneVariant>& variants,
                              const std::string& capture_folder, const SceneRunOptions& options);

}  // namespace ingress::scenarios

#endif  // INGRESS_SCENARIOS_SCENE_RUN_H_
