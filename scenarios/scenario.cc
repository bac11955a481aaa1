#include "scenarios/scenario.h"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <numbers>
#include <set>
#include <sstream>

#include "models/spec_jitter.h"
#include "models/vehicle_features.h"
#include "models/vehicle_spec.h"
#include "scenarios/gates.h"
#include "scenarios/number_text.h"
#include "sensors_sim/heads.h"
#include "sensors_sim/simulation_settings.h"

namespace ingress::scenarios {
namespace {

constexpr double kRadiansPerDegree = std::numbers::pi / 180;
constexpr int kMaxScenes = 1'000'000;
constexpr int kMaxWalkaroundFrames = 2000;
constexpr int kMinWalkaroundFrames = 10;  // fewer leave the model too sparse to register to
constexpr int kMaxClutter = 100;
constexpr int kMaxRandomViews = 64;
constexpr int kMaxBumps = 2000;

constexpr std::pair<std::string_view, sim::ClutterKind> kClutterNames[] = {
    {"box", sim::ClutterKind::kBox},
    {"barrel", sim::ClutterKind::kBarrel},
    {"wall", sim::ClutterKind::kWall},
    {"person", sim::ClutterKind::kPerson},
    {"vehicle_block", sim::ClutterKind::kVehicleBlock}};

// Reads one scenario document; every error names the source, the line and the key.
class Reader {
 public:
  Reader(std::string source, std::string folder)
      : source_(std::move(source)), folder_(std::move(folder)) {}

  std::string Where(const YAML::Node& node) const {
    const YAML::Mark mark = node.Mark();
    return mark.is_null() ? source_ : source_ + ":" + std::to_string(mark.line + 1);
  }

  Error At(const YAML::Node& node, const std::string& key, const std::string& what) const {
    return Error{Where(node), key + ": " + what};
  }

  // A mapping whose keys are all in `allowed`; `key` names it ("" for the document).
  Status CheckMapping(const YAML::Node& node, const std::string& key,
                      const std::set<std::string>& allowed) const {
    if (!node.IsMap()) {
      return Error{Where(node), (key.empty() ? "the scenario" : key) + " must be a mapping"};
    }
    for (const auto& entry : node) {
      const std::string name = entry.first.Scalar();
      if (!allowed.contains(name)) {
        std::string known;
        for (const std::string& k : allowed) known += (known.empty() ? "" : ", ") + k;
        return Error{Where(entry.first),
                     "unknown key '" + Join(key, name) + "' (known: " + known + ")"};
      }
    }
    return OkStatus();
  }

  static std::string Join(const std::string& prefix, const std::string& key) {
    return prefix.empty() ? key : prefix + "." + key;
  }

  Status Number(const YAML::Node& node, const std::string& key, double low, double high,
                double& out) const {
    if (!node.IsScalar()) return At(node, key, "must be a number");
    const std::optional<double> value = ParseFiniteNumber(node.Scalar());
    if (!value) return At(node, key, "'" + node.Scalar() + "' is not a number");
    if (*value < low || *value > high) {
      return At(
          node, key,
          node.Scalar() + " is not in [" + FormatNumber(low) + ", " + FormatNumber(high) + "]");
    }
    out = *value;
    return OkStatus();
  }

  Status Integer(const YAML::Node& node, const std::string& key, long long low, long long high,
                 long long& out) const {
    if (!node.IsScalar()) return At(node, key, "must be a whole number");
    std::istringstream text(node.Scalar());
    long long value = 0;
    text >> value;
    if (text.fail() || !text.eof()) {
      return At(node, key, "'" + node.Scalar() + "' is not a whole number");
    }
    if (value < low || value > high) {
      return At(
          node, key,
          node.Scalar() + " is not in [" + std::to_string(low) + ", " + std::to_string(high) + "]");
    }
    out = value;
    return OkStatus();
  }

  Status Int(const YAML::Node& node, const std::string& key, int low, int high, int& out) const {
    long long value = 0;
    INGRESS_RETURN_IF_ERROR(Integer(node, key, low, high, value));
    out = static_cast<int>(value);
    return OkStatus();
  }

  // [min, max], or a single number for both; `scale` converts the file's unit (degrees) to code's.
  Status Range(const YAML::Node& node, const std::string& key, double low, double high,
               double scale, Interval& out) const {
    Interval read;
    if (node.IsScalar()) {
      INGRESS_RETURN_IF_ERROR(Number(node, key, low, high, read.min));
      read.max = read.min;
    } else if (node.IsSequence() && node.size() == 2) {
      INGRESS_RETURN_IF_ERROR(Number(node[0], key, low, high, read.min));
      INGRESS_RETURN_IF_ERROR(Number(node[1], key, low, high, read.max));
      if (read.min > read.max) return At(node, key, "min is above max");
    } else {
      return At(node, key, "must be a number or [min, max]");
    }
    out = {read.min * scale, read.max * scale};
    return OkStatus();
  }

  Status Strings(const YAML::Node& node, const std::string& key,
                 std::vector<std::string>& out) const {
    std::vector<std::string> read;
    if (node.IsScalar()) {
      read.push_back(node.Scalar());
    } else if (node.IsSequence() && node.size() > 0) {
      for (const auto& item : node) {
        if (!item.IsScalar() || item.Scalar().empty()) {
          return At(item, key, "each entry must be a name");
        }
        read.push_back(item.Scalar());
      }
    } else {
      return At(node, key, "must be a name or a non-empty list of names");
    }
    out = std::move(read);
    return OkStatus();
  }

  // A vehicle entry as the scene will use it: files resolved against the scenario's folder.
  std::string VehicleEntry(const std::string& entry) const {
    const bool is_file = entry.find('/') != std::string::npos || entry.ends_with(".yaml");
    if (!is_file || std::filesystem::path(entry).is_absolute() || folder_.empty()) return entry;
    return (std::filesystem::path(folder_) / entry).lexically_normal().string();
  }

  Result<Scenario> Read(const YAML::Node& root) const;

 private:
  Status ReadGround(const YAML::Node& node, Scenario::Ground& ground) const;
  Status ReadClutter(const YAML::Node& node, Scenario::Clutter& clutter) const;
  Status ReadViews(const YAML::Node& node, Scenario::Views& views) const;
  Status ReadFigures(const YAML::Node& node, std::vector<ValueDraw>& draws) const;
  Status ReadFeatures(const YAML::Node& node, std::vector<ValueDraw>& draws) const;

  std::string source_;
  std::string folder_;
};

Status Reader::ReadGround(const YAML::Node& node, Scenario::Ground& ground) const {
  INGRESS_RETURN_IF_ERROR(CheckMapping(
      node, "ground", {"kind", "tilt_deg", "bumps", "bump_height", "bump_size", "bump_radius"}));
  if (node["kind"]) {
    const std::string kind = node["kind"].IsScalar() ? node["kind"].Scalar() : "";
    if (kind == "flat") {
      ground.kind = GroundKind::kFlat;
    } else if (kind == "tilted") {
      ground.kind = GroundKind::kTilted;
    } else if (kind == "rough") {
      ground.kind = GroundKind::kRough;
    } else {
      return At(node["kind"], "ground.kind", "'" + kind + "' is not flat, tilted or rough");
    }
  }
  // A slope past 15 deg is not a parking spot: the vehicle would roll, and the perception's
  // rough rectification (the head's IMU against gravity) would be far off.
  if (node["tilt_deg"]) {
    INGRESS_RETURN_IF_ERROR(
        Range(node["tilt_deg"], "ground.tilt_deg", 0, 15, kRadiansPerDegree, ground.tilt));
  }
  if (node["bumps"]) {
    INGRESS_RETURN_IF_ERROR(Int(node["bumps"], "ground.bumps", 0, kMaxBumps, ground.bumps));
  }
  for (auto [key, low, high, field] : {std::tuple{"bump_height", 0.001, 0.1, &ground.bump_height},
                                       std::tuple{"bump_size", 0.01, 1.0, &ground.bump_size},
                                       std::tuple{"bump_radius", 1.0, 20.0, &ground.bump_radius}}) {
    if (!node[key]) continue;
    INGRESS_RETURN_IF_ERROR(Number(node[key], std::string("ground.") + key, low, high, *field));
  }
  if (ground.kind == GroundKind::kTilted && !node["tilt_deg"]) {
    return At(node, "ground.tilt_deg", "a tilted ground needs its slope");
  }
  return OkStatus();
}

Status Reader::ReadClutter(const YAML::Node& node, Scenario::Clutter& clutter) const {
  INGRESS_RETURN_IF_ERROR(CheckMapping(node, "clutter", {"count", "kinds"}));
  if (node["count"]) {
    Interval count;
    INGRESS_RETURN_IF_ERROR(Range(node["count"], "clutter.count", 0, kMaxClutter, 1, count));
    if (count.min != std::floor(count.min) || count.max != std::floor(count.max)) {
      return At(node["count"], "clutter.count", "must be whole numbers");
    }
    clutter.min = static_cast<int>(count.min), clutter.max = static_cast<int>(count.max);
  }
  if (node["kinds"]) {
    std::vector<std::string> names;
    INGRESS_RETURN_IF_ERROR(Strings(node["kinds"], "clutter.kinds", names));
    clutter.kinds.clear();
    for (const std::string& name : names) {
      const auto* found = std::find_if(std::begin(kClutterNames), std::end(kClutterNames),
                                       [&](const auto& k) { return k.first == name; });
      if (found == std::end(kClutterNames)) {
        return At(node["kinds"], "clutter.kinds",
                  "'" + name + "' is not box, barrel, wall, person or vehicle_block");
      }
      clutter.kinds.push_back(found->second);
    }
  }
  return OkStatus();
}

// A `figures:` or `features:` key without its "_deg" suffix, and whether it had one (an angle's
// range is written in degrees).
std::pair<std::string, bool> WithoutDegrees(const std::string& name) {
  constexpr std::string_view kSuffix = "_deg";
  if (!name.ends_with(kSuffix)) return {name, false};
  return {name.substr(0, name.size() - kSuffix.size()), true};
}

// figures: {KEY: [min, max], ...}: a catalog figure drawn anew per scene; an angle's key ends in
// _deg and its range is in degrees.
Status Reader::ReadFigures(const YAML::Node& node, std::vector<ValueDraw>& draws) const {
  if (!node.IsMap()) return At(node, "figures", "must be a mapping of FIGURE: [min, max]");
  const std::vector<models::FigureInfo> figures = models::ListFigures();
  for (const auto& entry : node) {
    const std::string name = entry.first.Scalar();
    const std::string key = Join("figures", name);
    // Not a structured binding: clang 14 cannot capture one in the lambda below.
    const std::pair<std::string, bool> split = WithoutDegrees(name);
    const std::string& figure = split.first;
    const bool degrees = split.second;
    const auto found = std::find_if(figures.begin(), figures.end(),
                                    [&](const models::FigureInfo& f) { return f.key == figure; });
    if (found == figures.end() || degrees != (found->kind == "angle")) {
      return Error{Where(entry.first),
                   "unknown key '" + key +
                       "' (a catalog figure, models/vehicle_spec.cc; an angle's ends in _deg)"};
    }
    const double scale = degrees ? kRadiansPerDegree : 1;
    ValueDraw draw{figure, 1, {}, found->kind == "count"};
    INGRESS_RETURN_IF_ERROR(
        Range(entry.second, key, found->min / scale, found->max / scale, scale, draw.range));
    draws.push_back(draw);
  }
  return OkStatus();
}

// features: {KEY: ...}: a flag's probability (KEY: 0.5); a value's range (KEY: [min, max] or a
// single value), drawn every scene; or either with its probability (KEY: {p: 0.5, range: [...]}).
// An angle's key ends in _deg and its range is in degrees.
Status Reader::ReadFeatures(const YAML::Node& node, std::vector<ValueDraw>& draws) const {
  if (!node.IsMap()) return At(node, "features", "must be a mapping of FEATURE: draw");
  for (const auto& entry : node) {
    const std::string name = entry.first.Scalar();
    const std::string key = Join("features", name);
    const auto [option_key, degrees] = WithoutDegrees(name);
    const models::FeatureOption* option = models::FindFeatureOption(option_key);
    if (option == nullptr || degrees != (option->kind == "angle")) {
      std::string known;
      for (const models::FeatureOption& o : models::FeatureOptions()) {
        known += (known.empty() ? "" : ", ") + o.key + (o.kind == "angle" ? "_deg" : "");
      }
      return Error{Where(entry.first), "unknown key '" + key + "' (known: " + known + ")"};
    }
    const bool flag = option->kind == "flag";
    const double scale = degrees ? kRadiansPerDegree : 1;
    ValueDraw draw{option_key, 1, {1, 1}, flag || option->kind == "count"};
    YAML::Node value = entry.second;
    if (value.IsMap()) {
      INGRESS_RETURN_IF_ERROR(CheckMapping(
          value, key, flag ? std::set<std::string>{"p"} : std::set<std::string>{"p", "range"}));
      if (value["p"]) {
        INGRESS_RETURN_IF_ERROR(Number(value["p"], key + ".p", 0, 1, draw.probability));
      }
      if (!flag && !value["range"]) return At(value, key, "needs its range");
      value = value["range"];
    } else if (flag) {
      INGRESS_RETURN_IF_ERROR(Number(value, key, 0, 1, draw.probability));
    }
    if (!flag) {
      INGRESS_RETURN_IF_ERROR(
          Range(value, key, option->min / scale, option->max / scale, scale, draw.range));
    }
    draws.push_back(draw);
  }
  return OkStatus();
}

Status Reader::ReadViews(const YAML::Node& node, Scenario::Views& views) const {
  INGRESS_RETURN_IF_ERROR(CheckMapping(node, "views", {"presets", "random", "standoff", "height"}));
  if (node["presets"]) {
    views.presets.clear();
    if (!(node["presets"].IsSequence() && node["presets"].size() == 0)) {
      std::vector<std::string> names;
      INGRESS_RETURN_IF_ERROR(Strings(node["presets"], "views.presets", names));
      for (const std::string& name : names) {
        if (name == "all") {
          views.presets.assign(std::begin(sensors_sim::kAllViews),
                               std::end(sensors_sim::kAllViews));
        } else if (auto view = sensors_sim::ParseView(name)) {
          views.presets.push_back(*view);
        } else {
          return At(node["presets"], "views.presets",
                    "'" + name +
                        "' is not PassengerMid (PM), PassengerRear (PR), DriverSteering (DS), "
                        "PassengerSteering (PS) or all");
        }
      }
    }
  }
  if (node["random"]) {
    INGRESS_RETURN_IF_ERROR(Int(node["random"], "views.random", 0, kMaxRandomViews, views.random));
  }
  // The Xtion sees nothing nearer than 0.75 m (specs/sensors.md); a head further than 3 m from
  // the vehicle sees it past the 2 m crop of the views (DESIGN.md, step 1).
  if (node["standoff"]) {
    INGRESS_RETURN_IF_ERROR(Range(node["standoff"], "views.standoff", 0.2, 3.0, 1, views.standoff));
  }
  if (node["height"]) {
    INGRESS_RETURN_IF_ERROR(Range(node["height"], "views.height", 0.5, 2.5, 1, views.height));
  }
  return OkStatus();
}

Result<Scenario> Reader::Read(const YAML::Node& root) const {
  Scenario scenario;
  scenario.source = source_;
  if (!root || root.IsNull()) return Error{source_, "the scenario is empty"};
  INGRESS_RETURN_IF_ERROR(
      CheckMapping(root, "",
                   {"name", "seed", "count", "vehicles", "drive", "jitter", "figures", "features",
                    "pose", "ground", "clutter", "walkaround", "head", "sensors", "views",
                    "head_error", "perception", "simulation", "gates"}));
  if (!root["name"] || !root["name"].IsScalar() || root["name"].Scalar().empty()) {
    return Error{Where(root), "name: every scenario needs a name"};
  }
  scenario.name = root["name"].Scalar();
  if (root["seed"]) {
    long long seed = 0;
    INGRESS_RETURN_IF_ERROR(
        Integer(root["seed"], "seed", 0, std::numeric_limits<long long>::max(), seed));
    scenario.seed = static_cast<std::uint64_t>(seed);
  }
  if (root["count"]) {
    INGRESS_RETURN_IF_ERROR(Int(root["count"], "count", 1, kMaxScenes, scenario.count));
  }
  if (root["vehicles"]) {
    std::vector<std::string> names;
    INGRESS_RETURN_IF_ERROR(Strings(root["vehicles"], "vehicles", names));
    scenario.vehicles.clear();
    for (const std::string& name : names) scenario.vehicles.push_back(VehicleEntry(name));
  }
  if (root["drive"]) {
    const std::string drive = root["drive"].IsScalar() ? root["drive"].Scalar() : "";
    static const std::map<std::string, DriveChoice> kDrives = {{"catalog", DriveChoice::kCatalog},
                                                               {"left", DriveChoice::kLeft},
                                                               {"right", DriveChoice::kRight},
                                                               {"random", DriveChoice::kRandom}};
    const auto found = kDrives.find(drive);
    if (found == kDrives.end()) {
      return At(root["drive"], "drive", "'" + drive + "' is not catalog, left, right or random");
    }
    scenario.drive = found->second;
  }
  if (root["jitter"]) {
    INGRESS_RETURN_IF_ERROR(
        Number(root["jitter"], "jitter", 0, models::kMaxJitterFraction, scenario.jitter));
  }
  if (root["figures"]) {
    INGRESS_RETURN_IF_ERROR(ReadFigures(root["figures"], scenario.figures));
  }
  if (root["features"]) {
    INGRESS_RETURN_IF_ERROR(ReadFeatures(root["features"], scenario.features));
  }
  if (const YAML::Node pose = root["pose"]) {
    INGRESS_RETURN_IF_ERROR(CheckMapping(pose, "pose", {"x", "y", "yaw_deg"}));
    // Within 10 m of the origin: the ground plane spans +-30 m and the clutter ring reaches 8 m.
    if (pose["x"]) {
      INGRESS_RETURN_IF_ERROR(Range(pose["x"], "pose.x", -10, 10, 1, scenario.x));
    }
    if (pose["y"]) {
      INGRESS_RETURN_IF_ERROR(Range(pose["y"], "pose.y", -10, 10, 1, scenario.y));
    }
    if (pose["yaw_deg"]) {
      INGRESS_RETURN_IF_ERROR(
          Range(pose["yaw_deg"], "pose.yaw_deg", -360, 360, kRadiansPerDegree, scenario.yaw));
    }
  }
  if (root["ground"]) {
    INGRESS_RETURN_IF_ERROR(ReadGround(root["ground"], scenario.ground));
  }
  if (root["clutter"]) {
    INGRESS_RETURN_IF_ERROR(ReadClutter(root["clutter"], scenario.clutter));
  }
  if (const YAML::Node walkaround = root["walkaround"]) {
    INGRESS_RETURN_IF_ERROR(CheckMapping(walkaround, "walkaround", {"frames", "camera"}));
    if (walkaround["frames"]) {
      INGRESS_RETURN_IF_ERROR(Int(walkaround["frames"], "walkaround.frames", kMinWalkaroundFrames,
                                  kMaxWalkaroundFrames, scenario.simulation.walkaround.frames));
    }
    if (const YAML::Node camera = walkaround["camera"]) {
      const std::optional<SensorKind> kind =
          camera.IsScalar() ? SensorFromName(camera.Scalar()) : std::nullopt;
      if (!kind || !IsDepthCamera(*kind)) {
        return At(camera, "walkaround.camera",
                  "'" + (camera.IsScalar() ? camera.Scalar() : std::string("?")) +
                      "' is not a depth camera (xtion, d435i, d455)");
      }
      scenario.walkaround_camera = *kind;
    }
  }
  std::string heads;  // for messages: "paper, g1, h1"
  for (const sensors_sim::Head& h : sensors_sim::HeadPresets()) {
    heads += (heads.empty() ? "" : ", ") + h.name;
  }
  if (const YAML::Node head = root["head"]) {
    if (!head.IsScalar() || sensors_sim::FindHead(head.Scalar()) == nullptr) {
      return At(head, "head",
                "'" + (head.IsScalar() ? head.Scalar() : std::string("?")) + "' is not a head (" +
                    heads + ")");
    }
    scenario.head = head.Scalar();
    scenario.sensors.clear();  // the head's own unless `sensors:` says
    for (const sensors_sim::SensorMount& mount : sensors_sim::FindHead(scenario.head)->mounts) {
      // The D455 stands in for the D435i only when asked for.
      if (mount.sensor != "d455") scenario.sensors.push_back(*SensorFromName(mount.sensor));
    }
  }
  const sensors_sim::Head& carrier = *sensors_sim::FindHead(scenario.head);
  if (root["sensors"]) {
    std::vector<std::string> names;
    INGRESS_RETURN_IF_ERROR(Strings(root["sensors"], "sensors", names));
    scenario.sensors.clear();
    for (const std::string& name : names) {
      const std::optional<SensorKind> sensor = SensorFromName(name);
      if (!sensor) {
        return At(root["sensors"], "sensors",
                  "'" + name + "' is not xtion, hokuyo, d435i, d455 or mid360");
      }
      if (carrier.Find(name) == nullptr) {
        std::string carried;
        for (const sensors_sim::SensorMount& m : carrier.mounts) {
          carried += (carried.empty() ? "" : ", ") + m.sensor;
        }
        return At(root["sensors"], "sensors",
                  "'" + name + "' is not on the " + carrier.name + " head (it carries " + carried +
                      "; head: " + heads + ")");
      }
      scenario.sensors.push_back(*sensor);
    }
  }
  if (!(root["walkaround"] && root["walkaround"]["camera"])) {
    scenario.walkaround_camera = DefaultWalkaroundCamera(carrier, scenario.sensors);
  }
  if (root["views"]) {
    INGRESS_RETURN_IF_ERROR(ReadViews(root["views"], scenario.views));
  }
  if (const YAML::Node head = root["head_error"]) {
    INGRESS_RETURN_IF_ERROR(CheckMapping(head, "head_error", {"height_sigma", "tilt_sigma_deg"}));
    if (head["height_sigma"]) {
      INGRESS_RETURN_IF_ERROR(Number(head["height_sigma"], "head_error.height_sigma", 0, 0.5,
                                     scenario.head_error.height_sigma));
    }
    if (head["tilt_sigma_deg"]) {
      double degrees = 0;
      INGRESS_RETURN_IF_ERROR(
          Number(head["tilt_sigma_deg"], "head_error.tilt_sigma_deg", 0, 10, degrees));
      scenario.head_error.tilt_sigma = degrees * kRadiansPerDegree;
    }
  }
  if (const YAML::Node perception = root["perception"]) {
    if (!perception.IsMap()) return At(perception, "perception", "must be a mapping of KEY: VALUE");
    for (const auto& entry : perception) {
      if (!entry.second.IsScalar()) {
        return At(entry.second, "perception." + entry.first.Scalar(), "must be a single value");
      }
      scenario.perception.emplace_back(entry.first.Scalar(), entry.second.Scalar());
    }
  }
  if (const YAML::Node simulation = root["simulation"]) {
    if (!simulation.IsMap()) {
      return At(simulation, "simulation",
                "must be a mapping of groups (xtion:, hokuyo:, walkaround:)");
    }
    // Flattened to dotted keys and applied as read, so that a bad one names this file and line
    // rather than failing at the first scene.
    const auto& table = sensors_sim::SimulationSettingsTable();
    auto apply = [&](auto& self, const YAML::Node& map, const std::string& prefix) -> Status {
      for (const auto& entry : map) {
        const std::string key = prefix + entry.first.Scalar();
        if (entry.second.IsMap()) {
          INGRESS_RETURN_IF_ERROR(self(self, entry.second, key + "."));
          continue;
        }
        std::string value;
        if (entry.second.IsSequence()) {
          for (const auto& item : entry.second) {
            if (!item.IsScalar()) return At(item, "simulation." + key, "must be a list of values");
            value += (value.empty() ? "" : ",") + item.Scalar();
          }
        } else if (entry.second.IsScalar()) {
          value = entry.second.Scalar();
        } else {
          return At(entry.second, "simulation." + key, "must be a value or a list");
        }
        if (Status s = table.Apply(key + "=" + value, scenario.simulation); !s.ok()) {
          return At(entry.second, "simulation", s.error().what);
        }
      }
      return OkStatus();
    };
    INGRESS_RETURN_IF_ERROR(apply(apply, simulation, ""));
    if (Status s = sensors_sim::ValidateSimulationSettings(scenario.simulation); !s.ok()) {
      return At(simulation, "simulation", s.error().Message());
    }
  }
  if (scenario.views.presets.empty() && scenario.views.random == 0) {
    return Error{Where(root), "views: no presets and no random placements: nothing to capture"};
  }
  return scenario;
}

}  // namespace

namespace {
constexpr std::pair<SensorKind, std::string_view> kSensorNames[] = {
    {SensorKind::kXtion, "xtion"},
    {SensorKind::kHokuyo, "hokuyo"},
    {SensorKind::kD435i, "d435i"},
    {SensorKind::kD455, "d455"},
    {SensorKind::kMid360, "mid360"}};
}  // namespace

bool IsDepthCamera(SensorKind sensor) {
  return sensor == SensorKind::kXtion || sensor == SensorKind::kD435i ||
         sensor == SensorKind::kD455;
}

SensorKind DefaultWalkaroundCamera(const sensors_sim::Head& head,
                                   const std::vector<SensorKind>& sensors) {
  for (const SensorKind sensor : sensors) {
    if (IsDepthCamera(sensor)) return sensor;
  }
  for (const sensors_sim::SensorMount& mount : head.mounts) {
    const std::optional<SensorKind> sensor = SensorFromName(mount.sensor);
    if (sensor && IsDepthCamera(*sensor)) return *sensor;
  }
  return SensorKind::kXtion;
}

std::string_view SensorName(SensorKind sensor) {
  for (const auto& [kind, name] : kSensorNames) {
    if (kind == sensor) return name;
  }
  return "unknown";
}

std::optional<SensorKind> SensorFromName(std::string_view name) {
  for (const auto& [kind, known] : kSensorNames) {
    if (known == name) return kind;
  }
  return std::nullopt;
}

Result<Scenario> ParseScenarioYaml(std::string_view yaml, const std::string& source,
                                   const std::string& folder) {
  YAML::Node root;
  try {
    root = YAML::Load(std::string(yaml));
  } catch (const YAML::Exception& e) {
    return Error{e.mark.is_null() ? source : source + ":" + std::to_string(e.mark.line + 1),
                 "not valid YAML: " + e.msg};
  }
  Result<Scenario> scenario = Reader(source, folder).Read(root);
  // `ingress gate` reads the gates from this file after the batch; a broken gate is refused now,
  // before a batch runs for an hour only to fail at the end.
  if (scenario.ok() && root["gates"]) {
    INGRESS_RETURN_IF_ERROR(ParseGatesYaml(std::string(yaml), source));
  }
  return scenario;
}

Result<Scenario> LoadScenario(const std::string& path) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec))
    return Error{path, "no such scenario file (or not a regular file)"};
  std::ifstream in(path, std::ios::binary);
  if (!in) return Error{path, "cannot open the scenario file"};
  std::stringstream text;
  text << in.rdbuf();
  return ParseScenarioYaml(text.str(), path, std::filesystem::path(path).parent_path().string());
}

}  // namespace ingress::scenarios
