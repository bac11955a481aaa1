// Exact nearest-neighbour queries on a point cloud: FLANN's single k-d tree (the index PCL's
// KdTreeFLANN builds, 15 points a leaf), queried one point at a time.
//
// Written here rather than used through PCL because PCL 1.13's KdTreeFLANN (and
// pcl::search::KdTree over it) sends every single query through FLANN's batch interface, which
// wraps it in vectors and an index map and opens an OpenMP parallel region for it
// (flann/algorithms/nn_index.h, `#pragma omp parallel num_threads(params.cores)`, in PCL's
// OpenMP-built libraries). Measured on a scene's walkaround (catalog_sweep.yaml scene 4, perf):
// libgomp and the kernel calls it makes were 12 % of the CPU time, and a nearest-point query
// took 1.9 us through PCL against 0.7 us through the same index here. The answers are the same:
// the nearest point within a bound, or every point within a radius sorted as PCL sorts them.
#ifndef INGRESS_SPATIAL_POINT_INDEX_H_
#define INGRESS_SPATIAL_POINT_INDEX_H_

#include <flann/algorithms/dist.h>
#include <flann/algorithms/kdtree_single_index.h>
#include <pcl/point_cloud.h>

#include <Eigen/Core>
#include <cmath>
#include <memory>
#include <utility>
#include <vector>

namespace ingress::spatial {

class PointIndex {
 public:
  PointIndex() = default;
  // Indexes the cloud's finite points (x, y, z); the others are never found. Answers are indices
  // into `cloud`.
  template <typename PointT>
  explicit PointIndex(const pcl::PointCloud<PointT>& cloud) {
    xyz_.reserve(3 * cloud.size());
    for (std::size_t i = 0; i < cloud.size(); ++i) Add(cloud[i], static_cast<int>(i));
    Build();
  }
  // The same over the points of `cloud` that `indices` names.
  template <typename PointT>
  PointIndex(const pcl::PointCloud<PointT>& cloud, const std::vector<int>& indices) {
    xyz_.reserve(3 * indices.size());
    for (const int i : indices) Add(cloud[static_cast<std::size_t>(i)], i);
    Build();
  }

  bool empty() const { return ids_.empty(); }
  std::size_t size() const { return ids_.size(); }

  // The nearest indexed point to p no farther than sqrt(max_squared) (a point exactly at the
  // bound is found) and its squared distance; {-1, 0} when there is none or p is not finite.
  // The bound prunes the tree from the start: an unbounded search from a point far from every
  // indexed point visits most of the tree. Ties go to the first found, as in FLANN's own search.
  std::pair<int, float> Nearest(const Eigen::Vector3f& p, double max_squared) const;

  // Every indexed point closer to p than `radius` (strictly, as FLANN's radius search) and their
  // squared distances; both vectors are replaced. Nearest first, equal distances by index, as
  // PCL's sorted radius search gives them; or, with nearest_first false, in the order the tree
  // meets them, as its unsorted search does (the order PCL's features search in by default).
  // Returns the count.
  int WithinRadius(const Eigen::Vector3f& p, double radius, std::vector<int>& indices,
                   std::vector<float>& squared, bool nearest_first = true) const;

  // The k nearest indexed points to p, nearest first, as PCL's sorted k-nearest search.
  int KNearest(const Eigen::Vector3f& p, int k, std::vector<int>& indices,
               std::vector<float>& squared) const;

 private:
  template <typename PointT>
  void Add(const PointT& p, int id) {
    if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z)) return;
    xyz_.insert(xyz_.end(), {p.x, p.y, p.z});
    ids_.push_back(id);
  }
  void Build();

  using Index = flann::KDTreeSingleIndex<flann::L2_Simple<float>>;
  std::vector<float> xyz_;  // the finite points, 3 floats each (FLANN reorders its own copy)
  std::vector<int> ids_;    // the cloud's index of each
  std::unique_ptr<Index> index_;
};

}  // namespace ingress::spatial

#endif  // INGRESS_SPATIAL_POINT_INDEX_H_
