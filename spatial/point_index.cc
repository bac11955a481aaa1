#include "spatial/point_index.h"

#include <flann/util/matrix.h>
#include <flann/util/params.h>
#include <flann/util/result_set.h>

#include <algorithm>
#include <limits>

namespace ingress::spatial {
namespace {

// Leaves of 15 points, as PCL's KdTreeFLANN builds them (pcl/kdtree/impl/kdtree_flann.hpp).
constexpr int kLeafMaxSize = 15;

// Exact search: no limit on the leaves checked, no approximation (PCL's KdTreeFLANN default).
const flann::SearchParams& ExactSearch() {
  static const flann::SearchParams params(flann::FLANN_CHECKS_UNLIMITED, 0.0f, false);
  return params;
}

// FLANN's result set for the one nearest point closer than a bound: the bound is the pruning
// distance until a point is found, then that point's distance.
struct NearestWithin : flann::ResultSet<float> {
  explicit NearestWithin(float bound) : squared(bound) {}
  bool full() const override { return true; }  // worstDist() is a valid bound from the start
  void addPoint(float dist, std::size_t i) override {
    if (dist >= squared) return;
    squared = dist;
    index = i;
  }
  float worstDist() const override { return squared; }
  float squared;
  std::size_t index = std::numeric_limits<std::size_t>::max();
};

// FLANN's RadiusResultSet, into a buffer the caller keeps between queries.
struct WithinBound : flann::ResultSet<float> {
  WithinBound(float squared_radius, std::vector<flann::DistanceIndex<float>>& buffer)
      : bound(squared_radius), found(buffer) {}
  bool full() const override { return true; }
  void addPoint(float dist, std::size_t i) override {
    if (dist < bound) found.emplace_back(dist, i);
  }
  float worstDist() const override { return bound; }
  float bound;
  std::vector<flann::DistanceIndex<float>>& found;
};

}  // namespace

void PointIndex::Build() {
  if (ids_.empty()) return;
  const flann::Matrix<float> points(xyz_.data(), ids_.size(), 3);
  index_ = std::make_unique<Index>(points, flann::KDTreeSingleIndexParams(kLeafMaxSize));
  index_->buildIndex();
}

std::pair<int, float> PointIndex::Nearest(const Eigen::Vector3f& p, double max_squared) const {
  if (!index_ || !p.allFinite()) return {-1, 0.0f};
  // The next float up, so that a point at exactly the bound is found.
  NearestWithin result(std::nextafter(static_cast<float>(max_squared), INFINITY));
  index_->findNeighbors(result, p.data(), ExactSearch());
  if (result.index == std::numeric_limits<std::size_t>::max()) return {-1, 0.0f};
  return {ids_[result.index], result.squared};
}

int PointIndex::WithinRadius(const Eigen::Vector3f& p, double radius, std::vector<int>& indices,
                             std::vector<float>& squared, bool nearest_first) const {
  indices.clear();
  squared.clear();
  if (!index_ || !p.allFinite()) return 0;
  thread_local std::vector<flann::DistanceIndex<float>> found;
  found.clear();
  WithinBound result(static_cast<float>(radius * radius), found);
  index_->findNeighbors(result, p.data(), ExactSearch());
  if (nearest_first) std::sort(found.begin(), found.end());
  indices.reserve(found.size());
  squared.reserve(found.size());
  for (const auto& f : found) {
    indices.push_back(ids_[f.index_]);
    squared.push_back(f.dist_);
  }
  return static_cast<int>(found.size());
}

int PointIndex::KNearest(const Eigen::Vector3f& p, int k, std::vector<int>& indices,
                         std::vector<float>& squared) const {
  indices.clear();
  squared.clear();
  if (!index_ || !p.allFinite() || k <= 0) return 0;
  const std::size_t n = std::min(static_cast<std::size_t>(k), ids_.size());
  // The result set of PCL's k-nearest search below 250 neighbours (FLANN's KNN_HEAP_THRESHOLD).
  flann::KNNSimpleResultSet<float> result(n);
  index_->findNeighbors(result, p.data(), ExactSearch());
  const std::size_t count = result.size();
  std::vector<std::size_t> found(count);
  squared.resize(count);
  result.copy(found.data(), squared.data(), count, /*sorted=*/true);
  for (const std::size_t i : found) indices.push_back(ids_[i]);
  return static_cast<int>(count);
}

}  // namespace ingress::spatial
