#include "perception/internal/torus_fit.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <unsupported/Eigen/LevenbergMarquardt>

#include "core/check.h"

namespace ingress::perception {
namespace {

// Parameters: centre (3), polar and azimuth angles of the normal, radius, and the tube radius
// through a logistic map onto [min, max] (see TorusFitOptions).
constexpr int kParameters = 7;

Eigen::Vector3d NormalOf(double polar, double azimuth) {
  return {std::sin(polar) * std::cos(azimuth), std::sin(polar) * std::sin(azimuth),
          std::cos(polar)};
}

class Parameterization {
 public:
  explicit Parameterization(const TorusFitOptions& o)
      : min_(o.min_tube_radius), max_(o.max_tube_radius) {}
  Torus FromParameters(const Eigen::VectorXd& x) const {
    Torus t;
    t.centre = x.head<3>();
    t.normal = NormalOf(x[3], x[4]);
    t.radius = x[5];
    t.tube_radius = min_ + (max_ - min_) / (1 + std::exp(-x[6]));
    if (t.normal.z() < 0) t.normal = -t.normal;
    return t;
  }
  // d tube_radius / d x[6], of the logistic map in FromParameters.
  double TubeRadiusSlope(double x6) const {
    const double share = 1 / (1 + std::exp(-x6));
    return (max_ - min_) * share * (1 - share);
  }
  Eigen::VectorXd ToParameters(const Torus& t) const {
    Eigen::VectorXd x(kParameters);
    const Eigen::Vector3d n = t.normal.normalized();
    x.head<3>() = t.centre;
    x[3] = std::acos(std::clamp(n.z(), -1.0, 1.0));
    x[4] = std::atan2(n.y(), n.x());
    x[5] = t.radius;
    const double share = std::clamp((t.tube_radius - min_) / (max_ - min_), 0.01, 0.99);
    x[6] = std::log(share / (1 - share));
    return x;
  }

 private:
  double min_, max_;
};

// Below this |grad d . u| a ray is taken as tangent to the surface: no Newton step along it.
constexpr double kMinIncidence = 1e-3;

// A point's residual: its depth seen from the viewpoint, or its distance.
double Residual(const Torus& t, const Eigen::Vector3d& p,
                const std::optional<Eigen::Vector3d>& viewpoint) {
  return viewpoint ? NearSurfaceDepth(t, p, *viewpoint).depth : t.Distance(p);
}

// The residuals and their Jacobian (DistanceGradient or NearSurfaceDepthGradient, chained through
// the parameterization).
struct Residuals : Eigen::DenseFunctor<double> {
  Residuals(const std::vector<Eigen::Vector3d>& points, const Parameterization& map,
            const std::optional<Eigen::Vector3d>& viewpoint)
      : DenseFunctor<double>(kParameters, static_cast<int>(points.size())),
        points_(points),
        map_(map),
        viewpoint_(viewpoint) {}
  int operator()(const InputType& x, ValueType& f) const {
    const Torus t = map_.FromParameters(x);
    if (viewpoint_) {
      hits_.resize(points_.size());
      hits_at_ = x;
    }
    for (std::size_t i = 0; i < points_.size(); ++i) {
      if (viewpoint_) {
        hits_[i] = NearSurfaceDepth(t, points_[i], *viewpoint_);
        f[static_cast<int>(i)] = hits_[i].depth;
      } else {
        f[static_cast<int>(i)] = t.Distance(points_[i]);
      }
    }
    return 0;
  }
  int df(const InputType& x, JacobianType& jacobian) const {
    const double polar = x[3], azimuth = x[4];
    const Eigen::Vector3d dn_dpolar(std::cos(polar) * std::cos(azimuth),
                                    std::cos(polar) * std::sin(azimuth), -std::sin(polar));
    const Eigen::Vector3d dn_dazimuth(-std::sin(polar) * std::sin(azimuth),
                                      std::sin(polar) * std::cos(azimuth), 0);
    const double dt_dx6 = map_.TubeRadiusSlope(x[6]);
    // The normal as the angles give it, unflipped, so that its derivatives are these (the sign
    // of n does not change d).
    Torus t = map_.FromParameters(x);
    t.normal = NormalOf(polar, azimuth);
    // Levenberg-Marquardt takes the Jacobian where it last evaluated the residuals (the start, or
    // the step it accepted): the hits are those. The flipped normal above meets the same surface.
    const bool cached = viewpoint_ && hits_at_.size() == x.size() && hits_at_ == x;
    for (std::size_t i = 0; i < points_.size(); ++i) {
      const int row = static_cast<int>(i);
      const Eigen::Vector3d& p = points_[i];
      const TorusDistanceGradient g =
          !viewpoint_ ? DistanceGradient(t, p)
                      : NearSurfaceDepthGradient(
                            t, cached ? hits_[i] : NearSurfaceDepth(t, p, *viewpoint_));
      jacobian.block<1, 3>(row, 0) = g.centre.transpose();
      jacobian(row, 3) = g.normal.dot(dn_dpolar);
      jacobian(row, 4) = g.normal.dot(dn_dazimuth);
      jacobian(row, 5) = g.radius;
      jacobian(row, 6) = g.tube_radius * dt_dx6;
    }
    return 0;
  }
  const std::vector<Eigen::Vector3d>& points_;
  const Parameterization& map_;
  const std::optional<Eigen::Vector3d>& viewpoint_;
  // The last evaluation's hits from the viewpoint, one a point, and where it was (empty before
  // the first).
  mutable std::vector<NearSurfaceHit> hits_;
  mutable Eigen::VectorXd hits_at_;
};

// The points within `scale` times the outlier bounds of t.
std::vector<Eigen::Vector3d> Near(const std::vector<Eigen::Vector3d>& points, const Torus& t,
                                  const TorusFitOptions& o, double scale) {
  std::vector<Eigen::Vector3d> near;
  for (const Eigen::Vector3d& p : points) {
    bool kept = false;
    if (!o.viewpoint) {
      kept = std::abs(t.Distance(p)) <= scale * o.outlier_distance;
    } else {
      const NearSurfaceHit hit = NearSurfaceDepth(t, p, *o.viewpoint);
      kept = std::abs(hit.along) <= scale * o.ray_outlier &&
             (hit.meets || -hit.depth <= scale * o.outlier_distance);
    }
    if (kept) near.push_back(p);
  }
  return near;
}

}  // namespace

double Torus::Distance(const Eigen::Vector3d& p) const {
  const Eigen::Vector3d q = p - centre;
  const double along = q.dot(normal);
  const double across = (q - along * normal).norm();
  const double u = across - radius;
  return std::sqrt(u * u + along * along) - tube_radius;
}

TorusDistanceGradient DistanceGradient(const Torus& t, const Eigen::Vector3d& p) {
  // Below these (m) a point is taken to lie on the axis or on the tube's centreline, where the
  // distance is not differentiable; its derivatives there are those of a point just off it.
  constexpr double kMinRadial = 1e-9, kMinTube = 1e-9;
  const Eigen::Vector3d q = p - t.centre;
  const double a = q.dot(t.normal);
  const Eigen::Vector3d radial = q - a * t.normal;
  const double rho = std::max(radial.norm(), kMinRadial);
  const double u = rho - t.radius;
  const double s = std::max(std::sqrt(u * u + a * a), kMinTube);
  TorusDistanceGradient g;
  g.centre = -((u / rho) / s * radial + (a / s) * t.normal);
  g.normal = (a / s) * ((t.radius / rho) * radial + a * t.normal);
  g.radius = -u / s;
  return g;
}

NearSurfaceHit NearSurfaceDepth(const Torus& t, const Eigen::Vector3d& p,
                                const Eigen::Vector3d& viewpoint) {
  NearSurfaceHit out;
  const Eigen::Vector3d u = (p - viewpoint).normalized();
  // p's nearest centreline point k, and the centreline's direction there.
  const Eigen::Vector3d q = p - t.centre;
  Eigen::Vector3d radial = q - q.dot(t.normal) * t.normal;
  const double rho = radial.norm();
  radial = rho > 0 ? Eigen::Vector3d(radial / rho) : t.normal.unitOrthogonal();
  const Eigen::Vector3d k = t.centre + t.radius * radial;
  const Eigen::Vector3d tangent = t.normal.cross(radial).normalized();
  // The cylinder's cross-section: the ray and the tube's circle, projected along the centreline;
  // a length along the projected ray is `scale` times the length along the ray.
  Eigen::Vector3d to_k = k - p;
  to_k -= to_k.dot(tangent) * tangent;
  const Eigen::Vector3d across = u - u.dot(tangent) * tangent;
  const double scale = across.norm();
  const double m = scale > 0 ? to_k.dot(across) / scale : 0.0;  // to the closest approach
  const double h2 = std::max(to_k.squaredNorm() - m * m, 0.0);
  const double r2 = t.tube_radius * t.tube_radius;
  if (h2 > r2 || scale < kMinIncidence) {
    out.along = scale > 0 ? -m / scale : 0.0;
    out.surface = p - out.along * u;
    out.depth = -(std::sqrt(h2) - t.tube_radius);
    return out;
  }
  // How far p lies beyond the cylinder's near side along the ray, then a Newton step on
  // d(p - along u) = 0; a step that leaves the tube's reach keeps the cylinder's.
  const double cylinder = (std::sqrt(r2 - h2) - m) / scale;
  auto incidence = [&](double a) { return -DistanceGradient(t, p - a * u).centre.dot(u); };
  double along = cylinder;
  if (const double slope = incidence(along); std::abs(slope) >= kMinIncidence) {
    along += t.Distance(p - along * u) / slope;
  }
  // A ray that grazes the tube has its two roots close together, and Newton may land on the one
  // where it leaves: the cylinder's root stands then, as it does for a step out of the tube's
  // reach.
  out.incidence = incidence(along);
  if (!std::isfinite(along) || std::abs(along - cylinder) > t.tube_radius || out.incidence >= 0) {
    along = cylinder;
    out.incidence = incidence(along);
    if (out.incidence >= 0) {  // grazing: as a ray that passes it by nothing
      out.along = along;
      out.surface = p - along * u;
      out.depth = 0;
      return out;
    }
  }
  out.meets = true;
  out.along = along;
  out.surface = p - along * u;
  out.depth = along * std::abs(out.incidence);
  return out;
}

TorusDistanceGradient NearSurfaceDepthGradient(const Torus& t, const NearSurfaceHit& hit) {
  TorusDistanceGradient g = DistanceGradient(t, hit.surface);
  g.centre = -g.centre;
  g.normal = -g.normal;
  g.radius = -g.radius;
  g.tube_radius = -g.tube_radius;
  return g;
}

double TruncatedCost(const std::vector<Eigen::Vector3d>& points, const Torus& t,
                     const TorusFitOptions& options) {
  const double bound = options.outlier_distance * options.outlier_distance;
  double cost = 0;
  for (const Eigen::Vector3d& p : points)
    cost += std::min(std::pow(Residual(t, p, options.viewpoint), 2), bound);
  return cost;
}

namespace {

TorusFit FitInRounds(const std::vector<Eigen::Vector3d>& points, const Torus& initial,
                     const TorusFitOptions& options) {
  const Parameterization map(options);
  TorusFit fit;
  fit.torus = initial;
  fit.torus.tube_radius =
      std::clamp(initial.tube_radius, options.min_tube_radius, options.max_tube_radius);
  // The first round starts from a rough guess: it takes the points within twice the outlier
  // bounds of it.
  std::vector<Eigen::Vector3d> kept = Near(points, fit.torus, options, 2);
  for (int round = 0; round < options.rounds && kept.size() >= kParameters; ++round) {
    Residuals residuals(kept, map, options.viewpoint);
    Eigen::LevenbergMarquardt<Residuals> solver(residuals);
    solver.setMaxfev(options.max_evaluations);
    Eigen::VectorXd x = map.ToParameters(fit.torus);
    const auto status = solver.minimize(x);
    fit.converged = status != Eigen::LevenbergMarquardtSpace::TooManyFunctionEvaluation &&
                    status != Eigen::LevenbergMarquardtSpace::ImproperInputParameters;
    fit.torus = map.FromParameters(x);
    std::vector<Eigen::Vector3d> inliers = Near(points, fit.torus, options, 1);
    const bool unchanged = inliers.size() == kept.size();
    kept = std::move(inliers);
    if (unchanged) break;
  }
  double sum_sq = 0;
  for (const Eigen::Vector3d& p : kept) {
    sum_sq += std::pow(Residual(fit.torus, p, options.viewpoint), 2);
  }
  fit.points = static_cast<int>(kept.size());
  fit.rms = kept.empty() ? 0.0 : std::sqrt(sum_sq / static_cast<double>(kept.size()));
  return fit;
}

}  // namespace

TorusFit FitTorus(const std::vector<Eigen::Vector3d>& points, const Torus& initial,
                  const TorusFitOptions& options) {
  INGRESS_CHECK(options.min_tube_radius < options.max_tube_radius,
                "the tube radius bounds are ordered");
  if (!options.viewpoint) return FitInRounds(points, initial, options);
  // The depth's basin is the narrower (a ray that enters the tube in one guess passes beside it in
  // another): the distance's fit first, then the depth's from there.
  TorusFitOptions nearest = options;
  nearest.viewpoint.reset();
  return RefineFromViewpoint(points, FitInRounds(points, initial, nearest), options);
}

TorusFit RefineFromViewpoint(const std::vector<Eigen::Vector3d>& points, const TorusFit& nearest,
                             const TorusFitOptions& options) {
  INGRESS_CHECK(options.viewpoint, "a fit along rays needs the viewpoint");
  TorusFit fit = FitInRounds(points, nearest.torus, options);
  // The depth's fit undoes where the range noise moved the first one; moved farther than the
  // noise's bound, it has strayed on a short arc (on the accuracy suite, 61 mm off with 44 % of
  // the rim in view, where the first was 16 mm off): the first stands.
  if ((fit.torus.centre - nearest.torus.centre).norm() > options.ray_outlier) return nearest;
  return fit;
}

}  // namespace ingress::perception
