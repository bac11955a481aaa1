// A depth camera's image as the cloud the simulated cameras (the Xtion, the RealSense) give: an
// organized width x height PointXYZ cloud in the sensor body frame (REP-103), NaN where the depth
// is NaN, with the sensor's world pose in VIEWPOINT.
#ifndef INGRESS_SENSORS_SIM_DEPTH_CLOUD_H_
#define INGRESS_SENSORS_SIM_DEPTH_CLOUD_H_

#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include <Eigen/Geometry>
#include <vector>

#include "sim/depth_renderer.h"

namespace ingress::sensors_sim {

// `depth`: row-major optical depth per pixel of `camera` (sim::BackProject's pinhole).
pcl::PointCloud<pcl::PointXYZ> DepthCloud(const sim::PinholeCamera& camera,
                                          const std::vector<float>& depth,
                                          const Eigen::Isometry3d& world_from_sensor);

}  // namespace ingress::sensors_sim

#endif  // INGRESS_SENSORS_SIM_DEPTH_CLOUD_H_
