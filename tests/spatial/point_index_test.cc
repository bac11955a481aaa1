#include "spatial/point_index.h"

#include <gtest/gtest.h>
#include <pcl/features/normal_3d.h>
#include <pcl/point_types.h>
#include <pcl/search/kdtree.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <utility>
#include <vector>

#include "spatial/indexed_search.h"
#include "spatial/nearest_point_correspondences.h"

namespace ingress::spatial {
namespace {

// Points on a 2 cm grid over a 1 m square, jittered, plus a few off it: a voxelized surface's
// density, with exact grid ties taken out by the jitter.
pcl::PointCloud<pcl::PointXYZ> Cloud(unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> jitter(-0.004f, 0.004f);
  pcl::PointCloud<pcl::PointXYZ> cloud;
  for (int i = 0; i < 50; ++i) {
    for (int j = 0; j < 50; ++j) {
      const auto x = static_cast<float>(i), y = static_cast<float>(j);
      cloud.push_back(pcl::PointXYZ(0.02f * x + jitter(rng), 0.02f * y + jitter(rng),
                                    0.1f * std::sin(0.1f * x) + jitter(rng)));
    }
  }
  return cloud;
}

// The brute-force answer: every point within `radius` (strictly), nearest first, ties by index.
std::vector<std::pair<float, int>> BruteWithin(const pcl::PointCloud<pcl::PointXYZ>& cloud,
                                               const Eigen::Vector3f& p, double radius) {
  std::vector<std::pair<float, int>> found;
  const auto bound = static_cast<float>(radius * radius);
  for (std::size_t i = 0; i < cloud.size(); ++i) {
    const Eigen::Vector3f d = cloud[i].getVector3fMap() - p;
    const float squared = d.x() * d.x() + d.y() * d.y() + d.z() * d.z();
    if (std::isfinite(squared) && squared < bound) found.emplace_back(squared, static_cast<int>(i));
  }
  std::sort(found.begin(), found.end());
  return found;
}

TEST(PointIndexTest, NearestWithinTheBoundMatchesABruteForceSearch) {
  const pcl::PointCloud<pcl::PointXYZ> cloud = Cloud(1);
  const PointIndex index(cloud);
  ASSERT_EQ(index.size(), cloud.size());
  std::mt19937 rng(2);
  std::uniform_real_distribution<float> coordinate(-0.1f, 1.1f), height(-0.12f, 0.12f);
  int found = 0;
  for (int q = 0; q < 500; ++q) {
    const Eigen::Vector3f p(coordinate(rng), coordinate(rng), height(rng));
    const double bound = 0.03 * 0.03;
    const auto brute = BruteWithin(cloud, p, std::numeric_limits<float>::max());
    const auto [match, squared] = index.Nearest(p, bound);
    if (brute.front().first <= bound) {
      ++found;
      EXPECT_EQ(match, brute.front().second);
      EXPECT_FLOAT_EQ(squared, brute.front().first);
    } else {
      EXPECT_EQ(match, -1);
    }
  }
  EXPECT_GT(found, 50);  // both branches were exercised
  EXPECT_LT(found, 450);
}

TEST(PointIndexTest, APointExactlyAtTheBoundIsFound) {
  pcl::PointCloud<pcl::PointXYZ> cloud;
  cloud.push_back(pcl::PointXYZ(0.5f, 0, 0));
  const PointIndex index(cloud);
  EXPECT_EQ(index.Nearest(Eigen::Vector3f::Zero(), 0.25).first, 0);
  EXPECT_EQ(index.Nearest(Eigen::Vector3f::Zero(), 0.2499).first, -1);
}

TEST(PointIndexTest, WithinRadiusIsTheBruteForceSetNearestFirst) {
  const pcl::PointCloud<pcl::PointXYZ> cloud = Cloud(3);
  const PointIndex index(cloud);
  std::vector<int> indices;
  std::vector<float> squared;
  for (std::size_t q = 0; q < cloud.size(); q += 37) {
    const Eigen::Vector3f p = cloud[q].getVector3fMap();
    const auto brute = BruteWithin(cloud, p, 0.05);
    ASSERT_EQ(index.WithinRadius(p, 0.05, indices, squared), static_cast<int>(brute.size()));
    ASSERT_GT(brute.size(), 5u);
    for (std::size_t k = 0; k < brute.size(); ++k) {
      EXPECT_EQ(indices[k], brute[k].second);
      EXPECT_FLOAT_EQ(squared[k], brute[k].first);
    }
    // In the tree's order: the same set.
    index.WithinRadius(p, 0.05, indices, squared, /*nearest_first=*/false);
    std::vector<int> sorted = indices;
    std::sort(sorted.begin(), sorted.end());
    std::vector<int> expected;
    for (const auto& b : brute) expected.push_back(b.second);
    std::sort(expected.begin(), expected.end());
    EXPECT_EQ(sorted, expected);
  }
}

TEST(PointIndexTest, KNearestIsTheBruteForceFirstK) {
  const pcl::PointCloud<pcl::PointXYZ> cloud = Cloud(4);
  const PointIndex index(cloud);
  std::vector<int> indices;
  std::vector<float> squared;
  const Eigen::Vector3f p(0.31f, 0.47f, 0.05f);
  const auto brute = BruteWithin(cloud, p, std::numeric_limits<float>::max());
  ASSERT_EQ(index.KNearest(p, 7, indices, squared), 7);
  for (int k = 0; k < 7; ++k) EXPECT_EQ(indices[k], brute[k].second);
  // More than there are: every point.
  pcl::PointCloud<pcl::PointXYZ> three;
  for (int i = 0; i < 3; ++i) three.push_back(cloud[i]);
  EXPECT_EQ(PointIndex(three).KNearest(p, 10, indices, squared), 3);
}

TEST(PointIndexTest, NonFinitePointsAreNeverFoundAndIndicesStayTheCloudsOwn) {
  pcl::PointCloud<pcl::PointXYZ> cloud;
  const float nan = std::numeric_limits<float>::quiet_NaN();
  cloud.push_back(pcl::PointXYZ(nan, 0, 0));
  cloud.push_back(pcl::PointXYZ(1, 0, 0));
  cloud.push_back(pcl::PointXYZ(0, std::numeric_limits<float>::infinity(), 0));
  cloud.push_back(pcl::PointXYZ(2, 0, 0));
  const PointIndex index(cloud);
  EXPECT_EQ(index.size(), 2u);
  EXPECT_EQ(index.Nearest(Eigen::Vector3f(1.9f, 0, 0), 1).first, 3);
  EXPECT_EQ(index.Nearest(Eigen::Vector3f(nan, 0, 0), 1).first, -1);  // a query not finite
  // Over a subset of the cloud: answers are still the cloud's indices.
  const PointIndex subset(cloud, std::vector<int>{0, 3});
  EXPECT_EQ(subset.size(), 1u);
  EXPECT_EQ(subset.Nearest(Eigen::Vector3f(1, 0, 0), 10).first, 3);
}

TEST(PointIndexTest, AnEmptyIndexFindsNothing) {
  const PointIndex index{pcl::PointCloud<pcl::PointXYZ>()};
  std::vector<int> indices{1};
  std::vector<float> squared{1};
  EXPECT_TRUE(index.empty());
  EXPECT_EQ(index.Nearest(Eigen::Vector3f::Zero(), 1e9).first, -1);
  EXPECT_EQ(index.WithinRadius(Eigen::Vector3f::Zero(), 1, indices, squared), 0);
  EXPECT_TRUE(indices.empty());
  EXPECT_EQ(index.KNearest(Eigen::Vector3f::Zero(), 3, indices, squared), 0);
}

// PCL's NormalEstimation with IndexedSearch gives bit for bit the normals it gives with its own
// (unsorted) k-d tree: the same neighbours in the same order.
TEST(IndexedSearchTest, NormalsAreThoseOfPclsOwnTree) {
  const pcl::PointCloud<pcl::PointXYZ>::Ptr cloud(new pcl::PointCloud<pcl::PointXYZ>(Cloud(5)));
  auto normals = [&](pcl::search::Search<pcl::PointXYZ>::Ptr search) {
    pcl::NormalEstimation<pcl::PointXYZ, pcl::Normal> estimation;
    if (search) estimation.setSearchMethod(search);
    estimation.setInputCloud(cloud);
    estimation.setRadiusSearch(0.05);
    pcl::PointCloud<pcl::Normal> out;
    estimation.compute(out);
    return out;
  };
  const pcl::PointCloud<pcl::Normal> pcl_own = normals(nullptr);
  const pcl::PointCloud<pcl::Normal> indexed =
      normals(pcl::make_shared<IndexedSearch<pcl::PointXYZ>>());
  ASSERT_EQ(pcl_own.size(), indexed.size());
  for (std::size_t i = 0; i < pcl_own.size(); ++i) {
    EXPECT_EQ(pcl_own[i].normal_x, indexed[i].normal_x) << i;
    EXPECT_EQ(pcl_own[i].normal_y, indexed[i].normal_y) << i;
    EXPECT_EQ(pcl_own[i].normal_z, indexed[i].normal_z) << i;
    EXPECT_EQ(pcl_own[i].curvature, indexed[i].curvature) << i;
  }
}

TEST(IndexedSearchTest, SortedAndBoundedRadiusSearchesAreThoseOfPcl) {
  const pcl::PointCloud<pcl::PointXYZ>::Ptr cloud(new pcl::PointCloud<pcl::PointXYZ>(Cloud(6)));
  pcl::search::KdTree<pcl::PointXYZ> pcl_tree(/*sorted=*/true);
  pcl_tree.setInputCloud(cloud);
  IndexedSearch<pcl::PointXYZ> indexed(/*sorted=*/true);
  indexed.setInputCloud(cloud);
  pcl::Indices a, b;
  std::vector<float> da, db;
  for (std::size_t q = 0; q < cloud->size(); q += 101) {
    for (const unsigned max_nn : {0u, 4u}) {
      pcl_tree.radiusSearch((*cloud)[q], 0.05, a, da, max_nn);
      indexed.radiusSearch((*cloud)[q], 0.05, b, db, max_nn);
      EXPECT_EQ(a, b) << q << " max_nn " << max_nn;
      EXPECT_EQ(da, db);
    }
    pcl_tree.nearestKSearch((*cloud)[q], 5, a, da);
    indexed.nearestKSearch((*cloud)[q], 5, b, db);
    EXPECT_EQ(a, b);
  }
}

TEST(NearestPointCorrespondencesTest, PairsAreThoseOfPclsCorrespondenceEstimationAsTheSourceMoves) {
  pcl::PointCloud<pcl::PointNormal>::Ptr target(new pcl::PointCloud<pcl::PointNormal>);
  pcl::PointCloud<pcl::PointNormal>::Ptr source(new pcl::PointCloud<pcl::PointNormal>);
  pcl::copyPointCloud(Cloud(7), *target);
  pcl::copyPointCloud(Cloud(8), *source);
  for (auto& p : *source) p.z += 0.01f;
  pcl::registration::CorrespondenceEstimation<pcl::PointNormal, pcl::PointNormal> reference;
  reference.setInputSource(source);
  reference.setInputTarget(target);
  NearestPointCorrespondences ours(std::make_shared<const PointIndex>(*target));
  ours.setInputSource(source);
  ours.setInputTarget(target);
  // As ICP calls it: again after each small move of the source, each search then bounded by the
  // last match's distance; the pairs stay PCL's, moved near and far.
  for (const float step : {0.0f, 0.002f, 0.004f, 0.03f}) {
    SCOPED_TRACE(step);
    for (auto& p : *source) {
      p.x += step;
      p.y -= step / 2;
    }
    pcl::Correspondences expected, got;
    reference.determineCorrespondences(expected, 0.012);
    ours.determineCorrespondences(got, 0.012);
    ASSERT_GT(expected.size(), 100u);
    ASSERT_LT(expected.size(), source->size());  // the bound kept some out
    ASSERT_EQ(expected.size(), got.size());
    for (std::size_t k = 0; k < expected.size(); ++k) {
      EXPECT_EQ(expected[k].index_query, got[k].index_query);
      EXPECT_EQ(expected[k].index_match, got[k].index_match);
      EXPECT_FLOAT_EQ(expected[k].distance, got[k].distance);
    }
  }
}

}  // namespace
}  // namespace ingress::spatial
