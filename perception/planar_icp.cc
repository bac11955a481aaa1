#include "perception/internal/planar_icp.h"

#include <pcl/common/io.h>
#include <pcl/features/normal_3d.h>
#include <pcl/filters/filter.h>
#include <pcl/filters/voxel_grid.h>
#include <pcl/registration/default_convergence_criteria.h>
#include <pcl/registration/icp.h>
#include <pcl/registration/transformation_estimation_point_to_plane.h>
#include <pcl/registration/transformation_estimation_point_to_plane_lls.h>
#include <pcl/registration/warp_point_rigid_3d.h>
#include <pcl/search/kdtree.h>

#include <Eigen/Eigenvalues>
#include <cmath>
#include <utility>
#include <vector>

#include "perception/pcl_console.h"
#include "spatial/indexed_search.h"
#include "spatial/nearest_point_correspondences.h"
#include "spatial/point_index.h"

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

// The cloud's finite points that have a normal, with it.
pcl::PointCloud<pcl::PointNormal>::Ptr WithNormals(const pcl::PointCloud<pcl::PointXYZ>& cloud,
                                                   double normal_radius) {
  pcl::PointCloud<pcl::PointNormal>::Ptr out(new pcl::PointCloud<pcl::PointNormal>);
  pcl::PointCloud<pcl::PointXYZ>::Ptr finite(new pcl::PointCloud<pcl::PointXYZ>);
  pcl::Indices kept;
  pcl::removeNaNFromPointCloud(cloud, *finite, kept);
  if (finite->empty()) return out;
  pcl::PointCloud<pcl::Normal> normals;
  pcl::NormalEstimation<pcl::PointXYZ, pcl::Normal> estimation;
  estimation.setSearchMethod(pcl::make_shared<spatial::IndexedSearch<pcl::PointXYZ>>());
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
    out->push_back(q);
  }
  return out;
}

using Icp = pcl::IterativeClosestPoint<pcl::PointNormal, pcl::PointNormal>;

// PCL's ICP on `source` with the correspondences from `nearest` and the settings' limits.
void ConfigureIcp(Icp& icp, const Icp::TransformationEstimationPtr& estimation,
                  const pcl::PointCloud<pcl::PointNormal>::Ptr& target,
                  const std::shared_ptr<const spatial::PointIndex>& nearest,
                  const pcl::PointCloud<pcl::PointNormal>::Ptr& source,
                  const PlanarIcpSettings& settings) {
  QuietPclConsole();  // pcl_console.h
  icp.setTransformationEstimation(estimation);
  icp.setCorrespondenceEstimation(pcl::make_shared<spatial::NearestPointCorrespondences>(nearest));
  // The correspondences come from `nearest`; an empty tree PCL is told never to build keeps its
  // ICP from indexing the target a second time on every call.
  icp.setSearchMethodTarget(pcl::make_shared<pcl::search::KdTree<pcl::PointNormal>>(),
                            /*force_no_recompute=*/true);
  icp.setInputTarget(target);
  icp.setInputSource(source);
  icp.setMaxCorrespondenceDistance(settings.max_distance);
  icp.setMaximumIterations(settings.iterations);
  icp.setTransformationEpsilon(1e-8);
}

}  // namespace

PlanarIcp::PlanarIcp(const pcl::PointCloud<pcl::PointXYZ>& target, double normal_radius)
    : target_(WithNormals(target, normal_radius)),
      nearest_(std::make_shared<const spatial::PointIndex>(*target_)) {}

PlanarIcpSource ThinForIcp(const pcl::PointCloud<pcl::PointXYZ>& source, double voxel) {
  return {FiniteThinned(source, voxel)};
}

void PlanarIcp::Measure(const pcl::PointCloud<pcl::PointNormal>& source,
                        const Eigen::Isometry3d& pose, double max_distance,
                        FitQuality& quality) const {
  quality.fitness = 0;
  quality.rms = 0;
  quality.constraint = {};
  if (source.empty() || target_->empty()) return;
  const Eigen::Isometry3f pose_f = pose.cast<float>();
  int inliers = 0;
  double sum = 0;
  Eigen::Matrix2d normal_moment = Eigen::Matrix2d::Zero();
  for (const auto& p : source) {
    const auto [match, squared] =
        nearest_->Nearest(pose_f * p.getVector3fMap(), max_distance * max_distance);
    if (match < 0 || squared > max_distance * max_distance) continue;
    ++inliers;
    sum += squared;
    const Eigen::Vector2d n = (*target_)[match].getNormalVector3fMap().head<2>().cast<double>();
    normal_moment += n * n.transpose();
  }
  quality.fitness = static_cast<double>(inliers) / static_cast<double>(source.size());
  quality.constraint.matched = inliers;
  if (inliers == 0) return;
  quality.rms = std::sqrt(sum / inliers);
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> eigen(normal_moment / inliers);
  quality.constraint.weakest = eigen.eigenvalues()(0);  // ascending
  quality.constraint.weakest_direction = eigen.eigenvectors().col(0);
}

PlanarFit PlanarIcp::Align(const pcl::PointCloud<pcl::PointXYZ>& source, const Transform2D& initial,
                           const PlanarIcpSettings& settings) const {
  return Align(ThinForIcp(source, settings.voxel), initial, settings);
}

PlanarFit PlanarIcp::Align(const PlanarIcpSource& source, const Transform2D& initial,
                           const PlanarIcpSettings& settings) const {
  PlanarFit fit;
  fit.target_from_source = initial;
  const pcl::PointCloud<pcl::PointNormal>::Ptr& thinned = source.points;
  if (!thinned || thinned->empty() || target_->empty()) return fit;
  if (settings.iterations <= 0) {  // PCL's ICP would still run one iteration
    fit.hit_iteration_limit = true;
    Measure(*thinned, fit.target_from_source.ToIsometry(), settings.max_distance, fit);
    return fit;
  }

  using Estimation =
      pcl::registration::TransformationEstimationPointToPlane<pcl::PointNormal, pcl::PointNormal>;
  auto estimation = pcl::make_shared<Estimation>();
  estimation->setWarpFunction(
      pcl::make_shared<pcl::registration::WarpPointRigid3D<pcl::PointNormal, pcl::PointNormal>>());
  Icp icp;
  ConfigureIcp(icp, estimation, target_, nearest_, thinned, settings);
  pcl::PointCloud<pcl::PointNormal> aligned;
  icp.align(aligned, initial.ToIsometry().matrix().cast<float>());
  const Eigen::Matrix4f final_transform = icp.getFinalTransformation();
  fit.converged = icp.hasConverged() && final_transform.allFinite();
  fit.hit_iteration_limit =
      icp.getConvergeCriteria()->getConvergenceState() ==
      pcl::registration::DefaultConvergenceCriteria<float>::CONVERGENCE_CRITERIA_ITERATIONS;
  if (fit.converged) {
    fit.target_from_source =
        Transform2D::FromIsometry(Eigen::Isometry3d(final_transform.cast<double>()));
  }
  Measure(*thinned, fit.target_from_source.ToIsometry(), settings.max_distance, fit);
  return fit;
}

RigidFit PlanarIcp::AlignRigid(const PlanarIcpSource& source, const Eigen::Isometry3d& initial,
                               const PlanarIcpSettings& settings) const {
  RigidFit fit;
  fit.target_from_source = initial;
  const pcl::PointCloud<pcl::PointNormal>::Ptr& thinned = source.points;
  if (!thinned || thinned->empty() || target_->empty()) return fit;
  if (settings.iterations > 0) {
    Icp icp;
    ConfigureIcp(icp,
                 pcl::make_shared<pcl::registration::TransformationEstimationPointToPlaneLLS<
                     pcl::PointNormal, pcl::PointNormal>>(),
                 target_, nearest_, thinned, settings);
    pcl::PointCloud<pcl::PointNormal> aligned;
    icp.align(aligned, initial.matrix().cast<float>());
    // The linearized estimate of a view that holds no direction (a symmetric vehicle seen
    // whole) can come out not finite, and PCL still reports convergence.
    const Eigen::Matrix4d final_transform = icp.getFinalTransformation().cast<double>();
    fit.converged = icp.hasConverged() && final_transform.allFinite();
    if (fit.converged) fit.target_from_source = Eigen::Isometry3d(final_transform);
  }
  Measure(*thinned, fit.target_from_source, settings.max_distance, fit);
  return fit;
}

}  // namespace ingress::perception
