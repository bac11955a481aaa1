// PCL's correspondence estimation for ICP with its queries sent to a PointIndex (point_index.h):
// each source point paired with its nearest target point within the maximum distance, as PCL's
// own CorrespondenceEstimation pairs them. Given to pcl::IterativeClosestPoint with
// setCorrespondenceEstimation; the rest of PCL's ICP (the estimate, the convergence criteria) is
// unchanged. The index must be of the ICP's target cloud.
//
// Between ICP's iterations the source moves a little, so each search is bounded by the distance
// to the point the source point was paired with the last time (no nearer point can be farther):
// the tree prunes from the start, and the pairs are the same (a third less time a query on a
// 2 cm frame surface at a 3 cm gate).
#ifndef INGRESS_SPATIAL_NEAREST_POINT_CORRESPONDENCES_H_
#define INGRESS_SPATIAL_NEAREST_POINT_CORRESPONDENCES_H_

#include <pcl/point_types.h>
#include <pcl/registration/correspondence_estimation.h>

#include <memory>
#include <utility>
#include <vector>

#include "spatial/point_index.h"

namespace ingress::spatial {

class NearestPointCorrespondences
    : public pcl::registration::CorrespondenceEstimation<pcl::PointNormal, pcl::PointNormal> {
 public:
  explicit NearestPointCorrespondences(std::shared_ptr<const PointIndex> target_index);

  void determineCorrespondences(pcl::Correspondences& correspondences,
                                double max_distance) override;

  pcl::registration::CorrespondenceEstimationBase<pcl::PointNormal, pcl::PointNormal>::Ptr clone()
      const override;

  // The nearest target point to p within sqrt(max_squared) and its squared distance ({-1, 0}
  // when there is none), p being source point `source_index` where it is now: the search bounded
  // by that point's last match, which the answer then becomes. What determineCorrespondences asks
  // for each source point; after ICP, a caller's own pass over the aligned source (the same
  // points at the final pose) asks it too.
  std::pair<int, float> NearestOf(int source_index, const Eigen::Vector3f& p, double max_squared);

 private:
  std::shared_ptr<const PointIndex> target_index_;
  // Each source point's match at the last call, -1 where none; reset when the source's size
  // changes.
  std::vector<int> previous_;
};

}  // namespace ingress::spatial

#endif  // INGRESS_SPATIAL_NEAREST_POINT_CORRESPONDENCES_H_
