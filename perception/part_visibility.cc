#include "perception/part_visibility.h"

#include <pcl/common/point_tests.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

namespace ingress::perception {
namespace {

constexpr float kEmpty = std::numeric_limits<float>::infinity();

}  // namespace

ViewSensor SensorOfView(const RectifiedCloud& view, const ViewRegistration& registration,
                        const GroundConfig& ground) {
  ViewSensor out;
  const Eigen::Isometry3d& vehicle_from_rectified = registration.vehicle_from_rectified;
  out.origin = vehicle_from_rectified * view.rectified_from_input.translation();
  out.points.reserve(view.above_ground.size());
  const Eigen::Isometry3f transform = vehicle_from_rectified.cast<float>();
  for (const auto& p : view.above_ground) {
    pcl::PointXYZ q;
    q.getVector3fMap() = transform * p.getVector3fMap();
    out.points.push_back(q);
  }
  out.max_range = ground.view_max_range;
  return out;
}

DirectionMap::DirectionMap(const ViewSensor& sensor, double bin, double margin)
    : origin_(sensor.origin),
      max_range_(sensor.max_range),
      bin_(bin),
      margin_(margin),
      azimuth_bins_(std::max(1, static_cast<int>(std::ceil(2 * std::numbers::pi / bin)))),
      elevation_bins_(std::max(1, static_cast<int>(std::ceil(std::numbers::pi / bin)))),
      nearest_(static_cast<std::size_t>(azimuth_bins_) * elevation_bins_, kEmpty) {
  for (const auto& p : sensor.points) {
    if (!pcl::isFinite(p)) continue;
    const Eigen::Vector3d d = p.getVector3fMap().cast<double>() - origin_;
    const double range = d.norm();
    if (range <= 0) continue;
    const auto [a, e] = Bin(d, range);
    float& nearest = nearest_[Index(a, e)];
    nearest = std::min(nearest, static_cast<float>(range));
  }
}

std::pair<int, int> DirectionMap::Bin(const Eigen::Vector3d& d, double range) const {
  return {static_cast<int>(std::floor((std::atan2(d.y(), d.x()) + std::numbers::pi) / bin_)),
          static_cast<int>(std::floor((std::asin(d.z() / range) + std::numbers::pi / 2) / bin_))};
}

int DirectionMap::Index(int azimuth, int elevation) const {
  azimuth = (azimuth % azimuth_bins_ + azimuth_bins_) % azimuth_bins_;
  elevation = std::clamp(elevation, 0, elevation_bins_ - 1);
  return elevation * azimuth_bins_ + azimuth;
}

Visibility DirectionMap::At(const Eigen::Vector3d& place) const {
  const Eigen::Vector3d d = place - origin_;
  const double range = d.norm();
  if (range > max_range_) return Visibility::kOutOfView;
  if (range <= 0) return Visibility::kSeen;
  const auto [a, e] = Bin(d, range);
  if (nearest_[Index(a, e)] < range - margin_) return Visibility::kOccluded;
  bool any = false;
  for (int de = -1; de <= 1 && !any; ++de) {
    for (int da = -1; da <= 1 && !any; ++da) any = nearest_[Index(a + da, e + de)] != kEmpty;
  }
  if (any) return Visibility::kSeen;
  // Nothing in that direction: the ray went on to the ground (removed from the view's points)
  // within range, or the sensor did not look there.
  if (d.z() < 0) {
    const double to_ground = range * origin_.z() / -d.z();
    if (to_ground <= max_range_) return Visibility::kSeen;
  }
  return Visibility::kOutOfView;
}

std::optional<PartStatus> DirectionMap::WhyMissing(
    const std::vector<Eigen::Vector3d>& places) const {
  int occluded = 0, out_of_view = 0;
  for (const Eigen::Vector3d& place : places) {
    const Visibility v = At(place);
    occluded += v == Visibility::kOccluded;
    out_of_view += v == Visibility::kOutOfView;
  }
  if (2 * (occluded + out_of_view) <= static_cast<int>(places.size())) return std::nullopt;
  return out_of_view >= occluded ? PartStatus::kOutOfView : PartStatus::kOccluded;
}

}  // namespace ingress::perception
