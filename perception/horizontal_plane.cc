#include "perception/horizontal_plane.h"

#include <pcl/common/centroid.h>
#include <pcl/sample_consensus/method_types.h>
#include <pcl/sample_consensus/model_types.h>
#include <pcl/segmentation/sac_segmentation.h>

#include <Eigen/Eigenvalues>

namespace ingress::perception {

// PCL names models by the plane's relation to the axis: SACMODEL_PERPENDICULAR_PLANE is a plane
// perpendicular to the axis (its normal along it), which is a horizontal plane for axis +z;
// SACMODEL_PARALLEL_PLANE would find walls.
std::optional<HorizontalPlaneFit> FitHorizontalPlane(
    const pcl::PointCloud<pcl::PointXYZ>::ConstPtr& cloud, const HorizontalPlaneSearch& search) {
  if (cloud->size() < 3) return std::nullopt;
  pcl::SACSegmentation<pcl::PointXYZ> ransac;
  ransac.setModelType(pcl::SACMODEL_PERPENDICULAR_PLANE);
  ransac.setMethodType(pcl::SAC_RANSAC);
  ransac.setAxis(Eigen::Vector3f::UnitZ());
  ransac.setEpsAngle(search.max_tilt);
  ransac.setDistanceThreshold(search.threshold);
  ransac.setMaxIterations(search.max_iterations);
  ransac.setOptimizeCoefficients(false);  // the least-squares refit below does it
  ransac.setInputCloud(cloud);
  pcl::PointIndices inliers;
  pcl::ModelCoefficients coefficients;
  ransac.segment(inliers, coefficients);
  if (inliers.indices.size() < 3) return std::nullopt;

  // Least squares: the plane through the inliers' centroid normal to their smallest principal
  // direction.
  Eigen::Matrix3f covariance = Eigen::Matrix3f::Zero();
  Eigen::Vector4f centroid = Eigen::Vector4f::Zero();
  pcl::computeMeanAndCovarianceMatrix(*cloud, inliers.indices, covariance, centroid);
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> solver(covariance.cast<double>());
  Eigen::Vector3d normal = solver.eigenvectors().col(0);
  if (normal.z() < 0) normal = -normal;
  HorizontalPlaneFit fit;
  fit.plane.normal = normal;
  fit.plane.offset = -normal.dot(centroid.head<3>().cast<double>());
  fit.inliers = std::move(inliers.indices);
  return fit;
}

}  // namespace ingress::perception
