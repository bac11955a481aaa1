// The walkaround model: the paper's KinFu scan (Section II, Fig. 3), a minute-long handheld Xtion
// sweep around the vehicle fused into one cloud. Here: a loop around the vehicle at eye height,
// depth frames along it (the Xtion's, as the paper's, or a RealSense's), odometry with drift as
// each frame's first guess, frame-to-model ICP tracking against the surface fused so far, TSDF
// fusion at the tracked pose; then (ours) a pose graph over pairs of neighbouring frames that
// closes the loop, the frames fused again at its poses; and the final surface voxelized at 0.025 m
// (paper, Section II).
#ifndef INGRESS_SENSORS_SIM_WALKAROUND_H_
#define INGRESS_SENSORS_SIM_WALKAROUND_H_

#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include <Eigen/Geometry>
#include <cstdint>
#include <functional>
#include <vector>

#include "core/result.h"
#include "models/mjcf.h"
#include "models/vehicle_truth.h"
#include "sensors_sim/depth_camera.h"
#include "sensors_sim/tsdf_volume.h"
#include "sim/sim_world.h"

namespace ingress::sensors_sim {

struct WalkaroundConfig {
  // The path: one loop at `clearance` from the footprint rectangle, the camera at `height` (a
  // person holding the Xtion at eye level; the paper's scan was handheld) bobbing by
  // `height_wobble` twice per loop, looking at the nearest point of the vehicle's centreline
  // (kept half a width inside the ends) at `target_height`.
  int frames = 100;
  double clearance = 1.2;       // m from the footprint's sides to the path (ours: inside 0.75-4 m)
  double height = 1.6;          // m
  double height_wobble = 0.05;  // m
  double target_height = 0.5;   // m
  // Odometry (a visual-inertial or leg-odometry guess): each step's motion is scaled by
  // 1 + scale_bias and perturbed by Gaussian noise; the errors accumulate, so the guess drifts.
  double odometry_scale_bias = 0.03;        // ours: a few per cent, typical of leg odometry
  double odometry_translation_sigma = 0.1;  // fraction of the step's length
  double odometry_rotation_sigma = 0.005;   // rad per step, on each axis
  // What of each frame is used at all: depths past fusion_max_depth are dropped (0 keeps every
  // depth), and so are pixels within edge_erosion pixels of a depth jump of more than
  // edge_erosion_jump of the nearer depth (0 keeps every pixel). The Xtion's frames are used
  // whole, as the paper's KinFu did.
  double fusion_max_depth = 0;      // m
  int edge_erosion = 0;             // pixels
  double edge_erosion_jump = 0.05;  // relative depth step
  // A stereo camera's frames (DepthCamera::stereo, the RealSenses) are used otherwise (ours,
  // measured on two G1 golf cart and Gator walkarounds, docs/measurements.md): their noise grows
  // as Z^2 s / (f B) (the D435i's 2.3 cm at 2.5 m, over twice the Xtion's), so depths past
  // 2.5 m are not fused (fused, they biased the floor by 4-6 mm); their edges are fattened and
  // float between the surfaces (Intel's "edge fattening"), so two pixels around each jump are
  // dropped (kept, they moved the wheel 1.5-2 cm); and with both, tracking to 3 m holds best
  // (at 2 m it drifted 2-4 cm). Their pose-graph pairs are pulled in (pose_graph_pull_in: a
  // D435i's tracking slips 5-7 cm between two frames, and the pairs across the slip left the loop
  // open there). A pair's two ways may disagree by 3 cm rather than the Xtion's 1 cm, each about
  // the camera's depth RMS at the tracking cut (the D435i's 34 mm at 3 m; the Xtion's 10 mm at
  // 2.5 m): at 1 cm half of a D435i walkaround's pairs were refused, the loop's own among them,
  // and a model came out 7-8 cm off where it closed (docs/measurements.md).
  struct FrameUse {
    double icp_max_depth = 3.0;     // m
    double fusion_max_depth = 2.5;  // m
    int edge_erosion = 2;           // pixels
    double edge_erosion_jump = 0.05;
    double pose_graph_max_disagreement = 0.03;  // m
    bool pose_graph_pull_in = true;
    // No pair is dropped for its misfit (below): on the G1 sweep's D435i walkarounds, at 2 cm the
    // models came out 26 mm off in the mean of the medians against 17 (pairs the loop needed
    // went), and at 5 cm none was dropped.
    double pose_graph_max_misfit = 0;  // m
  } stereo;
  // Frame-to-model ICP, point to plane (Newcombe et al. 2011, Section 3.5; here PCL's).
  // The frame is cut at icp_max_depth and thinned to one point per icp_source_voxel. The cut is
  // what keeps tracking accurate: axial noise grows with the square of range (Nguyen et al.
  // 2012: 10 mm at 2.5 m, 26 mm at 4 m), and with the far points the pose error doubled here.
  double icp_max_depth = 2.5;      // m (ours, measured on the golf cart walkaround)
  double icp_source_voxel = 0.04;  // m
  // Pairs up to icp_max_correspondence apart (ours: at 5 cm the frames facing an end slid 2-3 cm
  // sideways, at 2.5 cm the Kawasaki's model came out 6.5 cm long). A frame that keeps too few
  // inliers so is retried from its guess at each wider gate in turn (ours: a sparse walkaround's
  // guess is 10-30 cm off), then settled back down to the tight gate.
  double icp_max_correspondence = 0.03;                                // m
  std::vector<double> icp_fallback_correspondences{0.05, 0.10, 0.20};  // m, ascending
  int icp_max_iterations = 30;
  double icp_transformation_epsilon = 1e-6;  // PCL's stop test on the squared change
  double icp_min_inlier_fraction = 0.3;      // below it the frame is "lost": the guess stands
  // The pose graph (ours; KinFu has none, sensors_sim/pose_graph.h): after tracking, each frame
  // and each of the next pose_graph_reach frames around the loop (the last ones and the first:
  // the loop closes) are aligned onto each other, both ways, by the same ICP and gate as the
  // tracking, on the points the other frame could have seen, onto the other frame thinned to
  // pose_graph_target_voxel; the poses that agree best with all those alignments are what the
  // model is fused at. 0 fuses at the tracked poses, as KinFu does (docs/measurements.md).
  int pose_graph_reach = 3;
  double pose_graph_target_voxel = 0.02;  // m; normals over 2.5 of these
  // A pair whose two ways put a point at icp_max_depth further apart than this is not used (ours:
  // a wrong alignment disagrees with its reverse). At 1 cm, as the Xtion's depth noise at the
  // tracking cut, it refused 10-30 % of the catalog sweep's pairs, the two ways of pairs measured
  // from guesses 1 mm off among them (their two errors add up), and the loop lay open where the
  // tracking slipped: four of its 16 models came out 18 mm off (docs/measurements.md).
  double pose_graph_max_disagreement = 0.03;  // m
  // Both ways of a pair can agree and be wrong together, stuck where a slipped guess left them (a
  // pair 78 mm off). After the optimum, the pair whose edge it misfits most, by more than this
  // at icp_max_depth (EdgeMisfit), is dropped and the graph solved again, until none is (ours:
  // catalog and realistic sweeps' walkarounds, docs/measurements.md: at 1 cm good pairs went and
  // a model came out 47 mm off; 1.5 to 2.5 cm gave the same poses). 0 drops none.
  double pose_graph_max_misfit = 0.02;  // m
  // Whether a pair is pulled in as tracking pulls in a lost frame: each way aligned with the
  // widening gates, and when the two ways disagree the one that fits worse aligned again from
  // where the other puts it (frame_alignment.h, MeasureBothWays). Off, a pair is aligned at the
  // tight gate alone from the tracked poses and kept only if its two ways agree at once. Off for
  // the Xtion's frames: on the paper's head it brought 94-98 % of the catalog sweep's views
  // within 2 cm and 0.5 deg (91 % off), but two of the eight walkaround accuracy scenes then
  // registered a random view 0.24 and 3 m off unflagged and gates.yaml's wheels came out off
  // (p95 centre 70 mm); on for a stereo camera's (below). docs/measurements.md.
  bool pose_graph_pull_in = false;
  // A pair's point-to-plane residuals count as at least this noise (ours: so that a pair that
  // fits unusually well does not outweigh all the others).
  double pose_graph_noise_floor = 0.003;  // m
  // Each pose is also held to its tracked pose by a prior this loose (ours: it decides only what
  // no pair does, such as where a frame that no pair holds stays).
  double pose_graph_prior_translation = 0.1;       // m
  double pose_graph_prior_rotation = 0.034906585;  // rad (2 deg)
  int pose_graph_iterations = 20;                  // Gauss-Newton steps at most (ours)
  // Fusion and output. `tsdf` is the volume the frames are tracked against; the output is fused
  // into a second volume like it but truncated at output_truncation. Behind what a frame sees,
  // the volume takes the frame's (negative) distance up to the truncation, so a part thinner than
  // that and seen from both sides swells (the steering wheel's tube). Tracking keeps the wider
  // band, which tracks better (docs/measurements.md).
  TsdfConfig tsdf;
  double output_truncation = 0.03;  // m; at least tsdf.voxel_size
  double volume_margin = 0.8;    // m of ground kept around the footprint (the paper's model has it)
  double volume_headroom = 0.2;  // m above the vehicle's highest part
  float output_min_weight = 3;   // frames that must agree before a voxel is output (ours)
  double output_voxel = 0.025;   // m (paper, Section II)
};

struct WalkaroundFrame {
  Eigen::Isometry3d true_pose = Eigen::Isometry3d::Identity();      // world from sensor body
  Eigen::Isometry3d odometry_pose = Eigen::Isometry3d::Identity();  // the drifting guess
  Eigen::Isometry3d tracked_pose = Eigen::Isometry3d::Identity();   // after ICP
  Eigen::Isometry3d fused_pose = Eigen::Isometry3d::Identity();     // after the pose graph
  bool tracked = false;        // ICP converged with enough inliers (frame 0: the anchor)
  bool widened = false;        // the tight gate lost it; a wider one pulled it in
  double inlier_fraction = 0;  // of the thinned frame within the correspondence distance
  double rms_error = 0;        // m, over those inliers
};

// Where a walkaround's time went, in wall-clock milliseconds over all its frames (reported,
// never asserted): the camera's frames (render and sensor model), the fused surface extracted
// for each frame to track against, the tracking (the frame cut and thinned, and ICP), fusion
// into the two volumes (both passes), the pose graph (the frames' surfaces, every pair's
// alignments and the solve) and the output surface voxelized.
struct WalkaroundTiming {
  double frames_ms = 0;
  double surface_ms = 0;
  double tracking_ms = 0;
  double fusion_ms = 0;
  double pose_graph_ms = 0;
  double output_ms = 0;
};

struct WalkaroundModel {
  pcl::PointCloud<pcl::PointXYZ> cloud;  // world frame, voxelized at output_voxel
  std::vector<WalkaroundFrame> frames;
  int pose_graph_pairs = 0;  // alignments that held and tied two poses (each pair is aligned
                             // both ways)
  WalkaroundTiming timing;
};

// The true path: `config.frames` poses around the vehicle at equal steps, counter-clockwise seen
// from above, starting beside the passenger door.
std::vector<Eigen::Isometry3d> WalkaroundPath(const models::VehicleTruth& truth,
                                              const models::WorldPlacement& placement,
                                              const WalkaroundConfig& config);

// The world box a walkaround's volumes span: the footprint's corners plus the margin, from just
// under the ground to the world's vehicle's top plus the headroom.
VolumeBounds FusionBounds(const sim::SimWorld& world, const models::VehicleTruth& truth,
                          const models::WorldPlacement& placement, const WalkaroundConfig& config);

// The odometry's poses for a true path: frame 0 is exact (the robot knows where it started), each
// later one is the previous guess composed with the true step, scaled and perturbed.
std::vector<Eigen::Isometry3d> DriftingOdometry(const std::vector<Eigen::Isometry3d>& path,
                                                const WalkaroundConfig& config, std::uint64_t seed);

// The translation error of the last frame, in metres, for the odometry, for the tracker and
// after the pose graph.
struct WalkaroundDrift {
  double odometry = 0;
  double tracked = 0;
  double fused = 0;
};
WalkaroundDrift FinalDrift(const std::vector<WalkaroundFrame>& frames);

// The configuration's own errors, named by key: fewer than 2 frames, a correspondence gate that is
// not positive, fallback gates that do not ascend from it, a negative pose-graph reach or a pose
// graph's voxel, noise floor or priors that are not positive.
Status ValidateWalkaroundConfig(const WalkaroundConfig& config);

// Captures the walkaround in `world` with `camera` and fuses it (a configuration
// ValidateWalkaroundConfig refuses is refused first). The fused volume spans the footprint plus the
// margin and the vehicle's height plus the headroom (from the world's vehicle). `progress`, when
// given, is called after each frame with (frames done, frames in all).
Result<WalkaroundModel> CaptureWalkaround(const sim::SimWorld& world, const DepthCamera& camera,
                                          const models::VehicleTruth& truth,
                                          const models::WorldPlacement& placement,
                                          const WalkaroundConfig& config, std::uint64_t seed,
                                          const std::function<void(int, int)>& progress = nullptr);

}  // namespace ingress::sensors_sim

#endif  // INGRESS_SENSORS_SIM_WALKAROUND_H_
