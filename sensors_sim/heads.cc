#include "sensors_sim/heads.h"

#include <numbers>

namespace ingress::sensors_sim {
namespace {

// A URDF joint's origin: xyz, then rpy as fixed axes x, y, z (R = Rz(yaw) Ry(pitch) Rx(roll)).
Eigen::Isometry3d Joint(double x, double y, double z, double roll, double pitch, double yaw) {
  Eigen::Isometry3d pose(Eigen::Translation3d(x, y, z));
  pose.rotate(Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()) *
              Eigen::AngleAxisd(pitch, Eigen::Vector3d::UnitY()) *
              Eigen::AngleAxisd(roll, Eigen::Vector3d::UnitX()));
  return pose;
}

// The H1's D435i joint is that of its left imager's optical frame (z forward, x right, y down);
// our sensor frame is the imager's body frame (x forward, y left, z up), i.e. optical rotated by
// the ROS optical convention rpy (-pi/2, 0, -pi/2) undone.
Eigen::Isometry3d OpticalToBody(const Eigen::Isometry3d& parent_from_optical) {
  const Eigen::Isometry3d body_from_optical =
      Joint(0, 0, 0, -std::numbers::pi / 2, 0, -std::numbers::pi / 2);
  return parent_from_optical * body_from_optical.inverse();
}

std::vector<Head> MakePresets() {
  constexpr double kPi = std::numbers::pi;
  // G1: d435_joint (0.0576235, 0.01753, 0.42987) rpy (0, 0.8307767, 0); mid360_joint (0.0002835,
  // 0.00003, 0.428434) rpy (pi, 0.0511207, 0), in torso_link; the head frame 0.43 m above it.
  constexpr double kG1Head = 0.43;
  // H1: d435_left_imager_joint (0.10848474394, 0.0175, 0.69317107367) rpy (-2.45735, 0, -1.5708)
  // (optical); mid360_joint (0.0472999018, 0, 0.67492878653) rpy (0, 0.243124, 0); the head
  // frame at the lidar's height.
  constexpr double kH1Head = 0.67492878653;
  return {
      {"paper",
       {{"xtion", Eigen::Isometry3d::Identity()}, {"hokuyo", Eigen::Isometry3d::Identity()}}},
      {"g1",
       {{"d435i", Joint(0.0576235, 0.01753, 0.42987 - kG1Head, 0, 0.8307767, 0)},
        {"d455", Joint(0.0576235, 0.01753, 0.42987 - kG1Head, 0, 0.8307767, 0)},
        {"mid360", Joint(0.0002835, 0.00003, 0.428434 - kG1Head, kPi, 0.0511207, 0)}}},
      {"h1",
       {{"d435i", OpticalToBody(
                      Joint(0.10848474394, 0.0175, 0.69317107367 - kH1Head, -2.45735, 0, -1.5708))},
        {"d455", OpticalToBody(
                     Joint(0.10848474394, 0.0175, 0.69317107367 - kH1Head, -2.45735, 0, -1.5708))},
        {"mid360", Joint(0.0472999018, 0, 0, 0, 0.243124, 0)}}},
  };
}

}  // namespace

const SensorMount* Head::Find(std::string_view sensor) const {
  for (const SensorMount& mount : mounts) {
    if (mount.sensor == sensor) return &mount;
  }
  return nullptr;
}

const std::vector<Head>& HeadPresets() {
  static const std::vector<Head> presets = MakePresets();
  return presets;
}

const Head* FindHead(std::string_view name) {
  for (const Head& head : HeadPresets()) {
    if (head.name == name) return &head;
  }
  return nullptr;
}

}  // namespace ingress::sensors_sim
