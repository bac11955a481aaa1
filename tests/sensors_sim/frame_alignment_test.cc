// Two neighbouring Xtion frames of the golf cart's walkaround aligned each onto the other, against
// the true relative pose of the path they were taken on: from the truth the pair stays on it;
// pulled in (pose_graph_pull_in) from a guess that slipped along the vehicle's side as the
// tracking does, it comes back to the truth; not pulled in, it is refused or on the truth; from a
// guess far off, no wrong pair is kept.
#include "sensors_sim/frame_alignment.h"

#include <gtest/gtest.h>

#include <cmath>
#include <iostream>
#include <numbers>
#include <vector>

#include "models/vehicle_geometry.h"
#include "sensors_sim/depth_camera.h"
#include "sensors_sim/tsdf_volume.h"
#include "sensors_sim/xtion.h"
#include "tests/support/catalog.h"
#include "tests/support/rendered_scene.h"

namespace ingress::sensors_sim {
namespace {

// Frames `first` and `first + 1` of the golf cart's walkaround path, kept as the pose graph keeps
// them, with the true pose of the second in the first's body frame.
struct FramePair {
  std::vector<KeptFrame> kept;
  Eigen::Isometry3d truth = Eigen::Isometry3d::Identity();
  sim::PinholeCamera pinhole;
};

class FrameAlignmentTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    scene_.vehicle = models::BuildVehicle(testing::CatalogSpec("golf_cart"));
    scene_.placement = {0.4, -0.3, 0.5};
    truth_ = models::ComputeTruth(scene_.vehicle.spec);
    rendered_ = new testing::RenderedScene(testing::MakeRenderedScene(scene_));
  }
  static void TearDownTestSuite() { delete rendered_; }

  static FramePair TakePair(int first, const WalkaroundConfig& config) {
    const XtionSimulator xtion{XtionConfig{}};
    const DepthCamera camera = XtionDepthCamera(xtion, *rendered_->world, *rendered_->renderer);
    const std::vector<Eigen::Isometry3d> path = WalkaroundPath(truth_, scene_.placement, config);
    FramePair pair;
    EXPECT_TRUE(rendered_->ok());
    if (!rendered_->ok()) return pair;
    pair.pinhole = camera.pinhole;
    pair.truth = path[first].inverse() * path[first + 1];
    for (int k = first; k <= first + 1; ++k) {
      auto frame = camera.frame(path[k], 7 + k);
      EXPECT_TRUE(frame.ok()) << frame.error().Message();
      if (!frame.ok()) return pair;
      pair.kept.push_back(KeptFrame{
          ThinnedFrame(frame.value(), config.icp_max_depth, config.icp_source_voxel),
          NearPointsThinned(frame.value(), config.icp_max_depth, config.pose_graph_target_voxel),
          nullptr, nullptr, DepthFromOrganizedCloud(frame.value())});
    }
    BuildSurfaces(pair.kept, config.pose_graph_target_voxel);
    return pair;
  }

  // How far `measured` (the second frame in the first's) puts the second frame from the truth:
  // its translation error plus its rotation error at the tracking's depth cut.
  static double ErrorAt(const Eigen::Isometry3d& measured, const Eigen::Isometry3d& truth,
                        double depth) {
    const Eigen::Isometry3d error = truth.inverse() * measured;
    return error.translation().norm() + Eigen::AngleAxisd(error.linear()).angle() * depth;
  }

  static sim::SceneDescription scene_;
  static models::VehicleTruth truth_;
  static testing::RenderedScene* rendered_;
};

sim::SceneDescription FrameAlignmentTest::scene_;
models::VehicleTruth FrameAlignmentTest::truth_;
testing::RenderedScene* FrameAlignmentTest::rendered_ = nullptr;

// An alignment on the truth: within 1.5 cm at the depth cut (2.5 m), the translation error plus
// the rotation's there; the slips below are 5 and 7 cm.
constexpr double kAgreed = 0.015;

// Frame 12 of 100 faces the cart's passenger side; the next is 0.16 m further along the path.
constexpr int kFirstFrame = 12;

TEST_F(FrameAlignmentTest, FromTheTruthBothWaysStayOnItAndAgree) {
  const WalkaroundConfig config;
  const FramePair pair = TakePair(kFirstFrame, config);
  ASSERT_EQ(pair.kept.size(), 2u);
  const auto both = MeasureBothWays(pair.kept[0], pair.kept[1], pair.truth, pair.pinhole, config);
  ASSERT_TRUE(both.has_value());
  const double forth = ErrorAt(both->first.measured, pair.truth, config.icp_max_depth);
  const double back = ErrorAt(both->second.measured.inverse(), pair.truth, config.icp_max_depth);
  std::cout << "from the truth: forth " << forth * 1000 << " mm, back " << back * 1000 << " mm\n";
  // One alignment of two Xtion frames is good to a few mm (measured: 5 and 1 mm).
  EXPECT_LT(forth, kAgreed);
  EXPECT_LT(back, kAgreed);
  // The edges' information is a point-to-plane fit's J^T J: symmetric, positive definite.
  for (const PoseGraphEdge* edge : {&both->first, &both->second}) {
    EXPECT_TRUE(edge->information.isApprox(edge->information.transpose()));
    EXPECT_GT(edge->information.ldlt().vectorD().minCoeff(), 0);
  }
}

// The tracking slips along the surfaces it sees (issue 33: 5-7 cm between two D435i frames): the
// pair is measured from the slipped guess and must come back to the truth, not keep the slip.
TEST_F(FrameAlignmentTest, PulledInFromAGuessThatSlippedAlongTheSideThePairComesBackToTheTruth) {
  WalkaroundConfig config;
  config.pose_graph_pull_in = true;
  const FramePair pair = TakePair(kFirstFrame, config);
  ASSERT_EQ(pair.kept.size(), 2u);
  // Slips along the path (the first frame's body y, sideways to what it looks at), both ways.
  for (const double slip : {-0.07, -0.05, 0.05, 0.07}) {
    const Eigen::Isometry3d guess = Eigen::Translation3d(0, slip, 0) * pair.truth;
    const auto both = MeasureBothWays(pair.kept[0], pair.kept[1], guess, pair.pinhole, config);
    ASSERT_TRUE(both.has_value()) << "slip " << slip;
    const double forth = ErrorAt(both->first.measured, pair.truth, config.icp_max_depth);
    const double back = ErrorAt(both->second.measured.inverse(), pair.truth, config.icp_max_depth);
    std::cout << "slip " << slip * 1000 << " mm: forth " << forth * 1000 << " mm, back "
              << back * 1000 << " mm\n";
    EXPECT_LT(forth, kAgreed) << "slip " << slip;
    EXPECT_LT(back, kAgreed) << "slip " << slip;
  }
}

// Not pulled in (the Xtion's default), a pair from a slipped guess is kept only if its two ways
// agree at once: then it is on the truth too.
TEST_F(FrameAlignmentTest, NotPulledInAPairFromASlippedGuessIsRefusedOrOnTheTruth) {
  const WalkaroundConfig config;
  ASSERT_FALSE(config.pose_graph_pull_in);
  const FramePair pair = TakePair(kFirstFrame, config);
  ASSERT_EQ(pair.kept.size(), 2u);
  int kept = 0;
  for (const double slip : {-0.07, -0.05, 0.05, 0.07}) {
    const Eigen::Isometry3d guess = Eigen::Translation3d(0, slip, 0) * pair.truth;
    const auto both = MeasureBothWays(pair.kept[0], pair.kept[1], guess, pair.pinhole, config);
    if (!both) continue;
    ++kept;
    EXPECT_LT(ErrorAt(both->first.measured, pair.truth, config.icp_max_depth), kAgreed);
    EXPECT_LT(ErrorAt(both->second.measured.inverse(), pair.truth, config.icp_max_depth), kAgreed);
  }
  std::cout << "not pulled in: " << kept << " of 4 slipped pairs kept\n";
}

// A guess far off (half a metre and 20 deg): whatever the alignments find, a pair that is kept
// agrees with the truth; none that keeps the error.
TEST_F(FrameAlignmentTest, PulledInFromAGuessFarOffNoWrongPairIsKept) {
  WalkaroundConfig config;
  config.pose_graph_pull_in = true;
  const FramePair pair = TakePair(kFirstFrame, config);
  ASSERT_EQ(pair.kept.size(), 2u);
  const Eigen::Isometry3d guess =
      Eigen::Translation3d(0.3, 0.4, 0.1) *
      Eigen::AngleAxisd(std::numbers::pi / 9, Eigen::Vector3d::UnitZ()) * pair.truth;
  const auto both = MeasureBothWays(pair.kept[0], pair.kept[1], guess, pair.pinhole, config);
  if (both) {
    EXPECT_LT(ErrorAt(both->first.measured, pair.truth, config.icp_max_depth), kAgreed);
    EXPECT_LT(ErrorAt(both->second.measured.inverse(), pair.truth, config.icp_max_depth), kAgreed);
  }
  std::cout << "from 0.5 m and 20 deg off: " << (both ? "kept, on the truth" : "refused") << "\n";
}

}  // namespace
}  // namespace ingress::sensors_sim
