#include "perception/horizontal_plane.h"

#include <pcl/common/centroid.h>
#include <pcl/sample_consensus/method_types.h>
#include <pcl/sample_consensus/model_types.h>
#include <pcl/segmentation/sac_segmentation.h>

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>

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

  HorizontalPlaneFit fit;
  fit.plane = LeastSquaresPlane(*cloud, inliers.indices);
  if (std::acos(std::min(1.0, fit.plane.normal.z())) > search.max_tilt) {
    // Inliers along a thin strip spread less across it than in height, and least squares then
    // tips the plane over; RANSAC's own plane stands.
    Eigen::Vector3d n(coefficients.values[0], coefficients.values[1], coefficients.values[2]);
    double d = coefficients.values[3];
    if (n.z() < 0) n = -n, d = -d;
    fit.plane.normal = n / n.norm();
    fit.plane.offset = d / n.norm();
  }
  fit.inliers = std::move(inliers.indices);
  return fit;
}

GroundPlane LeastSquaresPlane(const pcl::PointCloud<pcl::PointXYZ>& cloud,
                              const std::vector<int>& indices) {
  // The plane through the points' centroid normal to their smallest principal direction.
  Eigen::Matrix3f covariance = Eigen::Matrix3f::Zero();
  Eigen::Vector4f centroid = Eigen::Vector4f::Zero();
  pcl::computeMeanAndCovarianceMatrix(cloud, indices, covariance, centroid);
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> solver(covariance.cast<double>());
  Eigen::Vector3d normal = solver.eigenvectors().col(0);
  if (normal.z() < 0) normal = -normal;
  GroundPlane plane;
  plane.normal = normal;
  plane.offset = -normal.dot(centroid.head<3>().cast<double>());
  return plane;
}

}  // namespace ingress::perception
