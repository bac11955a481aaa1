// The vehicle as URDF: one link per part, named after it, each with visual and collision
// geometry, all fixed to a root link `base_link` (the vehicle frame). URDF has no capsule, so a
// capsule is written as a cylinder and two spheres; a mesh names its STL file (MeshFileName),
// which WriteMeshFiles writes. A link's part label is the longest label name
// its name begins with (PartLabelFromPartName).
#ifndef INGRESS_MODELS_URDF_H_
#define INGRESS_MODELS_URDF_H_

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <string>
#include <vector>

#include "core/result.h"
#include "models/vehicle_geometry.h"

namespace ingress::models {

std::string VehicleToUrdf(const VehicleModel& model);

// One visual of a link as urdfdom parsed it.
struct UrdfShape {
  Shape shape = Shape::kBox;  // box, cylinder, sphere or mesh (never capsule)
  Eigen::Vector3d position = Eigen::Vector3d::Zero();
  // Box: full sizes; cylinder: (r, r, length); mesh: its scale.
  Eigen::Vector3d size = Eigen::Vector3d::Zero();
  std::string mesh_filename;  // mesh: as written in the file
};
struct UrdfLink {
  std::string name;
  std::vector<UrdfShape> visuals;
  std::size_t collisions = 0;
};

// Parses a URDF file with urdfdom and lists the links under base_link with their visuals.
Result<std::vector<UrdfLink>> ReadUrdfLinks(const std::string& path);

// Every visual of every link of any URDF (for import), placed in the root link's frame through
// the joints' origins (movable joints at their zero position).
struct UrdfVisual {
  std::string link;
  std::string name;  // the visual's name attribute, "" when it has none
  Shape shape = Shape::kBox;
  Eigen::Isometry3d root_from_visual = Eigen::Isometry3d::Identity();
  Eigen::Vector3d size = Eigen::Vector3d::Zero();  // as UrdfShape::size
  std::string mesh_filename;                       // as written in the file
};
Result<std::vector<UrdfVisual>> ReadUrdfVisuals(const std::string& path);

}  // namespace ingress::models

#endif  // INGRESS_MODELS_URDF_H_
