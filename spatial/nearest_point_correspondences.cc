#include "spatial/nearest_point_correspondences.h"

#include <utility>

namespace ingress::spatial {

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
  correspondences.reserve(indices_->size());
  for (const auto index : *indices_) {
    const auto [match, squared] =
        target_index_->Nearest((*input_)[index].getVector3fMap(), max_squared);
    if (match < 0 || squared > max_squared) continue;
    correspondences.emplace_back(index, match, squared);
  }
  deinitCompute();
}

pcl::registration::CorrespondenceEstimationBase<pcl::PointNormal, pcl::PointNormal>::Ptr
NearestPointCorrespondences::clone() const {
  return pcl::make_shared<NearestPointCorrespondences>(*this);
}

}  // namespace ingress::spatial
