// A scenario file: a distribution of scenes (DESIGN.md, The harness). Which vehicles and how much
// their specs are jittered, where the vehicle stands, the ground, the clutter, the walkaround
// model, the sensors and where they stand, the error of the head pose the robot reports, and the
// perception configuration; a seed and a count. The format is documented in
// scenarios/paper_golf_cart.yaml, whose comments name every key.
#ifndef INGRESS_SCENARIOS_SCENARIO_H_
#define INGRESS_SCENARIOS_SCENARIO_H_

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "core/result.h"
#include "sensors_sim/heads.h"
#include "sensors_sim/sensor_poses.h"
#include "sensors_sim/simulation_settings.h"
#include "sim/clutter.h"

namespace ingress::scenarios {

// A closed interval a value is drawn from uniformly; min == max gives that value.
struct Interval {
  double min = 0, max = 0;
};

enum class DriveChoice { kCatalog, kLeft, kRight, kRandom };

// One value of a vehicle drawn per scene: a catalog figure (`figures:`, models::ListFigures) or a
// real-vehicle feature (`features:`, models::FeatureOptions).
struct ValueDraw {
  std::string key;         // "floor_height", "lip_depth"
  double probability = 1;  // on with this probability, else 0 (features only)
  Interval range;          // SI units; a flag's is [1, 1]
  bool whole = false;      // counts and flags: a whole number in the range
};
enum class GroundKind { kFlat, kTilted, kRough };
enum class SensorKind { kXtion, kHokuyo, kD435i, kD455, kMid360 };

std::string_view SensorName(SensorKind sensor);  // "xtion", "hokuyo", "d435i", "d455", "mid360"
std::optional<SensorKind> SensorFromName(std::string_view name);
bool IsDepthCamera(SensorKind sensor);  // the Xtion and the RealSenses
// The camera a scenario's walkaround uses unless it names one: the first depth camera of the
// scene's sensors, else the head's first (a robot builds its model with the camera it carries;
// the paper's head: the Xtion).
SensorKind DefaultWalkaroundCamera(const sensors_sim::Head& head,
                                   const std::vector<SensorKind>& sensors);

struct Scenario {
  std::string source;  // the file it was read from (for errors and the report)
  std::string name;
  std::uint64_t seed = 1;
  int count = 1;  // scenes

  // Catalog names, "random" (a catalog vehicle drawn per scene), or paths to vehicle .yaml files
  // (absolute, or already resolved against the scenario's folder). Scene i takes entry
  // i mod size, so a list of every catalog vehicle sweeps the catalog.
  std::vector<std::string> vehicles = {"golf_cart"};
  DriveChoice drive = DriveChoice::kCatalog;
  double jitter = 0;  // fraction, models::JitterSpec
  // After the jitter, per scene: figures drawn anew in their ranges, then the features drawn
  // (scenarios/vehicle_draw.h). Not for imported models, which are used as they are.
  std::vector<ValueDraw> figures;
  std::vector<ValueDraw> features;

  // The vehicle frame in the world.
  Interval x, y;  // m
  Interval yaw;   // rad
  struct Ground {
    GroundKind kind = GroundKind::kFlat;
    Interval tilt;              // rad; kTilted: the slope, toward a uniformly drawn direction
    int bumps = 150;            // kRough: low boxes scattered around the vehicle
    double bump_height = 0.03;  // m, the tallest bump
    double bump_size = 0.25;    // m, the widest bump
    double bump_radius = 4.0;   // m from the vehicle's centre
  } ground;
  struct Clutter {
    int min = 0, max = 0;  // objects, drawn per scene
    std::vector<sim::ClutterKind> kinds = {std::begin(sim::kAllClutterKinds),
                                           std::end(sim::kAllClutterKinds)};
  } clutter;
  // The head that carries the sensors (sensors_sim/heads.h): "paper", "g1" or "h1"; every sensor
  // must be on it. Without a `sensors:` list, the head's own (the paper's Xtion and Hokuyo, the
  // G1's and H1's D435i and Mid-360).
  std::string head = "paper";
  std::vector<SensorKind> sensors = {SensorKind::kXtion, SensorKind::kHokuyo};
  struct Views {
    std::vector<sensors_sim::ViewPreset> presets = {std::begin(sensors_sim::kAllViews),
                                                    std::end(sensors_sim::kAllViews)};
    int random = 0;               // extra placements around the vehicle, per scene
    Interval standoff{0.5, 1.2};  // m from the footprint's edge
    Interval height{1.1, 1.5};    // m, the head above the ground
  } views;
  sensors_sim::HeadReportError head_error;
  // Overrides of the perception configuration, in file order: {key, value} as `--set` takes them.
  std::vector<std::pair<std::string, std::string>> perception;
  // The depth camera whose frames the walkaround fuses into the model each view registers to
  // (`walkaround: {camera: d435i}`); DefaultWalkaroundCamera unless the file names one.
  SensorKind walkaround_camera = SensorKind::kXtion;
  // The simulated sensors and the walkaround (sensors_sim/simulation_settings.h): the defaults,
  // then `walkaround: {frames: N}` (walkaround.frames), then the `simulation:` section in file
  // order, then the command line's --set keys.
  sensors_sim::SimulationSettings simulation;
};

// Reads a scenario file. Unknown keys, wrong types and out-of-range values are errors naming the
// file, the line and the key. Vehicle files are resolved against the scenario's folder.
Result<Scenario> LoadScenario(const std::string& path);
// The same from text; `source` names it in errors, `folder` resolves relative vehicle files.
Result<Scenario> ParseScenarioYaml(std::string_view yaml, const std::string& source,
                                   const std::string& folder);

}  // namespace ingress::scenarios

#endif  // INGRESS_SCENARIOS_SCENARIO_H_
