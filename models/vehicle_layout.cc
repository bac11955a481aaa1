#include "models/vehicle_layout.h"

#include <cmath>

#include "models/feature_sizes.h"

namespace ingress::models {
namespace {

// Thicknesses nobody publishes and nothing measures: they only give the panels some body.
constexpr double kFloorThickness = 0.04;
constexpr double kCushionThickness = 0.12;

}  // namespace

VehicleLayout ComputeLayout(const VehicleSpec& spec) {
  VehicleLayout layout{};
  layout.front_x = spec.length / 2;
  layout.rear_x = -spec.length / 2;
  layout.dashboard_front_x = layout.front_x - spec.hood_length;
  layout.dashboard_rear_x = layout.dashboard_front_x - spec.dashboard_depth;
  layout.seat_front_x = layout.dashboard_rear_x - spec.floor_length;
  layout.seat_rear_x = layout.seat_front_x - spec.seat_depth;
  layout.bed_front_x = layout.rear_x + spec.bed_length;
  layout.driver_y_sign = spec.drive == DriveSide::kLeft ? 1.0 : -1.0;
  layout.floor_thickness = kFloorThickness;
  layout.cushion_thickness = kCushionThickness;

  // Tilt phi is the angle of the wheel plane from the ground (paper IV-B): phi = 0 is a flat wheel
  // facing up, phi = 90 deg a vertical wheel facing the driver at -x.
  const double phi = spec.steering_wheel_tilt;
  layout.wheel_centre = {layout.dashboard_rear_x - spec.steering_wheel_setback,
                         layout.driver_y_sign * spec.steering_wheel_offset,
                         spec.steering_wheel_height};
  layout.wheel_normal = {-std::sin(phi), 0.0, std::cos(phi)};
  layout.wheel_forward_axis = {std::cos(phi), 0.0, std::sin(phi)};
  const double r = spec.steering_wheel_diameter / 2;
  const double tube = spec.steering_wheel_tube_radius;
  // The rim is the circle c + r (cos t a + sin t y): its x spans r cos(phi), its z r sin(phi); the
  // tube adds at most its radius in every direction.
  layout.wheel_min_x = layout.wheel_centre.x() - r * std::cos(phi) - tube;
  layout.wheel_max_x = layout.wheel_centre.x() + r * std::cos(phi) + tube;
  layout.wheel_min_z = layout.wheel_centre.z() - r * std::sin(phi) - tube;
  layout.wheel_max_z = layout.wheel_centre.z() + r * std::sin(phi) + tube;
  layout.floor_centre_x = (layout.seat_front_x + layout.dashboard_rear_x) / 2;
  layout.floor_rise = -std::tan(spec.features.floor_slope);  // a positive slope rises to the rear
  layout.floor_front_x = layout.dashboard_rear_x + spec.features.lip_depth;
  layout.toe_x = layout.floor_front_x - spec.features.kick_panel;
  layout.floor_mat = spec.features.floor_mat;
  layout.pedal_x = layout.dashboard_rear_x - spec.pedal_setback + spec.features.pedal_forward;
  return layout;
}

std::array<Eigen::AlignedBox3d, 4> WheelWells(const VehicleSpec& spec) {
  const double r = spec.tyre_diameter / 2;
  std::array<Eigen::AlignedBox3d, 4> wells;
  int i = 0;
  for (double x : {spec.wheelbase / 2, -spec.wheelbase / 2}) {
    for (double y : {spec.track / 2, -spec.track / 2}) {
      const Eigen::Vector3d centre(x, y, r);
      const Eigen::Vector3d half =
          Eigen::Vector3d(r, spec.tyre_width / 2, r).array() + kWheelWellGap;
      wells[i++] = Eigen::AlignedBox3d(centre - half, centre + half);
    }
  }
  return wells;
}

}  // namespace ingress::models
