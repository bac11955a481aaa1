#include "sensors_sim/hokuyo.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <random>

#include "sensors_sim/reflectivity.h"

namespace ingress::sensors_sim {
namespace {

struct Beam {
  double range = -1;  // -1: no return
  models::PartLabel label = models::PartLabel::kNone;
  Eigen::Vector3d normal = Eigen::Vector3d::UnitZ();  // of the surface hit, world frame
};

}  // namespace

double SweepDuration(const HokuyoConfig& config) {
  const double amplitude = (config.tilt_max - config.tilt_min) / 2;
  return std::numbers::pi * amplitude / config.tilt_max_speed;
}

double TiltAt(const HokuyoConfig& config, double t) {
  const double amplitude = (config.tilt_max - config.tilt_min) / 2;
  const double omega = config.tilt_max_speed / amplitude;  // peak speed = amplitude x omega
  return (config.tilt_min + config.tilt_max) / 2 - amplitude * std::cos(omega * t);
}

double BeamAngle(const HokuyoConfig& config, int step) {
  return (step - (config.steps - 1) / 2) * config.step_angle;
}

HokuyoSweep HokuyoSimulator::Sweep(const sim::SimWorld& world,
                                   const Eigen::Isometry3d& world_from_head, std::uint64_t seed,
                                   const Eigen::Isometry3d& head_from_laser,
                                   const std::function<void(double)>& progress) const {
  const HokuyoConfig& c = config_;
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> noise(0.0, c.range_sigma);
  std::uniform_real_distribution<double> mix(0.0, 1.0);

  std::vector<int> kept_steps;
  for (int step = 0; step < c.steps; ++step) {
    if (std::abs(BeamAngle(c, step)) <= c.keep_field_of_view / 2 + 1e-12)
      kept_steps.push_back(step);
  }
  const int scans = static_cast<int>(std::floor(SweepDuration(c) / c.scan_period)) + 1;
  const double step_time = c.scan_active_time / (c.steps - 1);

  HokuyoSweep sweep;
  auto set_viewpoint = [&](pcl::PointCloud<pcl::PointXYZI>& cloud) {
    cloud.sensor_origin_ << world_from_head.translation().cast<float>(), 0.0f;
    cloud.sensor_orientation_ = Eigen::Quaternionf(world_from_head.rotation().cast<float>());
  };
  std::vector<Beam> beams(kept_steps.size());
  std::vector<Eigen::Isometry3d> head_from_tilted(kept_steps.size());
  for (int scan = 0; scan < scans; ++scan) {
    // Cast every beam of the scan first, so each can see its neighbours' ranges (mixed pixels).
    for (std::size_t b = 0; b < kept_steps.size(); ++b) {
      const double t = scan * c.scan_period + kept_steps[b] * step_time;
      // Positive tilt looks up: a rotation about +y by -tilt.
      head_from_tilted[b] =
          head_from_laser * Eigen::AngleAxisd(-TiltAt(c, t), Eigen::Vector3d::UnitY());
      const Eigen::Isometry3d laser = world_from_head * head_from_tilted[b];
      const double a = BeamAngle(c, kept_steps[b]);
      const sim::RayHit hit = world.CastRay(
          laser.translation(), laser.rotation() * Eigen::Vector3d(std::cos(a), std::sin(a), 0));
      ++sweep.beams_cast;
      if (hit.distance >= c.min_range && hit.distance <= c.max_range) {
        beams[b] = {hit.distance, hit.label, hit.normal};
      } else {
        beams[b] = {};
      }
    }
    for (std::size_t b = 0; b < kept_steps.size(); ++b) {
      const Beam& beam = beams[b];
      if (beam.range < 0) continue;
      const double a = BeamAngle(c, kept_steps[b]);
      const Eigen::Vector3d direction(std::cos(a), std::sin(a), 0);
      double range = beam.range;
      models::PartLabel label = beam.label;
      if (c.mixed_pixels) {
        const bool edge = (b > 0 && beams[b - 1].range >= 0 &&
                           std::abs(beams[b - 1].range - range) > c.mixed_pixel_jump) ||
                          (b + 1 < beams.size() && beams[b + 1].range >= 0 &&
                           std::abs(beams[b + 1].range - range) > c.mixed_pixel_jump);
        if (edge) {
          // The beam's two halves, cast at +-width/4 off its centre line.
          const Eigen::Isometry3d laser = world_from_head * head_from_tilted[b];
          double halves[2] = {range, range};
          for (int side = 0; side < 2; ++side) {
            const double offset = (side == 0 ? -0.25 : 0.25) * c.beam_width;
            const sim::RayHit h = world.CastRay(
                laser.translation(),
                laser.rotation() * Eigen::Vector3d(std::cos(a + offset), std::sin(a + offset), 0));
            ++sweep.beams_cast;
            if (h.distance >= c.min_range && h.distance <= c.max_range) halves[side] = h.distance;
          }
          const double w = mix(rng);
          range = w * halves[0] + (1 - w) * halves[1];
        }
      }
      if (c.range_noise) range += std::clamp(noise(rng), -c.range_bound, c.range_bound);
      const Eigen::Vector3d in_head = head_from_tilted[b] * (range * direction);
      const Eigen::Vector3d ideal_in_head = head_from_tilted[b] * (beam.range * direction);
      if (ideal_in_head.norm() > c.keep_range || in_head.norm() > c.keep_range) continue;

      const Eigen::Vector3d ray_world =
          (world_from_head.rotation() * head_from_tilted[b].rotation() * direction);
      const double cos_incidence = std::abs(beam.normal.dot(ray_world));
      const float intensity =
          static_cast<float>(c.intensity_scale * DiffuseReflectivity(beam.label) * cos_incidence);
      pcl::PointXYZI point;
      point.getVector3fMap() = in_head.cast<float>();
      point.intensity = intensity;
      sweep.cloud.push_back(point);
      point.getVector3fMap() = ideal_in_head.cast<float>();
      sweep.ideal_cloud.push_back(point);
      sweep.labels.push_back(label);
    }
    if (progress) progress(double(scan + 1) / scans);
  }
  set_viewpoint(sweep.cloud);
  set_viewpoint(sweep.ideal_cloud);
  return sweep;
}

}  // namespace ingress::sensors_sim
