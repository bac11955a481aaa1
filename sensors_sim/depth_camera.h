// A depth camera as code that only needs its frames sees it (the walkaround): the pinhole its
// organized frames have and a way to take a frame at a pose. The Xtion and the RealSenses are
// such cameras; the walkaround fuses whichever the scene's head carries.
#ifndef INGRESS_SENSORS_SIM_DEPTH_CAMERA_H_
#define INGRESS_SENSORS_SIM_DEPTH_CAMERA_H_

#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include <Eigen/Geometry>
#include <cstdint>
#include <functional>

#include "core/result.h"
#include "sensors_sim/realsense.h"
#include "sensors_sim/xtion.h"
#include "sim/depth_renderer.h"
#include "sim/sim_world.h"

namespace ingress::sensors_sim {

struct DepthCamera {
  // The frames' pinhole (width x height pixels, the optical depth of a pixel is its point's x).
  sim::PinholeCamera pinhole;
  // The organized frame (sensor body frame, REP-103, NaN where there is no data) taken from
  // `world_from_sensor`; the same pose and seed give the same frame.
  std::function<Result<pcl::PointCloud<pcl::PointXYZ>>(const Eigen::Isometry3d& world_from_sensor,
                                                       std::uint64_t seed)>
      frame;
  // Depth from stereo (a RealSense): noise growing as Z^2, fattened edges; the Xtion's structured
  // light is not.
  bool stereo = false;
};

// The cameras over a world and the renderer of their camera; each refers to its arguments, which
// must outlive it.
DepthCamera XtionDepthCamera(const XtionSimulator& xtion, sim::SimWorld& world,
                             sim::DepthRenderer& renderer);
DepthCamera RealSenseDepthCamera(const RealSenseSimulator& realsense, sim::SimWorld& world,
                                 sim::DepthRenderer& renderer);

// Sets to NaN the pixels of an organized frame (optical depth in x) that are past `max_depth`
// (0: none) or within `erosion` pixels (0: none; 1: the two pixels of the jump itself) of a jump
// between 4-neighbours of more than `jump_share` of the nearer depth.
void DropUnreliablePixels(pcl::PointCloud<pcl::PointXYZ>& frame, double max_depth, int erosion,
                          double jump_share);

}  // namespace ingress::sensors_sim

#endif  // INGRESS_SENSORS_SIM_DEPTH_CAMERA_H_
