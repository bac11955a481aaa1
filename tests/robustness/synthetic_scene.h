// A whole scene with a known vehicle, made without the simulator: the synthetic cabin's top
// surfaces (tests/support/synthetic_cabin.h) standing on a ground grid, turned and moved to a
// pose. The robustness tests break it in the ways a robot's data breaks (cut, duplicated, scaled to
// millimetres, moved far away) and the work probe grows it.
#ifndef INGRESS_TESTS_ROBUSTNESS_SYNTHETIC_SCENE_H_
#define INGRESS_TESTS_ROBUSTNESS_SYNTHETIC_SCENE_H_

#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include <Eigen/Geometry>
#include <cmath>
#include <cstdint>

#include "tests/support/synthetic_cabin.h"

namespace ingress::testing {

struct SceneLayout {
  SyntheticCabin cabin;
  double ground_half_extent = 3.0;  // m, the ground grid around the vehicle
  double ground_step = 0.02;        // m
  double vehicle_x = 0.3, vehicle_y = -0.2, vehicle_yaw = 0.4;  // the vehicle's pose, rad
};

inline Eigen::Isometry3d WorldFromVehicle(const SceneLayout& layout) {
  return Eigen::Translation3d(layout.vehicle_x, layout.vehicle_y, 0) *
         Eigen::AngleAxisd(layout.vehicle_yaw, Eigen::Vector3d::UnitZ());
}

// The ground grid and the cabin, in the world frame (ground at z = 0, +z up). `keep_vehicle`,
// in the vehicle frame, masks the cabin's points (a vehicle cut at the edge of the view).
inline pcl::PointCloud<pcl::PointXYZ> SyntheticScene(
    const SceneLayout& layout, const std::function<bool(double, double)>& keep_vehicle = nullptr) {
  pcl::PointCloud<pcl::PointXYZ> cloud;
  const Eigen::Isometry3d world_from_vehicle = WorldFromVehicle(layout);
  const double e = layout.ground_half_extent;
  for (double x = -e; x <= e; x += layout.ground_step) {
    for (double y = -e; y <= e; y += layout.ground_step) cloud.push_back(Point(x, y, 0));
  }
  for (const pcl::PointXYZ& p : CabinCloud(layout.cabin, keep_vehicle)) {
    const Eigen::Vector3d world = world_from_vehicle * Eigen::Vector3d(p.x, p.y, p.z);
    cloud.push_back(Point(world.x(), world.y(), world.z()));
  }
  return cloud;
}

}  // namespace ingress::testing

#endif  // INGRESS_TESTS_ROBUSTNESS_SYNTHETIC_SCENE_H_
