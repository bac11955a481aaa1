// The ground plane with a prior on its tilt (PlaneWithTiltPrior) against two independent oracles:
// the plain least-squares plane where the points are many and spread (the prior must not matter),
// and a brute-force minimisation of the stated posterior, the sum of squared height residuals
// weighted per noise cell plus the prior's term, over a fine grid of slopes. The RANSAC search
// (FitHorizontalPlane) against the plane of the whole cloud and a floor of known height.
#include "perception/internal/horizontal_plane.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <iterator>
#include <limits>
#include <numbers>
#include <numeric>
#include <random>
#include <set>
#include <utility>
#include <vector>

namespace ingress::perception {
namespace {

constexpr double kDeg = std::numbers::pi / 180;

struct Patch {
  pcl::PointCloud<pcl::PointXYZ> cloud;
  std::vector<int> indices;
};

// Points z = slope_x x + slope_y y + 0.02 + noise over [x0, x1] x [y0, y1].
Patch SlopedPatch(double x0, double x1, double y0, double y1, double slope_x, double slope_y,
                  double sigma, int count, std::uint32_t seed) {
  Patch patch;
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> ux(x0, x1), uy(y0, y1);
  std::normal_distribution<double> noise(0.0, sigma);
  for (int i = 0; i < count; ++i) {
    const double x = ux(rng), y = uy(rng);
    patch.cloud.push_back(
        pcl::PointXYZ(static_cast<float>(x), static_cast<float>(y),
                      static_cast<float>(slope_x * x + slope_y * y + 0.02 + noise(rng))));
  }
  patch.indices.resize(patch.cloud.size());
  std::iota(patch.indices.begin(), patch.indices.end(), 0);
  return patch;
}

// `count` points uniform over [x0, x1] x [y0, y1] x [z0, z1], added to the cloud: clutter.
void AddClutter(pcl::PointCloud<pcl::PointXYZ>& cloud, double x0, double x1, double y0, double y1,
                double z0, double z1, int count, std::uint32_t seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> ux(x0, x1), uy(y0, y1), uz(z0, z1);
  for (int i = 0; i < count; ++i) {
    cloud.push_back(pcl::PointXYZ(static_cast<float>(ux(rng)), static_cast<float>(uy(rng)),
                                  static_cast<float>(uz(rng))));
  }
}

double SlopeX(const GroundPlane& plane) { return -plane.normal.x() / plane.normal.z(); }
double SlopeY(const GroundPlane& plane) { return -plane.normal.y() / plane.normal.z(); }

// The weight of one point's squared height residual: one measurement per occupied noise cell,
// of the given variance.
double PointWeight(const Patch& patch, const TiltPrior& prior, double variance) {
  std::set<std::pair<long, long>> cells;
  for (const auto& p : patch.cloud) {
    cells.insert({static_cast<long>(std::floor(p.x / prior.noise_cell)),
                  static_cast<long>(std::floor(p.y / prior.noise_cell))});
  }
  return static_cast<double>(cells.size()) / static_cast<double>(patch.cloud.size()) / variance;
}

// The posterior's negative logarithm at slopes (a, b), with the intercept at its optimum for
// them, written out directly from PlaneWithTiltPrior's contract.
double NegativeLogPosterior(const Patch& patch, const TiltPrior& prior, double weight, double a,
                            double b) {
  const double n = static_cast<double>(patch.cloud.size());
  double mean_r = 0;
  for (const auto& p : patch.cloud) mean_r += (p.z - a * p.x - b * p.y) / n;
  double sum = 0;
  for (const auto& p : patch.cloud) sum += std::pow(p.z - a * p.x - b * p.y - mean_r, 2);
  return 0.5 * weight * sum + 0.5 * (a * a + b * b) / (prior.sigma * prior.sigma);
}

// The plain least-squares residual variance the contract names.
double PlainVariance(const Patch& patch) {
  const GroundPlane plain = PlaneWithTiltPrior(patch.cloud, patch.indices, {1e3, 1e-3});
  double sum = 0;
  for (const auto& p : patch.cloud) {
    sum += std::pow(p.z - plain.HeightAt(p.x, p.y), 2);
  }
  return sum / static_cast<double>(patch.cloud.size());
}

TEST(HorizontalPlaneTest, WideGroundDecidesItsOwnTiltWhateverThePrior) {
  // 4 m x 4 m, tilted 2 deg in x and 1 deg in y, 5 mm noise: the points' information dwarfs a
  // 0.5 deg prior, so the plane is the least-squares one.
  const Patch patch =
      SlopedPatch(-2, 2, -2, 2, std::tan(2 * kDeg), std::tan(1 * kDeg), 0.005, 20000, 3);
  const GroundPlane plane = PlaneWithTiltPrior(patch.cloud, patch.indices, {0.5 * kDeg, 0.3});
  EXPECT_NEAR(std::atan(SlopeX(plane)), 2 * kDeg, 0.02 * kDeg);
  EXPECT_NEAR(std::atan(SlopeY(plane)), 1 * kDeg, 0.02 * kDeg);
  EXPECT_NEAR(plane.HeightAt(0, 0), 0.02, 0.0005);
  EXPECT_GT(plane.normal.z(), 0);
}

TEST(HorizontalPlaneTest, ANarrowStripIsTheMinimumOfThePosterior) {
  // What the Xtion's preset views see of the ground: a strip 0.5 m deep, 3.4-3.9 m out, here
  // tilted 3 deg across it (along x) by a systematic error, 1 cm noise.
  const Patch patch = SlopedPatch(3.4, 3.9, -1.2, 1.2, std::tan(3 * kDeg), 0, 0.01, 2000, 5);
  const TiltPrior prior{0.5 * kDeg, 0.3};
  const GroundPlane plane = PlaneWithTiltPrior(patch.cloud, patch.indices, prior);
  const GroundPlane plain = PlaneWithTiltPrior(patch.cloud, patch.indices, {1e3, 1e-3});
  // Without the prior the strip tips the plane by its own 3 deg; with it, much less.
  EXPECT_NEAR(std::atan(SlopeX(plain)), 3 * kDeg, 0.5 * kDeg);
  EXPECT_LT(std::abs(std::atan(SlopeX(plane))), 1.5 * kDeg);
  EXPECT_GT(SlopeX(plane), 0);

  // The oracle: the posterior over a grid of slopes 0.002 deg apart around the estimate.
  const double weight = PointWeight(patch, prior, PlainVariance(patch));
  double best_a = 0, best_b = 0, best = std::numeric_limits<double>::infinity();
  for (int i = -30; i <= 30; ++i) {
    for (int j = -30; j <= 30; ++j) {
      const double a = SlopeX(plane) + i * 0.002 * kDeg, b = SlopeY(plane) + j * 0.002 * kDeg;
      const double value = NegativeLogPosterior(patch, prior, weight, a, b);
      if (value < best) best = value, best_a = a, best_b = b;
    }
  }
  // The estimate is the grid's best node.
  EXPECT_NEAR(SlopeX(plane), best_a, 0.0015 * kDeg);
  EXPECT_NEAR(SlopeY(plane), best_b, 0.0015 * kDeg);
}

TEST(HorizontalPlaneTest, PointsOnOneSpotLeaveTheTiltToThePrior) {
  Patch patch;
  for (int i = 0; i < 5; ++i) patch.cloud.push_back(pcl::PointXYZ(1.0f, 2.0f, 0.03f));
  patch.indices = {0, 1, 2, 3, 4};
  const GroundPlane plane = PlaneWithTiltPrior(patch.cloud, patch.indices, {0.5 * kDeg, 0.3});
  EXPECT_NEAR(plane.normal.z(), 1, 1e-12);
  EXPECT_NEAR(plane.HeightAt(1, 2), 0.03, 1e-6);
}

// A plane found on an even subset of the cloud is the plane found on all of it (the oracle), and
// its inliers are the whole cloud's: a level floor's 60k points 5 mm noisy, among 40k scattered
// through the slab around it.
TEST(HorizontalPlaneTest, ASampledSearchFindsThePlaneOfTheWholeCloud) {
  Patch floor = SlopedPatch(-0.6, 0.6, -0.5, 0.5, 0, 0, 0.005, 60000, 3);
  AddClutter(floor.cloud, -0.6, 0.6, -0.5, 0.5, -0.2, 0.2, 40000, 4);
  const auto cloud = floor.cloud.makeShared();
  HorizontalPlaneSearch search{5 * kDeg, 0, 0.02, 500, 0, 0, 0};
  const auto whole = FitHorizontalPlane(cloud, search);
  search.max_sample_points = 2000;
  const auto sampled = FitHorizontalPlane(cloud, search);
  ASSERT_TRUE(whole && sampled);
  EXPECT_NEAR(sampled->plane.HeightAt(0, 0), whole->plane.HeightAt(0, 0), 1e-3);
  EXPECT_NEAR(sampled->plane.HeightAt(0, 0), 0.02, 1e-3);
  EXPECT_LT(std::acos(sampled->plane.normal.dot(whole->plane.normal)), 0.2 * kDeg);
  // Every point of the cloud within the threshold of the plane is an inlier, not the subset's.
  int near = 0;
  for (const auto& p : cloud->points) {
    near += std::abs(sampled->plane.Distance(p.getVector3fMap().cast<double>())) <= 0.02;
  }
  EXPECT_GT(static_cast<int>(sampled->inliers.size()), 55000);
  EXPECT_NEAR(static_cast<double>(sampled->inliers.size()), near, 0.01 * near);
}

// The refit settles on the level surface: a floor and, beside it, a step 4.2 cm up (as far as the
// golf cart's sill lies below its floor) that the sampled plane, tilted across both, takes in
// part; refitted to its own inliers until they stay the same, the plane is the floor's, and
// without the refits it is not. (A step of 3 cm up still tips it by 1.4 deg: within twice the
// threshold, a plane can hold both.)
TEST(HorizontalPlaneTest, RefittingToItsOwnInliersSettlesOnTheFloor) {
  Patch scene = SlopedPatch(-0.5, 0.5, -0.6, 0.2, 0, 0, 0.003, 40000, 5);
  const Patch step = SlopedPatch(-0.5, 0.5, 0.2, 0.35, 0, 0, 0.003, 8000, 6);
  for (const auto& p : step.cloud) scene.cloud.push_back(pcl::PointXYZ(p.x, p.y, p.z + 0.042f));
  const auto cloud = scene.cloud.makeShared();
  HorizontalPlaneSearch search{5 * kDeg, 2 * kDeg, 0.02, 500, 0, 0.02, 3};
  const auto fit = FitHorizontalPlane(cloud, search);
  ASSERT_TRUE(fit);
  EXPECT_LT(std::acos(fit->plane.normal.z()), 0.1 * kDeg);
  EXPECT_NEAR(fit->plane.HeightAt(0, -0.2), 0.02, 1e-3);
  search.refit_rounds = 0;
  const auto once = FitHorizontalPlane(cloud, search);
  ASSERT_TRUE(once);
  EXPECT_GT(std::acos(once->plane.normal.z()), 0.3 * kDeg);
}

// The points a refitted plane was fitted to (its band, FittedPoints) are the ground's, whichever
// points RANSAC drew: with subsets of different sizes, and so different draws, the bands are the
// points within the threshold of one plane, and nearly the same ones (the view's ground, issue 35).
// Unrefitted, the band is the RANSAC inliers themselves.
TEST(HorizontalPlaneTest, ARefittedBandIsTheGroundsWhateverTheDraw) {
  Patch ground = SlopedPatch(-1.5, 1.5, -1.0, 1.0, 0, 0, 0.004, 50000, 7);
  AddClutter(ground.cloud, -1.5, 1.5, -1.0, 1.0, -0.1, 0.1, 30000, 8);
  const auto cloud = ground.cloud.makeShared();
  HorizontalPlaneSearch search{15 * kDeg, 0, 0.01, 1000, 0, 0.01, 3};
  std::vector<std::vector<int>> bands;
  for (const int subset : {0, 10000, 3000}) {
    search.max_sample_points = subset;
    const auto fit = FitHorizontalPlane(cloud, search);
    ASSERT_TRUE(fit) << subset;
    int near = 0;
    for (const auto& p : cloud->points) {
      near += std::abs(fit->plane.Distance(p.getVector3fMap().cast<double>())) <= 0.01;
    }
    EXPECT_NEAR(static_cast<double>(fit->FittedPoints().size()), near, 0.002 * near) << subset;
    bands.push_back(fit->FittedPoints());
  }
  for (std::size_t k = 1; k < bands.size(); ++k) {
    std::vector<int> shared;
    std::set_intersection(bands[0].begin(), bands[0].end(), bands[k].begin(), bands[k].end(),
                          std::back_inserter(shared));
    EXPECT_GT(static_cast<double>(shared.size()), 0.995 * static_cast<double>(bands[0].size()));
  }
  search.refit_rounds = 0;
  search.max_sample_points = 10000;
  const auto once = FitHorizontalPlane(cloud, search);
  ASSERT_TRUE(once);
  EXPECT_TRUE(once->refitted.empty());
  EXPECT_EQ(once->FittedPoints(), once->inliers);
}

}  // namespace
}  // namespace ingress::perception
