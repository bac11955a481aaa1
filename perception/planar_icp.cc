#include "perception/planar_icp.h"

#include <pcl/filters/voxel_grid.h>
#include <pcl/registration/default_convergence_criteria.h>
#include <pcl/registration/icp.h>
#include <pcl/registration/transformation_estimation_lm.h>
#include <pcl/registration/warp_point_rigid_3d.h>

#include <cmath>
#include <vector>

namespace ingress::perception {
namespace {

pcl::PointCloud<pcl::PointXYZ>::Ptr FiniteThinned(const pcl::PointCloud<pcl::PointXYZ>& cloud,
                                                  double voxel) {
  pcl::PointCloud<pcl::PointXYZ>::Ptr finite(new pcl::PointCloud<pcl::PointXYZ>);
  for (const auto& p : cloud) {
    if (std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z)) finite->push_back(p);
  }
  if (voxel <= 0 || finite->empty()) return finite;
  pcl::PointCloud<pcl::PointXYZ>::Ptr thinned(new pcl::PointCloud<pcl::PointXYZ>);
  pcl::VoxelGrid<pcl::PointXYZ> grid;
  grid.setInputCloud(finite);
  const float leaf = static_cast<float>(voxel);
  grid.setLeafSize(leaf, leaf, leaf);
  grid.filter(*thinned);
  return thinned;
}

}  // namespace

PlanarIcp::PlanarIcp(pcl::PointCloud<pcl::PointXYZ>::ConstPtr target)
    : target_(std::move(target)), tree_(new pcl::search::KdTree<pcl::PointXYZ>) {
  if (!target_->empty()) tree_->setInputCloud(target_);
}

void PlanarIcp::Measure(const pcl::PointCloud<pcl::PointXYZ>& source, const Transform2D& transform,
                        double max_distance, PlanarFit& fit) const {
  fit.fitness = 0;
  fit.rms = 0;
  if (source.empty() || target_->empty()) return;
  const Eigen::Isometry3f pose = transform.ToIsometry().cast<float>();
  std::vector<int> index(1);
  std::vector<float> squared(1);
  std::size_t inliers = 0;
  double sum = 0;
  for (const auto& p : source) {
    pcl::PointXYZ q;
    q.getVector3fMap() = pose * p.getVector3fMap();
    if (tree_->nearestKSearch(q, 1, index, squared) == 1 &&
        squared[0] <= max_distance * max_distance) {
      ++inliers;
      sum += squared[0];
    }
  }
  fit.fitness = static_cast<double>(inliers) / static_cast<double>(source.size());
  fit.rms = inliers > 0 ? std::sqrt(sum / static_cast<double>(inliers)) : 0.0;
}

PlanarFit PlanarIcp::Align(const pcl::PointCloud<pcl::PointXYZ>& source, const Transform2D& initial,
                           const PlanarIcpSettings& settings) const {
  PlanarFit fit;
  fit.target_from_source = initial;
  const pcl::PointCloud<pcl::PointXYZ>::Ptr thinned = FiniteThinned(source, settings.voxel);
  if (thinned->empty() || target_->empty()) return fit;

  // WarpPointRigid3D is PCL's (x, y, yaw) parametrisation; TransformationEstimation2D would also
  // shift z by the difference of the centroids.
  using Estimation = pcl::registration::TransformationEstimationLM<pcl::PointXYZ, pcl::PointXYZ>;
  auto estimation = pcl::make_shared<Estimation>();
  estimation->setWarpFunction(
      pcl::make_shared<pcl::registration::WarpPointRigid3D<pcl::PointXYZ, pcl::PointXYZ>>());
  pcl::IterativeClosestPoint<pcl::PointXYZ, pcl::PointXYZ> icp;
  icp.setTransformationEstimation(estimation);
  icp.setSearchMethodTarget(tree_, /*force_no_recompute=*/true);
  icp.setInputTarget(target_);
  icp.setInputSource(thinned);
  icp.setMaxCorrespondenceDistance(settings.max_distance);
  icp.setMaximumIterations(settings.iterations);
  icp.setTransformationEpsilon(1e-8);
  pcl::PointCloud<pcl::PointXYZ> aligned;
  icp.align(aligned, initial.ToIsometry().matrix().cast<float>());
  fit.converged = icp.hasConverged();
  fit.hit_iteration_limit =
      icp.getConvergeCriteria()->getConvergenceState() ==
      pcl::registration::DefaultConvergenceCriteria<float>::CONVERGENCE_CRITERIA_ITERATIONS;
  if (fit.converged) {
    fit.target_from_source =
        Transform2D::FromIsometry(Eigen::Isometry3d(icp.getFinalTransformation().cast<double>()));
  }
  Measure(*thinned, fit.target_from_source, settings.max_distance, fit);
  return fit;
}

}  // namespace ingress::perception
