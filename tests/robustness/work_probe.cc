// The program the linear-work test runs under callgrind: the synthetic scene made COPIES times
// denser (each copy of a point within 2 mm of it), then the perception of a scene cloud once, in
// PerceiveOnce, the only function whose instructions callgrind collects: the scene stage and the
// parts, PerceiveModel's first three steps (its fourth, the registration target, estimates ICP's
// normals within 6 cm of every point, which grows with the square of the density). Prints what it
// found, so that a run that finds nothing cannot pass for a cheap one.
#include <cstdio>
#include <cstdlib>
#include <random>

#include "perception/config.h"
#include "perception/scene_vehicle.h"
#include "perception/vehicle_parts.h"
#include "tests/robustness/synthetic_scene.h"

namespace ingress::testing {

// Noinline so that callgrind's --toggle-collect finds it by name.
[[gnu::noinline]] int PerceiveOnce(const pcl::PointCloud<pcl::PointXYZ>& cloud) {
  const perception::Config config;
  auto scene = perception::FindSceneVehicle(cloud, config);
  if (!scene.ok()) {
    std::fprintf(stderr, "work_probe: %s\n", scene.error().Message().c_str());
    return 1;
  }
  const auto& r = scene.value().vehicle.rectangle;
  const perception::VehicleParts parts = perception::FindVehicleParts(
      perception::VehicleFramePoints(scene.value()), {r.length, r.width}, config);
  std::printf("points %zu length %.3f width %.3f floor %s %.3f\n", cloud.size(), r.length, r.width,
              perception::PartStatusName(parts.floor.status).data(), parts.floor.height);
  return 0;
}

}  // namespace ingress::testing

int main(int argc, char** argv) {
  const int copies = argc > 1 ? std::atoi(argv[1]) : 1;
  if (copies < 1) {
    std::fprintf(stderr, "usage: work_probe COPIES (>= 1)\n");
    return 2;
  }
  ingress::testing::SceneLayout layout;
  layout.ground_step = 0.04;  // a small scene: callgrind runs it about 50 times slower
  const auto base = ingress::testing::SyntheticScene(layout);
  std::mt19937 rng(11);
  std::uniform_real_distribution<float> jitter(-0.002f, 0.002f);
  pcl::PointCloud<pcl::PointXYZ> cloud;
  for (const auto& p : base) {
    cloud.push_back(p);
    for (int k = 1; k < copies; ++k) {
      cloud.push_back(pcl::PointXYZ(p.x + jitter(rng), p.y + jitter(rng), p.z + jitter(rng)));
    }
  }
  return ingress::testing::PerceiveOnce(cloud);
}
