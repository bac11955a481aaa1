// The parametric vehicle: a VehicleSpec turned into labelled primitive shapes in the vehicle frame.
//
// Every shape is a box, cylinder, capsule or sphere so that MuJoCo's ray casting stays exact and
// fast (DESIGN.md, sim). Boxes of the body that would cut through a road wheel are split around a
// wheel well instead, as a real body is; the floor is left open to the sides (no doors, no roof,
// as in the paper).
#ifndef INGRESS_MODELS_VEHICLE_GEOMETRY_H_
#define INGRESS_MODELS_VEHICLE_GEOMETRY_H_

#include <Eigen/Geometry>
#include <memory>
#include <string>
#include <vector>

#include "models/part_label.h"
#include "models/triangle_mesh.h"
#include "models/vehicle_spec.h"

namespace ingress::models {

// kMesh: a triangle mesh, for vehicles imported from URDF or MJCF (models/vehicle_import.h); the
// parametric vehicles are primitives only.
enum class Shape { kBox, kCylinder, kCapsule, kSphere, kMesh };

struct Primitive {
  Shape shape = Shape::kBox;
  // Pose of the shape's centre in the vehicle frame; cylinders and capsules lie along local z.
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  // Box: half sizes along local x, y, z. Cylinder and capsule: (radius, radius, half length of the
  // axis, caps excluded). Sphere: (radius, radius, radius). Mesh: unused.
  Eigen::Vector3d half_size = Eigen::Vector3d::Zero();
  // Mesh: the triangles in the shape's local frame (shared: a mesh is often placed many times).
  std::shared_ptr<const TriangleMesh> mesh;
};

struct Part {
  PartLabel label = PartLabel::kNone;
  std::string name;  // unique in the vehicle: "wheel_front_left", "pedal_1", "floor", ...
  std::vector<Primitive> primitives;
};

struct VehicleModel {
  VehicleSpec spec;
  std::vector<Part> parts;
};

// Builds the parts of a spec that passes CheckGeometry (a contract: checked by assertion).
VehicleModel BuildVehicle(const VehicleSpec& spec);

// The spoke directions in the wheel plane, radians from the wheel's forward axis (12 o'clock for
// the driver) toward +y: 2 spokes at 3 and 9 o'clock, 3 adds 6 o'clock, 4 are diagonal.
std::vector<double> SpokeAngles(int spokes);

// Where a mesh primitive goes when the vehicle is written as URDF or MJCF: the file
// "meshes/<part>_<index>.stl" beside the URDF or MJCF file (index among the part's primitives).
std::string MeshFileName(const Part& part, int index);
inline constexpr const char* kMeshDirectory = "meshes";
// Writes every mesh primitive of `model` as binary STL under `directory`/meshes.
Status WriteMeshFiles(const VehicleModel& model, const std::string& directory);

// The axis-aligned bounding box of a primitive, for overlap checks and figures.
Eigen::AlignedBox3d BoundingBox(const Primitive& primitive);
// The same for a part and for a whole vehicle (the union of their primitives' boxes).
Eigen::AlignedBox3d BoundingBox(const Part& part);
Eigen::AlignedBox3d BoundingBox(const VehicleModel& model);

}  // namespace ingress::models

#endif  // INGRESS_MODELS_VEHICLE_GEOMETRY_H_
