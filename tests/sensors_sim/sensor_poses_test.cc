#include "sensors_sim/sensor_poses.h"

#include <gtest/gtest.h>

#include <map>
#include <numbers>

#include "models/vehicle_geometry.h"
#include "sim/depth_renderer.h"
#include "tests/support/catalog.h"

namespace ingress::sensors_sim {
namespace {

using models::PartLabel;

TEST(SensorPosesTest, LookAtPointsTheBodyXAtTheTarget) {
  const Eigen::Vector3d eye(1, 2, 1.3), target(0, 0, 0.3);
  const Eigen::Isometry3d pose = LookAt(eye, target);
  EXPECT_TRUE(pose.rotation().col(0).isApprox((target - eye).normalized()));
  EXPECT_NEAR(pose.rotation().col(1).z(), 0.0, 1e-12) << "no roll";
  EXPECT_GT(pose.rotation().col(2).z(), 0.0) << "body z up";
  EXPECT_NEAR(pose.rotation().determinant(), 1.0, 1e-12);
}

TEST(SensorPosesTest, HeadReportWithoutErrorIsExact) {
  const Eigen::Isometry3d pose =
      Eigen::Translation3d(0, 0, 1.3) * Eigen::AngleAxisd(0.4, Eigen::Vector3d::UnitY());
  const HeadReport exact = ReportHead(pose, {0.0, 0.0}, 1);
  EXPECT_NEAR(exact.height, 1.3, 1e-12);
  EXPECT_NEAR(exact.pitch, 0.4, 1e-12);
  EXPECT_NEAR(exact.roll, 0.0, 1e-12);
  const HeadReport noisy = ReportHead(pose, HeadReportError{}, 1);
  EXPECT_NE(noisy.height, exact.height);
  EXPECT_EQ(ReportHead(pose, HeadReportError{}, 1).height, noisy.height) << "seeded";
}

TEST(SensorPosesTest, AnUpsideDownHeadsNoisyRollStaysWithinHalfATurn) {
  // Rolled exactly half a turn: the IMU's error pushes the roll past +-pi half the time, and the
  // report wraps it (the perception and `ingress perceive --head-report` take [-pi, pi]).
  const Eigen::Isometry3d pose = Eigen::Translation3d(0, 0, 1.2) *
                                 Eigen::AngleAxisd(std::numbers::pi, Eigen::Vector3d::UnitX());
  int past_pi = 0;
  for (std::uint64_t seed = 1; seed <= 40; ++seed) {
    const HeadReport report = ReportHead(pose, HeadReportError{}, seed);
    EXPECT_LE(std::abs(report.roll), std::numbers::pi) << seed;
    // Within a few sigma of the true half turn, on whichever side it wrapped to.
    EXPECT_LT(std::numbers::pi - std::abs(report.roll), 5 * HeadReportError{}.tilt_sigma) << seed;
    if (report.roll < 0) ++past_pi;
  }
  EXPECT_GT(past_pi, 0);
  EXPECT_LT(past_pi, 40);
}

TEST(SensorPosesTest, NamesRoundTrip) {
  for (ViewPreset view : kAllViews) {
    EXPECT_EQ(ParseView(ViewName(view)), view);
    EXPECT_EQ(ParseView(ViewShortName(view)), view);
  }
  EXPECT_FALSE(ParseView("Roof").has_value());
}

// The paper's views, for every catalog vehicle and both drive sides: the floor views see the
// floor, the steering views see the rim, all from head height.
TEST(SensorPosesTest, PresetsSeeWhatThePaperSays) {
  auto context = sim::OffscreenContext::Create(640, 480);
  ASSERT_TRUE(context.ok());
  for (const models::CatalogEntry& entry : testing::Catalog()) {
    for (models::DriveSide drive : {models::DriveSide::kLeft, models::DriveSide::kRight}) {
      models::VehicleSpec spec = entry.spec;
      spec.drive = drive;
      sim::SceneDescription scene;
      scene.vehicle = models::BuildVehicle(spec);
      scene.placement = {1.0, -0.5, 0.7, 30};
      auto world = sim::SimWorld::Create(scene);
      ASSERT_TRUE(world.ok());
      auto renderer = sim::DepthRenderer::Create(*world.value(), *context.value());
      ASSERT_TRUE(renderer.ok());
      const models::VehicleTruth truth = models::ComputeTruth(spec);
      for (ViewPreset view : kAllViews) {
        const Eigen::Isometry3d pose = PresetPose(view, truth, scene.placement);
        EXPECT_NEAR(pose.translation().z(), 1.3, 1e-12);
        world.value()->SetSensorPose(pose);
        auto image = renderer.value()->Render();
        ASSERT_TRUE(image.ok());
        std::map<PartLabel, int> seen;
        for (PartLabel label : image.value().labels) ++seen[label];
        const bool floor_view =
            view == ViewPreset::kPassengerMid || view == ViewPreset::kPassengerRear;
        if (floor_view) {
          EXPECT_GT(seen[PartLabel::kFloor], 2000) << spec.name << " " << ViewName(view);
        } else {
          EXPECT_GT(seen[PartLabel::kSteeringRim], 500) << spec.name << " " << ViewName(view);
        }
      }
    }
  }
}

}  // namespace
}  // namespace ingress::sensors_sim
