// Fuzzes the perception pipeline on arbitrary clouds: the input's bytes are read as float
// (x, y, z) triples, NaN and Inf included, through perception::PerceiveModel (the scene stage, the
// parts on what it finds, the registration target), with the fuzzing configuration
// (fuzz_config.h).
#include <cstring>

#include "perception/pipeline.h"
#include "tests/robustness/fuzz/fuzz_config.h"
#include "tests/robustness/fuzz/fuzz_target.h"

INGRESS_FUZZ_TARGET(Perception) {
  constexpr std::size_t kPointBytes = 3 * sizeof(float);
  pcl::PointCloud<pcl::PointXYZ> cloud;
  cloud.reserve(size / kPointBytes);
  for (std::size_t offset = 0; offset + kPointBytes <= size; offset += kPointBytes) {
    float xyz[3];
    std::memcpy(xyz, data + offset, kPointBytes);
    cloud.push_back(pcl::PointXYZ(xyz[0], xyz[1], xyz[2]));
  }
  (void)perception::PerceiveModel(cloud, FuzzConfig());
}
