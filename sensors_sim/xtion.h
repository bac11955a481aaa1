// The Asus Xtion Pro Live (PrimeSense structured light) as the paper used it: 640 x 480 depth,
// fovy 45 deg, 0.75 to 4 m, blind in sunlight. Every effect of ../shared/specs/sensors.md is a
// switch and a parameter with its source. The stages run in this order on the ideal depth:
//   range limits -> lateral noise -> axial noise -> disparity quantization -> grazing dropout
//   -> 9 x 9 window holes -> projector shadow -> per-unit bias -> sunlight.
// Quantization comes after the noise so the output lies on the 1/8-px disparity lattice, as a real
// unit's does (the noise is what the disparity matcher sees before it rounds).
#ifndef INGRESS_SENSORS_SIM_XTION_H_
#define INGRESS_SENSORS_SIM_XTION_H_

#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include <Eigen/Geometry>
#include <cstdint>
#include <vector>

#include "core/result.h"
#include "models/part_label.h"
#include "sim/depth_renderer.h"

namespace ingress::sensors_sim {

struct XtionConfig {
  // Range (paper, Section II: about 0.75 to 4 m).
  bool range_limits = true;
  double min_range = 0.75;
  double max_range = 4.0;
  // Disparity quantization (Konolige and Mihelich, ROS kinect_calibration): z = f b / d with the
  // disparity d refined to 1/8 px and baseline b about 0.075 m.
  bool quantization = true;
  double baseline = 0.075;
  double subpixel_steps = 8;
  // Axial and lateral noise (Nguyen, Izadi and Lovell 2012, "Modeling Kinect sensor noise").
  bool axial_noise = true;
  bool lateral_noise = true;
  // Dropout at grazing incidence (heuristic, specs/sensors.md: about 75 deg).
  bool grazing_dropout = true;
  double max_incidence = 1.3089969389957472;  // rad (75 deg)
  // Holes where the correlation window is not consistently valid (Handa et al., ICL-NUIM: 9 x 9).
  bool window_holes = true;
  int window_size = 9;
  double window_min_valid = 0.75;  // fraction of the window that must hold data (heuristic)
  // Projector shadow: the projector sits `baseline` to the camera's right (optical +x), so the
  // background just left of a foreground edge gets no pattern (specs/sensors.md).
  bool projector_shadow = true;
  // Per-unit bias (Boehm: units differ by a few cm): z' = z (1 + bias_scale) + bias_offset.
  double bias_scale = 0;
  double bias_offset = 0;
  // Full sunlight blinds the projector's pattern (paper, Section II).
  bool sunlight = false;
};

// Nguyen et al. 2012: axial sigma (m) at depth z (m) and incidence theta (rad), and lateral sigma
// (pixels).
double AxialNoiseSigma(double z, double theta);
double LateralNoiseSigmaPixels(double theta);
// The depth step of one disparity quantum at depth z: z^2 / (f b steps) (derived).
double QuantizationStep(double z, double focal, const XtionConfig& config);

struct XtionFrame {
  // Organized 640 x 480 clouds in the sensor body frame (REP-103), NaN where there is no data,
  // with the sensor's world pose in VIEWPOINT (sensor_origin_, sensor_orientation_).
  pcl::PointCloud<pcl::PointXYZ> cloud;
  pcl::PointCloud<pcl::PointXYZ> ideal_cloud;  // before every effect: what the camera saw
  std::vector<models::PartLabel> labels;       // per pixel, of the surface measured; kNone if none
};

class XtionSimulator {
 public:
  explicit XtionSimulator(XtionConfig config) : config_(config) {}

  // Renders the world from `world_from_sensor` and applies the sensor model. The same world, pose,
  // configuration and seed give the same frame.
  Result<XtionFrame> Capture(sim::SimWorld& world, sim::DepthRenderer& renderer,
                             const Eigen::Isometry3d& world_from_sensor, std::uint64_t seed) const;

  // The sensor model alone, on a rendered ideal depth image (for tests and other renderers).
  XtionFrame Apply(const sim::DepthImage& ideal, const Eigen::Isometry3d& world_from_sensor,
                   std::uint64_t seed) const;

  const XtionConfig& config() const { return config_; }

 private:
  XtionConfig config_;
};

}  // namespace ingress::sensors_sim

#endif  // INGRESS_SENSORS_SIM_XTION_H_
