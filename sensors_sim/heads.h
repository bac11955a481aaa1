// The heads that carry the sensors: each a set of sensors with their mounts (extrinsics) in the
// head frame, the frame a view places (sensors_sim/sensor_poses.h) and whose height the robot
// knows. Mounts from ../shared/specs/modern_sensors.md (section 3, Unitree's URDFs, parent
// torso_link); our head frame is torso_link raised to the sensors, so that a view's head height
// is the sensors' height:
//   paper  the Xtion and the tilting Hokuyo at the head's origin (paper, Section II)
//   g1     Unitree G1 (g1_29dof_rev_1_0.urdf): the D435i 47.6 deg down, 5.8 cm ahead; the Mid-360
//          upside down (roll 180 deg, pitch 2.9 deg), 0.16 cm below it
//   h1     Unitree H1 (h1.urdf): the D435i's left imager 50.8 deg down, 6.1 cm ahead and 1.8 cm
//          up; the Mid-360 upright, pitched 13.9 deg down
// A sensor's report (height, pitch, roll) is its own: the robot composes its IMU and its legs'
// kinematics with the mount, as any robot with a URDF does.
#ifndef INGRESS_SENSORS_SIM_HEADS_H_
#define INGRESS_SENSORS_SIM_HEADS_H_

#include <Eigen/Geometry>
#include <string>
#include <string_view>
#include <vector>

namespace ingress::sensors_sim {

struct SensorMount {
  std::string sensor;  // "xtion", "hokuyo", "d435i", "d455", "mid360"
  Eigen::Isometry3d head_from_sensor = Eigen::Isometry3d::Identity();
};

struct Head {
  std::string name;
  std::vector<SensorMount> mounts;
  // The mount of `sensor`, or nullptr when the head does not carry it.
  const SensorMount* Find(std::string_view sensor) const;
};

// The presets, by name ("paper", "g1", "h1").
const std::vector<Head>& HeadPresets();
const Head* FindHead(std::string_view name);

}  // namespace ingress::sensors_sim

#endif  // INGRESS_SENSORS_SIM_HEADS_H_
