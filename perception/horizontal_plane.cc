#include "perception/internal/horizontal_plane.h"

#include <pcl/common/centroid.h>
#include <pcl/sample_consensus/method_types.h>
#include <pcl/sample_consensus/model_types.h>
#include <pcl/segmentation/sac_segmentation.h>

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <Eigen/QR>
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <unordered_set>

#include "core/check.h"
#include "core/grid_cell.h"
#include "perception/pcl_console.h"

namespace ingress::perception {

// PCL names models by the plane's relation to the axis: SACMODEL_PERPENDICULAR_PLANE is a plane
// perpendicular to the axis (its normal along it), which is a horizontal plane for axis +z;
// SACMODEL_PARALLEL_PLANE would find walls.
std::optional<HorizontalPlaneFit> FitHorizontalPlane(
    const pcl::PointCloud<pcl::PointXYZ>::ConstPtr& cloud, const HorizontalPlaneSearch& search) {
  if (cloud->size() < 3) return std::nullopt;
  QuietPclConsole();  // degenerate samples are our result's business (pcl_console.h)
  pcl::SACSegmentation<pcl::PointXYZ> ransac;
  ransac.setModelType(pcl::SACMODEL_PERPENDICULAR_PLANE);
  ransac.setMethodType(pcl::SAC_RANSAC);
  ransac.setAxis(Eigen::Vector3f::UnitZ());
  ransac.setEpsAngle(search.sample_max_tilt > 0 ? std::min(search.sample_max_tilt, search.max_tilt)
                                                : search.max_tilt);
  ransac.setDistanceThreshold(search.threshold);
  ransac.setMaxIterations(search.max_iterations);
  ransac.setOptimizeCoefficients(false);  // the least-squares refit below does it
  ransac.setInputCloud(cloud);
  const bool sampled = search.max_sample_points > 0 &&
                       cloud->size() > static_cast<std::size_t>(search.max_sample_points);
  if (sampled) {
    pcl::IndicesPtr subset(new pcl::Indices);
    const std::size_t stride = (cloud->size() + search.max_sample_points - 1) /
                               static_cast<std::size_t>(search.max_sample_points);
    for (std::size_t i = 0; i < cloud->size(); i += stride) subset->push_back(static_cast<int>(i));
    ransac.setIndices(subset);
  }
  pcl::PointIndices inliers;
  pcl::ModelCoefficients coefficients;
  ransac.segment(inliers, coefficients);
  if (inliers.indices.size() < 3) return std::nullopt;
  if (sampled) {
    // PCL's plane coefficients have a unit normal.
    const Eigen::Vector4f plane(coefficients.values[0], coefficients.values[1],
                                coefficients.values[2], coefficients.values[3]);
    const float threshold = static_cast<float>(search.threshold);
    inliers.indices.clear();
    for (std::size_t i = 0; i < cloud->size(); ++i) {
      const Eigen::Vector4f p((*cloud)[i].x, (*cloud)[i].y, (*cloud)[i].z, 1.0f);
      if (std::abs(plane.dot(p)) <= threshold) inliers.indices.push_back(static_cast<int>(i));
    }
  }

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
  // Local optimization (ours): the plane fitted again to the points within refit_threshold of
  // the last fit, until they stay the same. The first fit's points are those of the sampled plane,
  // whose band, tilted, also crosses the edges of surfaces beside the floor and tips the fit;
  // each refit's band follows the plane onto the floor.
  std::vector<int> near;
  for (int round = 0; round < search.refit_rounds; ++round) {
    std::vector<int> now;
    for (std::size_t i = 0; i < cloud->size(); ++i) {
      const Eigen::Vector3d p = (*cloud)[i].getVector3fMap().cast<double>();
      if (std::abs(fit.plane.Distance(p)) <= search.refit_threshold) {
        now.push_back(static_cast<int>(i));
      }
    }
    if (now.size() < 3 || now == near) break;
    const GroundPlane refit = LeastSquaresPlane(*cloud, now);
    if (std::acos(std::min(1.0, refit.normal.z())) > search.max_tilt) break;
    fit.plane = refit;
    near = std::move(now);
  }
  fit.refitted = std::move(near);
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

GroundPlane PlaneWithTiltPrior(const pcl::PointCloud<pcl::PointXYZ>& cloud,
                               const std::vector<int>& indices, const TiltPrior& prior) {
  INGRESS_CHECK(indices.size() >= 3 && prior.sigma > 0 && prior.noise_cell > 0,
                "three points at least and a positive prior");
  const double n = static_cast<double>(indices.size());
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  for (const int i : indices) mean += cloud[i].getVector3fMap().cast<double>();
  mean /= n;
  // The normal equations of the centred heights, z - zbar = a (x - xbar) + b (y - ybar).
  Eigen::Matrix2d spread = Eigen::Matrix2d::Zero();
  Eigen::Vector2d moment = Eigen::Vector2d::Zero();
  std::unordered_set<std::uint64_t> cells;
  for (const int i : indices) {
    const Eigen::Vector3d d = cloud[i].getVector3fMap().cast<double>() - mean;
    spread += d.head<2>() * d.head<2>().transpose();
    moment += d.head<2>() * d.z();
    // Cells beyond the saturation limit (a point far away) share one key, which only undercounts
    // a cloud no sensor makes.
    const std::int32_t cx = FloorToCell(cloud[i].x / prior.noise_cell),
                       cy = FloorToCell(cloud[i].y / prior.noise_cell);
    cells.insert(static_cast<std::uint64_t>(static_cast<std::uint32_t>(cx)) << 32 |
                 static_cast<std::uint32_t>(cy));
  }
  // The noise variance from the residuals of the plain least-squares plane (a zero spread, all
  // the points on one spot, leaves the prior alone to decide).
  const Eigen::Vector2d plain = spread.completeOrthogonalDecomposition().solve(moment);
  double squared = 0;
  for (const int i : indices) {
    const Eigen::Vector3d d = cloud[i].getVector3fMap().cast<double>() - mean;
    squared += std::pow(d.z() - plain.dot(d.head<2>()), 2);
  }
  constexpr double kFloorVariance = 1e-10;  // m^2: exact synthetic points still weigh finitely
  const double variance = std::max(squared / n, kFloorVariance);
  const double weight = static_cast<double>(cells.size()) / n / variance;
  const Eigen::Matrix2d information =
      weight * spread + Eigen::Matrix2d::Identity() / (prior.sigma * prior.sigma);
  const Eigen::Vector2d slope = information.ldlt().solve(weight * moment);
  GroundPlane plane;
  plane.normal = Eigen::Vector3d(-slope.x(), -slope.y(), 1).normalized();
  plane.offset = -plane.normal.dot(mean);
  return plane;
}

}  // namespace ingress::perception
