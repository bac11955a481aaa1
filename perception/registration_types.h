// The value types of a view's registration (view_registration.h): planar transforms, the
// search's statistics and the ICP fits' quality. The algorithms that make them are internal
// (perception/internal/correlative_search.h, planar_icp.h).
#ifndef INGRESS_PERCEPTION_REGISTRATION_TYPES_H_
#define INGRESS_PERCEPTION_REGISTRATION_TYPES_H_

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cstdint>

namespace ingress::perception {

// A planar rigid transform p' = R(theta) p + t (DESIGN.md, Conventions: (dx, dy, dtheta)).
struct Transform2D {
  double x = 0, y = 0, theta = 0;
  Eigen::Vector2d Apply(const Eigen::Vector2d& p) const;
  Transform2D Inverse() const;
  // The same transform in 3-D: rotation about z, no change in z.
  Eigen::Isometry3d ToIsometry() const;
  // The planar part of an isometry (its yaw and x, y); exact for rotations about z.
  static Transform2D FromIsometry(const Eigen::Isometry3d& pose);
};

// The difference of two angles, wrapped to [-pi, pi].
double AngleDifference(double a, double b);

// What the branch and bound did (correlative_search.h).
struct SearchStats {
  std::int64_t bounds = 0;  // blocks whose bound was computed (rotation ranges included)
  std::int64_t leaves = 0;  // candidates scored exactly
};

// How well a view's matched surfaces fix its horizontal position: the smaller eigenvalue of the
// mean of n_xy n_xy^T over the source points with a target point within reach, n that target
// point's normal, and its direction. A view that sees only surfaces facing one way (a side panel)
// has ~0 and slides along `weakest_direction` (the degenerate direction of ICP's normal equations:
// Zhang, Kaess and Singh 2016, "On degeneracy of optimization-based state estimation problems").
struct TranslationConstraint {
  double weakest = 0;                                            // in [0, 0.5]
  Eigen::Vector2d weakest_direction = Eigen::Vector2d::UnitX();  // unit, target frame
  int matched = 0;                                               // source points within reach
};

// How the (thinned) source lies on the target at the final transform, measured in one pass.
struct FitQuality {
  double fitness = 0;  // share of the (thinned) source points with a target point within reach
  double rms = 0;      // m; point-to-point, over those points
  TranslationConstraint constraint;
};

struct PlanarFit : FitQuality {
  Transform2D target_from_source;
  bool converged = false;
  bool hit_iteration_limit = false;  // stopped by the iteration count, not by convergence
};

struct RigidFit : FitQuality {
  Eigen::Isometry3d target_from_source = Eigen::Isometry3d::Identity();
  bool converged = false;
};

// A source cloud as Align uses it: its finite points, voxel-thinned. A view aligned from several
// starts is thinned once.
}  // namespace ingress::perception

#endif  // INGRESS_PERCEPTION_REGISTRATION_TYPES_H_
