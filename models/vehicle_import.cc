#include "models/vehicle_import.h"

#include <cctype>
#include <cstdio>
#include <filesystem>
#include <set>

#include "models/model_pieces.h"

namespace ingress::models {
namespace {

constexpr double kMaxExtent = 20;     // m: no vehicle is longer (the truth file's size limit)
constexpr double kMinExtent = 0.2;    // m: a smaller model is in the wrong units
constexpr double kLabelSlack = 0.05;  // m a label may reach past the model's bounding box

std::string Sanitized(const std::string& name) {
  std::string out;
  for (const char c : name) {
    out += std::isalnum(static_cast<unsigned char>(c)) ? static_cast<char>(std::tolower(c)) : '_';
  }
  return out.empty() ? "piece" : out;
}

std::string Metres(const Eigen::Vector3d& v) {
  char buffer[96];
  std::snprintf(buffer, sizeof buffer, "(%.3f, %.3f, %.3f) m", v.x(), v.y(), v.z());
  return buffer;
}

// Every labelled point must lie in the model (its box grown by the slack): a label in the wrong
// frame or units is caught here rather than graded against.
Status CheckInside(const Eigen::AlignedBox3d& bounds, const Eigen::Vector3d& point,
                   const std::string& source, const std::string& field) {
  const Eigen::AlignedBox3d grown(bounds.min().array() - kLabelSlack,
                                  bounds.max().array() + kLabelSlack);
  if (grown.contains(point)) return OkStatus();
  return Error{source, field + " at " + Metres(point) + " lies outside the model, which spans " +
                           Metres(bounds.min()) + " to " + Metres(bounds.max()) +
                           " (labels are in metres, REP-103 axes, the model's origin)"};
}

void Shift(VehicleTruth& t, const Eigen::Vector3d& d) {
  t.floor.height += d.z();
  t.floor.x_min += d.x(), t.floor.x_max += d.x(), t.floor.y_min += d.y(), t.floor.y_max += d.y();
  t.seat.cushion.min += d, t.seat.cushion.max += d;
  t.seat.front_x += d.x(), t.seat.height += d.z();
  t.dashboard.rear_x += d.x(), t.dashboard.top_z += d.z();
  t.dashboard.y_min += d.y(), t.dashboard.y_max += d.y();
  t.steering_wheel.centre += d;
  for (AxisBox& pedal : t.pedals) pedal.min += d, pedal.max += d;
}

}  // namespace

Result<ImportedVehicle> ImportVehicle(const std::string& model_path, const VehicleLabels& labels) {
  const std::string extension = std::filesystem::path(model_path).extension().string();
  Result<std::vector<ModelPiece>> pieces =
      extension == ".urdf" ? ReadUrdfPieces(model_path)
      : extension == ".xml" || extension == ".mjcf"
          ? ReadMjcfPieces(model_path)
          : Result<std::vector<ModelPiece>>(Error{model_path,
                                                  "not a model ingress imports: give a "
                                                  ".urdf, or MJCF as .xml or .mjcf"});
  if (!pieces.ok()) return pieces.error();
  if (pieces.value().empty()) return Error{model_path, "the model has no visual geometry"};

  // Scale and axes, then the bounds of it all.
  const Eigen::Affine3d vehicle_from_model(labels.scale * labels.vehicle_from_model_axes);
  Eigen::AlignedBox3d bounds;
  for (ModelPiece& piece : pieces.value()) {
    piece.mesh = Transformed(piece.mesh, vehicle_from_model);
    bounds.extend(Bounds(piece.mesh));
  }
  const Eigen::Vector3d extent = bounds.sizes();
  if (extent.maxCoeff() > kMaxExtent || extent.maxCoeff() < kMinExtent) {
    char scale[32];
    std::snprintf(scale, sizeof scale, "%g", labels.scale);
    return Error{model_path, "the model spans " + Metres(extent) + " at scale " + scale +
                                 ": wrong units? (labels " + labels.source +
                                 ", field scale: 0.001 reads millimetres)"};
  }

  // Labels that do not sit in the model.
  const VehicleTruth& t = labels.parts;
  const std::pair<Eigen::Vector3d, const char*> points[] = {
      {{t.floor.x_min, t.floor.y_min, t.floor.height}, "floor (x_min, y_min, height)"},
      {{t.floor.x_max, t.floor.y_max, t.floor.height}, "floor (x_max, y_max, height)"},
      {t.seat.cushion.min, "seat.cushion.min"},
      {t.seat.cushion.max, "seat.cushion.max"},
      {{t.dashboard.rear_x, t.dashboard.y_min, t.dashboard.top_z}, "dashboard"},
      {t.steering_wheel.centre, "steering_wheel.centre"},
  };
  for (const auto& [point, field] : points) {
    INGRESS_RETURN_IF_ERROR(CheckInside(bounds, point, labels.source, field));
  }
  for (std::size_t i = 0; i < t.pedals.size(); ++i) {
    for (const Eigen::Vector3d& corner : {t.pedals[i].min, t.pedals[i].max}) {
      INGRESS_RETURN_IF_ERROR(
          CheckInside(bounds, corner, labels.source, "pedals[" + std::to_string(i) + "]"));
    }
  }

  // The origin onto the ground under the footprint's centre.
  ImportedVehicle imported;
  GroundRectangle footprint;
  if (labels.footprint) {
    footprint = *labels.footprint;
  } else {
    imported.footprint_from_geometry = true;
    footprint = {bounds.center().x(), bounds.center().y(), 0, extent.x(), extent.y()};
  }
  imported.origin_shift = Eigen::Vector3d(-footprint.x, -footprint.y, -bounds.min().z());
  footprint.x = footprint.y = 0;

  // Parts: one per piece, labelled by the first of its names the labels give, else by its name's
  // prefix (PartLabelFromPartName), else body.
  std::set<std::string> used_keys, names;
  VehicleModel& model = imported.model;
  model.spec.name = labels.vehicle;
  model.spec.display_name = labels.vehicle + " (imported from " +
                            std::filesystem::path(model_path).filename().string() + ")";
  model.spec.drive = labels.drive;
  const Eigen::Affine3d shift(Eigen::Translation3d(imported.origin_shift));
  for (ModelPiece& piece : pieces.value()) {
    std::optional<PartLabel> label;
    for (const std::string& key : piece.keys) {
      if (const auto found = labels.part_of.find(key); found != labels.part_of.end()) {
        label = found->second;
        used_keys.insert(key);
        break;
      }
    }
    if (!label) label = PartLabelFromPartName(Sanitized(piece.name));
    if (!label || *label == PartLabel::kGround || *label == PartLabel::kClutter ||
        *label == PartLabel::kNone) {
      imported.unlabelled.push_back(piece.name);
      label = PartLabel::kBody;
    }
    // The part's name starts with its label's, as URDF link names must (PartLabelFromPartName).
    const std::string label_name(PartLabelName(*label));
    std::string base = Sanitized(piece.name);
    if (PartLabelFromPartName(base) != label) base = label_name + "_" + base;
    std::string name = base;
    for (int k = 2; names.contains(name); ++k) name = base + "_" + std::to_string(k);
    names.insert(name);
    Part part{*label, name, {}};
    for (TriangleMesh& chunk : SplitMesh(Transformed(piece.mesh, shift))) {
      Primitive primitive;
      primitive.shape = Shape::kMesh;
      imported.triangles += chunk.size();
      primitive.mesh = std::make_shared<const TriangleMesh>(std::move(chunk));
      part.primitives.push_back(std::move(primitive));
    }
    model.parts.push_back(std::move(part));
  }
  for (const auto& [key, label] : labels.part_of) {
    if (!used_keys.contains(key)) {
      return Error{labels.source, "parts." + key + " names no link, geom or mesh of " + model_path};
    }
  }

  imported.truth = labels.parts;
  imported.truth.vehicle = labels.vehicle;
  imported.truth.drive = labels.drive;
  imported.truth.footprint = footprint;
  Shift(imported.truth, imported.origin_shift);
  if (imported.truth.floor.height <= 0) {
    return Error{labels.source,
                 "floor.height puts the floor at or under the model's lowest point "
                 "(the ground): wrong frame or units?"};
  }
  return imported;
}

}  // namespace ingress::models
