// The parametric vehicle: a VehicleSpec turned into labelled primitive shapes in the vehicle frame.
//
// Every shape is a box, cylinder, capsule or sphere so that MuJoCo's ray casting stays exact and
// fast (DESIGN.md, sim). Boxes of the body that would cut through a road wheel are split around a
// wheel well instead, as a real body is; the floor is left open to the sides (no doors, no roof,
// as in the paper).
#ifndef INGRESS_MODELS_VEHICLE_GEOMETRY_H_
#define INGRESS_MODELS_VEHICLE_GEOMETRY_H_

#include <Eigen/Geometry>
#include <string>
#include <vector>

#include "models/part_label.h"
#include "models/vehicle_spec.h"

namespace ingress::models {

enum class Shape { kBox, kCylinder, kCapsule, kSphere };

struct Primitive {
  Shape shape = Shape::kBox;
  // Pose of the shape's centre in the vehicle frame; cylinders and capsules lie along local z.
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  // Box: half sizes along local x, y, z. Cylinder and capsule: (radius, radius, half length of the
  // axis, caps excluded). Sphere: (radius, radius, radius).
  Eigen::Vector3d half_size = Eigen::Vector3d::Zero();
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

// The axis-aligned bounding box of a primitive, for overlap checks and figures.
Eigen::AlignedBox3d BoundingBox(const Primitive& primitive);
// The same for a part and for a whole vehicle (the union of their primitives' boxes).
Eigen::AlignedBox3d BoundingBox(const Part& part);
Eigen::AlignedBox3d BoundingBox(const VehicleModel& model);

}  // namespace ingress::models

#endif  // INGRESS_MODELS_VEHICLE_GEOMETRY_H_
