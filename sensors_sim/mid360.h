// The Livox Mid-360: a lidar with four lasers scanning 360 deg around and -7 to +52 deg up in a
// non-repetitive pattern, 200,000 points a second in 10 Hz frames, whose coverage of the field
// grows with the integration time. Figures from ../shared/specs/modern_sensors.md (section 2);
// where the sheet has none, the value is ours, a setting, and says so.
//
// The pattern (ours, built from what the sheet says; Livox publishes no formula for it): point k
// is fired at t_k = k / rate by laser k mod 4; the four lasers form a fan 2.8 deg apart in
// elevation (the table's rows 1-4) that turns about the vertical axis once every 5.51 ms (about
// 1,100 rows a turn), and whose centre drifts up and down the field as the sum of two sinusoids
// of incommensurate periods (0.37 s and 0.113 s), starting at the top (43-52 deg at t = 0, as in
// the table; 20-28 deg at 1 s against the table's 20-29). The turn is not a whole number of
// points, so the azimuths of one turn fall between those of the last; with the drift the pattern
// does not repeat within a second, and 1 deg cells of the field are 51 % covered after 0.1 s,
// 97 % after 0.5 s and 99 % after 1 s.
//
// Each point is cast at its own time from the head's pose then (sim::SimWorld::CastRay), so a
// moving head gives the motion distortion a walking robot sees; points are reported in the
// sensor frame of their own time, as the Livox driver does, with their time in the frame.
#ifndef INGRESS_SENSORS_SIM_MID360_H_
#define INGRESS_SENSORS_SIM_MID360_H_

#include <pcl/point_cloud.h>
#include <pcl/point_types.h>
#include <pcl/register_point_struct.h>

#include <Eigen/Geometry>
#include <cstdint>
#include <string>
#include <vector>

#include "core/result.h"
#include "models/part_label.h"
#include "sim/sim_world.h"

namespace ingress::sensors_sim {

// One return as the Livox ROS driver's PointXYZRTLT holds it (DRV2): position (m, sensor frame),
// reflectivity 0-255 (0-150 diffuse 0-100 %), tag (0: high confidence), laser line, and its time
// in seconds from the start of the capture (the driver's is absolute; ours is the frame's).
// Plain fields, not PCL_ADD_POINT4D's anonymous union (a GNU extension the pedantic build refuses);
// PCL reads and writes it by the registered fields below.
struct LivoxPoint {
  float x = 0, y = 0, z = 0;
  float intensity = 0;
  std::uint8_t tag = 0;
  std::uint8_t line = 0;
  double timestamp = 0;
  Eigen::Vector3f position() const { return {x, y, z}; }
  void set_position(const Eigen::Vector3f& p) { x = p.x(), y = p.y(), z = p.z(); }
};

struct Mid360Config {
  double point_rate = 200000;                   // points/s, first return (TX, WR)
  double integration_time = 0.1;                // s: one 10 Hz frame; up to 1 s accumulated
  double start_time = 0;                        // s into the pattern where the capture begins
  int lasers = 4;                               // (kLineNumberMid360, DRV2)
  double min_elevation = -0.12217304763960307;  // rad (-7 deg, WR)
  double max_elevation = 0.90757121103705141;   // rad (+52 deg)
  double laser_spacing = 0.048869219055841226;  // rad (2.8 deg: the table's rows 1-4)
  double turn_period = 0.00551;                 // s a turn takes (about 1,100 rows, the table)
  double drift_period_a = 0.37;                 // s (ours: the fan's slow drift)
  double drift_period_b = 0.113;                // s (ours: its faster one)
  // Range: a 0.1 m blind zone; 40 m at 10 % reflectivity, 70 m at 80 % (WR, 100 klx), linear in
  // reflectivity between (ours: the sheet gives no law).
  double blind_zone = 0.1;
  double max_range_dark = 40, max_range_bright = 70;
  // Range noise, 1 sigma (WR): at most 3 cm at 0.2 m and 2 cm at 10 m, linear between, growing in
  // proportion to range beyond 10 m (ours).
  bool range_noise = true;
  double near_sigma = 0.03, near_range = 0.2;
  double far_sigma = 0.02, far_range = 10;
  // Angular noise, 1 sigma on each axis (WR: < 0.15 deg).
  bool angular_noise = true;
  double angular_sigma = 0.0026179938779914941;  // rad (0.15 deg)
  // Reflectivity 0-150 for diffuse surfaces: 150 x reflectivity x |cos incidence| (ours).
  double reflectivity_scale = 150;
  // The head's motion during a scan in a runner's scene (the simulator itself takes a
  // MovingPose): forward along the head's +x, and yaw. Standing still by default.
  double walk_speed = 0;  // m/s
  double turn_rate = 0;   // rad/s
};

// The pattern: the time, laser, azimuth (rad, about +z from +x) and elevation (rad) of point k.
struct Mid360Ray {
  double time = 0;
  int laser = 0;
  double azimuth = 0, elevation = 0;
};
Mid360Ray Mid360PatternRay(const Mid360Config& config, std::int64_t k);
// The range noise sigma at range r.
double Mid360RangeSigma(const Mid360Config& config, double r);
// The farthest range for a surface of diffuse reflectivity 0-1.
double Mid360MaxRange(const Mid360Config& config, double reflectivity);

// The head's pose at time t of a capture: constant linear and angular velocity (m/s, rad/s, in
// the sensor frame at t = 0) from `start`. Write MovingPose{start} to stand still: an Eigen
// vector initialized with {} holds garbage, not zeros.
struct MovingPose {
  Eigen::Isometry3d start = Eigen::Isometry3d::Identity();
  Eigen::Vector3d linear = Eigen::Vector3d::Zero();
  Eigen::Vector3d angular = Eigen::Vector3d::Zero();
  Eigen::Isometry3d At(double t) const;
};

struct Mid360Scan {
  // Sensor frame of each point's time (REP-103, x forward, z up), VIEWPOINT the pose at t = 0.
  pcl::PointCloud<LivoxPoint> cloud;
  pcl::PointCloud<LivoxPoint> ideal_cloud;  // the same rays, true ranges and directions
  std::vector<models::PartLabel> labels;    // per point
  std::size_t rays_cast = 0;                // returns and misses
};

class Mid360Simulator {
 public:
  explicit Mid360Simulator(Mid360Config config) : config_(config) {}

  // integration_time worth of points from `world_from_sensor` (the lidar's own frame, as
  // mounted: an inverted G1 lidar is a rotated frame). The same world, motion, configuration and
  // seed give the same scan.
  Mid360Scan Scan(const sim::SimWorld& world, const MovingPose& world_from_sensor,
                  std::uint64_t seed) const;

  const Mid360Config& config() const { return config_; }

 private:
  Mid360Config config_;
};

// Writes a scan as a binary PCD with its fields x y z intensity tag line timestamp, atomically;
// ingress perceive reads its x y z.
Status WriteLivoxPcd(const std::string& path, const pcl::PointCloud<LivoxPoint>& cloud);

}  // namespace ingress::sensors_sim

POINT_CLOUD_REGISTER_POINT_STRUCT(ingress::sensors_sim::LivoxPoint,
                                  (float, x, x)(float, y, y)(float, z, z)(float, intensity,
                                                                          intensity)(
                                      std::uint8_t, tag, tag)(std::uint8_t, line,
                                                              line)(double, timestamp, timestamp))

#endif  // INGRESS_SENSORS_SIM_MID360_H_
