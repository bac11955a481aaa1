// Where the parts of a VehicleSpec sit in the vehicle frame: the front-to-back stacking of hood,
// dashboard, floor, seat and bed, and the steering wheel's pose. Derived, never stored, so the spec
// stays the single source of every dimension.
#ifndef INGRESS_MODELS_VEHICLE_LAYOUT_H_
#define INGRESS_MODELS_VEHICLE_LAYOUT_H_

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <array>

#include "models/vehicle_spec.h"

namespace ingress::models {

struct VehicleLayout {
  double front_x;            // front bumper, length / 2
  double rear_x;             // rear bumper, -length / 2
  double dashboard_front_x;  // where the hood ends
  double dashboard_rear_x;   // the dashboard face the driver sees; the floor's front edge
  double seat_front_x;       // the floor's rear edge
  double seat_rear_x;
  double bed_front_x;        // the cargo bed spans [rear_x, bed_front_x]
  double driver_y_sign;      // +1 left-hand drive, -1 right-hand drive
  double floor_thickness;    // of the floor panel under its top surface
  double cushion_thickness;  // of the seat cushion under its top
  // The steering wheel: centre, unit normal (pointing at the driver: up and toward -x) and the
  // in-plane unit axis that points forward and up (angle 0 of the spoke angles).
  Eigen::Vector3d wheel_centre;
  Eigen::Vector3d wheel_normal;
  Eigen::Vector3d wheel_forward_axis;
  // The rim's extent along x and z (tube included).
  double wheel_min_x, wheel_max_x, wheel_min_z, wheel_max_z;
  // The floor's top, sloped by features.floor_slope about the middle between the seat's front and
  // the dashboard's face, where it stands at the spec's floor_height:
  // z = floor_height + floor_rise * (x - floor_centre_x). It reaches forward to floor_front_x,
  // under the dashboard's lip (features.lip_depth) when there is one.
  double floor_centre_x, floor_rise, floor_front_x;
  double FloorTop(double floor_height, double x) const {
    return floor_height + floor_rise * (x - floor_centre_x);
  }
  // Where a foot stands: the flat floor ends at toe_x, the foot of a kick panel
  // (features.kick_panel; floor_front_x without one), and a floor mat (features.floor_mat) lies
  // floor_mat above the floor's top.
  double toe_x, floor_mat;
  double pedal_x;  // the pads' centre along x: pedal_setback behind the face, moved by
                   // features.pedal_forward
  double StepTop(double floor_height, double x) const {
    return FloorTop(floor_height, x) + floor_mat;
  }
};

VehicleLayout ComputeLayout(const VehicleSpec& spec);

// The space cut out of the body round each road wheel (front left, front right, rear left, rear
// right), kWheelWellGap clear of the tyre.
std::array<Eigen::AlignedBox3d, 4> WheelWells(const VehicleSpec& spec);

}  // namespace ingress::models

#endif  // INGRESS_MODELS_VEHICLE_LAYOUT_H_
