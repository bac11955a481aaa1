// How the depth cameras' per-pixel noise (xtion.cc, realsense.cc) splits a frame's rows over the
// cores. Each row seeds its own generator, but std::normal_distribution (libstdc++'s polar method
// draws two values at a time) keeps its spare draw from one row for the next row of the same
// slice, so the slices must not move with the number of cores: split by ParallelForRanges'
// default, a frame on one core differed from the same frame on two (xtion_test.cc). Always two
// slices (ForNoiseRowSlices), the split every frame so far was made with on the two-core machines
// here, so the frames and every row graded from them stay as they were.
#ifndef INGRESS_SENSORS_SIM_NOISE_SLICES_H_
#define INGRESS_SENSORS_SIM_NOISE_SLICES_H_

#include <functional>

#include "core/parallel.h"

namespace ingress::sensors_sim {

constexpr int kNoiseRowSlices = 2;

// fn(row_begin, row_end) over a frame's rows in those slices, on as many cores.
inline void ForNoiseRowSlices(int rows, const std::function<void(int, int)>& fn) {
  ParallelForRanges(rows, fn, kNoiseRowSlices);
}

}  // namespace ingress::sensors_sim

#endif  // INGRESS_SENSORS_SIM_NOISE_SLICES_H_
