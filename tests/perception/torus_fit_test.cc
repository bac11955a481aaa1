// The torus fit against tori known in closed form: points on the upper half of a tube, with and
// without noise and outliers, from a rough start.
#include "perception/torus_fit.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <numbers>
#include <random>

namespace ingress::perception {
namespace {

std::vector<Eigen::Vector3d> UpperSurface(const Torus& t, double noise, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> n(0.0, noise);
  Eigen::Vector3d u = t.normal.unitOrthogonal();
  const Eigen::Vector3d v = t.normal.cross(u);
  std::vector<Eigen::Vector3d> points;
  for (double a = 0; a < 2 * std::numbers::pi; a += 0.03) {
    const Eigen::Vector3d radial = std::cos(a) * u + std::sin(a) * v;
    for (double s = 0; s < 2 * std::numbers::pi; s += 0.3) {
      const Eigen::Vector3d out = std::cos(s) * radial + std::sin(s) * t.normal;
      if (out.z() < 0) continue;
      points.push_back(t.centre + t.radius * radial + t.tube_radius * out +
                       Eigen::Vector3d(n(rng), n(rng), n(rng)));
    }
  }
  return points;
}

Torus Wheel() {
  Torus t;
  t.centre = {0.2, 0.25, 1.1};
  const double phi = 50 * std::numbers::pi / 180;
  t.normal = {-std::sin(phi), 0, std::cos(phi)};
  t.radius = 0.173;
  t.tube_radius = 0.014;
  return t;
}

Torus RoughStart(const Torus& truth) {
  Torus start = truth;
  start.centre += Eigen::Vector3d(0.01, -0.01, 0.02);
  start.normal = Eigen::Vector3d(-0.7, 0.05, 0.75).normalized();
  start.radius = truth.radius + 0.01;
  start.tube_radius = 0.015;
  return start;
}

TEST(TorusFitTest, DistanceIsZeroOnTheSurfaceAndTubeRadiusOnTheCentreline) {
  const Torus t = Wheel();
  for (const Eigen::Vector3d& p : UpperSurface(t, 0.0, 1)) EXPECT_NEAR(t.Distance(p), 0, 1e-12);
  const Eigen::Vector3d on_centreline = t.centre + t.radius * t.normal.unitOrthogonal();
  EXPECT_NEAR(t.Distance(on_centreline), -t.tube_radius, 1e-12);
}

// The closed-form gradient against central differences of Distance, at points inside and outside
// the tube, above and below the wheel's plane.
TEST(TorusFitTest, DistanceGradientMatchesCentralDifferences) {
  const Torus t = Wheel();
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> offset(-0.25, 0.25);
  constexpr double kStep = 1e-6, kTolerance = 1e-6;
  for (int k = 0; k < 50; ++k) {
    const Eigen::Vector3d p = t.centre + Eigen::Vector3d(offset(rng), offset(rng), offset(rng));
    const TorusDistanceGradient g = DistanceGradient(t, p);
    for (int axis = 0; axis < 3; ++axis) {
      Torus plus = t, minus = t;
      plus.centre[axis] += kStep, minus.centre[axis] -= kStep;
      EXPECT_NEAR(g.centre[axis], (plus.Distance(p) - minus.Distance(p)) / (2 * kStep), kTolerance);
      plus = t, minus = t;
      plus.normal[axis] += kStep, minus.normal[axis] -= kStep;  // Distance takes n as given
      EXPECT_NEAR(g.normal[axis], (plus.Distance(p) - minus.Distance(p)) / (2 * kStep), kTolerance);
    }
    Torus plus = t, minus = t;
    plus.radius += kStep, minus.radius -= kStep;
    EXPECT_NEAR(g.radius, (plus.Distance(p) - minus.Distance(p)) / (2 * kStep), kTolerance);
  }
}

TEST(TorusFitTest, RecoversAnExactTorusFromARoughStart) {
  const Torus truth = Wheel();
  const TorusFit fit = FitTorus(UpperSurface(truth, 0.0, 1), RoughStart(truth), {});
  EXPECT_TRUE(fit.converged);
  EXPECT_NEAR((fit.torus.centre - truth.centre).norm(), 0, 1e-4);
  EXPECT_NEAR(fit.torus.normal.dot(truth.normal), 1, 1e-6);
  EXPECT_NEAR(fit.torus.radius, truth.radius, 1e-4);
  EXPECT_NEAR(fit.torus.tube_radius, truth.tube_radius, 1e-4);
  EXPECT_LT(fit.rms, 1e-5);
}

TEST(TorusFitTest, NoiseAndOutliersLeaveMillimetres) {
  const Torus truth = Wheel();
  auto points = UpperSurface(truth, 0.002, 2);
  // A spoke's worth of points inside the rim.
  for (double s = 0.03; s < 0.15; s += 0.002)
    points.push_back(truth.centre + s * truth.normal.unitOrthogonal());
  const TorusFit fit = FitTorus(points, RoughStart(truth), {});
  EXPECT_LT((fit.torus.centre - truth.centre).norm(), 0.002);
  EXPECT_NEAR(2 * fit.torus.radius, 2 * truth.radius, 0.002);
  EXPECT_GT(fit.torus.normal.dot(truth.normal), std::cos(0.5 * std::numbers::pi / 180));
  EXPECT_NEAR(fit.torus.tube_radius, truth.tube_radius, 0.002);
}

}  // namespace
}  // namespace ingress::perception
