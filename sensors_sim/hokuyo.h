// The Hokuyo UTM-30LX-EW on the paper's tilting servo (Section II): 1081 beams over 270 deg at
// 0.25 deg, one scan every 25 ms, the servo following a sinusoid over [-45, 45] deg at up to
// 10 deg/s; one cloud is one sweep from -45 to +45 deg, cut to the front 180 deg and 4 m.
// Every beam is cast with mj_ray at its own time and tilt. Constants from specs/sensors.md.
#ifndef INGRESS_SENSORS_SIM_HOKUYO_H_
#define INGRESS_SENSORS_SIM_HOKUYO_H_

#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include <Eigen/Geometry>
#include <cstdint>
#include <functional>
#include <vector>

#include "models/part_label.h"
#include "sim/sim_world.h"

namespace ingress::sensors_sim {

struct HokuyoConfig {
  // Scanner (datasheet; SCIP 2.0): steps 0..1080, step 540 straight ahead.
  int steps = 1081;
  double step_angle = 0.0043633231299858239;  // rad (0.25 deg)
  double scan_period = 0.025;                 // s (40 Hz)
  double scan_active_time = 0.0188;           // s the 1081 steps take within a scan
  double min_range = 0.1;                     // m
  double max_range = 30.0;                    // m
  // Range noise: sigma below 10 mm at < 10 m, accuracy +-30 mm (datasheet).
  bool range_noise = true;
  double range_sigma = 0.010;
  double range_bound = 0.030;
  // Mixed pixels (Tuley, Vandapel and Hebert 2005): a beam straddling a depth edge returns a
  // range in between. Beams whose neighbour differs by more than mixed_pixel_jump are split into
  // sub-beams across beam_width and return a random mix of their ranges.
  bool mixed_pixels = true;
  double beam_width = 0.0043633231299858239;  // rad: one step
  double mixed_pixel_jump = 0.1;              // m
  // The servo (paper, Section II): sinusoid between tilt_min and tilt_max (positive is up),
  // peak speed tilt_max_speed; one sweep is half a period.
  double tilt_min = -0.78539816339744828;       // rad (-45 deg)
  double tilt_max = 0.78539816339744828;        // rad (+45 deg)
  double tilt_max_speed = 0.17453292519943295;  // rad/s (10 deg/s)
  // What the paper keeps (Section II): the front 180 deg and points within 4 m of the head.
  double keep_field_of_view = 3.1415926535897931;  // rad
  double keep_range = 4.0;                         // m
  // Intensity: reflectivity x |cos(incidence)| scaled to the UTM's unitless counts.
  double intensity_scale = 4000.0;
};

// The servo's tilt at time t from the start of a sweep, and the sweep's duration.
double TiltAt(const HokuyoConfig& config, double t);
double SweepDuration(const HokuyoConfig& config);
// The beam angle of step i in the scan plane (0 ahead, positive to the left).
double BeamAngle(const HokuyoConfig& config, int step);

struct HokuyoSweep {
  // In the head frame (REP-103) with the head's world pose in VIEWPOINT.
  pcl::PointCloud<pcl::PointXYZI> cloud;
  pcl::PointCloud<pcl::PointXYZI> ideal_cloud;  // same beams, true ranges, no mixing
  std::vector<models::PartLabel> labels;        // per point
  std::size_t beams_cast = 0;
};

class HokuyoSimulator {
 public:
  explicit HokuyoSimulator(HokuyoConfig config) : config_(config) {}

  // One sweep from the head pose; `head_from_laser` is the laser's mount at tilt 0.
  // `progress`, when given, is called with the fraction done.
  HokuyoSweep Sweep(const sim::SimWorld& world, const Eigen::Isometry3d& world_from_head,
                    std::uint64_t seed,
                    const Eigen::Isometry3d& head_from_laser = Eigen::Isometry3d::Identity(),
                    const std::function<void(double)>& progress = nullptr) const;

  const HokuyoConfig& config() const { return config_; }

 private:
  HokuyoConfig config_;
};

}  // namespace ingress::sensors_sim

#endif  // INGRESS_SENSORS_SIM_HOKUYO_H_
