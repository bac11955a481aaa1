// The ground truth of a vehicle: every functional part's parameters in the vehicle frame, as the
// perception must estimate them. Computed from the spec (not measured on the shapes), written as
// truth.json and read back for grading.
#ifndef INGRESS_MODELS_VEHICLE_TRUTH_H_
#define INGRESS_MODELS_VEHICLE_TRUTH_H_

#include <Eigen/Core>
#include <cmath>
#include <string>
#include <vector>

#include "core/result.h"
#include "models/vehicle_spec.h"

namespace ingress::models {

// A seat's height is its cushion's top this far behind its front edge, where the thighs of one
// sitting down rest; on a cushion that slopes it differs from the middle's by a third of the rise.
// The perception measures the same place: its band (parts.band, 12 cm) from the front edge.
inline constexpr double kSeatHeightSetback = 0.06;  // m

struct AxisBox {  // axis-aligned in the vehicle frame
  Eigen::Vector3d min = Eigen::Vector3d::Zero();
  Eigen::Vector3d max = Eigen::Vector3d::Zero();
};

// A rectangle on the ground plane: centre, heading of its length axis, length and width (paper
// III-A's R = (x, y, theta, l, w)).
struct GroundRectangle {
  double x = 0, y = 0, theta = 0, length = 0, width = 0;
};

struct VehicleTruth {
  std::string vehicle;  // catalog name
  DriveSide drive = DriveSide::kLeft;
  // Where the vehicle frame is in the world: (x, y, yaw) on the ground plane.
  double world_x = 0, world_y = 0, world_yaw = 0;

  GroundRectangle footprint;  // in the vehicle frame: centred, theta 0
  // The panel a foot steps on: from the seat's front edge to the dashboard, on into a footwell
  // under the dashboard's lip (features.lip_depth: toes go under it).
  struct Floor {
    double height = 0;  // of its top at the rectangle's centre
    double x_min = 0, x_max = 0, y_min = 0, y_max = 0;
    double slope = 0;  // rad, rising toward the rear (features.floor_slope)
    // The top's height at `x`: where a sloped floor is measured, the truth is taken there too.
    double HeightAt(double x) const { return height - std::tan(slope) * (x - (x_min + x_max) / 2); }
  } floor;
  struct Seat {
    AxisBox cushion;
    double front_x = 0;
    double height = 0;  // top of the cushion kSeatHeightSetback behind its front edge
    double depth = 0;
    double back_angle = 0;  // rad from vertical
  } seat;
  struct Dashboard {
    double rear_x = 0;  // the face toward the driver: the floor's front boundary
    double top_z = 0;
    double y_min = 0, y_max = 0;
  } dashboard;
  struct SteeringWheel {
    Eigen::Vector3d centre = Eigen::Vector3d::Zero();
    Eigen::Vector3d normal = Eigen::Vector3d::UnitZ();  // toward the driver
    double radius = 0;                                  // rim centreline
    double tilt = 0;                                    // rad, plane from the ground (paper IV-B)
    double tube_radius = 0;
    std::vector<double> spoke_angles;  // rad in the wheel plane, see SpokeAngles
  } steering_wheel;
  std::vector<AxisBox> pedals;  // the pads
  // What the vehicle has beyond the template (models/vehicle_features.h); written as the options
  // that are on, and all off in a file without them.
  VehicleFeatures features;
};

VehicleTruth ComputeTruth(const VehicleSpec& spec);

// JSON with metres and radians, plus degree copies of the angles for people reading it.
std::string TruthToJson(const VehicleTruth& truth);
Result<VehicleTruth> TruthFromJson(const std::string& json, const std::string& source);
Status WriteTruthFile(const std::string& path, const VehicleTruth& truth);
Result<VehicleTruth> ReadTruthFile(const std::string& path);

}  // namespace ingress::models

#endif  // INGRESS_MODELS_VEHICLE_TRUTH_H_
