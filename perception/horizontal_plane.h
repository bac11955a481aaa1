// A horizontal plane in a cloud: PCL's RANSAC with an axis constraint, then a least-squares refit
// on its inliers. The ground (paper III-A, III-B) and the floor (paper IV-A) are both found so.
#ifndef INGRESS_PERCEPTION_HORIZONTAL_PLANE_H_
#define INGRESS_PERCEPTION_HORIZONTAL_PLANE_H_

#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include <Eigen/Core>
#include <cstddef>
#include <optional>
#include <vector>

namespace ingress::perception {

// The plane n . p + d = 0 with the unit normal n pointing up (away from the ground's underside).
struct GroundPlane {
  Eigen::Vector3d normal = Eigen::Vector3d::UnitZ();
  double offset = 0;
  double Distance(const Eigen::Vector3d& p) const { return normal.dot(p) + offset; }
  // The plane's height above (x, y); the normal is near vertical wherever this is used.
  double HeightAt(double x, double y) const {
    return -(offset + normal.x() * x + normal.y() * y) / normal.z();
  }
};

struct HorizontalPlaneSearch {
  double max_tilt = 0;     // rad, > 0: the normal within this of +z (0 would disable the test)
  double threshold = 0;    // m: RANSAC inlier distance
  int max_iterations = 0;  // RANSAC iterations
};

struct HorizontalPlaneFit {
  GroundPlane plane;
  std::vector<int> inliers;  // indices into the cloud, of the RANSAC plane
};

// The least-squares plane through the points `indices` (normal up). Contract: three or more.
GroundPlane LeastSquaresPlane(const pcl::PointCloud<pcl::PointXYZ>& cloud,
                              const std::vector<int>& indices);

// Nothing when the cloud has fewer than three points or no plane within the tilt holds three.
// Deterministic: PCL seeds its sampler with a constant.
std::optional<HorizontalPlaneFit> FitHorizontalPlane(
    const pcl::PointCloud<pcl::PointXYZ>::ConstPtr& cloud, const HorizontalPlaneSearch& search);

}  // namespace ingress::perception

#endif  // INGRESS_PERCEPTION_HORIZONTAL_PLANE_H_
