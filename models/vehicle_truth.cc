#include "models/vehicle_truth.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>
#include <numbers>
#include <sstream>

#include "core/atomic_file.h"
#include "models/json_document.h"
#include "models/vehicle_geometry.h"
#include "models/vehicle_layout.h"

namespace ingress::models {
namespace {

using nlohmann::json;

constexpr double kDegPerRad = 180.0 / std::numbers::pi;
constexpr int kFormatVersion = 1;

json Vec(const Eigen::Vector3d& v) { return json::array({v.x(), v.y(), v.z()}); }
json Box(const AxisBox& box) { return {{"min", Vec(box.min)}, {"max", Vec(box.max)}}; }

// The largest size a truth file may give, m: utility vehicles are under 5 m long.
constexpr double kMaxSize = 20;

// Reads with checks: every access names the JSON path that is missing or of the wrong type.
class Reader {
 public:
  explicit Reader(std::string source) : source_(std::move(source)) {}

  double Number(const json& node, const std::string& path) {
    if (!node.is_number()) return Fail(path, "a number");
    const double value = node.get<double>();
    if (!std::isfinite(value)) return Fail(path, "a finite number");
    return value;
  }
  // A size: positive and at most kMaxSize, so that a file in millimetres or a corrupted number
  // is refused when read rather than graded against.
  double Size(const json& node, const std::string& path) {
    const double value = Number(node, path);
    if (!failed() && (value <= 0 || value > kMaxSize)) {
      return Fail(path, "a size in (0, " + std::to_string(static_cast<int>(kMaxSize)) +
                            "] m, not " + node.dump());
    }
    return value;
  }
  Eigen::Vector3d Vector(const json& node, const std::string& path) {
    if (!node.is_array() || node.size() != 3) {
      Fail(path, "an array of 3 numbers");
      return Eigen::Vector3d::Zero();
    }
    return {Number(node[0], path + "[0]"), Number(node[1], path + "[1]"),
            Number(node[2], path + "[2]")};
  }
  AxisBox BoxAt(const json& node, const std::string& path) {
    return {Vector(At(node, "min", path), path + ".min"),
            Vector(At(node, "max", path), path + ".max")};
  }
  const json& At(const json& node, const char* key, const std::string& path) {
    static const json kNull;
    if (!node.is_object() || !node.contains(key)) {
      Fail(path.empty() ? key : path + "." + key, "present");
      return kNull;
    }
    return node[key];
  }
  double Fail(const std::string& path, const std::string& expected) {
    if (error_.what.empty()) error_ = {source_, path + " must be " + expected};
    return 0;
  }
  bool failed() const { return !error_.what.empty(); }
  const Error& error() const { return error_; }

 private:
  std::string source_;
  Error error_;
};

}  // namespace

VehicleTruth ComputeTruth(const VehicleSpec& s) {
  const VehicleLayout l = ComputeLayout(s);
  VehicleTruth t;
  t.vehicle = s.name;
  t.drive = s.drive;
  const VehicleFeatures& f = s.features;
  t.features = f;
  // A brush guard and an open tailgate lengthen the footprint, a bed wider than the body widens it.
  const FeatureReach reach = FootprintReach(s);
  const double front = l.front_x + reach.front, rear = l.rear_x - reach.rear;
  t.footprint = {(front + rear) / 2, 0, 0, front - rear, s.width + reach.width};
  // The flat floor a foot steps on: to a kick panel's foot, on a mat's top.
  t.floor = {l.StepTop(s.floor_height, (l.seat_front_x + l.toe_x) / 2),
             l.seat_front_x,
             l.toe_x,
             -s.floor_width / 2,
             s.floor_width / 2,
             f.floor_slope};
  // A cushion rising to its front edge spans half its rise above and below its middle's height.
  t.seat.cushion = {
      {l.seat_rear_x, -s.seat_width / 2, s.seat_height - f.cushion_rise / 2 - l.cushion_thickness},
      {l.seat_front_x, s.seat_width / 2, s.seat_height + f.cushion_rise / 2}};
  t.seat.front_x = l.seat_front_x;
  // Where the thighs rest: kSeatHeightSetback behind the front edge (vehicle_truth.h).
  t.seat.height = s.seat_height + f.cushion_rise * (0.5 - kSeatHeightSetback / s.seat_depth);
  t.seat.depth = s.seat_depth;
  t.seat.back_angle = s.seat_back_angle;
  t.dashboard = {l.dashboard_rear_x, s.dashboard_height, -s.floor_width / 2, s.floor_width / 2};
  t.steering_wheel = {l.wheel_centre,
                      l.wheel_normal,
                      s.steering_wheel_diameter / 2,
                      s.steering_wheel_tilt,
                      s.steering_wheel_tube_radius,
                      SpokeAngles(s.steering_spokes)};
  // The pads where the builder put them (models/vehicle_geometry.cc).
  const VehicleModel model = BuildVehicle(s);
  for (const Part& part : model.parts) {
    if (part.label != PartLabel::kPedal) continue;
    const Eigen::AlignedBox3d box = BoundingBox(part);
    t.pedals.push_back({box.min(), box.max()});
  }
  return t;
}

std::string TruthToJson(const VehicleTruth& t) {
  json spokes = json::array();
  for (double angle : t.steering_wheel.spoke_angles) spokes.push_back(angle);
  json pedals = json::array();
  for (const AxisBox& pedal : t.pedals) pedals.push_back(Box(pedal));
  json features = json::object();
  for (const FeatureOption& option : FeatureOptions()) {
    if (const double value = FeatureValue(t.features, option.key); value != 0) {
      features[option.key] = value;
    }
  }
  const json root = {
      {"format", "ingress.truth"},
      {"version", kFormatVersion},
      {"units",
       "metres and radians in the vehicle frame (REP-103: +x forward, +y left, +z up; "
       "origin on the ground under the footprint centre)"},
      {"vehicle", t.vehicle},
      {"drive", t.drive == DriveSide::kLeft ? "left" : "right"},
      {"world_pose", {{"x", t.world_x}, {"y", t.world_y}, {"yaw", t.world_yaw}}},
      {"footprint",
       {{"x", t.footprint.x},
        {"y", t.footprint.y},
        {"theta", t.footprint.theta},
        {"length", t.footprint.length},
        {"width", t.footprint.width}}},
      {"floor",
       {{"height", t.floor.height},
        {"x_min", t.floor.x_min},
        {"x_max", t.floor.x_max},
        {"y_min", t.floor.y_min},
        {"y_max", t.floor.y_max},
        {"slope", t.floor.slope},
        {"slope_deg", t.floor.slope * kDegPerRad}}},
      {"seat",
       {{"cushion", Box(t.seat.cushion)},
        {"front_x", t.seat.front_x},
        {"height", t.seat.height},
        {"depth", t.seat.depth},
        {"back_angle", t.seat.back_angle},
        {"back_angle_deg", t.seat.back_angle * kDegPerRad}}},
      {"dashboard",
       {{"rear_x", t.dashboard.rear_x},
        {"top_z", t.dashboard.top_z},
        {"y_min", t.dashboard.y_min},
        {"y_max", t.dashboard.y_max}}},
      {"steering_wheel",
       {{"centre", Vec(t.steering_wheel.centre)},
        {"normal", Vec(t.steering_wheel.normal)},
        {"radius", t.steering_wheel.radius},
        {"tilt", t.steering_wheel.tilt},
        {"tilt_deg", t.steering_wheel.tilt * kDegPerRad},
        {"tube_radius", t.steering_wheel.tube_radius},
        {"spoke_angles", spokes}}},
      {"pedals", pedals},
      {"features", features},
  };
  return root.dump(2) + "\n";
}

Result<VehicleTruth> TruthFromJson(const std::string& text, const std::string& source) {
  Result<json> parsed = ParseJson(text, source);
  if (!parsed.ok()) return parsed.error();
  const json& root = parsed.value();
  INGRESS_RETURN_IF_ERROR(CheckFormat(root, source, "ingress.truth", kFormatVersion, "truth file"));
  Reader r(source);
  VehicleTruth t;
  const json& vehicle = r.At(root, "vehicle", "");
  if (vehicle.is_string())
    t.vehicle = vehicle.get<std::string>();
  else
    r.Fail("vehicle", "a string");
  const json& drive = r.At(root, "drive", "");
  if (drive == "left" || drive == "right")
    t.drive = drive == "left" ? DriveSide::kLeft : DriveSide::kRight;
  else
    r.Fail("drive", "\"left\" or \"right\"");
  const json& pose = r.At(root, "world_pose", "");
  t.world_x = r.Number(r.At(pose, "x", "world_pose"), "world_pose.x");
  t.world_y = r.Number(r.At(pose, "y", "world_pose"), "world_pose.y");
  t.world_yaw = r.Number(r.At(pose, "yaw", "world_pose"), "world_pose.yaw");
  const json& fp = r.At(root, "footprint", "");
  t.footprint = {r.Number(r.At(fp, "x", "footprint"), "footprint.x"),
                 r.Number(r.At(fp, "y", "footprint"), "footprint.y"),
                 r.Number(r.At(fp, "theta", "footprint"), "footprint.theta"),
                 r.Size(r.At(fp, "length", "footprint"), "footprint.length"),
                 r.Size(r.At(fp, "width", "footprint"), "footprint.width")};
  const json& floor = r.At(root, "floor", "");
  t.floor = {r.Size(r.At(floor, "height", "floor"), "floor.height"),
             r.Number(r.At(floor, "x_min", "floor"), "floor.x_min"),
             r.Number(r.At(floor, "x_max", "floor"), "floor.x_max"),
             r.Number(r.At(floor, "y_min", "floor"), "floor.y_min"),
             r.Number(r.At(floor, "y_max", "floor"), "floor.y_max")};
  // Files from before issue 31 have no slope and no features: a flat floor and the template.
  if (floor.is_object() && floor.contains("slope")) {
    t.floor.slope = r.Number(floor["slope"], "floor.slope");
  }
  const json& seat = r.At(root, "seat", "");
  t.seat.cushion = r.BoxAt(r.At(seat, "cushion", "seat"), "seat.cushion");
  t.seat.front_x = r.Number(r.At(seat, "front_x", "seat"), "seat.front_x");
  t.seat.height = r.Size(r.At(seat, "height", "seat"), "seat.height");
  t.seat.depth = r.Size(r.At(seat, "depth", "seat"), "seat.depth");
  t.seat.back_angle = r.Number(r.At(seat, "back_angle", "seat"), "seat.back_angle");
  const json& dash = r.At(root, "dashboard", "");
  t.dashboard = {r.Number(r.At(dash, "rear_x", "dashboard"), "dashboard.rear_x"),
                 r.Number(r.At(dash, "top_z", "dashboard"), "dashboard.top_z"),
                 r.Number(r.At(dash, "y_min", "dashboard"), "dashboard.y_min"),
                 r.Number(r.At(dash, "y_max", "dashboard"), "dashboard.y_max")};
  const json& wheel = r.At(root, "steering_wheel", "");
  t.steering_wheel.centre =
      r.Vector(r.At(wheel, "centre", "steering_wheel"), "steering_wheel.centre");
  t.steering_wheel.normal =
      r.Vector(r.At(wheel, "normal", "steering_wheel"), "steering_wheel.normal");
  t.steering_wheel.radius =
      r.Size(r.At(wheel, "radius", "steering_wheel"), "steering_wheel.radius");
  t.steering_wheel.tilt = r.Number(r.At(wheel, "tilt", "steering_wheel"), "steering_wheel.tilt");
  t.steering_wheel.tube_radius =
      r.Size(r.At(wheel, "tube_radius", "steering_wheel"), "steering_wheel.tube_radius");
  const json& spokes = r.At(wheel, "spoke_angles", "steering_wheel");
  if (spokes.is_array()) {
    for (std::size_t i = 0; i < spokes.size(); ++i) {
      t.steering_wheel.spoke_angles.push_back(
          r.Number(spokes[i], "steering_wheel.spoke_angles[" + std::to_string(i) + "]"));
    }
  } else {
    r.Fail("steering_wheel.spoke_angles", "an array");
  }
  const json& pedals = r.At(root, "pedals", "");
  if (pedals.is_array()) {
    for (std::size_t i = 0; i < pedals.size(); ++i) {
      t.pedals.push_back(r.BoxAt(pedals[i], "pedals[" + std::to_string(i) + "]"));
    }
  } else {
    r.Fail("pedals", "an array");
  }
  if (root.contains("features")) {
    const json& features = root["features"];
    if (!features.is_object()) r.Fail("features", "an object");
    for (auto item = features.begin(); features.is_object() && item != features.end(); ++item) {
      const std::string path = "features." + item.key();
      if (FindFeatureOption(item.key()) == nullptr) {
        r.Fail(path, "a known feature (models/vehicle_features.h)");
        break;
      }
      SetFeatureValue(t.features, item.key(), r.Number(item.value(), path));
    }
  }
  if (r.failed()) return r.error();
  return t;
}

Status WriteTruthFile(const std::string& path, const VehicleTruth& truth) {
  return WriteTextFileAtomically(path, TruthToJson(truth));
}

Result<VehicleTruth> ReadTruthFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return Error{path, "cannot open the truth file"};
  std::ostringstream text;
  text << in.rdbuf();
  return TruthFromJson(text.str(), path);
}

}  // namespace ingress::models
