#include "sensors_sim/depth_cloud.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/parallel.h"

namespace ingress::sensors_sim {

pcl::PointCloud<pcl::PointXYZ> DepthCloud(const sim::PinholeCamera& camera,
                                          const std::vector<float>& depth,
                                          const Eigen::Isometry3d& world_from_sensor) {
  constexpr float kNaN = std::numeric_limits<float>::quiet_NaN();
  pcl::PointCloud<pcl::PointXYZ> cloud(camera.width, camera.height,
                                       pcl::PointXYZ(kNaN, kNaN, kNaN));
  const Eigen::Matrix3d body_from_optical = sim::BodyFromOptical();
  // sim::BackProject with the focal length computed once: it costs a tangent, per pixel a third
  // of a RealSense frame's time.
  const double focal = camera.focal(), cx = camera.cx(), cy = camera.cy();
  ParallelForRanges(camera.height, [&](int row_begin, int row_end) {
    for (int r = row_begin; r < row_end; ++r) {
      for (int c = 0; c < camera.width; ++c) {
        const float z = depth[static_cast<std::size_t>(r) * camera.width + c];
        if (std::isnan(z)) continue;
        const Eigen::Vector3d optical((c + 0.5 - cx) / focal * z, (r + 0.5 - cy) / focal * z, z);
        const Eigen::Vector3f p = (body_from_optical * optical).cast<float>();
        cloud.at(c, r) = pcl::PointXYZ(p.x(), p.y(), p.z());
      }
    }
  });
  cloud.is_dense = std::none_of(depth.begin(), depth.end(), [](float z) { return std::isnan(z); });
  cloud.sensor_origin_ << world_from_sensor.translation().cast<float>(), 0.0f;
  cloud.sensor_orientation_ = Eigen::Quaternionf(world_from_sensor.rotation().cast<float>());
  return cloud;
}

}  // namespace ingress::sensors_sim
