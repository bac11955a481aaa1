// The perception configuration the perception fuzz targets run with: the same code on every path
// as the defaults, at sizes that let the fuzzer try hundreds of inputs a second (crashes, hangs and
// undefined behaviour are sought here, not accuracy). Coarser cells make every grid 16 times
// smaller; fewer particles, iterations, angle bins, angle steps and RANSAC rounds shorten the
// searches; the 5 m range and the 100,000-cell bound keep a scattered input's grids small (a larger
// one is the same refusal a larger grid gives with the defaults). `tools/run fuzz` also bounds the
// inputs it makes to 1,024 points (-max_len); the corpus test replays seeds and regressions whole.
#ifndef INGRESS_TESTS_ROBUSTNESS_FUZZ_FUZZ_CONFIG_H_
#define INGRESS_TESTS_ROBUSTNESS_FUZZ_FUZZ_CONFIG_H_

#include "perception/config.h"

namespace ingress::fuzz {

inline const perception::Config& FuzzConfig() {
  static const perception::Config config = [] {
    perception::Config light;
    for (const char* assignment : {
             "ground.max_point_range=5",
             "ground.ransac_max_iterations=50",
             "heightmap.resolution=0.04",
             "heightmap.max_cells=100000",
             "vehicle.cell_size=0.12",
             "vehicle.particles=20",
             "vehicle.iterations=5",
             "vehicle.angle_bins=12",
             "vehicle.refine_max_passes=4",
             "floor.cell_size=0.04",
             "floor.particles=10",
             "floor.iterations=2",
             "floor.refine_max_passes=4",
             "floor.ransac_max_iterations=50",
             "wheel.cell_size=0.04",
             "wheel.particles=10",
             "wheel.iterations=5",
             "wheel.refine_max_passes=4",
             "registration.coarse_downsample=8",
             "registration.coarse_angle_step_deg=3",
             "registration.fine_angle_step_deg=1.5",
             "registration.fine_downsample=4",
             "registration.icp_voxel=0.12",
             "registration.icp_iterations=3",
             "registration.tilt_icp_iterations=2",
             "parts.visibility_bin_deg=2",
         }) {
      if (!perception::ApplyConfigAssignment(assignment, light).ok()) __builtin_trap();
    }
    if (!perception::ValidateConfig(light).ok()) __builtin_trap();
    return light;
  }();
  return config;
}

}  // namespace ingress::fuzz

#endif  // INGRESS_TESTS_ROBUSTNESS_FUZZ_FUZZ_CONFIG_H_
