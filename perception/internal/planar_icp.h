// ICP restricted to (x, y, yaw) between two rectified clouds (DESIGN.md step 4; paper III-B). Both
// clouds have the ground at z = 0 already, so the registration must not trade height or tilt for
// a better fit. PCL's IterativeClosestPoint with its point-to-plane Levenberg-Marquardt estimate
// over WarpPointRigid3D (translation in x and y, rotation about z): point-to-plane because most of
// a vehicle seen from above is horizontal, where point-to-point pairs of two independent samplings
// pull at random in x and y and hold the estimate back (measured: 8 mm and 0.3 deg left of a 2 cm,
// 1 deg offset after 50 iterations), while a plane residual only pulls across the faces that fix
// x, y and yaw. Correspondences are nearest neighbours in 3-D within a distance limit, so height
// still tells parts apart. The time goes to the nearest-neighbour queries, so the source is thinned
// first, and they go to FLANN's index directly rather than through PCL's KD-tree wrapper (see
// planar_icp.cc). AlignRigid is the same ICP free in all six degrees of freedom, for what the
// rectification left: the view's tilt and height (view_registration.h).
#ifndef INGRESS_PERCEPTION_INTERNAL_PLANAR_ICP_H_
#define INGRESS_PERCEPTION_INTERNAL_PLANAR_ICP_H_

#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include <Eigen/Geometry>
#include <memory>

#include "perception/internal/correlative_search.h"
#include "perception/registration_types.h"
#include "spatial/point_index.h"

namespace ingress::perception {

struct PlanarIcpSettings {
  double max_distance = 0.05;  // m; farther pairs are not correspondences
  int iterations = 30;         // 0: no ICP, the initial transform is measured
  double voxel = 0.02;         // m; the source is thinned to this before aligning (0: not thinned)
};

struct PlanarIcpSource {
  pcl::PointCloud<pcl::PointNormal>::Ptr points;
};
PlanarIcpSource ThinForIcp(const pcl::PointCloud<pcl::PointXYZ>& source, double voxel);

class PlanarIcp {
 public:
  // The target's normals (PCL NormalEstimation over `normal_radius`) and its nearest-point index
  // are computed once here and reused by every Align.
  explicit PlanarIcp(const pcl::PointCloud<pcl::PointXYZ>& target, double normal_radius = 0.06);

  // Aligns `source` starting from `initial`. A source with no finite point, or a target with
  // none, gives the initial transform with fitness 0.
  PlanarFit Align(const pcl::PointCloud<pcl::PointXYZ>& source, const Transform2D& initial,
                  const PlanarIcpSettings& settings) const;
  // The same on a source ThinForIcp made (settings.voxel is not used: it was thinned already).
  PlanarFit Align(const PlanarIcpSource& source, const Transform2D& initial,
                  const PlanarIcpSettings& settings) const;
  // Point-to-plane in x, y, z, roll, pitch and yaw (PCL's linearised least squares), with the
  // same correspondences; the initial transform with fitness 0 when either cloud is empty.
  RigidFit AlignRigid(const PlanarIcpSource& source, const Eigen::Isometry3d& initial,
                      const PlanarIcpSettings& settings) const;

 private:
  // `source` after `pose` against the target, pairs up to max_distance.
  void Measure(const pcl::PointCloud<pcl::PointNormal>& source, const Eigen::Isometry3d& pose,
               double max_distance, FitQuality& quality) const;

  pcl::PointCloud<pcl::PointNormal>::Ptr target_;
  std::shared_ptr<const spatial::PointIndex> nearest_;
};

}  // namespace ingress::perception

#endif  // INGRESS_PERCEPTION_INTERNAL_PLANAR_ICP_H_
