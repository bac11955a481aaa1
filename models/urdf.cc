#include "models/urdf.h"

#include <console_bridge/console.h>
#include <urdf_model/model.h>
#include <urdf_parser/urdf_parser.h>

#include <Eigen/Geometry>
#include <cstdio>
#include <fstream>
#include <mutex>
#include <sstream>

namespace ingress::models {
namespace {

// urdfdom reports what it cannot read through console_bridge, and skips a visual or collision
// it cannot parse instead of failing the model. While one file is parsed this handler takes
// those messages, so that the first error refuses the file and is named in ours (and nothing is
// printed). console_bridge's handler is process-wide, hence the mutex around each parse.
class UrdfdomErrors : public console_bridge::OutputHandler {
 public:
  void log(const std::string& text, console_bridge::LogLevel level, const char*, int) override {
    if (level >= console_bridge::CONSOLE_BRIDGE_LOG_ERROR && first.empty()) first = text;
  }
  std::string first;
};

struct ParsedUrdf {
  urdf::ModelInterfaceSharedPtr model;
  std::string first_error;
};

ParsedUrdf ParseUrdfCollectingErrors(const std::string& text) {
  static std::mutex mutex;
  const std::lock_guard lock(mutex);
  UrdfdomErrors errors;
  console_bridge::useOutputHandler(&errors);
  ParsedUrdf parsed{urdf::parseURDF(text), {}};
  console_bridge::restorePreviousOutputHandler();
  parsed.first_error = errors.first;
  return parsed;
}

// The URDF file parsed by urdfdom, or what is wrong with it.
Result<urdf::ModelInterfaceSharedPtr> ParseUrdfFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return Error{path, "cannot open the URDF file"};
  std::ostringstream text;
  text << in.rdbuf();
  const ParsedUrdf parsed = ParseUrdfCollectingErrors(text.str());
  if (!parsed.model || !parsed.first_error.empty()) {
    return Error{path, "urdfdom could not parse the URDF" +
                           (parsed.first_error.empty() ? "" : ": " + parsed.first_error)};
  }
  return parsed.model;
}

std::string Triple(const Eigen::Vector3d& v) {
  char buffer[96];
  std::snprintf(buffer, sizeof buffer, "%.9g %.9g %.9g", v.x(), v.y(), v.z());
  return buffer;
}

// URDF's rpy: R = Rz(yaw) Ry(pitch) Rx(roll).
std::string Origin(const Eigen::Isometry3d& pose) {
  const Eigen::Vector3d ypr = pose.rotation().eulerAngles(2, 1, 0);
  return "<origin xyz=\"" + Triple(pose.translation()) + "\" rpy=\"" +
         Triple({ypr[2], ypr[1], ypr[0]}) + "\"/>";
}

std::string GeometryXml(Shape shape, const Eigen::Vector3d& half) {
  char buffer[128];
  switch (shape) {
    case Shape::kBox:
      return "<box size=\"" + Triple(2 * half) + "\"/>";
    case Shape::kCylinder:
    case Shape::kCapsule:
      std::snprintf(buffer, sizeof buffer, "<cylinder radius=\"%.9g\" length=\"%.9g\"/>", half.x(),
                    2 * half.z());
      return buffer;
    case Shape::kSphere:
      std::snprintf(buffer, sizeof buffer, "<sphere radius=\"%.9g\"/>", half.x());
      return buffer;
    case Shape::kMesh:
      break;  // written with its file name by VehicleToUrdf
  }
  return "";
}

// The URDF shapes standing for one primitive: a capsule is a cylinder with a sphere at each end.
std::vector<std::pair<Shape, Eigen::Isometry3d>> UrdfPieces(const Primitive& p) {
  if (p.shape != Shape::kCapsule) return {{p.shape, p.pose}};
  const Eigen::Vector3d end = p.pose.rotation() * Eigen::Vector3d(0, 0, p.half_size.z());
  Eigen::Isometry3d a = Eigen::Isometry3d::Identity(), b = Eigen::Isometry3d::Identity();
  a.translation() = p.pose.translation() + end;
  b.translation() = p.pose.translation() - end;
  return {{Shape::kCylinder, p.pose}, {Shape::kSphere, a}, {Shape::kSphere, b}};
}

}  // namespace

std::string VehicleToUrdf(const VehicleModel& model) {
  std::ostringstream out;
  out << "<?xml version=\"1.0\"?>\n"
      << "<!-- " << model.spec.display_name << ", made by ingress from models/catalog/"
      << model.spec.name
      << ".yaml. Frame: REP-103, origin on the ground under the footprint "
         "centre. -->\n"
      << "<robot name=\"" << model.spec.name << "\">\n"
      << "  <link name=\"base_link\"/>\n";
  for (const Part& part : model.parts) {
    out << "  <link name=\"" << part.name << "\">\n";
    for (const char* element : {"visual", "collision"}) {
      for (std::size_t i = 0; i < part.primitives.size(); ++i) {
        const Primitive& primitive = part.primitives[i];
        if (primitive.shape == Shape::kMesh) {
          out << "    <" << element << ">" << Origin(primitive.pose)
              << "<geometry><mesh filename=\"" << MeshFileName(part, static_cast<int>(i))
              << "\"/></geometry></" << element << ">\n";
          continue;
        }
        for (const auto& [shape, pose] : UrdfPieces(primitive)) {
          const Eigen::Vector3d half = shape == Shape::kSphere
                                           ? Eigen::Vector3d::Constant(primitive.half_size.x())
                                           : primitive.half_size;
          out << "    <" << element << ">" << Origin(pose) << "<geometry>"
              << GeometryXml(shape, half) << "</geometry></" << element << ">\n";
        }
      }
    }
    out << "  </link>\n"
        << "  <joint name=\"" << part.name << "_joint\" type=\"fixed\">"
        << "<parent link=\"base_link\"/><child link=\"" << part.name << "\"/>"
        << "<origin xyz=\"0 0 0\" rpy=\"0 0 0\"/></joint>\n";
  }
  out << "</robot>\n";
  return out.str();
}

Result<std::vector<UrdfVisual>> ReadUrdfVisuals(const std::string& path) {
  auto parsed = ParseUrdfFile(path);
  if (!parsed.ok()) return parsed.error();
  auto isometry = [](const urdf::Pose& pose) {
    double x = 0, y = 0, z = 0, w = 1;
    pose.rotation.getQuaternion(x, y, z, w);
    Eigen::Isometry3d out = Eigen::Isometry3d::Identity();
    out.linear() = Eigen::Quaterniond(w, x, y, z).normalized().toRotationMatrix();
    out.translation() = Eigen::Vector3d(pose.position.x, pose.position.y, pose.position.z);
    return out;
  };
  std::vector<UrdfVisual> visuals;
  std::vector<std::pair<urdf::LinkConstSharedPtr, Eigen::Isometry3d>> pending = {
      {parsed.value()->getRoot(), Eigen::Isometry3d::Identity()}};
  while (!pending.empty()) {
    const auto [link, root_from_link] = pending.back();
    pending.pop_back();
    for (const urdf::VisualSharedPtr& visual : link->visual_array) {
      const std::string where =
          "link " + link->name + ", visual " +
          (visual->name.empty() ? std::to_string(visuals.size() + 1) : visual->name);
      if (!visual->geometry) return Error{path, where + " has no geometry"};
      UrdfVisual v;
      v.link = link->name;
      v.name = visual->name;
      v.root_from_visual = root_from_link * isometry(visual->origin);
      switch (visual->geometry->type) {
        case urdf::Geometry::BOX: {
          const auto& box = dynamic_cast<const urdf::Box&>(*visual->geometry);
          v.shape = Shape::kBox, v.size = {box.dim.x, box.dim.y, box.dim.z};
          break;
        }
        case urdf::Geometry::CYLINDER: {
          const auto& c = dynamic_cast<const urdf::Cylinder&>(*visual->geometry);
          v.shape = Shape::kCylinder, v.size = {c.radius, c.radius, c.length};
          break;
        }
        case urdf::Geometry::SPHERE: {
          const auto& s = dynamic_cast<const urdf::Sphere&>(*visual->geometry);
          v.shape = Shape::kSphere, v.size = {s.radius, s.radius, s.radius};
          break;
        }
        case urdf::Geometry::MESH: {
          const auto& m = dynamic_cast<const urdf::Mesh&>(*visual->geometry);
          v.shape = Shape::kMesh, v.size = {m.scale.x, m.scale.y, m.scale.z};
          v.mesh_filename = m.filename;
          break;
        }
      }
      if (!v.root_from_visual.matrix().allFinite()) {
        return Error{path, where + ": the origin is not finite"};
      }
      if (!v.size.allFinite() || (v.size.array() <= 0).any()) {
        return Error{path, where + ": the size or scale must be positive and finite"};
      }
      visuals.push_back(std::move(v));
    }
    // Depth first, children in file order: reversed onto the stack.
    for (auto joint = link->child_joints.rbegin(); joint != link->child_joints.rend(); ++joint) {
      const urdf::LinkConstSharedPtr child = parsed.value()->getLink((*joint)->child_link_name);
      if (child) {
        pending.emplace_back(child,
                             root_from_link * isometry((*joint)->parent_to_joint_origin_transform));
      }
    }
  }
  return visuals;
}

Result<std::vector<UrdfLink>> ReadUrdfLinks(const std::string& path) {
  auto parsed = ParseUrdfFile(path);
  if (!parsed.ok()) return parsed.error();
  const urdf::ModelInterfaceSharedPtr& model = parsed.value();
  const urdf::LinkConstSharedPtr root = model->getRoot();
  if (!root || root->name != "base_link") return Error{path, "the root link is not base_link"};
  std::vector<UrdfLink> links;
  for (const urdf::LinkSharedPtr& child : root->child_links) {
    UrdfLink link{child->name, {}, child->collision_array.size()};
    for (const urdf::VisualSharedPtr& visual : child->visual_array) {
      const std::string where =
          "link " + child->name + ", visual " + std::to_string(link.visuals.size() + 1);
      if (!visual->geometry) return Error{path, where + " has no geometry"};
      UrdfShape shape;
      const urdf::Vector3& p = visual->origin.position;
      shape.position = {p.x, p.y, p.z};
      switch (visual->geometry->type) {
        case urdf::Geometry::BOX: {
          const auto& box = dynamic_cast<const urdf::Box&>(*visual->geometry);
          shape = {Shape::kBox, shape.position, {box.dim.x, box.dim.y, box.dim.z}, {}};
          break;
        }
        case urdf::Geometry::CYLINDER: {
          const auto& c = dynamic_cast<const urdf::Cylinder&>(*visual->geometry);
          shape = {Shape::kCylinder, shape.position, {c.radius, c.radius, c.length}, {}};
          break;
        }
        case urdf::Geometry::SPHERE: {
          const auto& s = dynamic_cast<const urdf::Sphere&>(*visual->geometry);
          shape = {Shape::kSphere, shape.position, {s.radius, s.radius, s.radius}, {}};
          break;
        }
        case urdf::Geometry::MESH: {
          const auto& m = dynamic_cast<const urdf::Mesh&>(*visual->geometry);
          shape = {Shape::kMesh, shape.position, {m.scale.x, m.scale.y, m.scale.z}, m.filename};
          break;
        }
        default:
          return Error{path, "link " + child->name + " has a geometry ingress does not write"};
      }
      // urdfdom reads "nan" and "-1" as numbers: a shape ingress would draw wrong is refused.
      if (!shape.position.allFinite()) {
        return Error{path, where + ": the origin is not finite"};
      }
      if (!shape.size.allFinite() || (shape.size.array() <= 0).any()) {
        return Error{path, where + ": the size must be positive and finite"};
      }
      link.visuals.push_back(shape);
    }
    links.push_back(std::move(link));
  }
  return links;
}

}  // namespace ingress::models
