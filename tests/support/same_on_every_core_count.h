// A frame made once on each of several numbers of cores (core/parallel.h, SetDefaultWorkerCount)
// must come out the same: for the depth cameras' tests (sensors_sim/noise_slices.h).
#ifndef INGRESS_TESTS_SUPPORT_SAME_ON_EVERY_CORE_COUNT_H_
#define INGRESS_TESTS_SUPPORT_SAME_ON_EVERY_CORE_COUNT_H_

#include <gtest/gtest.h>
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include <cmath>
#include <cstddef>
#include <vector>

#include "core/parallel.h"

namespace ingress::testing {

// Runs `make` (returning an organized cloud) once on each core count, the default restored after,
// and expects every cloud to equal the first point for point (NaN where it is NaN). Returns how
// many points of the first hold a depth.
template <typename Make>
int MeasuredAndSameOnEveryCoreCount(const std::vector<int>& core_counts, Make make) {
  std::vector<pcl::PointCloud<pcl::PointXYZ>> clouds;
  for (const int cores : core_counts) {
    SetDefaultWorkerCount(cores);
    clouds.push_back(make());
  }
  SetDefaultWorkerCount(0);
  int measured = 0;
  for (const auto& p : clouds.front()) measured += !std::isnan(p.x);
  for (std::size_t f = 1; f < clouds.size(); ++f) {
    EXPECT_EQ(clouds[f].size(), clouds.front().size());
    for (std::size_t i = 0; i < clouds.front().size() && i < clouds[f].size(); ++i) {
      const float a = clouds.front()[i].x, b = clouds[f][i].x;
      if (!((std::isnan(a) && std::isnan(b)) || a == b)) {
        ADD_FAILURE() << core_counts[f] << " cores against " << core_counts.front() << ": point "
                      << i << " at " << b << " m, not " << a << " m";
        break;
      }
    }
  }
  return measured;
}

}  // namespace ingress::testing

#endif  // INGRESS_TESTS_SUPPORT_SAME_ON_EVERY_CORE_COUNT_H_
