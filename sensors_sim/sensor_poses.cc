#include "sensors_sim/sensor_poses.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <random>

#include "core/check.h"

namespace ingress::sensors_sim {

namespace {

struct ViewNames {
  ViewPreset view;
  std::string_view name;
  std::string_view short_name;
};
constexpr ViewNames kViewNames[] = {
    {ViewPreset::kPassengerMid, "PassengerMid", "PM"},
    {ViewPreset::kPassengerRear, "PassengerRear", "PR"},
    {ViewPreset::kDriverSteering, "DriverSteering", "DS"},
    {ViewPreset::kPassengerSteering, "PassengerSteering", "PS"},
};

const ViewNames& NamesOf(ViewPreset view) {
  for (const ViewNames& names : kViewNames) {
    if (names.view == view) return names;
  }
  INGRESS_CHECK(false, "every preset has names");
  return kViewNames[0];
}

}  // namespace

std::string_view ViewName(ViewPreset view) { return NamesOf(view).name; }

std::string_view ViewShortName(ViewPreset view) { return NamesOf(view).short_name; }

std::optional<ViewPreset> ParseView(std::string_view name) {
  for (const ViewNames& names : kViewNames) {
    if (name == names.name || name == names.short_name) return names.view;
  }
  return std::nullopt;
}

Eigen::Isometry3d LookAt(const Eigen::Vector3d& eye, const Eigen::Vector3d& target) {
  const Eigen::Vector3d forward = (target - eye).normalized();
  Eigen::Vector3d left = Eigen::Vector3d::UnitZ().cross(forward);
  if (left.norm() < 1e-9) left = Eigen::Vector3d::UnitY();  // looking straight up or down
  left.normalize();
  Eigen::Matrix3d rotation;
  rotation.col(0) = forward;
  rotation.col(1) = left;
  rotation.col(2) = forward.cross(left);
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.linear() = rotation;
  pose.translation() = eye;
  return pose;
}

Eigen::Isometry3d PresetPose(ViewPreset view, const models::VehicleTruth& truth,
                             const models::WorldPlacement& placement, const HeadPlacement& head) {
  const double driver = truth.drive == models::DriveSide::kLeft ? 1.0 : -1.0;
  const double side_y = truth.footprint.width / 2 + head.standoff;
  const Eigen::Vector3d floor_centre((truth.floor.x_min + truth.floor.x_max) / 2, 0,
                                     truth.floor.height);
  const Eigen::Vector3d& wheel = truth.steering_wheel.centre;
  Eigen::Vector3d eye, target;
  switch (view) {
    case ViewPreset::kPassengerMid:
      eye = {floor_centre.x(), -driver * side_y, head.height};
      target = floor_centre;
      break;
    case ViewPreset::kPassengerRear:
      eye = {truth.seat.cushion.min.x(), -driver * side_y, head.height};
      target = floor_centre;
      break;
    case ViewPreset::kDriverSteering:
      eye = {wheel.x() - 0.3, driver * side_y, head.height};
      target = wheel;
      break;
    case ViewPreset::kPassengerSteering:
      eye = {wheel.x() - 0.3, -driver * side_y, head.height};
      target = wheel;
      break;
  }
  const Eigen::Isometry3d world_from_vehicle = placement.WorldFromVehicle();
  return LookAt(world_from_vehicle * eye, world_from_vehicle * target);
}

HeadReport ReportHead(const Eigen::Isometry3d& world_from_head, const HeadReportError& error,
                      std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> unit(0.0, 1.0);
  const Eigen::Vector3d forward = world_from_head.rotation().col(0);
  const Eigen::Vector3d left = world_from_head.rotation().col(1);
  HeadReport report;
  report.height = world_from_head.translation().z() + error.height_sigma * unit(rng);
  report.pitch = std::asin(std::clamp(-forward.z(), -1.0, 1.0)) + error.tilt_sigma * unit(rng);
  report.roll = std::asin(std::clamp(left.z(), -1.0, 1.0));
  // Upside down (body +z pointing down): the roll past 90 deg with the same sine.
  if (world_from_head.rotation().col(2).z() < 0) {
    report.roll = (report.roll >= 0 ? std::numbers::pi : -std::numbers::pi) - report.roll;
  }
  // Kept in [-pi, pi] as the perception reads it: an upside-down roll near pi plus noise wraps.
  report.roll = std::remainder(report.roll + error.tilt_sigma * unit(rng), 2 * std::numbers::pi);
  return report;
}

}  // namespace ingress::sensors_sim
