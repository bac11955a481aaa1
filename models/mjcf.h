// The vehicle in a MuJoCo world (MJCF, for MuJoCo 2.2.2): a ground plane and the vehicle as one
// static body of primitive geoms. Each geom carries its part label twice: as its `user` value
// (<size nuser_geom="1"/>; the number of models/part_label.h) and in its name, PART/INDEX with
// PART the part's name (e.g. "steering_rim/7"). Mesh geoms name their STL file (MeshFileName),
// which WriteMeshFiles writes beside the MJCF. The simulator adds clutter and sensors.
#ifndef INGRESS_MODELS_MJCF_H_
#define INGRESS_MODELS_MJCF_H_

#include <initializer_list>
#include <string>

#include "models/vehicle_geometry.h"

namespace ingress::models {

struct WorldPlacement {
  double x = 0, y = 0, yaw = 0;  // the vehicle frame in the world, on the ground plane
  double ground_half_size = 30;  // m; the ground plane spans +- this

  // The rigid transform this placement describes: vehicle frame to world frame.
  Eigen::Isometry3d WorldFromVehicle() const {
    return Eigen::Translation3d(x, y, 0) * Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ());
  }
};

// The whole world file: a header, the ground plane and the vehicle.
std::string VehicleWorldToMjcf(const VehicleModel& model, const WorldPlacement& placement = {});

// Pieces for code that writes its own world around the vehicle (the simulator): the ground geom
// and the vehicle's <body> element, each indented for <worldbody>.
std::string GroundGeomMjcf(double half_size);
// The <asset> element naming the vehicle's mesh files (MeshFileName), or "" when it has none.
std::string VehicleMeshAssetsMjcf(const VehicleModel& model);
// Numbers as MJCF attribute text: space-separated, 9 significant digits.
std::string MjcfNumbers(std::initializer_list<double> values);
std::string VehicleBodyMjcf(const VehicleModel& model, const WorldPlacement& placement);

}  // namespace ingress::models

#endif  // INGRESS_MODELS_MJCF_H_
