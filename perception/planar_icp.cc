#include "perception/planar_icp.h"

#include <pcl/common/io.h>
#include <pcl/features/normal_3d.h>
#include <pcl/filters/filter.h>
#include <pcl/filters/voxel_grid.h>
#include <pcl/registration/default_convergence_criteria.h>
#include <pcl/registration/icp.h>
#include <pcl/registration/transformation_estimation_point_to_plane.h>
#include <pcl/registration/warp_point_rigid_3d.h>

#include <cmath>
#include <vector>

namespace ingress::perception {
namespace {

pcl::PointCloud<pcl::PointNormal>::Ptr FiniteThinned(const pcl::PointCloud<pcl::PointXYZ>& cloud,
                                                     double voxel) {
  pcl::PointCloud<pcl::PointXYZ>::Ptr finite(new pcl::PointCloud<pcl::PointXYZ>);
  pcl::Indices kept;
  pcl::removeNaNFromPointCloud(cloud, *finite, kept);
  pcl::PointCloud<pcl::PointXYZ> thinned;
  if (voxel > 0 && !finite->empty()) {
    pcl::VoxelGrid<pcl::PointXYZ> grid;
    grid.setInputCloud(finite);
    const float leaf = static_cast<float>(voxel);
    grid.setLeafSize(leaf, leaf, leaf);
    grid.filter(thinned);
  } else {
    thinned = *finite;
  }
  // The source's normals stay zero: the point-to-plane estimate takes the target's.
  pcl::PointCloud<pcl::PointNormal>::Ptr out(new pcl::PointCloud<pcl::PointNormal>);
  pcl::copyPointCloud(thinned, *out);
  return out;
}

}  // namespace

PlanarIcp::PlanarIcp(const pcl::PointCloud<pcl::PointXYZ>& target, double normal_radius)
    : target_(new pcl::PointCloud<pcl::PointNormal>),
      tree_(new pcl::search::KdTree<pcl::PointNormal>) {
  pcl::PointCloud<pcl::PointXYZ>::Ptr finite(new pcl::PointCloud<pcl::PointXYZ>);
  pcl::Indices kept;
  pcl::removeNaNFromPointCloud(target, *finite, kept);
  if (finite->empty()) return;
  pcl::PointCloud<pcl::Normal> normals;
  pcl::NormalEstimation<pcl::PointXYZ, pcl::Normal> estimation;
  estimation.setInputCloud(finite);
  estimation.setRadiusSearch(normal_radius);
  estimation.compute(normals);
  for (std::size_t i = 0; i < finite->size(); ++i) {
    // A point too isolated for a normal (NaN) cannot be a plane correspondence.
    if (!std::isfinite(normals[i].normal_x)) continue;
    pcl::PointNormal q;
    q.x = (*finite)[i].x, q.y = (*finite)[i].y, q.z = (*finite)[i].z;
    q.normal_x = normals[i].normal_x, q.normal_y = normals[i].normal_y;
    q.normal_z = normals[i].normal_z, q.curvature = normals[i].curvature;
    target_->push_back(q);
  }
  if (!target_->empty()) tree_->setInputCloud(target_);
}

void PlanarIcp::Measure(const pcl::PointCloud<pcl::PointNormal>& source,
                        const Transform2D& transform, double max_distance, PlanarFit& fit) const {
  fit.fitness = 0;
  fit.rms = 0;
  if (source.empty() || target_->empty()) return;
  const Eigen::Isometry3f pose = transform.ToIsometry().cast<float>();
  std::vector<int> index(1);
  std::vector<float> squared(1);
  std::size_t inliers = 0;
  double sum = 0;
  for (const auto& p : source) {
    pcl::PointNormal q;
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
  const pcl::PointCloud<pcl::PointNormal>::Ptr thinned = FiniteThinned(source, settings.voxel);
  if (thinned->empty() || target_->empty()) return fit;

  using Estimation =
      pcl::registration::TransformationEstimationPointToPlane<pcl::PointNormal, pcl::PointNormal>;
  auto estimation = pcl::make_shared<Estimation>();
  estimation->setWarpFunction(
      pcl::make_shared<pcl::registration::WarpPointRigid3D<pcl::PointNormal, pcl::PointNormal>>());
  pcl::IterativeClosestPoint<pcl::PointNormal, pcl::PointNormal> icp;
  icp.setTransformationEstimation(estimation);
  icp.setSearchMethodTarget(tree_, /*force_no_recompute=*/true);
  icp.setInputTarget(target_);
  icp.setInputSource(thinned);
  icp.setMaxCorrespondenceDistance(settings.max_distance);
  icp.setMaximumIterations(settings.iterations);
  icp.setTransformationEpsilon(1e-8);
  pcl::PointCloud<pcl::PointNormal> aligned;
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
