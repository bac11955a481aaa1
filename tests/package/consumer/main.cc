// Uses the installed library: configuration, a cloud and its heightmap.
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include <iostream>

#include "perception/config.h"
#include "perception/heightmap.h"

int main() {
  ingress::perception::Config config;
  pcl::PointCloud<pcl::PointXYZ> cloud;
  cloud.push_back({0.0f, 0.0f, 0.3f});
  cloud.push_back({0.5f, 0.2f, 0.7f});
  auto built = ingress::perception::BuildHeightmap(cloud, config.heightmap);
  if (!built.ok() || built.value().points_used != 2) return 1;
  std::cout << "floor.z_max: " << config.floor.z_max << "\n";
  return 0;
}
