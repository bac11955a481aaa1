#include "perception/internal/stray_points.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <map>
#include <numeric>
#include <random>
#include <set>
#include <utility>
#include <vector>

namespace ingress::perception {
namespace {

using PointCloud = pcl::PointCloud<pcl::PointXYZ>;

GroundConfig Squares(double cell, int min_points, double share) {
  GroundConfig config;
  config.cluster_cell = cell;
  config.cluster_cell_min_points = min_points;
  config.min_cluster_share = share;
  return config;
}

// `count` points spread over the square whose lower corner is (x, y), 0.5 m wide.
void AddSquare(PointCloud& cloud, double x, double y, int count) {
  for (int i = 0; i < count; ++i) {
    const double f = (i + 0.5) / count;
    cloud.push_back(
        pcl::PointXYZ(static_cast<float>(x + 0.5 * f), static_cast<float>(y + 0.25), 1.0f));
  }
}

// The oracle: squares by brute force, clusters by union-find over every pair of dense squares
// that touch (8-neighbours), the kept squares by checking every square against every kept one.
std::vector<bool> BruteForceKept(const PointCloud& cloud, const GroundConfig& config) {
  using Cell = std::pair<long, long>;
  std::map<Cell, int> count;
  std::vector<Cell> cell_of;
  for (const auto& p : cloud) {
    const Cell c{static_cast<long>(std::floor(p.x / config.cluster_cell)),
                 static_cast<long>(std::floor(p.y / config.cluster_cell))};
    ++count[c];
    cell_of.push_back(c);
  }
  std::vector<Cell> dense;
  for (const auto& [c, n] : count) {
    if (n >= config.cluster_cell_min_points) dense.push_back(c);
  }
  std::vector<std::size_t> parent(dense.size());
  std::iota(parent.begin(), parent.end(), 0);
  const auto root = [&](std::size_t i) {
    while (parent[i] != i) i = parent[i];
    return i;
  };
  const auto touch = [](const Cell& a, const Cell& b) {
    return std::abs(a.first - b.first) <= 1 && std::abs(a.second - b.second) <= 1;
  };
  for (std::size_t i = 0; i < dense.size(); ++i) {
    for (std::size_t j = i + 1; j < dense.size(); ++j) {
      if (touch(dense[i], dense[j])) parent[root(i)] = root(j);
    }
  }
  std::map<std::size_t, int> total;
  for (std::size_t i = 0; i < dense.size(); ++i) total[root(i)] += count[dense[i]];
  int largest = 0;
  for (const auto& [r, n] : total) largest = std::max(largest, n);
  std::set<Cell> kept_dense;
  for (std::size_t i = 0; i < dense.size(); ++i) {
    if (total[root(i)] >= config.min_cluster_share * largest) kept_dense.insert(dense[i]);
  }
  std::vector<bool> kept;
  for (const Cell& c : cell_of) {
    bool near = dense.empty();
    for (const Cell& k : kept_dense) near = near || touch(c, k);
    kept.push_back(near);
  }
  return kept;
}

TEST(StrayPoints, IsolatedPointsGoAndTheClusterStays) {
  PointCloud cloud;
  AddSquare(cloud, 0.0, 0.0, 50);
  AddSquare(cloud, 0.5, 0.0, 50);
  cloud.push_back(pcl::PointXYZ(20, 20, 1));
  cloud.push_back(pcl::PointXYZ(-30, 5, 1));
  EXPECT_EQ(DropStrayPoints(cloud, Squares(0.5, 3, 0.01)), 2u);
  ASSERT_EQ(cloud.size(), 100u);
  EXPECT_EQ(cloud.width, 100u);
  for (const auto& p : cloud) EXPECT_LT(std::abs(p.x), 1.01f);
}

TEST(StrayPoints, TheSparseFringeOfAClusterStays) {
  PointCloud cloud;
  AddSquare(cloud, 0.0, 0.0, 50);
  AddSquare(cloud, 0.5, 0.0, 1);  // touches the dense square: kept
  AddSquare(cloud, 1.0, 0.0, 1);  // two squares away: dropped
  EXPECT_EQ(DropStrayPoints(cloud, Squares(0.5, 3, 0.01)), 1u);
}

TEST(StrayPoints, ASmallClusterGoesBesideALargeOne) {
  PointCloud cloud;
  AddSquare(cloud, 0.0, 0.0, 1000);
  AddSquare(cloud, 10.0, 0.0, 9);    // 0.9 % of the largest
  AddSquare(cloud, -10.0, 0.0, 10);  // 1 %: kept
  EXPECT_EQ(DropStrayPoints(cloud, Squares(0.5, 3, 0.01)), 9u);
  EXPECT_EQ(cloud.size(), 1010u);
  // A share of 0 keeps every dense cluster.
  PointCloud again;
  AddSquare(again, 0.0, 0.0, 1000);
  AddSquare(again, 10.0, 0.0, 9);
  EXPECT_EQ(DropStrayPoints(again, Squares(0.5, 3, 0.0)), 0u);
}

TEST(StrayPoints, NothingDenseKeepsEverything) {
  PointCloud cloud;
  for (int i = 0; i < 10; ++i) cloud.push_back(pcl::PointXYZ(static_cast<float>(3 * i), 0, 1));
  EXPECT_EQ(DropStrayPoints(cloud, Squares(0.5, 3, 0.01)), 0u);
  EXPECT_EQ(cloud.size(), 10u);
  PointCloud empty;
  EXPECT_EQ(DropStrayPoints(empty, Squares(0.5, 3, 0.01)), 0u);
}

TEST(StrayPoints, FarCoordinatesAreStrayNotUndefined) {
  constexpr float kMax = std::numeric_limits<float>::max();
  PointCloud cloud;
  AddSquare(cloud, 0.0, 0.0, 20);
  for (const auto& p : {pcl::PointXYZ(kMax, kMax, 1), pcl::PointXYZ(-kMax, 0, 1),
                        pcl::PointXYZ(1e30f, -1e30f, 1), pcl::PointXYZ(0, 1e10f, 1)}) {
    cloud.push_back(p);
  }
  EXPECT_EQ(DropStrayPoints(cloud, Squares(0.5, 3, 0.01)), 4u);
}

TEST(StrayPoints, MatchesTheBruteForceOracleOnRandomClouds) {
  std::mt19937 rng(7);
  for (int trial = 0; trial < 40; ++trial) {
    // Blobs of varied size and density among uniform scatter: every case (dense, fringe, small
    // cluster, stray) occurs.
    std::uniform_real_distribution<float> anywhere(-8, 8);
    std::normal_distribution<float> spread(0, 0.6f);
    std::uniform_int_distribution<int> blob_size(0, 400);
    PointCloud cloud;
    for (int blob = 0; blob < 4; ++blob) {
      const float cx = anywhere(rng), cy = anywhere(rng);
      for (int n = blob_size(rng); n > 0; --n) {
        cloud.push_back(pcl::PointXYZ(cx + spread(rng), cy + spread(rng), 1));
      }
    }
    for (int n = 0; n < 150; ++n) cloud.push_back(pcl::PointXYZ(anywhere(rng), anywhere(rng), 1));
    const GroundConfig config =
        Squares(0.4 + 0.05 * (trial % 5), 2 + trial % 4, 0.02 * (trial % 3));
    const std::vector<bool> expected = BruteForceKept(cloud, config);
    PointCloud expected_cloud;
    for (std::size_t i = 0; i < cloud.size(); ++i) {
      if (expected[i]) expected_cloud.push_back(cloud[i]);
    }
    PointCloud kept = cloud;
    EXPECT_EQ(DropStrayPoints(kept, config), cloud.size() - expected_cloud.size()) << trial;
    ASSERT_EQ(kept.size(), expected_cloud.size()) << trial;
    for (std::size_t i = 0; i < kept.size(); ++i) {
      EXPECT_EQ(kept[i].x, expected_cloud[i].x) << trial;
      EXPECT_EQ(kept[i].y, expected_cloud[i].y) << trial;
    }
  }
}

}  // namespace
}  // namespace ingress::perception
