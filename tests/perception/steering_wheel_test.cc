// The steering-wheel detector on synthetic cabins (tests/support/synthetic_cabin.h) whose wheel is
// exactly known: found and fitted in 3-D with its spokes (and not a rod that misses the hub nor a
// clump by the rim), absent, cut to less than half, on the right, a fit kept from straying off its
// footprint, and the ridge test that keeps a steep face from passing for a rim.
#include "perception/steering_wheel.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <vector>

#include "tests/support/synthetic_cabin.h"

namespace ingress::perception {
namespace {

using testing::CabinCloud;
using testing::SyntheticCabin;

constexpr double kDeg = std::numbers::pi / 180;

SteeringWheelEstimate Find(const SyntheticCabin& cabin, const pcl::PointCloud<pcl::PointXYZ>& cloud,
                           const WheelConfig& config = {}) {
  return FindSteeringWheel(cloud, {cabin.length, cabin.width}, config, 3);
}

void ExpectWheel(const SyntheticCabin& cabin, const SteeringWheelEstimate& w) {
  ASSERT_EQ(w.status, PartStatus::kFound) << w.reason;
  EXPECT_GE(w.score, 0.5);
  ASSERT_TRUE(w.fitted);
  EXPECT_LT((w.centre - cabin.wheel_centre).norm(), 0.003);
  EXPECT_NEAR(w.radius, cabin.wheel_radius, 0.002);
  EXPECT_NEAR(w.tilt, cabin.wheel_tilt, 1 * kDeg);
  EXPECT_NEAR(w.tube_radius, cabin.tube_radius, 0.002);
  // The normal points up and toward the driver (-x).
  EXPECT_GT(w.normal.z(), 0);
  EXPECT_LT(w.normal.x(), 0);
}

// Every spoke found, each within 2 deg of where it is, and no other.
void ExpectSpokes(const SyntheticCabin& cabin, const SteeringWheelEstimate& w) {
  ASSERT_EQ(w.spoke_angles.size(), cabin.spoke_angles.size());
  std::vector<double> truth = cabin.spoke_angles;
  std::sort(truth.begin(), truth.end());
  for (std::size_t i = 0; i < truth.size(); ++i) {
    EXPECT_NEAR(w.spoke_angles[i], truth[i], 2 * kDeg) << "spoke " << i;
  }
}

TEST(SteeringWheelTest, FindsAndFitsTheWheel) {
  const SyntheticCabin cabin;
  const SteeringWheelEstimate w = Find(cabin, CabinCloud(cabin));
  ExpectWheel(cabin, w);
  ExpectSpokes(cabin, w);
}

TEST(SteeringWheelTest, SpokeAnglesOfTwoThreeAndFourSpokeWheelsAndNone) {
  // The vehicle models' layouts (models::SpokeAngles), a lopsided one, and a rim alone.
  constexpr double q = std::numbers::pi / 2;
  for (const std::vector<double>& spokes : std::vector<std::vector<double>>{
           {q, 3 * q}, {q / 2, 3 * q / 2, 5 * q / 2, 7 * q / 2}, {0.3, 2.0, 4.1}, {}}) {
    SyntheticCabin cabin;
    cabin.spoke_angles = spokes;
    const SteeringWheelEstimate w = Find(cabin, CabinCloud(cabin));
    ExpectWheel(cabin, w);
    ExpectSpokes(cabin, w);
  }
}

// The point in the cabin wheel's plane `rho` from its centre, `angle_deg` from its 12 o'clock
// toward its side (the spokes' convention).
Eigen::Vector3d InWheelPlane(const SyntheticCabin& cabin, double rho, double angle_deg) {
  const WheelPlaneAxes axes =
      PlaneAxes(Eigen::Vector3d(-std::sin(cabin.wheel_tilt), 0, std::cos(cabin.wheel_tilt)));
  return cabin.wheel_centre +
         rho * (std::cos(angle_deg * kDeg) * axes.up + std::sin(angle_deg * kDeg) * axes.side);
}

// The cabin with `extra` points: the wheel and its spokes are found as they are, and with the
// spoke bounds `lifted` the extra points pass for one more spoke.
void ExpectNoSpokeOf(const SyntheticCabin& cabin, const std::vector<Eigen::Vector3d>& extra,
                     const WheelConfig& lifted) {
  pcl::PointCloud<pcl::PointXYZ> cloud = CabinCloud(cabin);
  for (const Eigen::Vector3d& q : extra) {
    pcl::PointXYZ p;
    p.getVector3fMap() = q.cast<float>();
    cloud.push_back(p);
  }
  const SteeringWheelEstimate w = Find(cabin, cloud);
  ExpectWheel(cabin, w);
  ExpectSpokes(cabin, w);
  EXPECT_EQ(Find(cabin, cloud, lifted).spoke_angles.size(), cabin.spoke_angles.size() + 1);
}

// A rod in the wheel's plane between hub and rim that does not run to the hub (its axis passes
// 4.1 cm from the centre, past wheel.spoke_max_offset) is not a spoke.
TEST(SteeringWheelTest, ARodThatMissesTheHubIsNoSpoke) {
  const SyntheticCabin cabin;
  const Eigen::Vector3d from = InWheelPlane(cabin, 0.07, 340), to = InWheelPlane(cabin, 0.15, 320);
  std::vector<Eigen::Vector3d> rod;
  for (double s = 0; s <= 1; s += 0.02) rod.push_back(from + s * (to - from));
  WheelConfig lifted;
  lifted.spoke_max_offset = 1.0;
  ExpectNoSpokeOf(cabin, rod, lifted);
}

// A clump of points in the wheel's plane next to the rim, 5.5 cm deep and 15 deg wide, is not a
// spoke: it is about half as wide as long (wheel.spoke_max_width).
TEST(SteeringWheelTest, AClumpByTheRimIsNoSpoke) {
  const SyntheticCabin cabin;
  std::vector<Eigen::Vector3d> clump;
  for (double rho = 0.095; rho <= 0.15; rho += 0.005) {
    for (double angle = 307.5; angle <= 322.5; angle += 2.5) {
      clump.push_back(InWheelPlane(cabin, rho, angle));
    }
  }
  WheelConfig lifted;
  lifted.spoke_max_width = 1.0;
  lifted.spoke_max_offset = 1.0;
  ExpectNoSpokeOf(cabin, clump, lifted);
}

TEST(SteeringWheelTest, SpokeAnglesAreTheWheelsOwnSeenFromEitherEnd) {
  // The cabin turned around: the wheel faces +x and sits at -y, its spokes are where they were.
  SyntheticCabin cabin;
  cabin.spoke_angles = {0.3, 2.0, 4.1};
  const SteeringWheelEstimate w = Find(cabin, testing::TurnedAround(CabinCloud(cabin)));
  ASSERT_EQ(w.status, PartStatus::kFound) << w.reason;
  EXPECT_GT(w.normal.x(), 0);
  ExpectSpokes(cabin, w);
}

TEST(SteeringWheelTest, FindsARightHandWheel) {
  SyntheticCabin cabin;
  cabin.wheel_centre.y() = -0.25;
  const SteeringWheelEstimate w = Find(cabin, CabinCloud(cabin));
  ExpectWheel(cabin, w);
  ExpectSpokes(cabin, w);
  EXPECT_LT(w.centre.y(), 0);
}

// Issue 31: on a real UTV's fused model the rim's 3-D fit started from the median height of the
// slice's points near the footprint ellipse, most of them a dashboard's lip and the column's
// shroud under the rim, and came out 15-17 cm low, leaning the wrong way. Here a lip 12 cm under
// the rim's lowest point spans the wheel, a shroud rises under the hub, and the rim is sampled
// sparsely (as a walkaround sees a 3 cm tube): the fit starts from the rim's own evidence.
TEST(SteeringWheelTest, ALipAndAColumnShroudUnderTheRimDoNotPullItDown) {
  SyntheticCabin cabin;
  const double lowest = cabin.wheel_centre.z() - cabin.wheel_radius * std::sin(cabin.wheel_tilt);
  cabin.slabs_beneath = {
      {-0.05, cabin.floor_x_max, 0.0, 0.5, lowest - 0.12},   // the lip over the footwell
      {0.12, cabin.floor_x_max, 0.19, 0.31, lowest - 0.04},  // the column's shroud
  };
  const auto cloud = CabinCloud(cabin, nullptr, 0.01, 0.12);
  const SteeringWheelEstimate w = Find(cabin, cloud);
  ExpectWheel(cabin, w);
}

TEST(SteeringWheelTest, NoWheelIsNoEvidence) {
  SyntheticCabin cabin;
  cabin.has_wheel = false;
  const SteeringWheelEstimate w = Find(cabin, CabinCloud(cabin));
  EXPECT_EQ(w.status, PartStatus::kNoEvidence) << w.score;
  EXPECT_LT(w.score, 0.5);
}

// A footprint no sample voted for (wheel.min_score at its lowest admits one) is reported as it
// is, at the slice's middle height, without a rim fit: on a level plate at wheel height every
// sample is against the wheel or neither.
TEST(SteeringWheelTest, AFootprintWithoutRimEvidenceIsNotFitted) {
  const SyntheticCabin cabin;
  pcl::PointCloud<pcl::PointXYZ> plate;
  for (double x = -cabin.length / 2 + 0.005; x < cabin.length / 2; x += 0.01) {
    for (double y = -cabin.width / 2 + 0.005; y < cabin.width / 2; y += 0.01) {
      plate.push_back(testing::Point(x, y, 1.0));
    }
  }
  WheelConfig config;
  config.min_score = -1;
  const SteeringWheelEstimate w = Find(cabin, plate, config);
  ASSERT_EQ(w.status, PartStatus::kFound) << w.reason;
  EXPECT_LE(w.score, 0);
  EXPECT_FALSE(w.fitted);
  EXPECT_DOUBLE_EQ(w.centre.z(), (config.z_min + config.z_max) / 2);
}

TEST(SteeringWheelTest, LessThanHalfARimIsNoEvidence) {
  const SyntheticCabin cabin;
  // Only the left third of the rim is in view.
  const auto cloud = CabinCloud(cabin, [&](double, double y) {
    return y > cabin.wheel_centre.y() + 0.5 * cabin.wheel_radius;
  });
  EXPECT_NE(Find(cabin, cloud).status, PartStatus::kFound);
}

TEST(SteeringWheelTest, AFitThatMovesFartherThanFitMaxShiftFromTheFootprintIsNotKept) {
  const SyntheticCabin cabin;
  const auto cloud = CabinCloud(cabin);
  const SteeringWheelEstimate fitted = Find(cabin, cloud);
  ASSERT_TRUE(fitted.fitted);
  const double shift =
      std::hypot(fitted.centre.x() - fitted.footprint.x, fitted.centre.y() - fitted.footprint.y);
  ASSERT_GT(shift, 2e-4);  // the 3-D fit moved the centre off the footprint's
  WheelConfig config;
  config.fit_max_shift = 2 * shift;
  EXPECT_TRUE(Find(cabin, cloud, config).fitted);
  config.fit_max_shift = shift / 2;
  const SteeringWheelEstimate kept = Find(cabin, cloud, config);
  ASSERT_EQ(kept.status, PartStatus::kFound) << kept.reason;
  EXPECT_FALSE(kept.fitted);
  // The footprint stands: its centre, radius and tilt, no tube and no spokes.
  EXPECT_EQ(kept.centre.x(), kept.footprint.x);
  EXPECT_EQ(kept.centre.y(), kept.footprint.y);
  EXPECT_EQ(kept.radius, kept.footprint.radius);
  EXPECT_EQ(kept.tilt, kept.footprint.tilt);
  EXPECT_EQ(kept.tube_radius, 0);
  EXPECT_TRUE(kept.spoke_angles.empty());
}

TEST(SteeringWheelTest, ASteepFaceIsNotARimWithTheRidgeTest) {
  // No wheel; a back rest leaning 15 deg from vertical instead of the vertical one, sampled on a
  // 1 cm grid like every other surface (and hiding what is under it).
  SyntheticCabin cabin;
  cabin.has_wheel = false;
  auto cloud = CabinCloud(cabin, [](double x, double) { return x < -0.75 || x >= -0.45; });
  for (double x = -0.75; x < -0.45; x += 0.01) {
    for (double y = -0.5; y < 0.5; y += 0.01) {
      cloud.push_back(testing::Point(x, y, 0.65 + (x + 0.75) * std::tan(75 * kDeg)));
    }
  }
  const SteeringWheelEstimate w = Find(cabin, cloud);
  EXPECT_EQ(w.status, PartStatus::kNoEvidence)
      << "P " << w.score << " at (" << w.footprint.x << ", " << w.footprint.y << ") r "
      << w.footprint.radius << " tilt " << w.footprint.tilt / kDeg;
  // The paper's outside test alone takes the face for a wheel: the ridge test is what stops it.
  WheelConfig paper;
  paper.ridge_test = false;
  EXPECT_EQ(Find(cabin, cloud, paper).status, PartStatus::kFound);
}

TEST(SteeringWheelTest, TooFewPointsAtWheelHeightIsNoData) {
  const SyntheticCabin cabin;
  const auto cloud = CabinCloud(cabin, [](double, double) { return false; });
  const SteeringWheelEstimate w = Find(cabin, cloud);
  EXPECT_EQ(w.status, PartStatus::kNoData);
  EXPECT_NE(w.reason.find("wheel height"), std::string::npos) << w.reason;
}

// P of hypotheses on the cabin's wheel-height slice.
double ScoreOn(const SyntheticCabin& cabin, const WheelHypothesis& h) {
  const auto cloud = CabinCloud(cabin);
  const WheelConfig config;
  HeightmapConfig grid;
  grid.resolution = config.cell_size;
  pcl::PointCloud<pcl::PointXYZ> slice;
  for (const auto& p : cloud) {
    if (p.z >= config.z_min && p.z <= config.z_max) slice.push_back(p);
  }
  auto map = BuildHeightmap(slice, grid, GroundBox{-1.2, -0.6, 1.2, 0.6});
  EXPECT_TRUE(map.ok());
  if (!map.ok()) return NAN;
  return WheelScorer(map.value().heightmap, config).Score(h);
}

TEST(SteeringWheelTest, ScoreIsOneOnTheTrueEllipseAndLowBesideIt) {
  SyntheticCabin cabin;
  cabin.spoke_angles.clear();
  const WheelHypothesis truth{cabin.wheel_centre.x(), cabin.wheel_centre.y(), cabin.wheel_radius,
                              cabin.wheel_tilt};
  EXPECT_GE(ScoreOn(cabin, truth), 0.9);
  WheelHypothesis beside = truth;
  beside.y -= 0.15;
  EXPECT_LT(ScoreOn(cabin, beside), 0.5);
  // Three spokes: the samples where a spoke meets the rim have a high inside and count neither
  // way (about 4 of the 64 each), none counts against.
  cabin.spoke_angles = {std::numbers::pi / 2, std::numbers::pi, 3 * std::numbers::pi / 2};
  EXPECT_GE(ScoreOn(cabin, truth), 0.75);
}

}  // namespace
}  // namespace ingress::perception
