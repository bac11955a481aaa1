#include "spatial/nearest_point_correspondences.h"

#include <algorithm>
#include <utility>

namespace ingress::spatial {
namespace {

// The relative slack on the last match's squared distance (and, squared, an absolute one in
// square metres): float rounding, never a different answer.
constexpr double kBoundSlack = 1e-5;

}  // namespace

NearestPointCorrespondences::NearestPointCorrespondences(
    std::shared_ptr<const PointIndex> target_index)
    : target_index_(std::move(target_index)) {
  corr_name_ = "NearestPointCorrespondences";
}

void NearestPointCorrespondences::determineCorrespondences(pcl::Correspondences& correspondences,
                                                           double max_distance) {
  correspondences.clear();
  if (!initCompute()) return;
  const double max_squared = max_distance * max_distance;
  if (previous_.size() != input_->size()) previous_.assign(input_->size(), -1);
  correspondences.reserve(indices_->size());
  for (const auto index : *indices_) {
    const auto [match, squared] = NearestOf(index, (*input_)[index].getVector3fMap(), max_squared);
    if (match < 0 || squared > max_squared) continue;
    correspondences.emplace_back(index, match, squared);
  }
  deinitCompute();
}

std::pair<int, float> NearestPointCorrespondences::NearestOf(int source_index,
                                                             const Eigen::Vector3f& p,
                                                             double max_squared) {
  const bool known = source_index >= 0 && static_cast<std::size_t>(source_index) < previous_.size();
  if (!known) return target_index_->Nearest(p, max_squared);
  int& before = previous_[static_cast<std::size_t>(source_index)];
  double bound = max_squared;
  if (before >= 0 && target_ && static_cast<std::size_t>(before) < target_->size()) {
    // A hair over the last match's distance: FLANN sums the squares in its own order.
    const double last =
        ((*target_)[static_cast<std::size_t>(before)].getVector3fMap() - p).squaredNorm();
    bound = std::min(max_squared, last * (1 + kBoundSlack) + kBoundSlack * kBoundSlack);
  }
  auto found = target_index_->Nearest(p, bound);
  if (found.first < 0 && bound < max_squared) {
    found = target_index_->Nearest(p, max_squared);  // never seen; a guard
  }
  before = found.first;
  return found;
}

pcl::registration::CorrespondenceEstimationBase<pcl::PointNormal, pcl::PointNormal>::Ptr
NearestPointCorrespondences::clone() const {
  return pcl::make_shared<NearestPointCorrespondences>(*this);
}

}  // namespace ingress::spatial
