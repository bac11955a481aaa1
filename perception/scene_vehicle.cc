#include "perception/scene_vehicle.h"

#include <pcl/common/transforms.h>

#include "core/stopwatch.h"

namespace ingress::perception {

Result<SceneVehicle> FindSceneVehicle(const pcl::PointCloud<pcl::PointXYZ>& cloud,
                                      const Config& config) {
  auto start = Clock::now();
  auto ground = RectifyScene(cloud, config.ground);
  if (!ground.ok()) return ground.error();
  const double ground_ms = MillisecondsSince(start);
  if (ground.value().above_ground.empty()) {
    return Error{"ground", "no point lies above the ground plane (ground.removal_height = " +
                               std::to_string(config.ground.removal_height) + " m)"};
  }
  start = Clock::now();
  auto built = BuildHeightmap(ground.value().above_ground, config.heightmap);
  if (!built.ok()) return built.error();
  const double heightmap_ms = MillisecondsSince(start);
  start = Clock::now();
  auto vehicle = FindVehicleRectangle(built.value().heightmap, config.vehicle, config.seed);
  if (!vehicle.ok()) return vehicle.error();
  const double vehicle_ms = MillisecondsSince(start);

  SceneVehicle out{std::move(ground).value(),
                   std::move(built.value().heightmap),
                   std::move(vehicle).value(),
                   Heightmap({0, 0}, config.heightmap.resolution, 0, 0),
                   {},
                   {ground_ms, heightmap_ms, vehicle_ms}};
  out.vehicle_heightmap = VehicleHeightmap(out.scene_heightmap, out.vehicle.rectangle);
  out.vehicle_points = TrimToRectangle(out.ground.above_ground, out.vehicle.rectangle);
  return out;
}

pcl::PointCloud<pcl::PointXYZ> VehicleFramePoints(const SceneVehicle& scene) {
  pcl::PointCloud<pcl::PointXYZ> points;
  pcl::transformPointCloud(scene.vehicle_points, points,
                           RectifiedFromVehicle(scene.vehicle.rectangle).inverse().cast<float>());
  return points;
}

}  // namespace ingress::perception
