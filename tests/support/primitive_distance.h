// The exact signed distance to a vehicle's primitives, as the oracle for reconstructed surfaces:
// negative inside, closed forms per shape (box, cylinder and capsule along local z, sphere).
#ifndef INGRESS_TESTS_SUPPORT_PRIMITIVE_DISTANCE_H_
#define INGRESS_TESTS_SUPPORT_PRIMITIVE_DISTANCE_H_

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <limits>

#include "models/vehicle_geometry.h"

namespace ingress::testing {

inline double SignedDistance(const models::Primitive& primitive, const Eigen::Vector3d& vehicle) {
  const Eigen::Vector3d p = primitive.pose.inverse() * vehicle;
  const Eigen::Vector3d& h = primitive.half_size;
  switch (primitive.shape) {
    case models::Shape::kBox: {
      const Eigen::Vector3d q = p.cwiseAbs() - h;
      return q.cwiseMax(0.0).norm() + std::min(q.maxCoeff(), 0.0);
    }
    case models::Shape::kCylinder: {
      const Eigen::Vector2d d(p.head<2>().norm() - h.x(), std::abs(p.z()) - h.z());
      return d.cwiseMax(0.0).norm() + std::min(d.maxCoeff(), 0.0);
    }
    case models::Shape::kCapsule: {
      const Eigen::Vector3d axis(0, 0, std::clamp(p.z(), -h.z(), h.z()));
      return (p - axis).norm() - h.x();
    }
    case models::Shape::kSphere:
      return p.norm() - h.x();
  }
  return std::numeric_limits<double>::infinity();
}

// The distance from a point in the vehicle frame to the nearest primitive surface of the vehicle.
inline double DistanceToVehicle(const models::VehicleModel& vehicle, const Eigen::Vector3d& p) {
  double best = std::numeric_limits<double>::infinity();
  for (const models::Part& part : vehicle.parts) {
    for (const models::Primitive& primitive : part.primitives) {
      best = std::min(best, std::abs(SignedDistance(primitive, p)));
    }
  }
  return best;
}

}  // namespace ingress::testing

#endif  // INGRESS_TESTS_SUPPORT_PRIMITIVE_DISTANCE_H_
