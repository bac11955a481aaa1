#include "sensors_sim/frame_alignment.h"

#include <pcl/features/normal_3d.h>
#include <pcl/filters/voxel_grid.h>
#include <pcl/registration/icp.h>
#include <pcl/registration/transformation_estimation_point_to_plane_lls.h>
#include <pcl/search/kdtree.h>

#include <algorithm>
#include <cmath>

#include "core/parallel.h"
#include "spatial/indexed_search.h"
#include "spatial/nearest_point_correspondences.h"

namespace ingress::sensors_sim {
namespace {

// One run of PCL's point-to-plane ICP of the thinned frame (sensor body frame) onto the surface
// (with its index), from `start`, pairing points up to `gate` apart. Inliers: frame points
// whose nearest surface point lies within the gate.
IcpOutcome AlignOnce(const pcl::PointCloud<pcl::PointNormal>::Ptr& source,
                     const pcl::PointCloud<pcl::PointNormal>::Ptr& target,
                     const SurfaceIndex& index, const Eigen::Isometry3d& start, double gate,
                     const WalkaroundConfig& config) {
  IcpOutcome outcome{start};
  pcl::IterativeClosestPoint<pcl::PointNormal, pcl::PointNormal> icp;
  icp.setTransformationEstimation(
      pcl::make_shared<pcl::registration::TransformationEstimationPointToPlaneLLS<
          pcl::PointNormal, pcl::PointNormal>>());
  const auto correspondences = pcl::make_shared<spatial::NearestPointCorrespondences>(index);
  icp.setCorrespondenceEstimation(correspondences);
  icp.setInputSource(source);
  icp.setInputTarget(target);
  // The correspondences come from `index`; an empty search PCL is told never to build keeps its
  // ICP from indexing the target again.
  icp.setSearchMethodTarget(pcl::make_shared<pcl::search::KdTree<pcl::PointNormal>>(),
                            /*force_no_recompute=*/true);
  icp.setMaxCorrespondenceDistance(gate);
  icp.setMaximumIterations(config.icp_max_iterations);
  icp.setTransformationEpsilon(config.icp_transformation_epsilon);
  pcl::PointCloud<pcl::PointNormal> aligned;
  icp.align(aligned, start.matrix().cast<float>());
  if (!icp.hasConverged()) return outcome;

  double sum = 0;
  for (std::size_t k = 0; k < aligned.size(); ++k) {
    // Each bounded by where ICP's last iteration paired the point.
    const auto [match, squared] =
        correspondences->NearestOf(static_cast<int>(k), aligned[k].getVector3fMap(), gate * gate);
    if (match >= 0 && squared <= gate * gate) {
      outcome.inliers.emplace_back(static_cast<int>(k), match);
      sum += squared;
    }
  }
  const auto inliers = static_cast<double>(outcome.inliers.size());
  outcome.inlier_fraction = inliers / static_cast<double>(aligned.size());
  outcome.rms_error = inliers > 0 ? std::sqrt(sum / inliers) : 0;
  if (outcome.inlier_fraction >= config.icp_min_inlier_fraction) {
    outcome.pose = Eigen::Isometry3d(icp.getFinalTransformation().cast<double>());
    outcome.tracked = true;
  }
  return outcome;
}

// The thinned points of a frame (NearPointsThinned at `voxel`) with their normals, over 2.5
// voxels: what another frame is aligned to in a pose-graph pair.
pcl::PointCloud<pcl::PointNormal>::Ptr SurfaceWithNormals(
    const pcl::PointCloud<pcl::PointXYZ>::Ptr& thinned, double voxel) {
  pcl::PointCloud<pcl::PointNormal>::Ptr out(new pcl::PointCloud<pcl::PointNormal>);
  if (thinned->empty()) return out;
  pcl::PointCloud<pcl::Normal> normals;
  pcl::NormalEstimation<pcl::PointXYZ, pcl::Normal> estimation;
  estimation.setSearchMethod(pcl::make_shared<spatial::IndexedSearch<pcl::PointXYZ>>());
  estimation.setInputCloud(thinned);
  estimation.setRadiusSearch(2.5 * voxel);
  estimation.compute(normals);
  out->reserve(thinned->size());
  for (std::size_t i = 0; i < thinned->size(); ++i) {
    if (!std::isfinite(normals[i].normal_x)) continue;  // too isolated for a plane
    pcl::PointNormal q;
    q.getVector3fMap() = (*thinned)[i].getVector3fMap();
    q.getNormalVector3fMap() = normals[i].getNormalVector3fMap();
    q.curvature = normals[i].curvature;
    out->push_back(q);
  }
  return out;
}

// The points of `to`'s thinned frame that `from` could have seen, `to` placed at `guess` in
// `from`'s body frame: inside `from`'s image and nearer than its depth cut, by the gate's width at
// least, and not hidden behind what `from` saw there (nor where it saw nothing). The others have
// no counterpart in `from`, yet the nearest of `from`'s points to them are the ones at the edge of
// its view, on the side the camera moved away from: a pair aligned on every point comes out
// short (measured on the golf cart walkaround against the true poses: 1.5 mm short per 0.15 m
// step, 1 %; with this cut 0.0 to 0.6 mm over one to three steps). Found by projection, as in
// KinectFusion's projective data association (Newcombe et al. 2011, Section 3.5), since `from`'s
// depth image is at hand.
pcl::PointCloud<pcl::PointNormal>::Ptr SeenFrom(const KeptFrame& from, const KeptFrame& to,
                                                const Eigen::Isometry3d& guess,
                                                const sim::PinholeCamera& camera,
                                                const WalkaroundConfig& config) {
  const double gate = config.icp_max_correspondence, focal = camera.focal();
  const Eigen::Isometry3d optical_from_to =
      Eigen::Isometry3d(sim::BodyFromOptical().transpose()) * guess;
  pcl::PointCloud<pcl::PointNormal>::Ptr seen(new pcl::PointCloud<pcl::PointNormal>);
  for (const auto& p : *to.source) {
    const Eigen::Vector3d q = optical_from_to * p.getVector3fMap().cast<double>();
    if (!(q.z() > 0 && q.z() <= config.icp_max_depth - gate)) continue;
    const double margin = focal * gate / q.z();  // pixels
    const double u = focal * q.x() / q.z() + camera.cx(), v = focal * q.y() / q.z() + camera.cy();
    if (!(u >= margin && u < camera.width - margin && v >= margin && v < camera.height - margin)) {
      continue;
    }
    const float depth =
        from.depth[static_cast<std::size_t>(v) * camera.width + static_cast<std::size_t>(u)];
    if (std::isfinite(depth) && depth >= q.z() - gate) seen->push_back(p);
  }
  return seen;
}

// One way of a pose-graph pair: its edge, and how well it fits.
struct PairFit {
  PoseGraphEdge edge;
  double inlier_fraction = 0;  // of the points aligned, within the gate at the end
};

// Frame `to` aligned to frame `from` from `guess` (AlignWithFallback when pose_graph_pull_in, else
// at the tight gate alone), on the points of `to` that
// `from` could have seen; the edge's information is the point-to-plane fit's J^T J over the pairs
// within the gate, over their residuals' variance (at least the noise floor's). Nothing when the
// alignment does not hold.
std::optional<PairFit> MeasurePair(const KeptFrame& from, const KeptFrame& to,
                                   const Eigen::Isometry3d& guess, const sim::PinholeCamera& camera,
                                   const WalkaroundConfig& config) {
  if (from.surface->size() < 3) return std::nullopt;
  const pcl::PointCloud<pcl::PointNormal>::Ptr source = SeenFrom(from, to, guess, camera, config);
  if (source->empty()) return std::nullopt;
  const IcpOutcome aligned =
      config.pose_graph_pull_in ? AlignWithFallback(source, from.surface, from.index, guess, config)
                                : AlignOnce(source, from.surface, from.index, guess,
                                            config.icp_max_correspondence, config);
  if (!aligned.tracked) return std::nullopt;
  const Eigen::Isometry3f pose = aligned.pose.cast<float>();
  Matrix6d normal_matrix = Matrix6d::Zero();
  double squared_sum = 0;
  for (const auto& [source_index, target_index] : aligned.inliers) {
    const Eigen::Vector3f p = (*source)[source_index].getVector3fMap();
    const auto& q = (*from.surface)[target_index];
    const Eigen::Vector3d n = q.getNormalVector3fMap().cast<double>();
    // The residual n . (pose exp(step) p - q): its gradient in to's frame is (m, p x m), m the
    // normal taken into to's frame.
    const Eigen::Vector3d m = aligned.pose.linear().transpose() * n;
    Vector6d gradient;
    gradient << m, p.cast<double>().cross(m);
    normal_matrix += gradient * gradient.transpose();
    const double r = n.dot((pose * p - q.getVector3fMap()).cast<double>());
    squared_sum += r * r;
  }
  const std::size_t pairs = aligned.inliers.size();
  if (pairs == 0) return std::nullopt;
  const double floor = config.pose_graph_noise_floor;
  const double variance = std::max(squared_sum / static_cast<double>(pairs), floor * floor);
  PairFit fit;
  fit.edge.measured = aligned.pose;
  fit.edge.information = normal_matrix / variance;
  fit.inlier_fraction = aligned.inlier_fraction;
  return fit;
}

// How far apart the two ways of a pair put a point at `depth` in front of the camera, at most:
// `loop` is one way composed with the other (the identity when they agree).
double Disagreement(const Eigen::Isometry3d& loop, double depth) {
  return loop.translation().norm() + Eigen::AngleAxisd(loop.linear()).angle() * depth;
}

}  // namespace

pcl::PointCloud<pcl::PointXYZ>::Ptr NearPointsThinned(const pcl::PointCloud<pcl::PointXYZ>& frame,
                                                      double max_depth, double voxel) {
  pcl::PointCloud<pcl::PointXYZ>::Ptr finite(new pcl::PointCloud<pcl::PointXYZ>);
  for (const auto& p : frame) {
    if (std::isfinite(p.x) && p.x <= max_depth) finite->push_back(p);
  }
  pcl::PointCloud<pcl::PointXYZ>::Ptr thinned(new pcl::PointCloud<pcl::PointXYZ>);
  if (finite->empty()) return thinned;
  pcl::VoxelGrid<pcl::PointXYZ> grid;
  grid.setInputCloud(finite);
  grid.setLeafSize(static_cast<float>(voxel), static_cast<float>(voxel), static_cast<float>(voxel));
  grid.filter(*thinned);
  return thinned;
}

pcl::PointCloud<pcl::PointNormal>::Ptr ThinnedFrame(const pcl::PointCloud<pcl::PointXYZ>& frame,
                                                    double max_depth, double voxel) {
  const pcl::PointCloud<pcl::PointXYZ>::Ptr thinned = NearPointsThinned(frame, max_depth, voxel);
  pcl::PointCloud<pcl::PointNormal>::Ptr out(new pcl::PointCloud<pcl::PointNormal>);
  out->reserve(thinned->size());
  for (const auto& p : *thinned) {
    pcl::PointNormal q;
    q.getVector3fMap() = p.getVector3fMap();
    q.getNormalVector3fMap() = Eigen::Vector3f::Zero();  // point-to-plane uses the target's
    q.curvature = 0;
    out->push_back(q);
  }
  return out;
}

IcpOutcome AlignWithFallback(const pcl::PointCloud<pcl::PointNormal>::Ptr& source,
                             const pcl::PointCloud<pcl::PointNormal>::Ptr& target,
                             const SurfaceIndex& index, const Eigen::Isometry3d& guess,
                             const WalkaroundConfig& config) {
  std::vector<double> gates{config.icp_max_correspondence};
  gates.insert(gates.end(), config.icp_fallback_correspondences.begin(),
               config.icp_fallback_correspondences.end());
  const IcpOutcome first = AlignOnce(source, target, index, guess, gates[0], config);
  if (first.tracked) return first;
  for (std::size_t wide = 1; wide < gates.size(); ++wide) {
    IcpOutcome held = AlignOnce(source, target, index, guess, gates[wide], config);
    if (!held.tracked) continue;
    for (std::size_t finer = wide; finer-- > 0;) {
      const IcpOutcome settled = AlignOnce(source, target, index, held.pose, gates[finer], config);
      if (!settled.tracked) break;
      held = settled;
    }
    held.widened = true;
    return held;
  }
  return first;
}

void BuildSurfaces(std::vector<KeptFrame>& kept, double voxel) {
  ParallelForRanges(static_cast<int>(kept.size()), [&](int begin, int end) {
    for (int k = begin; k < end; ++k) {
      kept[k].surface = SurfaceWithNormals(kept[k].thinned, voxel);
      kept[k].thinned.reset();
      kept[k].index = std::make_shared<const spatial::PointIndex>(*kept[k].surface);
    }
  });
}

std::optional<std::pair<PoseGraphEdge, PoseGraphEdge>> MeasureBothWays(
    const KeptFrame& i, const KeptFrame& j, const Eigen::Isometry3d& guess,
    const sim::PinholeCamera& camera, const WalkaroundConfig& config) {
  std::optional<PairFit> forth = MeasurePair(i, j, guess, camera, config);
  std::optional<PairFit> back = MeasurePair(j, i, guess.inverse(), camera, config);
  if (!forth && !back) return std::nullopt;
  auto agree = [&] {
    return forth && back &&
           Disagreement(forth->edge.measured * back->edge.measured, config.icp_max_depth) <=
               config.pose_graph_max_disagreement;
  };
  if (!agree()) {
    if (!config.pose_graph_pull_in) return std::nullopt;
    const bool redo_back = !back || (forth && forth->inlier_fraction >= back->inlier_fraction);
    std::optional<PairFit>& redone = redo_back ? back : forth;
    const double fitted = redone ? redone->inlier_fraction : 0;
    redone = redo_back ? MeasurePair(j, i, forth->edge.measured.inverse(), camera, config)
                       : MeasurePair(i, j, back->edge.measured.inverse(), camera, config);
    // Started where the other way puts it, the way redone must fit at least as well as it did:
    // else the other way is the one that is off.
    if (!agree() || redone->inlier_fraction < fitted) return std::nullopt;
  }
  return std::pair{forth->edge, back->edge};
}

}  // namespace ingress::sensors_sim
