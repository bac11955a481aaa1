// Fuzzes the view path of the perception on arbitrary clouds: the input's first three floats are
// the head report (height, pitch, roll), the rest (x, y, z) triples in the sensor frame, NaN and
// Inf included. The view goes through perception::PerceiveView against the synthetic scene's
// vehicle model (perceived once), as a robot's would, with the fuzzing configuration
// (fuzz_config.h).
#include <cstring>
#include <optional>

#include "perception/pipeline.h"
#include "tests/robustness/fuzz/fuzz_config.h"
#include "tests/robustness/fuzz/fuzz_target.h"
#include "tests/robustness/synthetic_scene.h"

namespace {

const ingress::perception::ModelPerception& TheModel() {
  static const ingress::perception::ModelPerception model = [] {
    auto perceived = ingress::perception::PerceiveModel(
        ingress::testing::SyntheticScene(ingress::testing::SceneLayout{}),
        ingress::fuzz::FuzzConfig());
    if (!perceived.ok() || !perceived.value().target) __builtin_trap();
    return std::move(perceived).value();
  }();
  return model;
}

}  // namespace

INGRESS_FUZZ_TARGET(ViewRegistration) {
  constexpr std::size_t kFloatBytes = sizeof(float), kPointBytes = 3 * kFloatBytes;
  if (size < kPointBytes) return;
  float head[3];
  std::memcpy(head, data, kPointBytes);
  pcl::PointCloud<pcl::PointXYZ> cloud;
  for (std::size_t offset = kPointBytes; offset + kPointBytes <= size; offset += kPointBytes) {
    float xyz[3];
    std::memcpy(xyz, data + offset, kPointBytes);
    cloud.push_back(pcl::PointXYZ(xyz[0], xyz[1], xyz[2]));
  }
  (void)perception::PerceiveView(cloud, {head[0], head[1], head[2]}, TheModel(), FuzzConfig());
}
