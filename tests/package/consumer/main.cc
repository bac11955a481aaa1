// Uses the installed library: configuration, a cloud and its heightmap, and the front door
// (perception/pipeline.h) on a synthetic scene, a 2.4 x 1.2 x 1 m block on flat ground.
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include <iostream>

#include "perception/config.h"
#include "perception/heightmap.h"
#include "perception/pipeline.h"

int main() {
  ingress::perception::Config config;
  pcl::PointCloud<pcl::PointXYZ> cloud;
  cloud.push_back({0.0f, 0.0f, 0.3f});
  cloud.push_back({0.5f, 0.2f, 0.7f});
  auto built = ingress::perception::BuildHeightmap(cloud, config.heightmap);
  if (!built.ok() || built.value().points_used != 2) return 1;
  std::cout << "floor.z_max: " << config.floor.z_max << "\n";

  pcl::PointCloud<pcl::PointXYZ> scene;
  for (float x = -3; x < 3; x += 0.02f) {
    for (float y = -3; y < 3; y += 0.02f) {
      const bool block = x > -1.2f && x < 1.2f && y > -0.6f && y < 0.6f;
      scene.push_back({x, y, block ? 1.0f : 0.0f});
    }
  }
  auto model = ingress::perception::PerceiveModel(scene, config);
  if (!model.ok()) {
    std::cerr << model.error().Message() << "\n";
    return 1;
  }
  std::cout << "vehicle: " << model.value().extent.length << " x " << model.value().extent.width
            << " m\n";
  return 0;
}
