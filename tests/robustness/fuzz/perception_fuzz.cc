// Fuzzes the perception pipeline on arbitrary clouds: the input's bytes are read as float
// (x, y, z) triples, NaN and Inf included, through perception::PerceiveModel (the scene stage, the
// parts on what it finds, the registration target).
// The searches run with few particles, iterations and angle bins: the same code on every path,
// less time per input (crashes, not accuracy, are sought here).
#include <cstring>

#include "perception/config.h"
#include "perception/pipeline.h"
#include "tests/robustness/fuzz/fuzz_target.h"

INGRESS_FUZZ_TARGET(Perception) {
  pcl::PointCloud<pcl::PointXYZ> cloud;
  constexpr std::size_t kPointBytes = 3 * sizeof(float);
  for (std::size_t offset = 0; offset + kPointBytes <= size; offset += kPointBytes) {
    float xyz[3];
    std::memcpy(xyz, data + offset, kPointBytes);
    cloud.push_back(pcl::PointXYZ(xyz[0], xyz[1], xyz[2]));
  }
  static const perception::Config config = [] {
    perception::Config light;
    for (const char* assignment :
         {"vehicle.particles=20", "vehicle.iterations=5", "vehicle.angle_bins=18",
          "floor.particles=10", "floor.iterations=2", "wheel.particles=10", "wheel.iterations=5",
          "ground.ransac_max_iterations=50", "floor.ransac_max_iterations=50"}) {
      if (!perception::ApplyConfigAssignment(assignment, light).ok()) __builtin_trap();
    }
    if (!perception::ValidateConfig(light).ok()) __builtin_trap();
    return light;
  }();
  (void)perception::PerceiveModel(cloud, config);
}
