// The walkaround model of the golf cart against the geometry it was built from: the fused surface
// lies on the vehicle's primitives, and ICP tracking drifts less than the odometry it starts from.
#include "sensors_sim/walkaround.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <iostream>

#include "models/vehicle_geometry.h"
#include "tests/support/catalog.h"
#include "tests/support/primitive_distance.h"
#include "tests/support/rendered_scene.h"

namespace ingress::sensors_sim {
namespace {

// The golf cart on flat ground at `placement`, rendered.
struct GolfCartScene {
  sim::SceneDescription scene;
  models::VehicleTruth truth;
  testing::RenderedScene rendered;
};
GolfCartScene RenderGolfCart(const models::WorldPlacement& placement) {
  GolfCartScene out;
  out.scene.vehicle = models::BuildVehicle(testing::CatalogSpec("golf_cart"));
  out.scene.placement = placement;
  out.truth = models::ComputeTruth(out.scene.vehicle.spec);
  out.rendered = testing::MakeRenderedScene(out.scene);
  return out;
}

double Median(std::vector<double> values) {
  std::nth_element(values.begin(), values.begin() + values.size() / 2, values.end());
  return values[values.size() / 2];
}

TEST(WalkaroundTest, PathCirclesTheVehicleAtTheClearanceLookingAtIt) {
  const models::VehicleTruth truth = models::ComputeTruth(testing::CatalogSpec("golf_cart"));
  const models::WorldPlacement placement{1.0, -2.0, 0.7};
  const WalkaroundConfig config;
  const auto path = WalkaroundPath(truth, placement, config);
  ASSERT_EQ(path.size(), static_cast<std::size_t>(config.frames));
  const Eigen::Isometry3d vehicle_from_world = placement.WorldFromVehicle().inverse();
  double swept = 0;
  for (std::size_t k = 0; k < path.size(); ++k) {
    const Eigen::Vector3d eye = vehicle_from_world * path[k].translation();
    // The clearance from the footprint rectangle, everywhere.
    const double hl = truth.footprint.length / 2, hw = truth.footprint.width / 2;
    const double dx = std::max(std::abs(eye.x()) - hl, 0.0);
    const double dy = std::max(std::abs(eye.y()) - hw, 0.0);
    EXPECT_NEAR(std::hypot(dx, dy), config.clearance, 1e-9) << k;
    EXPECT_NEAR(eye.z(), config.height, config.height_wobble + 1e-9);
    // Looking at the nearest centreline point at the target height.
    const Eigen::Vector3d forward = vehicle_from_world.linear() * path[k].linear().col(0);
    const Eigen::Vector3d target(std::clamp(eye.x(), hw - hl, hl - hw), 0, config.target_height);
    const Eigen::Vector3d to_target = target - eye;
    EXPECT_NEAR(forward.dot(to_target.normalized()), 1.0, 1e-9);
    const Eigen::Vector3d next = vehicle_from_world * path[(k + 1) % path.size()].translation();
    swept += std::atan2(eye.x() * next.y() - eye.y() * next.x(),
                        eye.x() * next.x() + eye.y() * next.y());
  }
  EXPECT_NEAR(swept, 2 * std::numbers::pi, 1e-9);  // one loop, counter-clockwise
  // It starts beside the passenger door: the right side of a left-hand-drive vehicle.
  const Eigen::Vector3d first = vehicle_from_world * path.front().translation();
  EXPECT_NEAR(first.x(), 0, 1e-9);
  EXPECT_LT(first.y(), 0);
}

TEST(WalkaroundTest, OdometryStartsExactAndDriftsWithTheBias) {
  const models::VehicleTruth truth = models::ComputeTruth(testing::CatalogSpec("golf_cart"));
  WalkaroundConfig config;
  const auto path = WalkaroundPath(truth, {}, config);
  const auto odometry = DriftingOdometry(path, config, 5);
  ASSERT_EQ(odometry.size(), path.size());
  EXPECT_TRUE(odometry.front().isApprox(path.front()));
  EXPECT_GT((odometry.back().translation() - path.back().translation()).norm(), 0.05);
  EXPECT_TRUE(DriftingOdometry(path, config, 5).back().isApprox(odometry.back()));
  config.odometry_scale_bias = config.odometry_translation_sigma = 0;
  config.odometry_rotation_sigma = 0;
  EXPECT_TRUE(DriftingOdometry(path, config, 5).back().isApprox(path.back(), 1e-9));
}

// The golf cart's walkaround fused with `config`: the surface lies on the vehicle's primitives
// (within 1.5 cm) and the ground, and the poses it was fused at end nearer the truth
// than the odometry.
void ExpectFusedGolfCartOnItsGeometry(const WalkaroundConfig& config) {
  const GolfCartScene cart = RenderGolfCart({0.4, -0.3, 0.5});
  ASSERT_TRUE(cart.rendered.ok());
  const sim::SceneDescription& scene = cart.scene;
  const testing::RenderedScene& rendered = cart.rendered;

  const XtionSimulator xtion{XtionConfig{}};
  auto model = CaptureWalkaround(*rendered.world,
                                 XtionDepthCamera(xtion, *rendered.world, *rendered.renderer),
                                 cart.truth, scene.placement, config, 3);
  ASSERT_TRUE(model.ok()) << model.error().Message();
  ASSERT_EQ(model.value().frames.size(), static_cast<std::size_t>(config.frames));

  const Eigen::Isometry3d vehicle_from_world = scene.placement.WorldFromVehicle().inverse();
  std::vector<double> vehicle_distance, ground_height;
  for (const auto& p : model.value().cloud) {
    const Eigen::Vector3d v = vehicle_from_world * p.getVector3fMap().cast<double>();
    if (v.z() > 0.05) {
      vehicle_distance.push_back(testing::DistanceToVehicle(scene.vehicle, v));
    } else {
      ground_height.push_back(std::abs(v.z()));
    }
  }
  ASSERT_GT(vehicle_distance.size(), 5000u);
  ASSERT_GT(ground_height.size(), 5000u);
  const double median = Median(vehicle_distance), ground = Median(ground_height);
  const WalkaroundDrift drift = FinalDrift(model.value().frames);
  const auto lost = std::count_if(model.value().frames.begin(), model.value().frames.end(),
                                  [](const WalkaroundFrame& f) { return !f.tracked; });
  std::vector<double> tracked_error, fused_error;
  for (const WalkaroundFrame& f : model.value().frames) {
    tracked_error.push_back((f.tracked_pose.translation() - f.true_pose.translation()).norm());
    fused_error.push_back((f.fused_pose.translation() - f.true_pose.translation()).norm());
  }
  std::cout << "pose graph reach " << config.pose_graph_reach << " ("
            << model.value().pose_graph_pairs << " pairs): fused points "
            << model.value().cloud.size() << ", vehicle median " << median * 1000
            << " mm, ground median " << ground * 1000 << " mm, drift odometry "
            << drift.odometry * 1000 << " mm, tracked " << drift.tracked * 1000 << " mm, fused "
            << drift.fused * 1000 << " mm, lost " << lost << ", pose error median tracked "
            << Median(tracked_error) * 1000 << " mm, fused " << Median(fused_error) * 1000
            << " mm\n";
  EXPECT_LT(median, 0.015);
  EXPECT_LT(ground, 0.015);
  EXPECT_LT(drift.tracked, drift.odometry);
  EXPECT_LT(drift.fused, drift.odometry);
  EXPECT_LE(lost, config.frames / 10);
  // The first frame is the anchor: the world frame is where the scan began.
  EXPECT_TRUE(
      model.value().frames.front().fused_pose.isApprox(model.value().frames.front().true_pose));
  if (config.pose_graph_reach == 0) {
    EXPECT_EQ(model.value().pose_graph_pairs, 0);
    for (const WalkaroundFrame& f : model.value().frames) {
      EXPECT_TRUE(f.fused_pose.isApprox(f.tracked_pose));
    }
  } else {
    // Neighbouring frames overlap: most pairs' alignments hold both ways and agree (measured:
    // 265 of 300 pairs), and the loop they close brings the poses nearer the truth than the
    // tracking alone.
    EXPECT_GE(model.value().pose_graph_pairs, 2 * config.frames * config.pose_graph_reach * 8 / 10);
    EXPECT_LT(Median(fused_error), Median(tracked_error));
  }
}

TEST(WalkaroundTest, TrackedOnlyTheFusedGolfCartLiesOnItsGeometryAndTrackingBeatsOdometry) {
  WalkaroundConfig config;
  config.pose_graph_reach = 0;
  ExpectFusedGolfCartOnItsGeometry(config);
}

TEST(WalkaroundTest, FusedAtThePoseGraphsPosesByDefaultTheGolfCartLiesOnItsGeometry) {
  ASSERT_GT(WalkaroundConfig{}.pose_graph_reach, 0);
  ExpectFusedGolfCartOnItsGeometry(WalkaroundConfig{});
}

// A sparse walkaround (12 frames, about 1.2 m apart, as the batch tests capture): the odometry's
// guess is then 10 to 30 cm off, more than the tight 3 cm gate pulls in, and the wider gates must
// catch such frames. The oracle is the true path: every frame is kept, and the tracker ends nearer
// the truth than the odometry and than the tight gate alone (measured: 330 mm, against 682 and
// 554 mm; frames this far apart overlap the model too little for ICP to be accurate, which is why
// the walkaround takes 100).
TEST(WalkaroundTest, ASparseWalkaroundIsPulledInByTheWiderGates) {
  const GolfCartScene cart = RenderGolfCart({0.4, -0.3, 0.5});
  ASSERT_TRUE(cart.rendered.ok());
  const sim::SceneDescription& scene = cart.scene;
  const testing::RenderedScene& rendered = cart.rendered;
  const models::VehicleTruth& truth = cart.truth;
  const XtionSimulator xtion{XtionConfig{}};

  WalkaroundConfig config;
  config.frames = 12;
  config.pose_graph_reach = 0;  // what is tested is the tracking
  WalkaroundConfig tight_only = config;
  tight_only.icp_fallback_correspondences.clear();
  auto both = CaptureWalkaround(*rendered.world,
                                XtionDepthCamera(xtion, *rendered.world, *rendered.renderer), truth,
                                scene.placement, config, 1);
  auto tight = CaptureWalkaround(*rendered.world,
                                 XtionDepthCamera(xtion, *rendered.world, *rendered.renderer),
                                 truth, scene.placement, tight_only, 1);
  ASSERT_TRUE(both.ok()) << both.error().Message();
  ASSERT_TRUE(tight.ok()) << tight.error().Message();

  const auto count = [](const WalkaroundModel& m, bool WalkaroundFrame::*flag) {
    return std::count_if(m.frames.begin(), m.frames.end(),
                         [flag](const WalkaroundFrame& f) { return f.*flag; });
  };
  const WalkaroundDrift drift = FinalDrift(both.value().frames);
  const WalkaroundDrift tight_drift = FinalDrift(tight.value().frames);
  std::cout << "widened " << count(both.value(), &WalkaroundFrame::widened) << " of "
            << config.frames << ", drift odometry " << drift.odometry * 1000 << " mm, tracked "
            << drift.tracked * 1000 << " mm, tight gate alone " << tight_drift.tracked * 1000
            << " mm (lost " << config.frames - count(tight.value(), &WalkaroundFrame::tracked)
            << ")\n";
  EXPECT_GT(count(both.value(), &WalkaroundFrame::widened), 0);
  EXPECT_EQ(count(both.value(), &WalkaroundFrame::tracked), config.frames);
  EXPECT_EQ(count(tight.value(), &WalkaroundFrame::widened), 0);
  EXPECT_LT(drift.tracked, drift.odometry);
  EXPECT_LT(drift.tracked, tight_drift.tracked);
}

TEST(WalkaroundTest, GatesThatDoNotAscendAreRefusedByName) {
  WalkaroundConfig config;
  EXPECT_TRUE(ValidateWalkaroundConfig(config).ok());
  config.icp_fallback_correspondences = {0.1, 0.05};
  Status valid = ValidateWalkaroundConfig(config);
  ASSERT_FALSE(valid.ok());
  EXPECT_EQ(valid.error().where, "walkaround.icp_fallback_correspondences");
  config.icp_fallback_correspondences = {0.02};  // below the 3 cm gate
  EXPECT_FALSE(ValidateWalkaroundConfig(config).ok());
  config.icp_fallback_correspondences = {};
  config.icp_max_correspondence = std::nan("");
  valid = ValidateWalkaroundConfig(config);
  ASSERT_FALSE(valid.ok());
  EXPECT_EQ(valid.error().where, "walkaround.icp_max_correspondence");
  config = WalkaroundConfig{};
  config.frames = 1;
  EXPECT_FALSE(ValidateWalkaroundConfig(config).ok());
  config = WalkaroundConfig{};
  config.pose_graph_reach = -1;
  valid = ValidateWalkaroundConfig(config);
  ASSERT_FALSE(valid.ok());
  EXPECT_EQ(valid.error().where, "walkaround.pose_graph_reach");
  config.pose_graph_reach = 0;  // no pose graph
  EXPECT_TRUE(ValidateWalkaroundConfig(config).ok());
  config.pose_graph_noise_floor = 0;
  valid = ValidateWalkaroundConfig(config);
  ASSERT_FALSE(valid.ok());
  EXPECT_EQ(valid.error().where, "walkaround.pose_graph_noise_floor");
  config.pose_graph_noise_floor = WalkaroundConfig{}.pose_graph_noise_floor;
  config.pose_graph_max_disagreement = std::nan("");
  valid = ValidateWalkaroundConfig(config);
  ASSERT_FALSE(valid.ok());
  EXPECT_EQ(valid.error().where, "walkaround.pose_graph_max_disagreement");
  config = WalkaroundConfig{};
  config.output_truncation = config.tsdf.voxel_size / 2;  // the zero crossing needs two voxels
  valid = ValidateWalkaroundConfig(config);
  ASSERT_FALSE(valid.ok());
  EXPECT_EQ(valid.error().where, "walkaround.output_truncation");

  // The capture refuses it before rendering anything: a world is needed to call it, but no
  // frame is taken.
  const GolfCartScene cart = RenderGolfCart({});
  ASSERT_TRUE(cart.rendered.ok());
  config = WalkaroundConfig{};
  config.icp_fallback_correspondences = {0.1, 0.05};
  const XtionSimulator xtion{XtionConfig{}};
  auto model = CaptureWalkaround(
      *cart.rendered.world, XtionDepthCamera(xtion, *cart.rendered.world, *cart.rendered.renderer),
      cart.truth, cart.scene.placement, config, 1);
  ASSERT_FALSE(model.ok());
  EXPECT_EQ(model.error().where, "walkaround.icp_fallback_correspondences");
}

}  // namespace
}  // namespace ingress::sensors_sim
