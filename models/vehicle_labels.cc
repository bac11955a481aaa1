#include "models/vehicle_labels.h"

#include <yaml-cpp/yaml.h>

#include <Eigen/Geometry>
#include <cmath>
#include <filesystem>
#include <numbers>
#include <set>

namespace ingress::models {
namespace {

constexpr double kMaxLabelSize = 20;  // m: the truth file's limit; a file in millimetres is refused
constexpr double kRadPerDeg = std::numbers::pi / 180;

// Reads fields by path ("steering_wheel.radius"), keeping the first problem.
class LabelsReader {
 public:
  explicit LabelsReader(std::string source) : source_(std::move(source)) {}

  bool failed() const { return !first_.empty(); }
  Error error() const { return {source_, first_}; }
  void Fail(const std::string& path, const std::string& what) {
    if (first_.empty()) first_ = path + ": " + what;
  }

  YAML::Node Child(const YAML::Node& map, const std::string& key, const std::string& path,
                   bool required = true) {
    if (failed()) return {};
    if (!map.IsMap()) {
      Fail(path.empty() ? "(top)" : path, "must be a map");
      return {};
    }
    YAML::Node child = map[key];
    if (!child && required) Fail(Join(path, key), "is missing");
    return child;
  }

  double Number(const YAML::Node& node, const std::string& path) {
    if (failed() || !node) return 0;
    double value = 0;
    if (!node.IsScalar() || !YAML::convert<double>::decode(node, value)) {
      Fail(path, "must be a number, not " + Text(node));
      return 0;
    }
    if (!std::isfinite(value)) Fail(path, "must be finite, not " + Text(node));
    return value;
  }
  double Size(const YAML::Node& node, const std::string& path) {
    const double value = Number(node, path);
    if (!failed() && node && (value <= 0 || value > kMaxLabelSize)) {
      Fail(path, "must be a size in (0, 20] m, not " + Text(node) +
                     " (is the file in millimetres? sizes are in metres)");
    }
    return value;
  }
  double Coordinate(const YAML::Node& node, const std::string& path) {
    const double value = Number(node, path);
    if (!failed() && node && std::abs(value) > kMaxLabelSize) {
      Fail(path, "must be within 20 m of the model's origin, not " + Text(node) +
                     " (coordinates are in metres)");
    }
    return value;
  }
  Eigen::Vector3d Point(const YAML::Node& node, const std::string& path) {
    if (failed() || !node) return Eigen::Vector3d::Zero();
    if (!node.IsSequence() || node.size() != 3) {
      Fail(path, "must be a list of 3 numbers [x, y, z], not " + Text(node));
      return Eigen::Vector3d::Zero();
    }
    Eigen::Vector3d v;
    for (int i = 0; i < 3; ++i) v[i] = Coordinate(node[i], path + "[" + std::to_string(i) + "]");
    return v;
  }
  AxisBox Box(const YAML::Node& node, const std::string& path) {
    AxisBox box{Point(Child(node, "min", path), Join(path, "min")),
                Point(Child(node, "max", path), Join(path, "max"))};
    if (!failed() && (box.max.array() <= box.min.array()).any()) {
      Fail(path, "max must exceed min on every axis");
    }
    return box;
  }
  std::string String(const YAML::Node& node, const std::string& path) {
    if (failed() || !node) return "";
    if (!node.IsScalar()) Fail(path, "must be a word, not " + Text(node));
    return node.Scalar();
  }
  // Rejects keys the format does not have (a typo would otherwise be silently ignored).
  void OnlyKeys(const YAML::Node& map, const std::set<std::string>& keys, const std::string& path) {
    if (failed() || !map.IsMap()) return;
    for (const auto& entry : map) {
      const std::string key = entry.first.as<std::string>();
      if (!keys.contains(key)) Fail(Join(path, key), "is not a field of the labels format");
    }
  }

  static std::string Join(const std::string& path, const std::string& key) {
    return path.empty() ? key : path + "." + key;
  }

 private:
  static std::string Text(const YAML::Node& node) {
    if (node.IsScalar()) return "\"" + node.Scalar() + "\"";
    return node.IsSequence() ? "a list" : node.IsMap() ? "a map" : "nothing";
  }
  std::string source_;
  std::string first_;
};

std::optional<Eigen::Vector3d> AxisVector(const std::string& name) {
  static const std::map<std::string, Eigen::Vector3d> axes = {
      {"+x", Eigen::Vector3d::UnitX()}, {"-x", -Eigen::Vector3d::UnitX()},
      {"+y", Eigen::Vector3d::UnitY()}, {"-y", -Eigen::Vector3d::UnitY()},
      {"+z", Eigen::Vector3d::UnitZ()}, {"-z", -Eigen::Vector3d::UnitZ()}};
  const auto found = axes.find(name);
  if (found == axes.end()) return std::nullopt;
  return found->second;
}

}  // namespace

Result<VehicleLabels> LoadLabelsFile(const std::string& path) {
  YAML::Node root;
  try {
    root = YAML::LoadFile(path);
  } catch (const YAML::BadFile&) {
    return Error{path, "cannot open the labels file"};
  } catch (const YAML::Exception& e) {
    return Error{path, std::string("not YAML: ") + e.what()};
  }
  LabelsReader r(path);
  VehicleLabels labels;
  labels.source = path;
  r.OnlyKeys(root,
             {"format", "version", "vehicle", "model", "scale", "up_axis", "forward_axis", "drive",
              "footprint", "floor", "seat", "dashboard", "steering_wheel", "pedals", "parts"},
             "");
  if (r.String(r.Child(root, "format", ""), "format") != "ingress.labels" && !r.failed()) {
    r.Fail("format", "must be ingress.labels");
  }
  if (r.Number(r.Child(root, "version", ""), "version") != 1 && !r.failed()) {
    r.Fail("version", "must be 1 (the version this ingress reads)");
  }
  labels.vehicle = r.String(r.Child(root, "vehicle", ""), "vehicle");
  if (!r.failed() && labels.vehicle.empty()) r.Fail("vehicle", "must name the vehicle");
  if (const YAML::Node model = r.Child(root, "model", "", false); model && !r.failed()) {
    labels.model = (std::filesystem::path(path).parent_path() / r.String(model, "model")).string();
  }
  if (const YAML::Node scale = r.Child(root, "scale", "", false); scale && !r.failed()) {
    labels.scale = r.Number(scale, "scale");
    if (!r.failed() && !(labels.scale > 0 && labels.scale <= 100)) {
      r.Fail("scale", "must be in (0, 100] metres per model unit (0.001 for millimetres)");
    }
  }
  std::string up = "+z", forward = "+x";
  if (const YAML::Node n = r.Child(root, "up_axis", "", false); n) up = r.String(n, "up_axis");
  if (const YAML::Node n = r.Child(root, "forward_axis", "", false); n) {
    forward = r.String(n, "forward_axis");
  }
  const auto up_vector = AxisVector(up), forward_vector = AxisVector(forward);
  if (!r.failed() && !up_vector) r.Fail("up_axis", "must be one of +x -x +y -y +z -z, not " + up);
  if (!r.failed() && !forward_vector) {
    r.Fail("forward_axis", "must be one of +x -x +y -y +z -z, not " + forward);
  }
  if (!r.failed() && std::abs(up_vector->dot(*forward_vector)) > 0.5) {
    r.Fail("forward_axis", forward + " is not at right angles to up_axis " + up);
  }
  if (!r.failed()) {
    // Rows: the model's forward, left and up axes, so model coordinates map to REP-103.
    Eigen::Matrix3d m;
    m.row(0) = forward_vector->transpose();
    m.row(1) = up_vector->cross(*forward_vector).transpose();  // left = up x forward
    m.row(2) = up_vector->transpose();
    labels.vehicle_from_model_axes = m;
  }
  const std::string drive = r.String(r.Child(root, "drive", ""), "drive");
  if (!r.failed() && drive != "left" && drive != "right") {
    r.Fail("drive", "must be left or right, not " + drive);
  }
  labels.drive = drive == "right" ? DriveSide::kRight : DriveSide::kLeft;
  labels.parts.drive = labels.drive;
  labels.parts.vehicle = labels.vehicle;

  if (const YAML::Node fp = r.Child(root, "footprint", "", false); fp && !r.failed()) {
    r.OnlyKeys(fp, {"x", "y", "yaw_deg", "length", "width"}, "footprint");
    GroundRectangle rectangle;
    rectangle.x = r.Coordinate(r.Child(fp, "x", "footprint"), "footprint.x");
    rectangle.y = r.Coordinate(r.Child(fp, "y", "footprint"), "footprint.y");
    if (const YAML::Node yaw = r.Child(fp, "yaw_deg", "footprint", false); yaw) {
      if (r.Number(yaw, "footprint.yaw_deg") != 0 && !r.failed()) {
        r.Fail("footprint.yaw_deg", "must be 0: the footprint is along the vehicle's axes");
      }
    }
    rectangle.length = r.Size(r.Child(fp, "length", "footprint"), "footprint.length");
    rectangle.width = r.Size(r.Child(fp, "width", "footprint"), "footprint.width");
    labels.footprint = rectangle;
  }

  VehicleTruth& t = labels.parts;
  const YAML::Node floor = r.Child(root, "floor", "");
  r.OnlyKeys(floor, {"height", "x_min", "x_max", "y_min", "y_max"}, "floor");
  // A height in the model's frame: below its origin when the origin is above the ground.
  t.floor.height = r.Coordinate(r.Child(floor, "height", "floor"), "floor.height");
  t.floor.x_min = r.Coordinate(r.Child(floor, "x_min", "floor"), "floor.x_min");
  t.floor.x_max = r.Coordinate(r.Child(floor, "x_max", "floor"), "floor.x_max");
  t.floor.y_min = r.Coordinate(r.Child(floor, "y_min", "floor"), "floor.y_min");
  t.floor.y_max = r.Coordinate(r.Child(floor, "y_max", "floor"), "floor.y_max");
  if (!r.failed() && (t.floor.x_max <= t.floor.x_min || t.floor.y_max <= t.floor.y_min)) {
    r.Fail("floor", "x_max must exceed x_min and y_max y_min");
  }

  const YAML::Node seat = r.Child(root, "seat", "");
  r.OnlyKeys(seat, {"cushion", "depth", "back_angle_deg"}, "seat");
  t.seat.cushion = r.Box(r.Child(seat, "cushion", "seat"), "seat.cushion");
  t.seat.front_x = t.seat.cushion.max.x();
  t.seat.height = t.seat.cushion.max.z();
  t.seat.depth = t.seat.cushion.max.x() - t.seat.cushion.min.x();
  if (const YAML::Node depth = r.Child(seat, "depth", "seat", false); depth) {
    t.seat.depth = r.Size(depth, "seat.depth");
  }
  const double back = r.Number(r.Child(seat, "back_angle_deg", "seat"), "seat.back_angle_deg");
  if (!r.failed() && (back < 0 || back > 60)) {
    r.Fail("seat.back_angle_deg", "must be in [0, 60] degrees from vertical");
  }
  t.seat.back_angle = back * kRadPerDeg;

  const YAML::Node dash = r.Child(root, "dashboard", "");
  r.OnlyKeys(dash, {"rear_x", "top_z", "y_min", "y_max"}, "dashboard");
  t.dashboard.rear_x = r.Coordinate(r.Child(dash, "rear_x", "dashboard"), "dashboard.rear_x");
  t.dashboard.top_z = r.Coordinate(r.Child(dash, "top_z", "dashboard"), "dashboard.top_z");
  t.dashboard.y_min = r.Coordinate(r.Child(dash, "y_min", "dashboard"), "dashboard.y_min");
  t.dashboard.y_max = r.Coordinate(r.Child(dash, "y_max", "dashboard"), "dashboard.y_max");

  const YAML::Node wheel = r.Child(root, "steering_wheel", "");
  r.OnlyKeys(wheel, {"centre", "normal", "radius", "tube_radius", "spoke_angles_deg"},
             "steering_wheel");
  auto& w = t.steering_wheel;
  w.centre = r.Point(r.Child(wheel, "centre", "steering_wheel"), "steering_wheel.centre");
  w.normal = r.Point(r.Child(wheel, "normal", "steering_wheel"), "steering_wheel.normal");
  if (!r.failed() && w.normal.norm() < 1e-6) r.Fail("steering_wheel.normal", "must not be 0");
  if (!r.failed()) w.normal.normalize();
  if (!r.failed() && w.normal.z() <= 0) {
    r.Fail("steering_wheel.normal", "must point up toward the driver (its z above 0)");
  }
  w.tilt = std::acos(std::clamp(w.normal.z(), -1.0, 1.0));  // the plane's angle from the ground
  w.radius = r.Size(r.Child(wheel, "radius", "steering_wheel"), "steering_wheel.radius");
  w.tube_radius =
      r.Size(r.Child(wheel, "tube_radius", "steering_wheel"), "steering_wheel.tube_radius");
  if (const YAML::Node spokes = r.Child(wheel, "spoke_angles_deg", "steering_wheel", false);
      spokes && !r.failed()) {
    if (!spokes.IsSequence()) r.Fail("steering_wheel.spoke_angles_deg", "must be a list");
    for (std::size_t i = 0; !r.failed() && i < spokes.size(); ++i) {
      w.spoke_angles.push_back(
          r.Number(spokes[i], "steering_wheel.spoke_angles_deg[" + std::to_string(i) + "]") *
          kRadPerDeg);
    }
  }

  if (const YAML::Node pedals = r.Child(root, "pedals", "", false); pedals && !r.failed()) {
    if (!pedals.IsSequence()) r.Fail("pedals", "must be a list of boxes {min, max}");
    for (std::size_t i = 0; !r.failed() && i < pedals.size(); ++i) {
      t.pedals.push_back(r.Box(pedals[i], "pedals[" + std::to_string(i) + "]"));
    }
  }

  if (const YAML::Node parts = r.Child(root, "parts", "", false); parts && !r.failed()) {
    if (!parts.IsMap()) r.Fail("parts", "must map link, geom or mesh names to part labels");
    for (const auto& entry : parts) {
      if (r.failed()) break;
      const std::string name = entry.first.as<std::string>();
      const std::string label = r.String(entry.second, "parts." + name);
      const auto part = PartLabelFromName(label);
      if (!r.failed() && (!part || *part == PartLabel::kNone || *part == PartLabel::kGround ||
                          *part == PartLabel::kClutter)) {
        r.Fail("parts." + name, "\"" + label +
                                    "\" is not a vehicle part label (body, wheel, "
                                    "floor, seat_cushion, ... see models/part_label.h)");
      }
      if (!r.failed()) labels.part_of[name] = *part;
    }
  }
  if (r.failed()) return r.error();
  return labels;
}

}  // namespace ingress::models
