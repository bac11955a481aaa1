#include "sensors_sim/walkaround.h"

#include <pcl/features/normal_3d.h>
#include <pcl/filters/voxel_grid.h>
#include <pcl/registration/icp.h>
#include <pcl/registration/transformation_estimation_point_to_plane_lls.h>
#include <pcl/search/kdtree.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <random>
#include <string>
#include <utility>
#include <vector>

#include "core/parallel.h"
#include "sensors_sim/pose_graph.h"
#include "sensors_sim/sensor_poses.h"

namespace ingress::sensors_sim {
namespace {

// Seeds of the frames' noise: the walkaround's seed times a stride larger than any frame
// count, plus the frame.
constexpr std::uint64_t kFrameSeedStride = 1'000'003;

// The world box the volume spans: the footprint's corners plus the margin, from just under the
// ground to the vehicle's top plus the headroom.
VolumeBounds FusionBounds(const sim::SimWorld& world, const models::VehicleTruth& truth,
                          const models::WorldPlacement& placement, const WalkaroundConfig& config) {
  const Eigen::Isometry3d world_from_vehicle = placement.WorldFromVehicle();
  const double top = models::BoundingBox(world.scene().vehicle).max().z();
  Eigen::AlignedBox3d box;
  const double hl = truth.footprint.length / 2, hw = truth.footprint.width / 2;
  for (const double sx : {-1.0, 1.0}) {
    for (const double sy : {-1.0, 1.0}) {
      const Eigen::Vector3d corner(truth.footprint.x + sx * hl, truth.footprint.y + sy * hw, 0);
      box.extend(world_from_vehicle * corner);
    }
  }
  VolumeBounds bounds;
  bounds.min = box.min() - Eigen::Vector3d(config.volume_margin, config.volume_margin, 0);
  bounds.max = box.max() + Eigen::Vector3d(config.volume_margin, config.volume_margin, 0);
  bounds.min.z() = -config.tsdf.truncation;  // the ground's back side
  bounds.max.z() = top + config.volume_headroom;
  return bounds;
}

// The frame's finite points up to `max_depth`, thinned to one per voxel (empty when none is left).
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

// The frame's points up to `max_depth`, thinned to one per voxel: ICP's source.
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

struct IcpOutcome {
  explicit IcpOutcome(const Eigen::Isometry3d& start) : pose(start) {}  // untracked, at start
  Eigen::Isometry3d pose;
  bool tracked = false;
  bool widened = false;
  double inlier_fraction = 0;
  double rms_error = 0;
  // (source index, target index) of the source points whose nearest target point lies within
  // the gate at the final pose.
  std::vector<std::pair<int, int>> inliers;
};

using SurfaceTree = pcl::search::KdTree<pcl::PointNormal>;

// One run of PCL's point-to-plane ICP of the thinned frame (sensor body frame) onto the fused
// surface (world frame, its k-d tree built once per frame), from `start`, pairing points up to
// `gate` apart. Inliers: frame points whose nearest surface point lies within the gate.
IcpOutcome AlignOnce(const pcl::PointCloud<pcl::PointNormal>::Ptr& source,
                     const pcl::PointCloud<pcl::PointNormal>::Ptr& target,
                     const SurfaceTree::Ptr& tree, const Eigen::Isometry3d& start, double gate,
                     const WalkaroundConfig& config) {
  IcpOutcome outcome{start};
  pcl::IterativeClosestPoint<pcl::PointNormal, pcl::PointNormal> icp;
  icp.setTransformationEstimation(
      pcl::make_shared<pcl::registration::TransformationEstimationPointToPlaneLLS<
          pcl::PointNormal, pcl::PointNormal>>());
  icp.setInputSource(source);
  icp.setInputTarget(target);
  icp.setSearchMethodTarget(tree, /*force_no_recompute=*/true);
  icp.setMaxCorrespondenceDistance(gate);
  icp.setMaximumIterations(config.icp_max_iterations);
  icp.setTransformationEpsilon(config.icp_transformation_epsilon);
  pcl::PointCloud<pcl::PointNormal> aligned;
  icp.align(aligned, start.matrix().cast<float>());
  if (!icp.hasConverged()) return outcome;

  std::vector<int> index(1);
  std::vector<float> squared(1);
  double sum = 0;
  for (std::size_t k = 0; k < aligned.size(); ++k) {
    if (tree->nearestKSearch(aligned[k], 1, index, squared) == 1 && squared[0] <= gate * gate) {
      outcome.inliers.emplace_back(static_cast<int>(k), index[0]);
      sum += squared[0];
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

// Aligns the thinned frame to the fused surface, starting from the odometry's `guess`. The tight
// gate first: wide pairs pull a frame that faces a flat end sideways, off a right start (measured
// on the golf cart and the Kawasaki with exact odometry: 2-3 cm at 5 cm pairs, under 1.5 cm at
// 2.5-3 cm). A frame the tight gate loses (its guess too far off, as in a sparse walkaround) is
// tried at each wider gate in turn until one holds it, then settled gate by gate back down to the
// tight one; it keeps the pose of the finest gate that held it.
IcpOutcome TrackFrame(const pcl::PointCloud<pcl::PointNormal>::Ptr& source,
                      const pcl::PointCloud<pcl::PointNormal>::Ptr& target,
                      const Eigen::Isometry3d& guess, const WalkaroundConfig& config) {
  if (source->empty() || target->size() < 3) return IcpOutcome{guess};
  const SurfaceTree::Ptr tree(new SurfaceTree);
  tree->setInputCloud(target);
  std::vector<double> gates{config.icp_max_correspondence};
  gates.insert(gates.end(), config.icp_fallback_correspondences.begin(),
               config.icp_fallback_correspondences.end());
  const IcpOutcome first = AlignOnce(source, target, tree, guess, gates[0], config);
  if (first.tracked) return first;
  for (std::size_t wide = 1; wide < gates.size(); ++wide) {
    IcpOutcome held = AlignOnce(source, target, tree, guess, gates[wide], config);
    if (!held.tracked) continue;
    for (std::size_t finer = wide; finer-- > 0;) {
      const IcpOutcome settled = AlignOnce(source, target, tree, held.pose, gates[finer], config);
      if (!settled.tracked) break;
      held = settled;
    }
    held.widened = true;
    return held;
  }
  return first;
}

pcl::PointCloud<pcl::PointXYZ> VoxelizedSurface(const TsdfVolume& volume, float min_weight,
                                                double voxel) {
  const pcl::PointCloud<pcl::PointNormal> surface = volume.ExtractSurface(min_weight);
  pcl::PointCloud<pcl::PointXYZ>::Ptr points(new pcl::PointCloud<pcl::PointXYZ>);
  points->reserve(surface.size());
  for (const auto& p : surface) points->push_back(pcl::PointXYZ(p.x, p.y, p.z));
  pcl::PointCloud<pcl::PointXYZ> out;
  pcl::VoxelGrid<pcl::PointXYZ> grid;
  grid.setInputCloud(points);
  grid.setLeafSize(static_cast<float>(voxel), static_cast<float>(voxel), static_cast<float>(voxel));
  grid.filter(out);
  out.sensor_origin_.setZero();
  out.sensor_orientation_.setIdentity();
  return out;
}

// The thinned points of a frame (NearPointsThinned at `voxel`) with their normals, over 2.5
// voxels: what another frame is aligned to in a pose-graph pair.
pcl::PointCloud<pcl::PointNormal>::Ptr SurfaceWithNormals(
    const pcl::PointCloud<pcl::PointXYZ>::Ptr& thinned, double voxel) {
  pcl::PointCloud<pcl::PointNormal>::Ptr out(new pcl::PointCloud<pcl::PointNormal>);
  if (thinned->empty()) return out;
  pcl::PointCloud<pcl::Normal> normals;
  pcl::NormalEstimation<pcl::PointXYZ, pcl::Normal> estimation;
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

// A frame's clouds kept for the pose graph, and its depth image: what it saw, and what is fused
// again.
struct KeptFrame {
  pcl::PointCloud<pcl::PointNormal>::Ptr source;   // ThinnedFrame
  pcl::PointCloud<pcl::PointXYZ>::Ptr thinned;     // NearPointsThinned at the pose graph's voxel
  pcl::PointCloud<pcl::PointNormal>::Ptr surface;  // SurfaceWithNormals of it, and its k-d tree
  SurfaceTree::Ptr tree;
  std::vector<float> depth;
};

// The kept frames' surfaces and k-d trees, over the cores (each frame's are its own).
void BuildSurfaces(std::vector<KeptFrame>& kept, double voxel) {
  ParallelForRanges(static_cast<int>(kept.size()), [&](int begin, int end) {
    for (int k = begin; k < end; ++k) {
      kept[k].surface = SurfaceWithNormals(kept[k].thinned, voxel);
      kept[k].thinned.reset();
      kept[k].tree.reset(new SurfaceTree);
      if (!kept[k].surface->empty()) kept[k].tree->setInputCloud(kept[k].surface);
    }
  });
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

// Frame `to` aligned to frame `from` from the tracked poses' relative pose, at the tight gate, on
// the points of `to` that `from` could have seen; the edge's information is the point-to-plane
// fit's J^T J over the pairs within the gate, over their residuals' variance (at least the noise
// floor's). False when the alignment does not hold.
bool MeasurePair(const KeptFrame& from, const KeptFrame& to, const Eigen::Isometry3d& guess,
                 const sim::PinholeCamera& camera, const WalkaroundConfig& config,
                 PoseGraphEdge& edge) {
  if (from.surface->size() < 3) return false;
  const pcl::PointCloud<pcl::PointNormal>::Ptr source = SeenFrom(from, to, guess, camera, config);
  if (source->empty()) return false;
  const double gate = config.icp_max_correspondence;
  const IcpOutcome aligned = AlignOnce(source, from.surface, from.tree, guess, gate, config);
  if (!aligned.tracked) return false;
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
  if (pairs == 0) return false;
  const double floor = config.pose_graph_noise_floor;
  const double variance = std::max(squared_sum / static_cast<double>(pairs), floor * floor);
  edge.measured = aligned.pose;
  edge.information = normal_matrix / variance;
  return true;
}

// How far apart the two ways of a pair put a point at `depth` in front of the camera, at most:
// `loop` is one way composed with the other (the identity when they agree).
double Disagreement(const Eigen::Isometry3d& loop, double depth) {
  return loop.translation().norm() + Eigen::AngleAxisd(loop.linear()).angle() * depth;
}

// The pose graph over the kept frames (walkaround.h, pose_graph_reach): the frames' fused poses.
std::vector<Eigen::Isometry3d> PoseGraphPoses(const std::vector<KeptFrame>& kept,
                                              const std::vector<WalkaroundFrame>& frames,
                                              const sim::PinholeCamera& camera,
                                              const WalkaroundConfig& config, int& pairs) {
  const int n = static_cast<int>(frames.size());
  std::vector<Eigen::Isometry3d> tracked;
  for (const WalkaroundFrame& f : frames) tracked.push_back(f.tracked_pose);
  const int reach = std::min(config.pose_graph_reach, n - 1);
  // Each frame's pairs to the frames after it, measured over the cores (the frames' clouds and
  // trees are only read) and gathered in frame order, so the result does not depend on the number
  // of threads. Each pair is measured both ways, each frame aligned onto the other: with the
  // Xtion's noise an alignment places the aligned frame a little inward and upward of the other,
  // whichever it is, so one way round the loop closes small and the two ways cancel (measured on
  // the golf cart walkaround against the true poses: one way, 0.3-0.4 mm per pair and the fused
  // poses 8.9 mm off in the median; both ways, 5.3 mm, and 4.7 mm when a pair is used only if
  // both ways hold and agree, pose_graph_max_disagreement; without the noise, 0.1-0.2 mm one way).
  std::vector<std::vector<PoseGraphEdge>> from_frame(n);
  ParallelForRanges(n, [&](int begin, int end) {
    for (int i = begin; i < end; ++i) {
      for (int d = 1; d <= reach; ++d) {
        const int j = (i + d) % n;
        // A short loop would meet a pair twice, once each way round.
        if (2 * d > n || (2 * d == n && j < i)) continue;
        PoseGraphEdge forth, back;
        forth.from = back.to = i;
        forth.to = back.from = j;
        const Eigen::Isometry3d guess = tracked[i].inverse() * tracked[j];
        if (MeasurePair(kept[i], kept[j], guess, camera, config, forth) &&
            MeasurePair(kept[j], kept[i], guess.inverse(), camera, config, back) &&
            Disagreement(forth.measured * back.measured, config.icp_max_depth) <=
                config.pose_graph_max_disagreement) {
          from_frame[i].push_back(forth);
          from_frame[i].push_back(back);
        }
      }
    }
  });
  std::vector<PoseGraphEdge> edges;
  for (const auto& frame_edges : from_frame) {
    edges.insert(edges.end(), frame_edges.begin(), frame_edges.end());
  }
  pairs = static_cast<int>(edges.size());
  PoseGraphOptions options;
  options.anchor = 0;
  options.iterations = config.pose_graph_iterations;
  const double t = config.pose_graph_prior_translation, r = config.pose_graph_prior_rotation;
  options.prior.diagonal() << Eigen::Vector3d::Constant(1 / (t * t)),
      Eigen::Vector3d::Constant(1 / (r * r));
  return OptimizePoseGraph(tracked, edges, options);
}

}  // namespace

std::vector<Eigen::Isometry3d> WalkaroundPath(const models::VehicleTruth& truth,
                                              const models::WorldPlacement& placement,
                                              const WalkaroundConfig& config) {
  // The loop is the footprint rectangle grown by the clearance: four sides joined by quarter
  // circles about the corners, walked counter-clockwise at equal steps of arc length.
  const double hl = truth.footprint.length / 2, hw = truth.footprint.width / 2;
  const double c = config.clearance, quarter = std::numbers::pi / 2 * c;
  struct Piece {
    double length;
    Eigen::Vector2d origin;     // a side's start, or an arc's centre
    Eigen::Vector2d direction;  // a side's unit direction; zero for an arc
    double angle;               // an arc's start angle
  };
  const Eigen::Vector2d arc = Eigen::Vector2d::Zero();
  const Piece pieces[] = {
      {2 * hl, {-hl, -hw - c}, {1, 0}, 0}, {quarter, {hl, -hw}, arc, -std::numbers::pi / 2},
      {2 * hw, {hl + c, -hw}, {0, 1}, 0},  {quarter, {hl, hw}, arc, 0},
      {2 * hl, {hl, hw + c}, {-1, 0}, 0},  {quarter, {-hl, hw}, arc, std::numbers::pi / 2},
      {2 * hw, {-hl - c, hw}, {0, -1}, 0}, {quarter, {-hl, -hw}, arc, std::numbers::pi},
  };
  double perimeter = 0;
  for (const Piece& piece : pieces) perimeter += piece.length;
  auto point_at = [&](double s) {
    s = std::fmod(s, perimeter);
    for (const Piece& piece : pieces) {
      if (s <= piece.length) {
        if (piece.direction != arc) return Eigen::Vector2d(piece.origin + s * piece.direction);
        const double angle = piece.angle + s / c;
        return Eigen::Vector2d(piece.origin +
                               c * Eigen::Vector2d(std::cos(angle), std::sin(angle)));
      }
      s -= piece.length;
    }
    return Eigen::Vector2d(pieces[0].origin);
  };
  // Start beside the passenger door: the middle of the right side (left-hand drive) or the left.
  const bool left_hand_drive = truth.drive == models::DriveSide::kLeft;
  const double start = left_hand_drive ? hl : hl + perimeter / 2;

  const Eigen::Isometry3d world_from_vehicle = placement.WorldFromVehicle();
  const Eigen::Vector2d centre(truth.footprint.x, truth.footprint.y);
  const double reach = std::max(hl - hw, 0.0);  // the centreline the camera looks at
  std::vector<Eigen::Isometry3d> path;
  for (int k = 0; k < config.frames; ++k) {
    const double phase = 2 * std::numbers::pi * k / config.frames;
    const Eigen::Vector2d ground = centre + point_at(start + perimeter * k / config.frames);
    const Eigen::Vector3d eye(ground.x(), ground.y(),
                              config.height + config.height_wobble * std::sin(2 * phase));
    const Eigen::Vector3d target(centre.x() + std::clamp(ground.x() - centre.x(), -reach, reach),
                                 centre.y(), config.target_height);
    path.push_back(LookAt(world_from_vehicle * eye, world_from_vehicle * target));
  }
  return path;
}

std::vector<Eigen::Isometry3d> DriftingOdometry(const std::vector<Eigen::Isometry3d>& path,
                                                const WalkaroundConfig& config,
                                                std::uint64_t seed) {
  std::vector<Eigen::Isometry3d> odometry;
  if (path.empty()) return odometry;
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> unit(0.0, 1.0);
  odometry.push_back(path.front());
  for (std::size_t k = 1; k < path.size(); ++k) {
    const Eigen::Isometry3d step = path[k - 1].inverse() * path[k];
    const double length = step.translation().norm();
    Eigen::Vector3d translation = step.translation() * (1 + config.odometry_scale_bias);
    for (int axis = 0; axis < 3; ++axis) {
      translation[axis] += config.odometry_translation_sigma * length * unit(rng);
    }
    Eigen::Vector3d rotation_error;
    for (int axis = 0; axis < 3; ++axis) {
      rotation_error[axis] = config.odometry_rotation_sigma * unit(rng);
    }
    Eigen::Isometry3d noisy = Eigen::Isometry3d::Identity();
    const double angle = rotation_error.norm();
    noisy.linear() = step.linear();
    if (angle > 0) {
      noisy.linear() *= Eigen::AngleAxisd(angle, rotation_error / angle).toRotationMatrix();
    }
    noisy.translation() = translation;
    odometry.push_back(odometry.back() * noisy);
  }
  return odometry;
}

WalkaroundDrift FinalDrift(const std::vector<WalkaroundFrame>& frames) {
  if (frames.empty()) return {};
  const WalkaroundFrame& last = frames.back();
  return {(last.odometry_pose.translation() - last.true_pose.translation()).norm(),
          (last.tracked_pose.translation() - last.true_pose.translation()).norm(),
          (last.fused_pose.translation() - last.true_pose.translation()).norm()};
}

Status ValidateWalkaroundConfig(const WalkaroundConfig& config) {
  if (config.frames < 2) return Error{"walkaround", "needs at least 2 frames"};
  if (!(config.icp_max_correspondence > 0)) {
    return Error{"walkaround.icp_max_correspondence",
                 "must be positive, got " + std::to_string(config.icp_max_correspondence) + " m"};
  }
  if (config.pose_graph_reach < 0) {
    return Error{"walkaround.pose_graph_reach", "must be 0 (no pose graph) or more, got " +
                                                    std::to_string(config.pose_graph_reach)};
  }
  const std::pair<const char*, double> positive[] = {
      {"walkaround.pose_graph_target_voxel", config.pose_graph_target_voxel},
      {"walkaround.pose_graph_noise_floor", config.pose_graph_noise_floor},
      {"walkaround.pose_graph_max_disagreement", config.pose_graph_max_disagreement},
      {"walkaround.pose_graph_prior_translation", config.pose_graph_prior_translation},
      {"walkaround.pose_graph_prior_rotation", config.pose_graph_prior_rotation}};
  for (const auto& [key, value] : positive) {
    if (!(value > 0)) return Error{key, "must be positive, got " + std::to_string(value)};
  }
  if (!(config.output_truncation >= config.tsdf.voxel_size)) {
    return Error{"walkaround.output_truncation",
                 "must be at least tsdf.voxel_size (" + std::to_string(config.tsdf.voxel_size) +
                     " m), got " + std::to_string(config.output_truncation) + " m"};
  }
  double finer_gate = config.icp_max_correspondence;
  for (const double gate : config.icp_fallback_correspondences) {
    if (!(gate > finer_gate)) {
      return Error{"walkaround.icp_fallback_correspondences",
                   "must ascend from icp_max_correspondence, got " + std::to_string(gate) +
                       " m after " + std::to_string(finer_gate) + " m"};
    }
    finer_gate = gate;
  }
  return OkStatus();
}

Result<WalkaroundModel> CaptureWalkaround(const sim::SimWorld& world, const DepthCamera& camera,
                                          const models::VehicleTruth& truth,
                                          const models::WorldPlacement& placement,
                                          const WalkaroundConfig& walkaround, std::uint64_t seed,
                                          const std::function<void(int, int)>& progress) {
  INGRESS_RETURN_IF_ERROR(ValidateWalkaroundConfig(walkaround));
  WalkaroundConfig config = walkaround;
  if (camera.stereo) {  // a stereo camera's frames are used as its own settings say
    config.icp_max_depth = walkaround.stereo.icp_max_depth;
    config.fusion_max_depth = walkaround.stereo.fusion_max_depth;
    config.edge_erosion = walkaround.stereo.edge_erosion;
    config.edge_erosion_jump = walkaround.stereo.edge_erosion_jump;
  }
  const VolumeBounds bounds = FusionBounds(world, truth, placement, config);
  auto volume = TsdfVolume::Create(bounds, config.tsdf);
  if (!volume.ok()) return volume.error();
  TsdfConfig output_tsdf = config.tsdf;
  output_tsdf.truncation = config.output_truncation;
  auto output = TsdfVolume::Create(bounds, output_tsdf);
  if (!output.ok()) return output.error();
  const std::vector<Eigen::Isometry3d> path = WalkaroundPath(truth, placement, config);
  const std::vector<Eigen::Isometry3d> odometry = DriftingOdometry(path, config, seed);

  WalkaroundModel model;
  const bool pose_graph = config.pose_graph_reach > 0;
  std::vector<KeptFrame> kept;
  for (int k = 0; k < config.frames; ++k) {
    auto frame = camera.frame(path[k], seed * kFrameSeedStride + k);
    if (!frame.ok()) return frame.error();
    DropUnreliablePixels(frame.value(), config.fusion_max_depth, config.edge_erosion,
                         config.edge_erosion_jump);
    const pcl::PointCloud<pcl::PointNormal>::Ptr source =
        ThinnedFrame(frame.value(), config.icp_max_depth, config.icp_source_voxel);
    WalkaroundFrame record;
    record.true_pose = path[k];
    record.odometry_pose = odometry[k];
    if (k == 0) {
      record.tracked_pose = path[0];  // the anchor: the world frame is where the scan began
      record.tracked = true;
      record.inlier_fraction = 1;
    } else {
      const Eigen::Isometry3d guess =
          model.frames.back().tracked_pose * (odometry[k - 1].inverse() * odometry[k]);
      const pcl::PointCloud<pcl::PointNormal>::Ptr surface(
          new pcl::PointCloud<pcl::PointNormal>(volume.value().ExtractSurface(1)));
      const IcpOutcome outcome = TrackFrame(source, surface, guess, config);
      record.tracked_pose = outcome.pose;
      record.tracked = outcome.tracked;
      record.widened = outcome.widened;
      record.inlier_fraction = outcome.inlier_fraction;
      record.rms_error = outcome.rms_error;
    }
    std::vector<float> depth = DepthFromOrganizedCloud(frame.value());
    volume.value().Integrate(depth, camera.pinhole, record.tracked_pose);
    record.fused_pose = record.tracked_pose;
    if (pose_graph) {
      kept.push_back(KeptFrame{
          source,
          NearPointsThinned(frame.value(), config.icp_max_depth, config.pose_graph_target_voxel),
          nullptr, nullptr, std::move(depth)});
    } else {
      output.value().Integrate(depth, camera.pinhole, record.tracked_pose);
    }
    model.frames.push_back(record);
    if (progress) progress(k + 1, config.frames);
  }
  if (pose_graph) {
    BuildSurfaces(kept, config.pose_graph_target_voxel);
    const std::vector<Eigen::Isometry3d> poses =
        PoseGraphPoses(kept, model.frames, camera.pinhole, config, model.pose_graph_pairs);
    for (int k = 0; k < config.frames; ++k) {
      model.frames[k].fused_pose = poses[k];
      output.value().Integrate(kept[k].depth, camera.pinhole, poses[k]);
    }
  }
  model.cloud = VoxelizedSurface(output.value(), config.output_min_weight, config.output_voxel);
  return model;
}

}  // namespace ingress::sensors_sim
