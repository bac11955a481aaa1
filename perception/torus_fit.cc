#include "perception/torus_fit.h"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <unsupported/Eigen/LevenbergMarquardt>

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

// The residuals and their Jacobian (DistanceGradient, chained through the parameterization).
struct Residuals : Eigen::DenseFunctor<double> {
  Residuals(const std::vector<Eigen::Vector3d>& points, const Parameterization& map)
      : DenseFunctor<double>(kParameters, static_cast<int>(points.size())),
        points_(points),
        map_(map) {}
  int operator()(const InputType& x, ValueType& f) const {
    const Torus t = map_.FromParameters(x);
    for (std::size_t i = 0; i < points_.size(); ++i)
      f[static_cast<int>(i)] = t.Distance(points_[i]);
    return 0;
  }
  int df(const InputType& x, JacobianType& jacobian) const {
    const double polar = x[3], azimuth = x[4], radius = x[5];
    const Eigen::Vector3d n = NormalOf(polar, azimuth);  // the sign of n does not change d
    const Eigen::Vector3d dn_dpolar(std::cos(polar) * std::cos(azimuth),
                                    std::cos(polar) * std::sin(azimuth), -std::sin(polar));
    const Eigen::Vector3d dn_dazimuth(-std::sin(polar) * std::sin(azimuth),
                                      std::sin(polar) * std::cos(azimuth), 0);
    const double dt_dx6 = map_.TubeRadiusSlope(x[6]);
    Torus t;
    t.centre = x.head<3>();
    t.normal = n;
    t.radius = radius;
    for (std::size_t i = 0; i < points_.size(); ++i) {
      const TorusDistanceGradient g = DistanceGradient(t, points_[i]);
      const int row = static_cast<int>(i);
      jacobian.block<1, 3>(row, 0) = g.centre.transpose();
      jacobian(row, 3) = g.normal.dot(dn_dpolar);
      jacobian(row, 4) = g.normal.dot(dn_dazimuth);
      jacobian(row, 5) = g.radius;
      jacobian(row, 6) = -dt_dx6;
    }
    return 0;
  }
  const std::vector<Eigen::Vector3d>& points_;
  const Parameterization& map_;
};

std::vector<Eigen::Vector3d> Near(const std::vector<Eigen::Vector3d>& points, const Torus& t,
                                  double distance) {
  std::vector<Eigen::Vector3d> near;
  for (const Eigen::Vector3d& p : points) {
    if (std::abs(t.Distance(p)) <= distance) near.push_back(p);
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

TorusFit FitTorus(const std::vector<Eigen::Vector3d>& points, const Torus& initial,
                  const TorusFitOptions& options) {
  assert(options.min_tube_radius < options.max_tube_radius);
  const Parameterization map(options);
  TorusFit fit;
  fit.torus = initial;
  fit.torus.tube_radius =
      std::clamp(initial.tube_radius, options.min_tube_radius, options.max_tube_radius);
  // The first round starts from a rough guess: it takes the points within twice the outlier
  // distance of it.
  std::vector<Eigen::Vector3d> kept = Near(points, fit.torus, 2 * options.outlier_distance);
  for (int round = 0; round < options.rounds && kept.size() >= kParameters; ++round) {
    Residuals residuals(kept, map);
    Eigen::LevenbergMarquardt<Residuals> solver(residuals);
    solver.setMaxfev(options.max_evaluations);
    Eigen::VectorXd x = map.ToParameters(fit.torus);
    const auto status = solver.minimize(x);
    fit.converged = status != Eigen::LevenbergMarquardtSpace::TooManyFunctionEvaluation &&
                    status != Eigen::LevenbergMarquardtSpace::ImproperInputParameters;
    fit.torus = map.FromParameters(x);
    std::vector<Eigen::Vector3d> inliers = Near(points, fit.torus, options.outlier_distance);
    const bool unchanged = inliers.size() == kept.size();
    kept = std::move(inliers);
    if (unchanged) break;
  }
  double sum_sq = 0;
  for (const Eigen::Vector3d& p : kept) sum_sq += std::pow(fit.torus.Distance(p), 2);
  fit.points = static_cast<int>(kept.size());
  fit.rms = kept.empty() ? 0.0 : std::sqrt(sum_sq / static_cast<double>(kept.size()));
  return fit;
}

}  // namespace ingress::perception
