// A pose graph (ours: the paper's KinFu scan has none). Frame-to-model tracking drifts, and on a
// loop around a vehicle the drift warps the fused model: the last frames snap back onto the
// first frames' surface, so the far side is where the error stays (measured on the golf cart: 2-5
// mm off early, 10-16 mm on the far side, 2.5 mm at the end). Here each edge is a relative pose
// measured by aligning one frame to another, with the information (inverse covariance) of that
// alignment, and the poses are those that agree best with every edge at once: the closing edges
// spread a loop's drift over the whole loop.
//
// Written here rather than with Ceres or g2o: it is a dense Gauss-Newton over at most a few
// hundred poses (one 6n x 6n solve a step, milliseconds at n = 100), and Debian's Ceres would add
// a large dependency for those few lines; PCL's LUM (Lu and Milios) optimises point-to-point
// correspondences, where the edges here carry the point-to-plane information that lets a frame
// facing a flat panel slide only along it.
#ifndef INGRESS_SENSORS_SIM_POSE_GRAPH_H_
#define INGRESS_SENSORS_SIM_POSE_GRAPH_H_

#include <Eigen/Geometry>
#include <limits>
#include <vector>

namespace ingress::sensors_sim {

using Vector6d = Eigen::Matrix<double, 6, 1>;
using Matrix6d = Eigen::Matrix<double, 6, 6>;

// The small motion (translation, rotation vector) of `error` = from^-1 to, and its inverse: the
// pose `step` moves `pose` to in its own frame.
Vector6d PoseLog(const Eigen::Isometry3d& error);
Eigen::Isometry3d Perturbed(const Eigen::Isometry3d& pose, const Vector6d& step);

struct PoseGraphEdge {
  int from = 0, to = 0;
  Eigen::Isometry3d measured = Eigen::Isometry3d::Identity();  // from's frame from to's frame
  // Of the residual PoseLog(measured^-1 from^-1 to), in to's frame.
  Matrix6d information = Matrix6d::Identity();
};

struct PoseGraphOptions {
  int anchor = 0;       // this node stays where it is (it defines the frame)
  int iterations = 20;  // Gauss-Newton steps at most; fewer once no pose moves 1 um or 1 urad
  // Every other node is also held to where it started with this information (of
  // PoseLog(start^-1 pose)): weak, so that it decides only what no edge does, such as where a node
  // with no edge stays.
  Matrix6d prior = Matrix6d::Zero();
  // OptimizePoseGraphDroppingMisfits: a group of edges some edge of which the optimum misfits by
  // more than this (EdgeMisfit at misfit_depth) is dropped, the worst first.
  double max_misfit = std::numeric_limits<double>::infinity();  // m
  double misfit_depth = 0;                                      // m
};

// The residual of an edge at the given poses (world from node).
Vector6d EdgeResidual(const PoseGraphEdge& edge, const Eigen::Isometry3d& from,
                      const Eigen::Isometry3d& to);

// How far an edge's residual at the given poses moves a point `depth` in front of its `to` node,
// at most: the residual's translation plus its rotation's angle times the depth.
double EdgeMisfit(const PoseGraphEdge& edge, const Eigen::Isometry3d& from,
                  const Eigen::Isometry3d& to, double depth);

// The poses (world from node) that minimise the sum over the edges of r^T information r, and of
// the priors, from `poses` as the start.
std::vector<Eigen::Isometry3d> OptimizePoseGraph(const std::vector<Eigen::Isometry3d>& poses,
                                                 const std::vector<PoseGraphEdge>& edges,
                                                 const PoseGraphOptions& options);

// OptimizePoseGraph over the edges of every group (a group: the edges one measurement gave, such
// as a pair's two ways), then, while the optimum misfits some group's edge by more than
// options.max_misfit, the group with the largest misfit is dropped and the graph solved again
// from `poses`. Edges that agree with each other can still be wrong together (a pair's two ways
// both stuck where a slipped guess left them); the loop's other edges then disagree with them.
// `kept`, when given, gets which groups were kept.
std::vector<Eigen::Isometry3d> OptimizePoseGraphDroppingMisfits(
    const std::vector<Eigen::Isometry3d>& poses,
    const std::vector<std::vector<PoseGraphEdge>>& groups, const PoseGraphOptions& options,
    std::vector<bool>* kept = nullptr);

}  // namespace ingress::sensors_sim

#endif  // INGRESS_SENSORS_SIM_POSE_GRAPH_H_
