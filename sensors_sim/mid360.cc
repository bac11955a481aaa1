#include "sensors_sim/mid360.h"

#include <pcl/io/pcd_io.h>

#include <algorithm>
#include <cmath>
#include <exception>
#include <numbers>
#include <random>

#include "core/atomic_file.h"
#include "sensors_sim/reflectivity.h"

namespace ingress::sensors_sim {
namespace {

// The drift's two sinusoids share the fan's travel 0.6 : 0.4 (ours) and both start at their top.
constexpr double kDriftShareA = 0.6, kDriftShareB = 0.4;

Eigen::Vector3d Direction(double azimuth, double elevation) {
  return {std::cos(elevation) * std::cos(azimuth), std::cos(elevation) * std::sin(azimuth),
          std::sin(elevation)};
}

}  // namespace

Mid360Ray Mid360PatternRay(const Mid360Config& c, std::int64_t k) {
  Mid360Ray ray;
  ray.time = c.start_time + static_cast<double>(k) / c.point_rate;
  ray.laser = static_cast<int>(k % c.lasers);
  const double turns = ray.time / c.turn_period;
  ray.azimuth = -2 * std::numbers::pi * (turns - std::floor(turns));  // clockwise seen from above
  const double half_fan = (c.lasers - 1) / 2.0 * c.laser_spacing;
  const double middle = (c.min_elevation + c.max_elevation) / 2;
  const double travel = (c.max_elevation - c.min_elevation) / 2 - half_fan;
  const double drift = kDriftShareA * std::cos(2 * std::numbers::pi * ray.time / c.drift_period_a) +
                       kDriftShareB * std::cos(2 * std::numbers::pi * ray.time / c.drift_period_b);
  ray.elevation = middle + travel * drift + (half_fan - ray.laser * c.laser_spacing);
  return ray;
}

double Mid360RangeSigma(const Mid360Config& c, double r) {
  if (r >= c.far_range) return c.far_sigma * r / c.far_range;
  const double w = std::clamp((r - c.near_range) / (c.far_range - c.near_range), 0.0, 1.0);
  return c.near_sigma + w * (c.far_sigma - c.near_sigma);
}

double Mid360MaxRange(const Mid360Config& c, double reflectivity) {
  // Linear through (10 %, dark) and (80 %, bright), never below the blind zone.
  const double w = (reflectivity - 0.1) / 0.7;
  return std::max(c.blind_zone, c.max_range_dark + w * (c.max_range_bright - c.max_range_dark));
}

Eigen::Isometry3d MovingPose::At(double t) const {
  Eigen::Isometry3d moved = start;
  moved.translate(linear * t);
  const double angle = angular.norm() * t;
  if (angle > 0) moved.rotate(Eigen::AngleAxisd(angle, angular.normalized()));
  return moved;
}

Mid360Scan Mid360Simulator::Scan(const sim::SimWorld& world, const MovingPose& world_from_sensor,
                                 std::uint64_t seed) const {
  const Mid360Config& c = config_;
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> unit_normal(0.0, 1.0);
  const auto first = static_cast<std::int64_t>(std::llround(c.start_time * c.point_rate));
  const auto count = static_cast<std::int64_t>(std::llround(c.integration_time * c.point_rate));
  Mid360Config from_zero = c;
  from_zero.start_time = 0;  // the pattern runs on from `first`; times are the capture's
  Mid360Scan scan;
  for (std::int64_t k = first; k < first + count; ++k) {
    const Mid360Ray ray = Mid360PatternRay(from_zero, k);
    const double t = static_cast<double>(k - first) / c.point_rate;
    const Eigen::Isometry3d pose = world_from_sensor.At(t);
    const Eigen::Vector3d direction = Direction(ray.azimuth, ray.elevation);
    const Eigen::Vector3d world_direction = pose.rotation() * direction;
    const sim::RayHit hit = world.CastRay(pose.translation(), world_direction);
    ++scan.rays_cast;
    if (hit.distance < c.blind_zone) continue;  // a miss is -1
    const double reflectivity = DiffuseReflectivity(hit.label);
    if (hit.distance > Mid360MaxRange(c, reflectivity)) continue;
    double range = hit.distance;
    if (c.range_noise) range += Mid360RangeSigma(c, range) * unit_normal(rng);
    double azimuth = ray.azimuth, elevation = ray.elevation;
    if (c.angular_noise) {
      azimuth += c.angular_sigma * unit_normal(rng) / std::max(0.05, std::cos(elevation));
      elevation += c.angular_sigma * unit_normal(rng);
    }
    LivoxPoint point;
    point.set_position((std::max(0.0, range) * Direction(azimuth, elevation)).cast<float>());
    point.intensity = static_cast<float>(std::min(
        255.0, c.reflectivity_scale * reflectivity * std::abs(hit.normal.dot(world_direction))));
    point.tag = 0;
    point.line = static_cast<std::uint8_t>(ray.laser);
    point.timestamp = t;
    scan.cloud.push_back(point);
    point.set_position((hit.distance * direction).cast<float>());
    scan.ideal_cloud.push_back(point);
    scan.labels.push_back(hit.label);
  }
  const Eigen::Isometry3d& start = world_from_sensor.start;
  for (pcl::PointCloud<LivoxPoint>* cloud : {&scan.cloud, &scan.ideal_cloud}) {
    cloud->sensor_origin_ << start.translation().cast<float>(), 0.0f;
    cloud->sensor_orientation_ = Eigen::Quaternionf(start.rotation().cast<float>());
  }
  return scan;
}

Status WriteLivoxPcd(const std::string& path, const pcl::PointCloud<LivoxPoint>& cloud) {
  return WriteFileAtomically(path, [&](const std::string& temporary) -> Status {
    try {
      pcl::PCDWriter writer;
      if (cloud.empty()) {
        // PCL writes no cloud without points; the header alone is a valid PCD.
        std::ofstream out(temporary, std::ios::binary | std::ios::trunc);
        out << pcl::PCDWriter::generateHeader(cloud, 0) << "DATA binary\n";
        if (!out) return Error{path, "cannot write"};
        return OkStatus();
      }
      if (writer.writeBinary(temporary, cloud) < 0) {
        return Error{path, "cannot write: PCL failed to write the cloud"};
      }
    } catch (const std::exception& e) {
      return Error{path, std::string("cannot write: ") + e.what()};
    }
    return OkStatus();
  });
}

}  // namespace ingress::sensors_sim
