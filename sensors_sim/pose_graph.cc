#include "sensors_sim/pose_graph.h"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <optional>
#include <vector>

#include "core/check.h"

namespace ingress::sensors_sim {
namespace {

// The residuals' Jacobians are taken numerically, by this step on each of a pose's six motions.
constexpr double kDifferenceStep = 1e-7;
constexpr double kConverged = 1e-6;  // m or rad: a step that moves no pose more than this ends it

// d residual(pose moved by a step) / d step, at `pose`.
template <typename Residual>
Matrix6d NumericJacobian(const Residual& residual, const Eigen::Isometry3d& pose,
                         const Vector6d& at) {
  Matrix6d jacobian;
  for (int k = 0; k < 6; ++k) {
    jacobian.col(k) =
        (residual(Perturbed(pose, Vector6d::Unit(k) * kDifferenceStep)) - at) / kDifferenceStep;
  }
  return jacobian;
}

}  // namespace

Vector6d PoseLog(const Eigen::Isometry3d& error) {
  const Eigen::AngleAxisd rotation(error.linear());
  Vector6d r;
  r.head<3>() = error.translation();
  r.tail<3>() = rotation.angle() * rotation.axis();
  return r;
}

Eigen::Isometry3d Perturbed(const Eigen::Isometry3d& pose, const Vector6d& step) {
  Eigen::Isometry3d delta = Eigen::Isometry3d::Identity();
  const double angle = step.tail<3>().norm();
  if (angle > 0) {
    delta.linear() = Eigen::AngleAxisd(angle, step.tail<3>() / angle).toRotationMatrix();
  }
  delta.translation() = step.head<3>();
  return pose * delta;
}

Vector6d EdgeResidual(const PoseGraphEdge& edge, const Eigen::Isometry3d& from,
                      const Eigen::Isometry3d& to) {
  return PoseLog(edge.measured.inverse() * from.inverse() * to);
}

double EdgeMisfit(const PoseGraphEdge& edge, const Eigen::Isometry3d& from,
                  const Eigen::Isometry3d& to, double depth) {
  const Vector6d r = EdgeResidual(edge, from, to);
  return r.head<3>().norm() + r.tail<3>().norm() * depth;
}

std::vector<Eigen::Isometry3d> OptimizePoseGraph(const std::vector<Eigen::Isometry3d>& start,
                                                 const std::vector<PoseGraphEdge>& edges,
                                                 const PoseGraphOptions& options) {
  const int n = static_cast<int>(start.size());
  INGRESS_CHECK(options.anchor >= 0 && options.anchor < n, "the anchor is one of the poses");
  std::vector<Eigen::Isometry3d> poses = start;
  for (int iteration = 0; iteration < options.iterations; ++iteration) {
    Eigen::MatrixXd h = Eigen::MatrixXd::Zero(6 * n, 6 * n);
    Eigen::VectorXd b = Eigen::VectorXd::Zero(6 * n);
    for (const PoseGraphEdge& edge : edges) {
      INGRESS_CHECK(edge.from >= 0 && edge.from < n && edge.to >= 0 && edge.to < n,
                    "an edge ties two of the poses");
      const Eigen::Isometry3d &from = poses[edge.from], &to = poses[edge.to];
      const Vector6d r = EdgeResidual(edge, from, to);
      const Matrix6d jf = NumericJacobian(
          [&](const Eigen::Isometry3d& moved) { return EdgeResidual(edge, moved, to); }, from, r);
      const Matrix6d jt = NumericJacobian(
          [&](const Eigen::Isometry3d& moved) { return EdgeResidual(edge, from, moved); }, to, r);
      const int f = 6 * edge.from, t = 6 * edge.to;
      const Matrix6d& w = edge.information;
      h.block<6, 6>(f, f) += jf.transpose() * w * jf;
      h.block<6, 6>(f, t) += jf.transpose() * w * jt;
      h.block<6, 6>(t, f) += jt.transpose() * w * jf;
      h.block<6, 6>(t, t) += jt.transpose() * w * jt;
      b.segment<6>(f) += jf.transpose() * w * r;
      b.segment<6>(t) += jt.transpose() * w * r;
    }
    for (int i = 0; i < n; ++i) {
      const Eigen::Isometry3d& initial = start[i];
      auto prior = [&](const Eigen::Isometry3d& pose) { return PoseLog(initial.inverse() * pose); };
      const Vector6d r = prior(poses[i]);
      const Matrix6d j = NumericJacobian(prior, poses[i], r);
      h.block<6, 6>(6 * i, 6 * i) += j.transpose() * options.prior * j;
      b.segment<6>(6 * i) += j.transpose() * options.prior * r;
    }
    // The anchor stays: its rows and columns become the identity's, its right-hand side zero.
    const int a = 6 * options.anchor;
    h.middleRows(a, 6).setZero();
    h.middleCols(a, 6).setZero();
    h.block<6, 6>(a, a).setIdentity();
    b.segment<6>(a).setZero();
    const Eigen::VectorXd step = h.ldlt().solve(-b);
    if (!step.allFinite()) break;  // a node nothing constrains (no edge and no prior)
    double largest = 0;
    for (int i = 0; i < n; ++i) {
      poses[i] = Perturbed(poses[i], step.segment<6>(6 * i));
      largest = std::max(largest, step.segment<6>(6 * i).cwiseAbs().maxCoeff());
    }
    if (largest < kConverged) break;
  }
  return poses;
}

std::vector<Eigen::Isometry3d> OptimizePoseGraphDroppingMisfits(
    const std::vector<Eigen::Isometry3d>& poses,
    const std::vector<std::vector<PoseGraphEdge>>& groups, const PoseGraphOptions& options,
    std::vector<bool>* kept) {
  std::vector<bool> in(groups.size(), true);
  for (;;) {
    std::vector<PoseGraphEdge> edges;
    for (std::size_t g = 0; g < groups.size(); ++g) {
      if (in[g]) edges.insert(edges.end(), groups[g].begin(), groups[g].end());
    }
    std::vector<Eigen::Isometry3d> solved = OptimizePoseGraph(poses, edges, options);
    std::optional<std::size_t> worst;
    double worst_misfit = options.max_misfit;
    for (std::size_t g = 0; g < groups.size(); ++g) {
      if (!in[g]) continue;
      for (const PoseGraphEdge& edge : groups[g]) {
        const double misfit =
            EdgeMisfit(edge, solved[edge.from], solved[edge.to], options.misfit_depth);
        if (misfit > worst_misfit) {
          worst_misfit = misfit;
          worst = g;
        }
      }
    }
    if (!worst) {
      if (kept) *kept = in;
      return solved;
    }
    in[*worst] = false;
  }
}

}  // namespace ingress::sensors_sim
