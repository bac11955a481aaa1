#include "models/mjcf.h"

#include <Eigen/Geometry>
#include <cmath>
#include <cstdio>
#include <sstream>

#include "models/part_label.h"

namespace ingress::models {
namespace {

std::string Rgba(PartLabel label) {
  const Rgb c = PartLabelColour(label);
  return MjcfNumbers({c.r / 255.0, c.g / 255.0, c.b / 255.0, 1.0});
}

std::string MeshAssetName(const Part& part, int index) {
  return part.name + "_" + std::to_string(index);
}

std::string GeomXml(const Part& part, const Primitive& p, int index) {
  const Eigen::Vector3d t = p.pose.translation();
  const Eigen::Quaterniond q(p.pose.rotation());
  auto sized = [](const char* type, const std::string& size) {
    return std::string("type=\"") + type + "\" size=\"" + size + "\"";
  };
  std::string shape;  // the attributes that say what the geom is
  switch (p.shape) {
    case Shape::kBox:
      shape = sized("box", MjcfNumbers({p.half_size.x(), p.half_size.y(), p.half_size.z()}));
      break;
    case Shape::kCylinder:
      shape = sized("cylinder", MjcfNumbers({p.half_size.x(), p.half_size.z()}));
      break;
    case Shape::kCapsule:
      shape = sized("capsule", MjcfNumbers({p.half_size.x(), p.half_size.z()}));
      break;
    case Shape::kSphere:
      shape = sized("sphere", MjcfNumbers({p.half_size.x()}));
      break;
    case Shape::kMesh:
      // Group 2: drawn by MuJoCo's viewers and renderer, left out of mj_ray (the simulator casts
      // rays at meshes through its own BVH, sim/mesh_ray_caster.h).
      shape = "type=\"mesh\" mesh=\"" + MeshAssetName(part, index) + "\" group=\"2\"";
      break;
  }
  return "      <geom name=\"" + part.name + "/" + std::to_string(index) + "\" " + shape +
         " pos=\"" + MjcfNumbers({t.x(), t.y(), t.z()}) + "\" quat=\"" +
         MjcfNumbers({q.w(), q.x(), q.y(), q.z()}) + "\" user=\"" +
         std::to_string(static_cast<int>(part.label)) + "\" rgba=\"" + Rgba(part.label) + "\"/>\n";
}

}  // namespace

std::string MjcfNumbers(std::initializer_list<double> values) {
  std::string out;
  char buffer[32];
  for (double value : values) {
    std::snprintf(buffer, sizeof buffer, "%.9g", value);
    if (!out.empty()) out += ' ';
    out += buffer;
  }
  return out;
}

std::string VehicleMeshAssetsMjcf(const VehicleModel& model) {
  std::string assets;
  for (const Part& part : model.parts) {
    for (std::size_t i = 0; i < part.primitives.size(); ++i) {
      if (part.primitives[i].shape != Shape::kMesh) continue;
      const int index = static_cast<int>(i);
      assets += "    <mesh name=\"" + MeshAssetName(part, index) + "\" file=\"" +
                MeshFileName(part, index) + "\"/>\n";
    }
  }
  return assets.empty() ? "" : "  <asset>\n" + assets + "  </asset>\n";
}

std::string GroundGeomMjcf(double half_size) {
  return "    <geom name=\"ground\" type=\"plane\" size=\"" +
         MjcfNumbers({half_size, half_size, 0.1}) + "\" user=\"" +
         std::to_string(static_cast<int>(PartLabel::kGround)) + "\" rgba=\"" +
         Rgba(PartLabel::kGround) + "\"/>\n";
}

std::string VehicleBodyMjcf(const VehicleModel& model, const WorldPlacement& placement) {
  const double half_yaw = placement.yaw / 2;
  std::string out = "    <body name=\"vehicle\" pos=\"" +
                    MjcfNumbers({placement.x, placement.y, 0}) + "\" quat=\"" +
                    MjcfNumbers({std::cos(half_yaw), 0, 0, std::sin(half_yaw)}) + "\">\n";
  for (const Part& part : model.parts) {
    int index = 0;
    for (const Primitive& primitive : part.primitives) out += GeomXml(part, primitive, index++);
  }
  return out + "    </body>\n";
}

std::string VehicleWorldToMjcf(const VehicleModel& model, const WorldPlacement& placement) {
  std::ostringstream out;
  out << "<!-- " << model.spec.display_name
      << " on a ground plane, made by ingress. Geom user = "
         "part label (models/part_label.h). -->\n"
      << "<mujoco model=\"" << model.spec.name << "\">\n"
      << "  <compiler angle=\"radian\"/>\n"
      << "  <size nuser_geom=\"1\"/>\n"
      << "  <visual><global offwidth=\"640\" offheight=\"480\"/></visual>\n"
      << VehicleMeshAssetsMjcf(model) << "  <worldbody>\n"
      << "    <light pos=\"0 0 6\" dir=\"0 0 -1\" directional=\"true\"/>\n"
      << GroundGeomMjcf(placement.ground_half_size) << VehicleBodyMjcf(model, placement)
      << "  </worldbody>\n"
      << "</mujoco>\n";
  return out.str();
}

}  // namespace ingress::models
