#include "sensors_sim/walkaround.h"

#include <pcl/filters/voxel_grid.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <random>
#include <string>
#include <utility>
#include <vector>

#include "core/parallel.h"
#include "core/stopwatch.h"
#include "sensors_sim/frame_alignment.h"
#include "sensors_sim/pose_graph.h"
#include "sensors_sim/sensor_poses.h"

namespace ingress::sensors_sim {
namespace {

// Seeds of the frames' noise: the walkaround's seed times a stride larger than any frame
// count, plus the frame.
constexpr std::uint64_t kFrameSeedStride = 1'000'003;

// A frame tracked onto the fused surface (AlignWithFallback, the surface's index built here).
IcpOutcome TrackFrame(const pcl::PointCloud<pcl::PointNormal>::Ptr& source,
                      const pcl::PointCloud<pcl::PointNormal>::Ptr& target,
                      const Eigen::Isometry3d& guess, const WalkaroundConfig& config) {
  if (source->empty() || target->size() < 3) return IcpOutcome{guess};
  return AlignWithFallback(source, target, std::make_shared<const spatial::PointIndex>(*target),
                           guess, config);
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
  // indices are only read) and gathered in frame order, so the result does not depend on the number
  // of threads. Each pair is measured both ways, each frame aligned onto the other: with the
  // Xtion's noise an alignment places the aligned frame a little inward and upward of the other,
  // whichever it is, so one way round the loop closes small and the two ways cancel (measured on
  // the golf cart walkaround against the true poses: one way, 0.3-0.4 mm per pair and the fused
  // poses 8.9 mm off in the median; both ways, 5.3 mm, and 4.7 mm when a pair is used only if
  // both ways hold and agree, pose_graph_max_disagreement; without the noise, 0.1-0.2 mm one way).
  // Each pair's two ways, one group (a pair the optimum misfits is dropped whole).
  std::vector<std::vector<std::vector<PoseGraphEdge>>> from_frame(n);
  ParallelForRanges(n, [&](int begin, int end) {
    for (int i = begin; i < end; ++i) {
      for (int d = 1; d <= reach; ++d) {
        const int j = (i + d) % n;
        // A short loop would meet a pair twice, once each way round.
        if (2 * d > n || (2 * d == n && j < i)) continue;
        const Eigen::Isometry3d guess = tracked[i].inverse() * tracked[j];
        const auto both = MeasureBothWays(kept[i], kept[j], guess, camera, config);
        if (both) {
          auto [forth, back] = *both;
          forth.from = back.to = i;
          forth.to = back.from = j;
          from_frame[i].push_back({forth, back});
        }
      }
    }
  });
  std::vector<std::vector<PoseGraphEdge>> groups;
  for (const auto& frame_pairs : from_frame) {
    groups.insert(groups.end(), frame_pairs.begin(), frame_pairs.end());
  }
  PoseGraphOptions options;
  options.anchor = 0;
  options.iterations = config.pose_graph_iterations;
  const double t = config.pose_graph_prior_translation, r = config.pose_graph_prior_rotation;
  options.prior.diagonal() << Eigen::Vector3d::Constant(1 / (t * t)),
      Eigen::Vector3d::Constant(1 / (r * r));
  if (config.pose_graph_max_misfit > 0) options.max_misfit = config.pose_graph_max_misfit;
  options.misfit_depth = config.icp_max_depth;
  std::vector<bool> used;
  std::vector<Eigen::Isometry3d> poses =
      OptimizePoseGraphDroppingMisfits(tracked, groups, options, &used);
  pairs = 0;
  for (std::size_t g = 0; g < groups.size(); ++g) {
    if (used[g]) pairs += static_cast<int>(groups[g].size());
  }
  return poses;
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
      {"walkaround.stereo.pose_graph_max_disagreement", config.stereo.pose_graph_max_disagreement},
      {"walkaround.pose_graph_prior_translation", config.pose_graph_prior_translation},
      {"walkaround.pose_graph_prior_rotation", config.pose_graph_prior_rotation}};
  for (const auto& [key, value] : positive) {
    if (!(value > 0)) return Error{key, "must be positive, got " + std::to_string(value)};
  }
  const std::pair<const char*, double> off_or_positive[] = {
      {"walkaround.pose_graph_max_misfit", config.pose_graph_max_misfit},
      {"walkaround.stereo.pose_graph_max_misfit", config.stereo.pose_graph_max_misfit}};
  for (const auto& [key, value] : off_or_positive) {
    if (!(value >= 0)) {
      return Error{key, "must be 0 (none dropped) or positive, got " + std::to_string(value)};
    }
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
    config.pose_graph_max_disagreement = walkaround.stereo.pose_graph_max_disagreement;
    config.pose_graph_pull_in = walkaround.stereo.pose_graph_pull_in;
    config.pose_graph_max_misfit = walkaround.stereo.pose_graph_max_misfit;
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
  WalkaroundTiming& timing = model.timing;
  for (int k = 0; k < config.frames; ++k) {
    Clock::time_point start = Clock::now();
    auto frame = camera.frame(path[k], seed * kFrameSeedStride + k);
    if (!frame.ok()) return frame.error();
    timing.frames_ms += MillisecondsSince(start);
    start = Clock::now();
    DropUnreliablePixels(frame.value(), config.fusion_max_depth, config.edge_erosion,
                         config.edge_erosion_jump);
    const pcl::PointCloud<pcl::PointNormal>::Ptr source =
        ThinnedFrame(frame.value(), config.icp_max_depth, config.icp_source_voxel);
    timing.tracking_ms += MillisecondsSince(start);  // the frame cut and thinned
    start = Clock::now();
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
      timing.surface_ms += MillisecondsSince(start);
      start = Clock::now();
      const IcpOutcome outcome = TrackFrame(source, surface, guess, config);
      record.tracked_pose = outcome.pose;
      record.tracked = outcome.tracked;
      record.widened = outcome.widened;
      record.inlier_fraction = outcome.inlier_fraction;
      record.rms_error = outcome.rms_error;
    }
    timing.tracking_ms += MillisecondsSince(start);
    start = Clock::now();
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
    timing.fusion_ms += MillisecondsSince(start);
    model.frames.push_back(record);
    if (progress) progress(k + 1, config.frames);
  }
  if (pose_graph) {
    Clock::time_point start = Clock::now();
    BuildSurfaces(kept, config.pose_graph_target_voxel);
    const std::vector<Eigen::Isometry3d> poses =
        PoseGraphPoses(kept, model.frames, camera.pinhole, config, model.pose_graph_pairs);
    timing.pose_graph_ms = MillisecondsSince(start);
    start = Clock::now();
    for (int k = 0; k < config.frames; ++k) {
      model.frames[k].fused_pose = poses[k];
      output.value().Integrate(kept[k].depth, camera.pinhole, poses[k]);
    }
    timing.fusion_ms += MillisecondsSince(start);
  }
  const Clock::time_point start = Clock::now();
  model.cloud = VoxelizedSurface(output.value(), config.output_min_weight, config.output_voxel);
  timing.output_ms = MillisecondsSince(start);
  return model;
}

}  // namespace ingress::sensors_sim
