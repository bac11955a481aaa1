// A least-squares torus through points on a steering wheel's rim: the rim's centreline circle
// (centre, plane normal, radius) and the tube radius around it, so that the wheel's size is not
// limited by the 1 cm heightmap and its grip thickness is known.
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
//
// A view's points are measured from the sensor's viewpoint instead (NearSurfaceDepth): a range
// sensor's noise lies along each ray, about 1 cm for the Hokuyo (datasheet), as much as the
// tube's radius, and a view sees one side of the rim. The distance to the nearest surface takes a
// point that the noise pushed deep into the tube as one near its far side: fitted so, the rims of
// the accuracy suite's passenger-side views slid 1-2 cm toward the sensor, with a tube 3-4 mm
// thin. The depth below the near surface, where the ray enters the tube, does not.
#ifndef INGRESS_PERCEPTION_INTERNAL_TORUS_FIT_H_
#define INGRESS_PERCEPTION_INTERNAL_TORUS_FIT_H_

#include <Eigen/Core>
#include <optional>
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
  double rms = 0;  // of the points kept: of the distance, or of the depth from a viewpoint
  int points = 0;  // kept after the outlier rounds
  bool converged = false;
};

struct TorusFitOptions {
  double outlier_distance = 0.01;  // m; points farther from the torus are dropped between rounds
  // The sensor that measured every point: the fit then minimizes NearSurfaceDepth, and drops the
  // points farther than ray_outlier along their ray from where it enters the tube (or passes it
  // closest), since range noise lies along the ray, and those whose ray passes farther than
  // outlier_distance beside the tube.
  std::optional<Eigen::Vector3d> viewpoint;
  double ray_outlier = 0.03;       // m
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
  double tube_radius = -1;
};
TorusDistanceGradient DistanceGradient(const Torus& t, const Eigen::Vector3d& p);

// p seen from `viewpoint`: X, where its ray enters the tube, and p's depth, how far along the ray
// it lies beyond X times the cosine of the incidence there (its depth below X's tangent plane,
// negative in front of it); for a ray that passes beside the tube, minus how far it passes, X
// then its point nearest the tube. X is where the ray meets the tube taken as a straight cylinder
// along the centreline at p's nearest centreline point, refined by a Newton step on the torus
// itself.
struct NearSurfaceHit {
  bool meets = false;
  Eigen::Vector3d surface = Eigen::Vector3d::Zero();  // X
  double along = 0;                                   // |p - X|, signed as the depth
  double incidence = 0;  // grad d . u at X, u the ray's direction: negative where it enters
  double depth = 0;
};
NearSurfaceHit NearSurfaceDepth(const Torus& t, const Eigen::Vector3d& p,
                                const Eigen::Vector3d& viewpoint);
// The derivatives of the depth: minus the distance's at X. Where the ray enters the tube, X is
// where d = 0 on it, so d along = dd / (grad d . u) (implicit function theorem), times the
// cosine; beside the tube, the depth is minus d's least value on the ray, taken at X (envelope
// theorem). Exact for p on the surface; off it, the change of the incidence is left out, as in
// Gauss-Newton.
TorusDistanceGradient NearSurfaceDepthGradient(const Torus& t, const NearSurfaceHit& hit);

// The sum over points of the squared residual (the distance, or the depth from a viewpoint), each
// at most outlier_distance squared. Compares fits from different starts.
double TruncatedCost(const std::vector<Eigen::Vector3d>& points, const Torus& t,
                     const TorusFitOptions& options);

// Fits from `initial`, using the points within twice the outlier distance of it first. With a
// viewpoint, fits by the distance first, then RefineFromViewpoint from that fit.
TorusFit FitTorus(const std::vector<Eigen::Vector3d>& points, const Torus& initial,
                  const TorusFitOptions& options);

// The depth's fit from options.viewpoint (which must be set), from `nearest`, a fit of the same
// points by the distance: kept if its centre stays within ray_outlier of nearest's, else nearest
// stands (its rms then of the distance).
TorusFit RefineFromViewpoint(const std::vector<Eigen::Vector3d>& points, const TorusFit& nearest,
                             const TorusFitOptions& options);

}  // namespace ingress::perception

#endif  // INGRESS_PERCEPTION_INTERNAL_TORUS_FIT_H_
