#include "models/mesh_export.h"

#include <cstdio>
#include <numbers>
#include <sstream>

namespace ingress::models {
namespace {

constexpr double kDegPerRad = 180 / std::numbers::pi;

std::string Number(double value) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.6g", value);
  return buffer;
}

std::string Point(const Eigen::Vector3d& p) {
  return "[" + Number(p.x()) + ", " + Number(p.y()) + ", " + Number(p.z()) + "]";
}

std::string Box(const AxisBox& box) {
  return "{min: " + Point(box.min) + ", max: " + Point(box.max) + "}";
}

}  // namespace

VehicleModel TriangulatedVehicle(const VehicleModel& model, int segments) {
  VehicleModel out;
  out.spec = model.spec;
  for (const Part& part : model.parts) {
    TriangleMesh mesh;
    for (const Primitive& primitive : part.primitives) {
      Append(mesh, TriangulatePrimitive(primitive, segments));
    }
    Part triangulated{part.label, part.name, {}};
    for (TriangleMesh& piece : SplitMesh(mesh)) {
      Primitive primitive;
      primitive.shape = Shape::kMesh;
      primitive.mesh = std::make_shared<const TriangleMesh>(std::move(piece));
      triangulated.primitives.push_back(std::move(primitive));
    }
    out.parts.push_back(std::move(triangulated));
  }
  return out;
}

std::string LabelsYaml(const VehicleTruth& t, const VehicleModel& model,
                       const std::string& model_file) {
  std::ostringstream out;
  out << "# The ground truth of an imported vehicle (ingress model import, "
         "models/vehicle_labels.h).\n"
      << "# Metres in REP-103 axes (+x forward, +y left, +z up) with the model file's origin,\n"
      << "# after scale and the axis correction; angles in degrees.\n"
      << "format: ingress.labels\n"
      << "version: 1\n"
      << "vehicle: " << t.vehicle << "\n"
      << "model: " << model_file << "\n"
      << "scale: 1          # metres per model unit (0.001 for a model in millimetres)\n"
      << "up_axis: +z       # the model's up and forward axes (many models are +y up)\n"
      << "forward_axis: +x\n"
      << "drive: " << (t.drive == DriveSide::kLeft ? "left" : "right") << "\n"
      << "# The footprint rectangle; left out, it is the model's bounding box.\n"
      << "footprint: {x: " << Number(t.footprint.x) << ", y: " << Number(t.footprint.y)
      << ", length: " << Number(t.footprint.length) << ", width: " << Number(t.footprint.width)
      << "}\n"
      << "floor: {height: " << Number(t.floor.height) << ", x_min: " << Number(t.floor.x_min)
      << ", x_max: " << Number(t.floor.x_max) << ", y_min: " << Number(t.floor.y_min)
      << ", y_max: " << Number(t.floor.y_max) << "}\n"
      << "seat:\n"
      << "  cushion: " << Box(t.seat.cushion) << "\n"
      << "  depth: " << Number(t.seat.depth) << "\n"
      << "  back_angle_deg: " << Number(t.seat.back_angle * kDegPerRad) << "\n"
      << "dashboard: {rear_x: " << Number(t.dashboard.rear_x)
      << ", top_z: " << Number(t.dashboard.top_z) << ", y_min: " << Number(t.dashboard.y_min)
      << ", y_max: " << Number(t.dashboard.y_max) << "}\n"
      << "steering_wheel:\n"
      << "  centre: " << Point(t.steering_wheel.centre) << "\n"
      << "  normal: " << Point(t.steering_wheel.normal) << "   # toward the driver\n"
      << "  radius: " << Number(t.steering_wheel.radius) << "   # of the rim's centreline\n"
      << "  tube_radius: " << Number(t.steering_wheel.tube_radius) << "\n"
      << "  spoke_angles_deg: [";
  for (std::size_t i = 0; i < t.steering_wheel.spoke_angles.size(); ++i) {
    out << (i ? ", " : "") << Number(t.steering_wheel.spoke_angles[i] * kDegPerRad);
  }
  out << "]   # from the wheel's 12 o'clock toward +y\n"
      << "pedals:\n";
  for (const AxisBox& pedal : t.pedals) out << "  - " << Box(pedal) << "\n";
  out << "# Which link (URDF), geom or body (MJCF) or mesh is which part; unnamed pieces take the\n"
      << "# label their name starts with (wheel_front_left: wheel), else body.\n"
      << "parts:\n";
  for (const Part& part : model.parts) {
    out << "  " << part.name << ": " << PartLabelName(part.label) << "\n";
  }
  return out.str();
}

}  // namespace ingress::models
