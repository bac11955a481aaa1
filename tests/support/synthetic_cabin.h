// A vehicle cabin with exactly known parts, as the points a sensor straight above it would see:
// the top surface of each box on a 1 cm grid (the floor between seat and dashboard, the chassis
// strips beside it, the seat, the dashboard, pedals), and the upper half of a steering wheel's
// tube as a torus. In the vehicle frame (+x front, +y left), for the part detectors' unit tests.
#ifndef INGRESS_TESTS_SUPPORT_SYNTHETIC_CABIN_H_
#define INGRESS_TESTS_SUPPORT_SYNTHETIC_CABIN_H_

#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <functional>
#include <numbers>
#include <optional>
#include <vector>

namespace ingress::testing {

struct SyntheticCabin {
  double length = 2.4, width = 1.2;  // the vehicle rectangle
  double floor_height = 0.3;
  double floor_x_min = 0.0, floor_x_max = 0.45, floor_half_width = 0.5;  // between seat and dash
  double chassis_height = 0.26;                   // beside the floor, out to the vehicle's sides
  double seat_height = 0.65, seat_x_min = -0.45;  // cushion from seat_x_min to floor_x_min
  double back_x = -0.45, back_top = 1.1;          // a vertical back rest behind the cushion
  double dash_height = 0.85, dash_x_max = 0.7;    // dashboard from floor_x_max to dash_x_max
  double hood_height = 0.7;                       // from dash_x_max to the front
  double deck_height = 0.7;                       // behind the back rest
  struct Pedal {
    double x_min, x_max, y_min, y_max, height;  // height above the floor
  };
  std::vector<Pedal> pedals = {{0.36, 0.39, 0.13, 0.21, 0.12}, {0.36, 0.39, 0.29, 0.37, 0.12}};
  bool has_wheel = true;
  Eigen::Vector3d wheel_centre{0.2, 0.25, 1.1};
  double wheel_radius = 0.173, wheel_tilt = 50 * std::numbers::pi / 180, tube_radius = 0.014;
  // As the vehicle models' truth: rad in the rim's plane from its 12 o'clock toward +y; each a
  // rod of 0.6 tube radii from the hub (4 cm) to the tube.
  std::vector<double> spoke_angles = {std::numbers::pi / 2, std::numbers::pi,
                                      3 * std::numbers::pi / 2};
  // Level surfaces under others (a dashboard's lip over the footwell, a steering column's shroud
  // under the rim): sampled beside the top surfaces, as a model fused from around the vehicle
  // sees them from the side.
  struct Slab {
    double x_min, x_max, y_min, y_max, height;  // height above the ground
  };
  std::vector<Slab> slabs_beneath;
  // Upright posts (a roll cage's A-pillars beside the dashboard, a canopy's posts): a column of
  // points every grid step up to `height` over each grid point of the footprint, as a model fused
  // from around the vehicle sees their sides.
  std::vector<Slab> posts;
  // The top surface at (x, y); nothing outside the vehicle.
  std::optional<double> TopAt(double x, double y) const {
    if (std::abs(x) > length / 2 || std::abs(y) > width / 2) return std::nullopt;
    for (const Pedal& p : pedals) {
      if (x >= p.x_min && x <= p.x_max && y >= p.y_min && y <= p.y_max) {
        return floor_height + p.height;
      }
    }
    if (x >= floor_x_min && x < floor_x_max) {
      return std::abs(y) <= floor_half_width ? floor_height : chassis_height;
    }
    if (x >= floor_x_max && x < dash_x_max) return dash_height;
    if (x >= dash_x_max) return hood_height;
    if (x >= seat_x_min && x < floor_x_min) return seat_height;
    if (x >= back_x - 0.05 && x < seat_x_min) return back_top;
    return deck_height;
  }
};

inline pcl::PointXYZ Point(double x, double y, double z) {
  return {static_cast<float>(x), static_cast<float>(y), static_cast<float>(z)};
}

// The cabin's points; `keep(x, y)` masks the top surfaces (occlusion, field of view). The wheel's
// rim is sampled on its upper half (the side facing up), every `rim_step` radians around and
// across the tube.
inline pcl::PointCloud<pcl::PointXYZ> CabinCloud(
    const SyntheticCabin& c, const std::function<bool(double, double)>& keep = nullptr,
    double step = 0.01, double rim_step = 0.02) {
  pcl::PointCloud<pcl::PointXYZ> cloud;
  for (double x = -c.length / 2 + step / 2; x < c.length / 2; x += step) {
    for (double y = -c.width / 2 + step / 2; y < c.width / 2; y += step) {
      if (keep && !keep(x, y)) continue;
      const std::optional<double> top = c.TopAt(x, y);
      if (top) cloud.push_back(Point(x, y, *top));
      for (const SyntheticCabin::Slab& post : c.posts) {
        if (!(x >= post.x_min && x <= post.x_max && y >= post.y_min && y <= post.y_max)) continue;
        for (double z = top.value_or(0) + step; z <= post.height; z += step) {
          cloud.push_back(Point(x, y, z));
        }
      }
      for (const SyntheticCabin::Slab& slab : c.slabs_beneath) {
        if (x >= slab.x_min && x <= slab.x_max && y >= slab.y_min && y <= slab.y_max) {
          cloud.push_back(Point(x, y, slab.height));
        }
      }
    }
  }
  if (c.has_wheel) {
    const double phi = c.wheel_tilt;
    // The rim leans back toward the driver: its front (+x) edge is the higher one.
    const Eigen::Vector3d normal(-std::sin(phi), 0, std::cos(phi));
    const Eigen::Vector3d forward(std::cos(phi), 0, std::sin(phi)), left(0, 1, 0);
    for (double t = 0; t < 2 * std::numbers::pi; t += rim_step) {
      const Eigen::Vector3d radial = std::cos(t) * forward + std::sin(t) * left;
      const Eigen::Vector3d on_rim = c.wheel_centre + c.wheel_radius * radial;
      for (double s = 0; s < 2 * std::numbers::pi; s += 0.2) {
        const Eigen::Vector3d out = std::cos(s) * radial + std::sin(s) * normal;
        if (out.z() < 0) continue;  // the underside is not seen from above
        const Eigen::Vector3d p = on_rim + c.tube_radius * out;
        if (keep && !keep(p.x(), p.y())) continue;
        cloud.push_back(Point(p.x(), p.y(), p.z()));
      }
    }
    const double spoke_radius = 0.6 * c.tube_radius;
    for (const double angle : c.spoke_angles) {
      const Eigen::Vector3d along = std::cos(angle) * forward + std::sin(angle) * left;
      const Eigen::Vector3d across = normal.cross(along);
      for (double r = 0.04; r <= c.wheel_radius - c.tube_radius; r += step / 2) {
        for (double s = 0; s < 2 * std::numbers::pi; s += 0.4) {
          const Eigen::Vector3d out = std::cos(s) * across + std::sin(s) * normal;
          if (out.z() < 0) continue;
          const Eigen::Vector3d p = c.wheel_centre + r * along + spoke_radius * out;
          if (keep && !keep(p.x(), p.y())) continue;
          cloud.push_back(Point(p.x(), p.y(), p.z()));
        }
      }
    }
  }
  cloud.width = static_cast<std::uint32_t>(cloud.size());
  cloud.height = 1;
  return cloud;
}

// The cloud turned by 180 deg about +z: the same cabin seen with front and back swapped.
inline pcl::PointCloud<pcl::PointXYZ> TurnedAround(const pcl::PointCloud<pcl::PointXYZ>& cloud) {
  pcl::PointCloud<pcl::PointXYZ> out;
  for (const auto& p : cloud) out.push_back(pcl::PointXYZ(-p.x, -p.y, p.z));
  return out;
}

}  // namespace ingress::testing

#endif  // INGRESS_TESTS_SUPPORT_SYNTHETIC_CABIN_H_
