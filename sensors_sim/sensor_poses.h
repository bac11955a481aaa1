// Where the sensor head stands: the paper's four static views (Section III-B, Fig. 6) as presets
// defined relative to the vehicle's parts, so they work for every vehicle size, and the rough head
// height and tilt a real robot would report (kinematics and IMU) for rough rectification.
#ifndef INGRESS_SENSORS_SIM_SENSOR_POSES_H_
#define INGRESS_SENSORS_SIM_SENSOR_POSES_H_

#include <Eigen/Geometry>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

#include "models/mjcf.h"
#include "models/vehicle_truth.h"

namespace ingress::sensors_sim {

enum class ViewPreset { kPassengerMid, kPassengerRear, kDriverSteering, kPassengerSteering };
inline constexpr ViewPreset kAllViews[] = {ViewPreset::kPassengerMid, ViewPreset::kPassengerRear,
                                           ViewPreset::kDriverSteering,
                                           ViewPreset::kPassengerSteering};

std::string_view ViewName(ViewPreset view);                  // "PassengerMid", ...
std::string_view ViewShortName(ViewPreset view);             // "PM", ...
std::optional<ViewPreset> ParseView(std::string_view name);  // either form

struct HeadPlacement {
  double height = 1.3;    // m; the Hubo's head (paper Section II)
  double standoff = 0.8;  // m between the vehicle's side and the head
};

// A pose whose body +x looks from `eye` at `target` with body +z as near world up as it can be.
Eigen::Isometry3d LookAt(const Eigen::Vector3d& eye, const Eigen::Vector3d& target);

// The world pose of the head for a preset, from the vehicle's truth and its world placement:
//  PassengerMid: beside the floor on the passenger side, looking at the floor;
//  PassengerRear: passenger side, beside the seat's rear, looking forward and down at the floor;
//  DriverSteering: driver side, just behind the wheel, looking at it;
//  PassengerSteering: passenger side, across from the wheel, looking at it.
Eigen::Isometry3d PresetPose(ViewPreset view, const models::VehicleTruth& truth,
                             const models::WorldPlacement& placement,
                             const HeadPlacement& head = {});

// What a robot reports about its head for rough rectification (paper III-B, footnote 2): height
// above the ground from kinematics, pitch and roll from the IMU, each with a Gaussian error.
struct HeadReportError {
  double height_sigma = 0.02;  // m (ours: kinematic chain of a humanoid)
  double tilt_sigma = 0.0087;  // rad, 0.5 deg (ours: a MEMS IMU at rest)
};
struct HeadReport {
  double height = 0;
  double pitch = 0;  // rad, positive looking down
  double roll = 0;   // rad; past +-90 deg for a sensor upside down (perception/ground.h)
};
HeadReport ReportHead(const Eigen::Isometry3d& world_from_head, const HeadReportError& error,
                      std::uint64_t seed);

}  // namespace ingress::sensors_sim

#endif  // INGRESS_SENSORS_SIM_SENSOR_POSES_H_
