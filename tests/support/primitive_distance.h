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

// The distance from p to the triangle (a, b, c): the closest point by its Voronoi region
// (Ericson, "Real-Time Collision Detection", 5.1.5).
inline double TriangleDistance(const Eigen::Vector3d& p, const Eigen::Vector3d& a,
                               const Eigen::Vector3d& b, const Eigen::Vector3d& c) {
  const Eigen::Vector3d ab = b - a, ac = c - a, ap = p - a;
  const double d1 = ab.dot(ap), d2 = ac.dot(ap);
  if (d1 <= 0 && d2 <= 0) return ap.norm();
  const Eigen::Vector3d bp = p - b;
  const double d3 = ab.dot(bp), d4 = ac.dot(bp);
  if (d3 >= 0 && d4 <= d3) return bp.norm();
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0 && d1 >= 0 && d3 <= 0) return (p - (a + d1 / (d1 - d3) * ab)).norm();
  const Eigen::Vector3d cp = p - c;
  const double d5 = ab.dot(cp), d6 = ac.dot(cp);
  if (d6 >= 0 && d5 <= d6) return cp.norm();
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0 && d2 >= 0 && d6 <= 0) return (p - (a + d2 / (d2 - d6) * ac)).norm();
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0 && d4 - d3 >= 0 && d5 - d6 >= 0) {
    return (p - (b + (d4 - d3) / ((d4 - d3) + (d5 - d6)) * (c - b))).norm();
  }
  const double denominator = 1 / (va + vb + vc);
  return (p - (a + ab * (vb * denominator) + ac * (vc * denominator))).norm();
}

// Negative inside for the solid primitives; a mesh gives the unsigned distance to its nearest
// triangle (by brute force: an oracle, not a fast path).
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
    case models::Shape::kMesh: {
      double best = std::numeric_limits<double>::infinity();
      const auto& m = *primitive.mesh;
      for (const auto& t : m.triangles) {
        best = std::min(best, TriangleDistance(p, m.vertices[t[0]].cast<double>(),
                                               m.vertices[t[1]].cast<double>(),
                                               m.vertices[t[2]].cast<double>()));
      }
      return best;
    }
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
