// A least-squares torus through points on a steering wheel's rim: the rim's centreline circle
// (centre, plane normal, radius) and the tube radius around it, so that the wheel's size is not
// limited by the 1 cm heightmap and its grip thickness is known (issue 7, 2 and 3(d)).
//
// PCL's sample-consensus models stop at circles and cylinders; a circle fitted to the surface
// points of a tube seen from one side is pulled toward the sensor by up to the tube radius. Hence
// this fit, by Eigen's Levenberg-Marquardt (unsupported module) on the point-to-torus distance
//   d(p) = sqrt((|q - (q.n) n| - R)^2 + (q.n)^2) - t,   q = p - c,
// with the normal as two angles (polar from +z, azimuth), which is regular for wheels tilted away
// from level, and outliers (spokes, the column) dropped between rounds. The tube radius is held
// inside [min_tube_radius, max_tube_radius] by a logistic map: with one side of the tube in view
// and nothing to stop it, it trades against the radius and inflates both (measured: R 0.27 m,
// t 0.25 m on a 0.173 m wheel).
#ifndef INGRESS_PERCEPTION_TORUS_FIT_H_
#define INGRESS_PERCEPTION_TORUS_FIT_H_

#include <Eigen/Core>
#include <vector>

namespace ingress::perception {

struct Torus {
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();
  Eigen::Vector3d normal = Eigen::Vector3d::UnitZ();  // unit, normal.z() >= 0
  double radius = 0;                                  // centreline circle
  double tube_radius = 0;
  // The distance from p to the torus's surface (negative inside the tube).
  double Distance(const Eigen::Vector3d& p) const;
};

struct TorusFit {
  Torus torus;
  double rms = 0;  // of the points kept
  int points = 0;  // kept after the outlier rounds
  bool converged = false;
};

struct TorusFitOptions {
  double outlier_distance = 0.01;  // m; points farther from the torus are dropped between rounds
  double min_tube_radius = 0.005;  // m
  double max_tube_radius = 0.04;   // m
  int rounds = 3;
  int max_evaluations = 400;  // per round
};

// The derivatives of t.Distance(p) in the centre, the normal (as a free 3-vector, not kept unit)
// and the radius; in the tube radius it is -1. With q = p - c, a = q.n, rho = |q - a n|,
// u = rho - R and s = sqrt(u^2 + a^2):
//   dd/dc = -(u (q - a n) / rho + a n) / s,   dd/dn = a (R (q - a n) / rho + a n) / s,
//   dd/dR = -u / s   (n unit).
// The fit's Jacobian, in closed form: numerical differences cost seven more passes over the
// points per step.
struct TorusDistanceGradient {
  Eigen::Vector3d centre, normal;
  double radius = 0;
};
TorusDistanceGradient DistanceGradient(const Torus& t, const Eigen::Vector3d& p);

// Fits from `initial`, using the points within twice the outlier distance of it first.
TorusFit FitTorus(const std::vector<Eigen::Vector3d>& points, const Torus& initial,
                  const TorusFitOptions& options);

}  // namespace ingress::perception

#endif  // INGRESS_PERCEPTION_TORUS_FIT_H_
