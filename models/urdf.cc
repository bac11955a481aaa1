#include "models/urdf.h"

#include <urdf_model/model.h>
#include <urdf_parser/urdf_parser.h>

#include <Eigen/Geometry>
#include <cstdio>
#include <fstream>
#include <sstream>

namespace ingress::models {
namespace {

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
      for (const Primitive& primitive : part.primitives) {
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

Result<std::vector<UrdfLink>> ReadUrdfLinks(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return Error{path, "cannot open the URDF file"};
  std::ostringstream text;
  text << in.rdbuf();
  const urdf::ModelInterfaceSharedPtr model = urdf::parseURDF(text.str());
  if (!model) return Error{path, "urdfdom could not parse the URDF"};
  const urdf::LinkConstSharedPtr root = model->getRoot();
  if (!root || root->name != "base_link") return Error{path, "the root link is not base_link"};
  std::vector<UrdfLink> links;
  for (const urdf::LinkSharedPtr& child : root->child_links) {
    UrdfLink link{child->name, {}, child->collision_array.size()};
    for (const urdf::VisualSharedPtr& visual : child->visual_array) {
      UrdfShape shape;
      const urdf::Vector3& p = visual->origin.position;
      shape.position = {p.x, p.y, p.z};
      switch (visual->geometry->type) {
        case urdf::Geometry::BOX: {
          const auto& box = dynamic_cast<const urdf::Box&>(*visual->geometry);
          shape = {Shape::kBox, shape.position, {box.dim.x, box.dim.y, box.dim.z}};
          break;
        }
        case urdf::Geometry::CYLINDER: {
          const auto& c = dynamic_cast<const urdf::Cylinder&>(*visual->geometry);
          shape = {Shape::kCylinder, shape.position, {c.radius, c.radius, c.length}};
          break;
        }
        case urdf::Geometry::SPHERE: {
          const auto& s = dynamic_cast<const urdf::Sphere&>(*visual->geometry);
          shape = {Shape::kSphere, shape.position, {s.radius, s.radius, s.radius}};
          break;
        }
        default:
          return Error{path, "link " + child->name + " has a geometry ingress does not write"};
      }
      link.visuals.push_back(shape);
    }
    links.push_back(std::move(link));
  }
  return links;
}

}  // namespace ingress::models
