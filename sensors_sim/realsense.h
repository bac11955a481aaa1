// The Intel RealSense D435i (and the D455, the same model with a 95 mm baseline): active stereo
// depth from the left imager, 848 x 480 (or 1280 x 720) over about 87 x 58 deg. Every figure is
// from ../shared/specs/modern_sensors.md (section 1); where the sheet has none, the value is ours,
// a setting, and says so. The stages run in this order on the ideal depth Z of the left imager:
//   invalid band and stereo occlusion (the right imager's view, from the ideal geometry)
//   -> projector shadow (a texture-less scene only) -> edge fattening and flying pixels
//   -> disparity d = f B / Z with noise of s px RMS and 1/32 px quantization -> Z' = f B / d'
//   -> min-Z and max range -> per-unit scale bias -> 1 mm units (0: no data).
// So the depth error grows as Z^2 s / (f B), Intel's own model of it.
#ifndef INGRESS_SENSORS_SIM_REALSENSE_H_
#define INGRESS_SENSORS_SIM_REALSENSE_H_

#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include <Eigen/Geometry>
#include <cstdint>
#include <vector>

#include "core/result.h"
#include "models/part_label.h"
#include "sim/depth_renderer.h"

namespace ingress::sensors_sim {

struct RealSenseConfig {
  // The depth mode: 848 x 480 is Intel's best (TUNE); 1280 x 720 the largest.
  int width = 848;
  int height = 480;
  // Focal length in pixels at this width: Intel's ~645 px at 1280, i.e. 427 at 848 (SUBPX); the
  // vertical field follows (58.7 deg at 480 rows; square pixels).
  double focal = 427;
  double baseline = 0.050;  // m, left to right imager (RSROS; the D455: 0.095)
  // Disparity noise: Gaussian, s px RMS (TUNE: about 0.08 typical on a textured target).
  bool disparity_noise = true;
  double subpixel_rms = 0.08;
  // Disparity comes in 1/32 px steps (3P, citing Intel).
  bool quantization = true;
  double subpixel_steps = 32;
  // Min-Z = f B / search: the matcher searches 126 px of disparity (3P): 170 mm at 848 x 480.
  bool range_limits = true;
  double disparity_search = 126;  // px
  double max_range = 10.0;        // m (Intel's Gazebo plugin: 0.2-10 m)
  // Left-edge invalid band: columns the right imager does not see (u - d < 0, DS* 4.5).
  bool invalid_band = true;
  // Stereo occlusion: a point hidden from the right imager (sensors_sim/offset_view.h) cannot be
  // matched.
  bool stereo_occlusion = true;
  // Projector shadow: the dot projector lights the scene from `projector_offset` along the optical
  // +x (ours: between the imagers). Where the scene has no texture of its own, the points it does
  // not light cannot be matched; with texture they still match (off by default).
  bool projector_shadow = false;
  double projector_offset = 0.025;  // m
  // Depth discontinuities: the matcher's window straddles the edge, so up to `edge_width` far-side
  // pixels next to a jump of more than `edge_jump` (relative depth) take the near depth (edge
  // fattening) or, a `flying_share` of them, a depth in between (flying pixels). The sheet has no
  // D435 figure: k = 2 px is its guess, the rest ours.
  bool edge_artifacts = true;
  int edge_width = 2;
  double edge_jump = 0.05;
  double flying_share = 0.5;
  // Per-unit scale error: Z (1 + bias_scale), within +-0.02 by the spec (< 2 % at 2 m).
  double bias_scale = 0;
};

// The D455: 95 mm baseline, 431.7 px at 848 (3P, one unit measured); min-Z f B / 126 = 0.33 m.
RealSenseConfig D455Config();

// The camera the simulator renders: 'name', its size, and the vertical field for `focal`.
sim::CameraSpec RealSenseCamera(const RealSenseConfig& config, const char* name = "realsense");
// Closed forms (TUNE, DS*): the depth RMS at Z from disparity noise s, Z^2 s / (f B); the width
// in pixels of the left invalid band at Z, f B / Z; the nearest depth, f B / search.
double RealSenseDepthRms(double z, const RealSenseConfig& config);
double RealSenseInvalidBand(double z, const RealSenseConfig& config);
double RealSenseMinDepth(const RealSenseConfig& config);

struct RealSenseFrame {
  // Organized width x height clouds in the sensor body frame (REP-103: x forward) at the left
  // imager, NaN where there is no data, with the imager's world pose in VIEWPOINT.
  pcl::PointCloud<pcl::PointXYZ> cloud;
  pcl::PointCloud<pcl::PointXYZ> ideal_cloud;  // before every effect
  // librealsense's z16 image: row-major, row 0 at the top, optical depth Z (not ray range) in mm,
  // 0 where there is no data; in the optical frame (x right, y down, z forward).
  std::vector<std::uint16_t> depth_mm;
  std::vector<models::PartLabel> labels;  // per pixel, of the surface measured; kNone if none
};

class RealSenseSimulator {
 public:
  explicit RealSenseSimulator(RealSenseConfig config) : config_(config) {}

  // Renders the world's camera that RealSenseCamera(config) describes (the renderer's) from the
  // left imager's pose `world_from_sensor` and applies the model. The same world, pose,
  // configuration and seed give the same frame.
  Result<RealSenseFrame> Capture(sim::SimWorld& world, sim::DepthRenderer& renderer,
                                 const Eigen::Isometry3d& world_from_sensor,
                                 std::uint64_t seed) const;

  // The model alone, on an ideal depth image of the left imager (for tests and other renderers).
  RealSenseFrame Apply(const sim::DepthImage& ideal, const Eigen::Isometry3d& world_from_sensor,
                       std::uint64_t seed) const;

  const RealSenseConfig& config() const { return config_; }

 private:
  RealSenseConfig config_;
};

}  // namespace ingress::sensors_sim

#endif  // INGRESS_SENSORS_SIM_REALSENSE_H_
