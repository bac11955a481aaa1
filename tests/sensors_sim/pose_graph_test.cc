// The pose graph against closed-form optima: exact edges give back the poses they were measured
// from, and on translations alone the optimum is the weighted linear least-squares solution; a
// wrong pair among exact ones is dropped and the truth comes back.
#include "sensors_sim/pose_graph.h"

#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <algorithm>
#include <random>
#include <vector>

namespace ingress::sensors_sim {
namespace {

Eigen::Isometry3d RandomPose(std::mt19937_64& rng, double translation, double angle) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  Vector6d step;
  step << translation * u(rng), translation * u(rng), translation * u(rng), angle * u(rng),
      angle * u(rng), angle * u(rng);
  return Perturbed(Eigen::Isometry3d::Identity(), step);
}

TEST(PoseGraphTest, PerturbedAndLoggedStepsAreInverse) {
  std::mt19937_64 rng(1);
  for (int k = 0; k < 20; ++k) {
    const Eigen::Isometry3d pose = RandomPose(rng, 2.0, 1.5);
    Vector6d step;
    step << 0.1, -0.2, 0.05, 0.3, -0.1, 0.2;
    const Vector6d back = PoseLog(pose.inverse() * Perturbed(pose, step));
    EXPECT_TRUE(back.isApprox(step, 1e-12)) << back.transpose();
  }
}

TEST(PoseGraphTest, ExactEdgesAroundALoopGiveBackTheirPoses) {
  std::mt19937_64 rng(7);
  std::vector<Eigen::Isometry3d> truth, start;
  for (int i = 0; i < 8; ++i) {
    truth.push_back(RandomPose(rng, 3.0, 3.0));
    // The anchor starts right; the others up to 5 cm and 3 deg off.
    start.push_back(i == 0 ? truth[0] : truth[i] * RandomPose(rng, 0.05, 0.05));
  }
  std::vector<PoseGraphEdge> edges;
  for (int i = 0; i < 8; ++i) {
    for (const int d : {1, 2}) {
      PoseGraphEdge edge;
      edge.from = i;
      edge.to = (i + d) % 8;
      edge.measured = truth[edge.from].inverse() * truth[edge.to];
      edges.push_back(edge);
    }
  }
  const std::vector<Eigen::Isometry3d> solved = OptimizePoseGraph(start, edges, {});
  ASSERT_EQ(solved.size(), truth.size());
  EXPECT_TRUE(solved[0].isApprox(truth[0], 1e-12));  // the anchor does not move
  for (int i = 1; i < 8; ++i) {
    EXPECT_LT((solved[i].translation() - truth[i].translation()).norm(), 1e-8) << i;
    EXPECT_LT(PoseLog(truth[i].inverse() * solved[i]).tail<3>().norm(), 1e-8) << i;
  }
}

// Translations only (every rotation measured as the identity and held there by an information a
// million million times the translations'): the residual of an edge is then t_to - t_from - m, so
// the optimum solves the weighted normal equations of the incidence matrix, written out here
// independently of the solver.
TEST(PoseGraphTest, OnTranslationsAloneTheOptimumIsTheWeightedLeastSquaresOne) {
  std::mt19937_64 rng(3);
  std::normal_distribution<double> noise(0.0, 0.02);
  const std::vector<Eigen::Vector3d> truth{
      {0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0.2}, {-0.5, 0.5, 0.1}};
  const int n = static_cast<int>(truth.size());
  std::vector<PoseGraphEdge> edges;
  std::vector<double> weights;
  for (int i = 0; i < n; ++i) {
    for (const int d : {1, 2}) {
      PoseGraphEdge edge;
      edge.from = i;
      edge.to = (i + d) % n;
      const Eigen::Vector3d measured =
          truth[edge.to] - truth[edge.from] + Eigen::Vector3d(noise(rng), noise(rng), noise(rng));
      edge.measured = Eigen::Translation3d(measured) * Eigen::Isometry3d::Identity();
      const double weight = 1 + i + 3 * d;
      edge.information.diagonal() << Eigen::Vector3d::Constant(weight),
          Eigen::Vector3d::Constant(1e12);
      edges.push_back(edge);
      weights.push_back(weight);
    }
  }
  // The oracle: unknowns t_1..t_{n-1} (t_0 = 0), one row per edge and axis.
  const int m = static_cast<int>(edges.size());
  Eigen::MatrixXd a = Eigen::MatrixXd::Zero(m, n - 1);
  Eigen::MatrixXd rhs(m, 3);
  for (int e = 0; e < m; ++e) {
    if (edges[e].to > 0) a(e, edges[e].to - 1) += 1;
    if (edges[e].from > 0) a(e, edges[e].from - 1) -= 1;
    rhs.row(e) = edges[e].measured.translation().transpose();
  }
  const Eigen::VectorXd w = Eigen::Map<const Eigen::VectorXd>(weights.data(), m);
  const Eigen::MatrixXd normal = a.transpose() * w.asDiagonal() * a;
  const Eigen::MatrixXd expected = normal.ldlt().solve(a.transpose() * w.asDiagonal() * rhs);

  const std::vector<Eigen::Isometry3d> start(n, Eigen::Isometry3d::Identity());
  const std::vector<Eigen::Isometry3d> solved = OptimizePoseGraph(start, edges, {});
  for (int i = 1; i < n; ++i) {
    EXPECT_LT((solved[i].translation() - expected.row(i - 1).transpose()).norm(), 1e-9) << i;
    EXPECT_LT(PoseLog(solved[i]).tail<3>().norm(), 1e-9) << i;
  }
}

TEST(PoseGraphTest, APriorHoldsANodeThatNoEdgeReachesWhereItStarted) {
  std::mt19937_64 rng(5);
  std::vector<Eigen::Isometry3d> truth;
  for (int i = 0; i < 4; ++i) truth.push_back(RandomPose(rng, 1.0, 1.0));
  std::vector<Eigen::Isometry3d> start = truth;
  start[1] = truth[1] * RandomPose(rng, 0.03, 0.03);
  start[3] = truth[3] * RandomPose(rng, 0.03, 0.03);  // node 3: no edge
  std::vector<PoseGraphEdge> edges;
  for (const auto& [from, to] : {std::pair{0, 1}, std::pair{1, 2}, std::pair{0, 2}}) {
    PoseGraphEdge edge;
    edge.from = from;
    edge.to = to;
    edge.measured = truth[from].inverse() * truth[to];
    edge.information = Matrix6d::Identity() * 1e6;
    edges.push_back(edge);
  }
  PoseGraphOptions options;
  options.prior = Matrix6d::Identity();  // a million times weaker than an edge
  const std::vector<Eigen::Isometry3d> solved = OptimizePoseGraph(start, edges, options);
  EXPECT_TRUE(solved[3].isApprox(start[3], 1e-12));
  // Node 1 goes nearly all the way to where its edges put it: the prior pulls it back by about a
  // millionth of its 3 cm start error.
  EXPECT_LT((solved[1].translation() - truth[1].translation()).norm(), 1e-6);
  EXPECT_LT((solved[2].translation() - truth[2].translation()).norm(), 1e-6);
}

// A loop of 12 poses with exact pairs one to three apart, each pair two edges (its two ways),
// and one pair whose two ways agree with each other and are both 5 cm and 1 deg off.
struct LoopWithAWrongPair {
  std::vector<Eigen::Isometry3d> truth, start;
  std::vector<std::vector<PoseGraphEdge>> groups;
  std::size_t wrong = 0;
};

LoopWithAWrongPair MakeLoopWithAWrongPair() {
  LoopWithAWrongPair loop;
  std::mt19937_64 rng(11);
  const int n = 12;
  for (int i = 0; i < n; ++i) {
    loop.truth.push_back(RandomPose(rng, 3.0, 3.0));
    loop.start.push_back(i == 0 ? loop.truth[0] : loop.truth[i] * RandomPose(rng, 0.03, 0.02));
  }
  Vector6d slip;
  slip << 0.05, 0, 0, 0, 0, 0.0175;
  for (int i = 0; i < n; ++i) {
    for (const int d : {1, 2, 3}) {
      const int j = (i + d) % n;
      Eigen::Isometry3d measured = loop.truth[i].inverse() * loop.truth[j];
      if (i == 5 && d == 3) {
        loop.wrong = loop.groups.size();
        measured = Perturbed(measured, slip);
      }
      PoseGraphEdge forth, back;
      forth.from = back.to = i;
      forth.to = back.from = j;
      forth.measured = measured;
      back.measured = measured.inverse();
      forth.information = back.information = Matrix6d::Identity() * 1e6;
      loop.groups.push_back({forth, back});
    }
  }
  return loop;
}

TEST(PoseGraphTest, APairThatAgreesWithItselfButNotWithTheLoopIsDroppedAndTheTruthComesBack) {
  const LoopWithAWrongPair loop = MakeLoopWithAWrongPair();
  PoseGraphOptions options;
  options.misfit_depth = 2.5;
  // Kept, the wrong pair pulls the poses around it off.
  std::vector<bool> kept;
  const auto pulled = OptimizePoseGraphDroppingMisfits(loop.start, loop.groups, options, &kept);
  EXPECT_EQ(std::count(kept.begin(), kept.end(), false), 0);
  double worst = 0;
  for (std::size_t i = 0; i < loop.truth.size(); ++i) {
    worst = std::max(worst, (pulled[i].translation() - loop.truth[i].translation()).norm());
  }
  EXPECT_GT(worst, 0.005);

  options.max_misfit = 0.02;
  const auto solved = OptimizePoseGraphDroppingMisfits(loop.start, loop.groups, options, &kept);
  ASSERT_EQ(kept.size(), loop.groups.size());
  for (std::size_t g = 0; g < kept.size(); ++g) EXPECT_EQ(kept[g], g != loop.wrong) << g;
  for (std::size_t i = 0; i < loop.truth.size(); ++i) {
    EXPECT_LT((solved[i].translation() - loop.truth[i].translation()).norm(), 1e-8) << i;
    EXPECT_LT(PoseLog(loop.truth[i].inverse() * solved[i]).tail<3>().norm(), 1e-8) << i;
  }
}

TEST(PoseGraphTest, AnEdgesMisfitIsItsResidualsTranslationPlusItsAngleAtTheDepth) {
  PoseGraphEdge edge;  // measured: the identity
  Vector6d off;
  off << 0.003, 0.004, 0, 0, 0.002, 0;  // 5 mm and 2 mrad
  EXPECT_NEAR(EdgeMisfit(edge, Eigen::Isometry3d::Identity(),
                         Perturbed(Eigen::Isometry3d::Identity(), off), 2.5),
              0.005 + 0.002 * 2.5, 1e-12);
}

}  // namespace
}  // namespace ingress::sensors_sim
