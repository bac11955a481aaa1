// The torus fit against tori known in closed form: points on the upper half of a tube, with and
// without noise and outliers, from a rough start; and along rays, the near side of a rim seen
// from beside the vehicle with range noise along each ray.
#include "perception/internal/torus_fit.h"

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

// A viewpoint beside the wheel of Wheel(): 1.9 m away toward -y and 0.45 m above its centre, as
// the accuracy suite's passenger-side views see the driver's wheel.
Eigen::Vector3d BesideTheWheel() { return Wheel().centre + Eigen::Vector3d(-0.3, -1.85, 0.45); }

// The surface point at rim angle a and tube angle s, with its outward normal.
struct SurfacePoint {
  Eigen::Vector3d at, outward;
};
SurfacePoint OnSurface(const Torus& t, double a, double s) {
  const Eigen::Vector3d u = t.normal.unitOrthogonal();
  const Eigen::Vector3d v = t.normal.cross(u);
  const Eigen::Vector3d radial = std::cos(a) * u + std::sin(a) * v;
  const Eigen::Vector3d out = std::cos(s) * radial + std::sin(s) * t.normal;
  return {t.centre + t.radius * radial + t.tube_radius * out, out};
}

// What a sensor at `viewpoint` sees of the rim's half nearest it: the surface facing it, each
// point moved along its ray by range noise of `sigma`, bounded at 3 sigma (a Hokuyo's).
std::vector<Eigen::Vector3d> NearHalfAlongRays(const Torus& t, const Eigen::Vector3d& viewpoint,
                                               double sigma, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> noise(0.0, sigma);
  std::vector<Eigen::Vector3d> points;
  for (double a = 0; a < 2 * std::numbers::pi; a += 0.02) {
    for (double s = 0; s < 2 * std::numbers::pi; s += 0.2) {
      const SurfacePoint x = OnSurface(t, a, s);
      const Eigen::Vector3d to_sensor = viewpoint - x.at;
      const Eigen::Vector3d rim = x.at - t.centre;
      if (x.outward.dot(to_sensor) <= 0 || rim.dot(to_sensor) <= 0) continue;
      const Eigen::Vector3d ray = -to_sensor.normalized();
      points.push_back(x.at + std::clamp(noise(rng), -3 * sigma, 3 * sigma) * ray);
    }
  }
  return points;
}

TEST(TorusFitTest, TheDepthIsBelowTheSurfaceTheRayEnters) {
  const Torus t = Wheel();
  const Eigen::Vector3d viewpoint = BesideTheWheel();
  int seen = 0;
  for (double a = 0; a < 2 * std::numbers::pi; a += 0.1) {
    for (double s = 0; s < 2 * std::numbers::pi; s += 0.25) {
      const SurfacePoint x = OnSurface(t, a, s);
      const Eigen::Vector3d ray = (x.at - viewpoint).normalized();
      // Facing the sensor, not grazing: a ray 5 mm either side of the surface still meets it.
      const double incidence = x.outward.dot(-ray);
      if (incidence < 0.5) continue;
      ++seen;
      for (const double along : {-0.005, 0.0, 0.005}) {
        const NearSurfaceHit hit = NearSurfaceDepth(t, x.at + along * ray, viewpoint);
        ASSERT_TRUE(hit.meets) << "rim angle " << a << ", tube angle " << s;
        EXPECT_NEAR((hit.surface - x.at).norm(), 0, 1e-7)
            << "rim angle " << a << ", tube angle " << s;
        EXPECT_NEAR(hit.depth, along * incidence, 1e-7);
      }
    }
  }
  EXPECT_GT(seen, 100);
}

TEST(TorusFitTest, ARayBesideTheTubeIsAsDeepAsMinusHowFarItPasses) {
  const Torus t = Wheel();
  const Eigen::Vector3d radial = t.normal.unitOrthogonal();
  // In the tube's cross-section, 4 mm outside it, looking along the wheel's axis.
  const Eigen::Vector3d p = t.centre + (t.radius + t.tube_radius + 0.004) * radial;
  const NearSurfaceHit hit = NearSurfaceDepth(t, p, p + t.normal);
  EXPECT_FALSE(hit.meets);
  EXPECT_NEAR(hit.depth, -0.004, 1e-12);
}

// The gradient against central differences of the depth, at points on the surface facing the
// sensor, where it is exact.
TEST(TorusFitTest, DepthGradientMatchesCentralDifferencesOnTheSurface) {
  const Torus t = Wheel();
  const Eigen::Vector3d viewpoint = BesideTheWheel();
  constexpr double kStep = 1e-6, kTolerance = 1e-6;
  auto depth = [&](const Torus& u, const Eigen::Vector3d& p) {
    return NearSurfaceDepth(u, p, viewpoint).depth;
  };
  int checked = 0;
  for (double a = 0; a < 2 * std::numbers::pi; a += 0.3) {
    for (double s = 0; s < 2 * std::numbers::pi; s += 0.5) {
      const SurfacePoint x = OnSurface(t, a, s);
      if (x.outward.dot((viewpoint - x.at).normalized()) < 0.3) continue;
      const NearSurfaceHit hit = NearSurfaceDepth(t, x.at, viewpoint);
      ASSERT_TRUE(hit.meets);
      ++checked;
      const TorusDistanceGradient g = NearSurfaceDepthGradient(t, hit);
      for (int axis = 0; axis < 3; ++axis) {
        Torus plus = t, minus = t;
        plus.centre[axis] += kStep, minus.centre[axis] -= kStep;
        EXPECT_NEAR(g.centre[axis], (depth(plus, x.at) - depth(minus, x.at)) / (2 * kStep),
                    kTolerance);
        plus = t, minus = t;
        plus.normal[axis] += kStep, minus.normal[axis] -= kStep;
        EXPECT_NEAR(g.normal[axis], (depth(plus, x.at) - depth(minus, x.at)) / (2 * kStep),
                    kTolerance);
      }
      Torus plus = t, minus = t;
      plus.radius += kStep, minus.radius -= kStep;
      EXPECT_NEAR(g.radius, (depth(plus, x.at) - depth(minus, x.at)) / (2 * kStep), kTolerance);
      plus = t, minus = t;
      plus.tube_radius += kStep, minus.tube_radius -= kStep;
      EXPECT_NEAR(g.tube_radius, (depth(plus, x.at) - depth(minus, x.at)) / (2 * kStep),
                  kTolerance);
    }
  }
  EXPECT_GT(checked, 30);
}

// The near half of a rim seen from beside it at 1.2 and 15.6 deg above its plane, with 1 cm range
// noise along the rays, from a start 2.4 cm off: fitted by the depth, the centre is within 3 mm
// (measured: at most 2.0 mm); by the distance to the nearest surface it slides 7-9 mm toward the
// sensor, as the accuracy suite's passenger-side Hokuyo views did.
TEST(TorusFitTest, FromTheViewpointTheNearHalfOfANoisyRimGivesItsCentre) {
  const Torus truth = Wheel();
  double worst_from_viewpoint = 0, best_nearest = INFINITY;
  for (const Eigen::Vector3d& offset :
       {Eigen::Vector3d(-0.3, -1.85, 0.45), Eigen::Vector3d(0.2, -1.85, 0.3)}) {
    const Eigen::Vector3d viewpoint = truth.centre + offset;
    for (std::uint64_t seed = 1; seed <= 3; ++seed) {
      const std::vector<Eigen::Vector3d> points = NearHalfAlongRays(truth, viewpoint, 0.01, seed);
      TorusFitOptions nearest;
      nearest.outlier_distance = 0.015;  // wheel.fit_outlier
      TorusFitOptions from_viewpoint = nearest;
      from_viewpoint.viewpoint = viewpoint;
      const TorusFit fit = FitTorus(points, RoughStart(truth), from_viewpoint);
      worst_from_viewpoint =
          std::max(worst_from_viewpoint, (fit.torus.centre - truth.centre).norm());
      const TorusFit by_nearest = FitTorus(points, RoughStart(truth), nearest);
      best_nearest = std::min(best_nearest, (by_nearest.torus.centre - truth.centre).norm());
    }
  }
  EXPECT_LT(worst_from_viewpoint, 0.003);
  EXPECT_GT(best_nearest, 0.006);
}

}  // namespace
}  // namespace ingress::perception
