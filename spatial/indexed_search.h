// PCL's search interface over a PointIndex (point_index.h), for the PCL algorithms that take a
// search method (NormalEstimation::setSearchMethod): the same neighbours as pcl::search::KdTree,
// in the same order, without its per-query overhead.
#ifndef INGRESS_SPATIAL_INDEXED_SEARCH_H_
#define INGRESS_SPATIAL_INDEXED_SEARCH_H_

#include <pcl/search/search.h>

#include <algorithm>
#include <memory>
#include <string>
#include <vector>

#include "spatial/point_index.h"

namespace ingress::spatial {

template <typename PointT>
class IndexedSearch : public pcl::search::Search<PointT> {
 public:
  using Base = pcl::search::Search<PointT>;
  using Ptr = std::shared_ptr<IndexedSearch<PointT>>;

  // `sorted` as pcl::search::KdTree's: radius searches nearest first, else in the tree's order
  // (NormalEstimation's own tree is unsorted).
  explicit IndexedSearch(bool sorted = false) : Base("IndexedSearch", sorted) {}

  void setInputCloud(const typename Base::PointCloudConstPtr& cloud,
                     const pcl::IndicesConstPtr& indices = pcl::IndicesConstPtr()) override {
    this->input_ = cloud;
    this->indices_ = indices;
    index_ = indices ? PointIndex(*cloud, *indices) : PointIndex(*cloud);
  }

  int nearestKSearch(const PointT& point, int k, pcl::Indices& k_indices,
                     std::vector<float>& k_sqr_distances) const override {
    return index_.KNearest(point.getVector3fMap(), k, k_indices, k_sqr_distances);
  }

  // max_nn > 0 keeps the max_nn nearest, as PCL's bounded radius search.
  int radiusSearch(const PointT& point, double radius, pcl::Indices& k_indices,
                   std::vector<float>& k_sqr_distances, unsigned int max_nn = 0) const override {
    const bool truncate = max_nn > 0;
    const int found = index_.WithinRadius(point.getVector3fMap(), radius, k_indices,
                                          k_sqr_distances, this->sorted_results_ || truncate);
    if (!truncate || found <= static_cast<int>(max_nn)) return found;
    k_indices.resize(max_nn);
    k_sqr_distances.resize(max_nn);
    return static_cast<int>(max_nn);
  }

 private:
  PointIndex index_;
};

}  // namespace ingress::spatial

#endif  // INGRESS_SPATIAL_INDEXED_SEARCH_H_
