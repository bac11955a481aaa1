// Metric depth and per-pixel part labels from the world's camera, rendered offscreen by MuJoCo.
//
// Depth is the distance along the optical axis, recovered exactly from the 24-bit depth buffer by
// inverting the perspective projection: z = n f / (f - d (f - n)) for buffer value d in [0, 1] and
// near and far planes n and f. Labels come from a second pass in MuJoCo's segmentation mode, where
// each pixel's colour is the id of the scene object it shows.
#ifndef INGRESS_SIM_DEPTH_RENDERER_H_
#define INGRESS_SIM_DEPTH_RENDERER_H_

#include <Eigen/Geometry>
#include <memory>
#include <vector>

#include "core/result.h"
#include "models/part_label.h"
#include "sim/offscreen_context.h"
#include "sim/sim_world.h"

namespace ingress::sim {

// A pinhole camera: square pixels, principal point at the image centre (MuJoCo's camera).
struct PinholeCamera {
  int width = 640;
  int height = 480;
  double fovy = 0;       // rad
  double focal() const;  // pixels
  double cx() const { return width / 2.0; }
  double cy() const { return height / 2.0; }
};

struct DepthImage {
  PinholeCamera camera;
  // Row-major, row 0 at the top of the image (optical +y down). NaN where nothing was hit.
  std::vector<float> depth;
  std::vector<models::PartLabel> labels;
  float at(int column, int row) const { return depth[row * camera.width + column]; }
  models::PartLabel label(int column, int row) const { return labels[row * camera.width + column]; }
};

class DepthRenderer {
 public:
  // Renders the world's camera `camera` (an index into scene().cameras). The context must be
  // that camera's size and stay alive as long as the renderer.
  static Result<std::unique_ptr<DepthRenderer>> Create(const SimWorld& world,
                                                       OffscreenContext& context,
                                                       std::size_t camera = 0);
  ~DepthRenderer();
  DepthRenderer(const DepthRenderer&) = delete;
  DepthRenderer& operator=(const DepthRenderer&) = delete;

  // Renders from the sensor pose last set on the world (SimWorld::SetSensorPose).
  Result<DepthImage> Render();

  const PinholeCamera& camera() const { return camera_; }

 private:
  struct State;
  DepthRenderer(const SimWorld& world, OffscreenContext& context, std::unique_ptr<State> state,
                const CameraSpec& camera);

  const SimWorld& world_;
  OffscreenContext& context_;
  std::unique_ptr<State> state_;
  PinholeCamera camera_;
};

// The point of pixel (column, row) at optical depth z, in the optical frame (z forward, x right,
// y down), and the rotation from the optical frame to the sensor body frame (REP-103).
Eigen::Vector3d BackProject(const PinholeCamera& camera, double column, double row, double z);
Eigen::Matrix3d BodyFromOptical();

}  // namespace ingress::sim

#endif  // INGRESS_SIM_DEPTH_RENDERER_H_
