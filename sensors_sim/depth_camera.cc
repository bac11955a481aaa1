#include "sensors_sim/depth_camera.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>
#include <vector>

namespace ingress::sensors_sim {
namespace {

// The camera whose frames are `simulator`'s Capture's clouds.
template <typename Simulator>
DepthCamera CameraOf(const Simulator& simulator, sim::SimWorld& world, sim::DepthRenderer& renderer,
                     bool stereo) {
  DepthCamera camera;
  camera.pinhole = renderer.camera();
  camera.stereo = stereo;
  camera.frame = [&simulator, &world, &renderer](
                     const Eigen::Isometry3d& world_from_sensor,
                     std::uint64_t seed) -> Result<pcl::PointCloud<pcl::PointXYZ>> {
    auto frame = simulator.Capture(world, renderer, world_from_sensor, seed);
    if (!frame.ok()) return frame.error();
    return std::move(frame.value().cloud);
  };
  return camera;
}

}  // namespace

// Written here: a mask over an organized depth image, which no library call does in this form.
void DropUnreliablePixels(pcl::PointCloud<pcl::PointXYZ>& frame, double max_depth, int erosion,
                          double jump_share) {
  if (max_depth <= 0 && erosion <= 0) return;  // the Xtion's frames: nothing to drop
  const float kNaN = std::numeric_limits<float>::quiet_NaN();
  const int w = static_cast<int>(frame.width), h = static_cast<int>(frame.height);
  std::vector<char> drop(frame.size(), 0);
  if (erosion > 0) {
    // A pixel beside a jump: the nearer depth and the farther differ by more than the share.
    auto jump = [&](int a, int b) {
      const float za = frame[a].x, zb = frame[b].x;
      if (!std::isfinite(za) || !std::isfinite(zb)) return false;
      return std::abs(za - zb) > jump_share * std::min(za, zb);
    };
    std::vector<char> edge(frame.size(), 0);
    for (int v = 0; v < h; ++v) {
      for (int u = 0; u < w; ++u) {
        const int i = v * w + u;
        if (u + 1 < w && jump(i, i + 1)) edge[i] = edge[i + 1] = 1;
        if (v + 1 < h && jump(i, i + w)) edge[i] = edge[i + w] = 1;
      }
    }
    const int r = erosion - 1;  // the jump's own pixels, then r more around
    for (int v = 0; v < h; ++v) {
      for (int u = 0; u < w; ++u) {
        if (!edge[v * w + u]) continue;
        for (int dv = std::max(-v, -r); dv <= std::min(h - 1 - v, r); ++dv) {
          for (int du = std::max(-u, -r); du <= std::min(w - 1 - u, r); ++du) {
            drop[(v + dv) * w + u + du] = 1;
          }
        }
      }
    }
  }
  for (std::size_t i = 0; i < frame.size(); ++i) {
    if (drop[i] || (max_depth > 0 && frame[i].x > max_depth)) {
      frame[i].x = frame[i].y = frame[i].z = kNaN;
    }
  }
}

DepthCamera XtionDepthCamera(const XtionSimulator& xtion, sim::SimWorld& world,
                             sim::DepthRenderer& renderer) {
  return CameraOf(xtion, world, renderer, false);
}

DepthCamera RealSenseDepthCamera(const RealSenseSimulator& realsense, sim::SimWorld& world,
                                 sim::DepthRenderer& renderer) {
  return CameraOf(realsense, world, renderer, true);
}

}  // namespace ingress::sensors_sim
