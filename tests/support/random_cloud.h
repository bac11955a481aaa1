// Random clouds with a fixed seed, for tests that compare against a brute-force oracle.
#ifndef INGRESS_TESTS_SUPPORT_RANDOM_CLOUD_H_
#define INGRESS_TESTS_SUPPORT_RANDOM_CLOUD_H_

#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include <cstdint>
#include <random>

namespace ingress::testing {

struct Box3 {
  float min_x, min_y, min_z, max_x, max_y, max_z;
};

inline pcl::PointCloud<pcl::PointXYZ> RandomCloud(std::size_t count, const Box3& box,
                                                  std::uint32_t seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> x(box.min_x, box.max_x), y(box.min_y, box.max_y),
      z(box.min_z, box.max_z);
  pcl::PointCloud<pcl::PointXYZ> cloud;
  cloud.reserve(count);
  for (std::size_t i = 0; i < count; ++i) cloud.push_back({x(rng), y(rng), z(rng)});
  return cloud;
}

}  // namespace ingress::testing

#endif  // INGRESS_TESTS_SUPPORT_RANDOM_CLOUD_H_
