// The walkaround's alignments of depth frames (sensors_sim/walkaround.h): a frame thinned for
// ICP, PCL's point-to-plane ICP from a guess with gates that widen when the tight one loses the
// frame, and the pose graph's pairs of frames, each aligned onto the other.
#ifndef INGRESS_SENSORS_SIM_FRAME_ALIGNMENT_H_
#define INGRESS_SENSORS_SIM_FRAME_ALIGNMENT_H_

#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include <Eigen/Geometry>
#include <memory>
#include <optional>
#include <utility>
#include <vector>

#include "sensors_sim/pose_graph.h"
#include "sensors_sim/walkaround.h"
#include "sim/depth_renderer.h"
#include "spatial/point_index.h"

namespace ingress::sensors_sim {

// The frame's finite points up to `max_depth`, thinned to one per voxel (empty when none is left).
pcl::PointCloud<pcl::PointXYZ>::Ptr NearPointsThinned(const pcl::PointCloud<pcl::PointXYZ>& frame,
                                                      double max_depth, double voxel);

// The frame's points up to `max_depth`, thinned to one per voxel: ICP's source.
pcl::PointCloud<pcl::PointNormal>::Ptr ThinnedFrame(const pcl::PointCloud<pcl::PointXYZ>& frame,
                                                    double max_depth, double voxel);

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

// A surface's nearest-point index (spatial/point_index.h).
using SurfaceIndex = std::shared_ptr<const spatial::PointIndex>;

// Aligns a thinned frame (sensor body frame) to a surface with normals (the fused one, or another
// frame's) from `guess`, with the surface's index: PCL's point-to-plane ICP. The tight gate
// (icp_max_correspondence) first: wide pairs pull a frame that faces a flat end sideways, off a
// right start (measured on the golf cart and the Kawasaki with exact odometry: 2-3 cm at 5 cm
// pairs, under 1.5 cm at 2.5-3 cm). A frame the tight gate loses (fewer than
// icp_min_inlier_fraction of its points within it: its guess too far off, as in a sparse
// walkaround) is tried at each wider gate in turn until one holds it, then settled gate by gate
// back down to the tight one; it keeps the pose of the finest gate that held it. Inliers: frame
// points whose nearest surface point lies within that gate.
IcpOutcome AlignWithFallback(const pcl::PointCloud<pcl::PointNormal>::Ptr& source,
                             const pcl::PointCloud<pcl::PointNormal>::Ptr& target,
                             const SurfaceIndex& index, const Eigen::Isometry3d& guess,
                             const WalkaroundConfig& config);

// A frame's clouds kept for the pose graph, and its depth image: what it saw, and what is fused
// again.
struct KeptFrame {
  pcl::PointCloud<pcl::PointNormal>::Ptr source;   // ThinnedFrame
  pcl::PointCloud<pcl::PointXYZ>::Ptr thinned;     // NearPointsThinned at the pose graph's voxel
  pcl::PointCloud<pcl::PointNormal>::Ptr surface;  // those with normals (BuildSurfaces), and
  SurfaceIndex index;                              // their nearest-point index
  std::vector<float> depth;
};

// The kept frames' surfaces (their `thinned` points with normals over 2.5 voxels) and indices,
// over the cores (each frame's are its own); `thinned` is released.
void BuildSurfaces(std::vector<KeptFrame>& kept, double voxel);

// Frames i and j (BuildSurfaces done) aligned each onto the other from `guess`, j's pose in i's
// body frame, each on the points of it that the other could have seen: the two edges (j in i's
// frame, i in j's; their from/to left to the caller) when both hold and agree within
// pose_graph_max_disagreement. With pose_graph_pull_in (else each way is aligned at the tight gate
// alone and the pair is kept only if they agree at once): where the tracking slipped between the
// two frames, one way can hold where the guess put it (a frame 7 cm off along the surfaces still
// keeps enough points within the tight gate) while the other pulls in right (seen on a G1 golf cart
// walkaround, D435i frames: one way 70 mm off the truth, the other 5 mm): so when the two disagree,
// or one does not hold, the way that fits worse is aligned again from where the other puts it, and
// the pair is kept if they then agree and it fits no worse than before.
std::optional<std::pair<PoseGraphEdge, PoseGraphEdge>> MeasureBothWays(
    const KeptFrame& i, const KeptFrame& j, const Eigen::Isometry3d& guess,
    const sim::PinholeCamera& camera, const WalkaroundConfig& config);

}  // namespace ingress::sensors_sim

#endif  // INGRESS_SENSORS_SIM_FRAME_ALIGNMENT_H_
