// Bad clouds for the perception library: every stage given a cloud it cannot
// use returns a result that says what it could not find, and a cloud it can use, however odd
// (far away, duplicated, ten million points, half a vehicle), gives the same answer as the plain
// one. The oracle is the synthetic scene's known vehicle (tests/robustness/synthetic_scene.h).
#include <gtest/gtest.h>
#include <pcl/common/transforms.h>

#include <cmath>
#include <limits>
#include <numbers>
#include <random>
#include <string>
#include <vector>

#include "perception/config.h"
#include "perception/ground.h"
#include "perception/pipeline.h"
#include "perception/scene_vehicle.h"
#include "perception/vehicle_parts.h"
#include "perception/view_registration.h"
#include "tests/robustness/bad_file.h"
#include "tests/robustness/synthetic_scene.h"

namespace ingress {
namespace {

using perception::Config;
using PointCloud = pcl::PointCloud<pcl::PointXYZ>;

PointCloud Transformed(const PointCloud& cloud, const Eigen::Affine3d& transform) {
  PointCloud out;
  pcl::transformPointCloud(cloud, out, transform);
  return out;
}

// Each point `copies` times, the copies jittered by `jitter` (0: exact duplicates).
PointCloud Repeated(const PointCloud& cloud, std::size_t copies, double jitter) {
  std::mt19937 rng(17);
  std::uniform_real_distribution<float> noise(static_cast<float>(-jitter),
                                              static_cast<float>(jitter));
  PointCloud out;
  out.reserve(cloud.size() * copies);
  for (const auto& p : cloud) {
    for (std::size_t k = 0; k < copies; ++k) {
      out.push_back(pcl::PointXYZ(p.x + noise(rng), p.y + noise(rng), p.z + noise(rng)));
    }
  }
  return out;
}

const testing::SceneLayout& Layout() {
  static const testing::SceneLayout layout;
  return layout;
}

const PointCloud& GoodScene() {
  static const PointCloud scene = testing::SyntheticScene(Layout());
  return scene;
}

void ExpectFailsSaying(const PointCloud& cloud, const std::string& says) {
  const auto found = perception::FindSceneVehicle(cloud, Config{});
  ASSERT_FALSE(found.ok()) << "found a vehicle";
  EXPECT_TRUE(testing::ContainsIgnoringCase(found.error().Message(), says))
      << found.error().Message() << "\n  should say: " << says;
}

// The rectangle found in `cloud` is the synthetic vehicle's, and the parts run on it.
void ExpectFindsTheVehicle(const PointCloud& cloud, double length_tolerance = 0.05) {
  // The scene stage and the parts (PerceiveModel's first three steps; its registration target
  // on ten million points takes minutes: the ICP target's normals are not thinned).
  const auto found = perception::FindSceneVehicle(cloud, Config{});
  ASSERT_TRUE(found.ok()) << found.error().Message();
  const auto& r = found.value().vehicle.rectangle;
  EXPECT_NEAR(r.length, Layout().cabin.length, length_tolerance);
  EXPECT_NEAR(r.width, Layout().cabin.width, 0.05);
  const perception::VehicleParts parts = perception::FindVehicleParts(
      perception::VehicleFramePoints(found.value()), {r.length, r.width}, Config{});
  EXPECT_EQ(parts.floor.status, perception::PartStatus::kFound);
  EXPECT_NEAR(parts.floor.height, Layout().cabin.floor_height, 0.01);
}

TEST(BadClouds, ThePlainSceneIsFound) { ExpectFindsTheVehicle(GoodScene()); }

TEST(BadClouds, EmptyOnePointAndAllNanAreRefused) {
  ExpectFailsSaying(PointCloud{}, "no finite points");
  PointCloud one;
  one.push_back(pcl::PointXYZ(1, 2, 0));
  ExpectFailsSaying(one, "plane");
  PointCloud nan = GoodScene();
  for (auto& p : nan) p.x = std::numeric_limits<float>::quiet_NaN();
  ExpectFailsSaying(nan, "no finite points");
  PointCloud inf = GoodScene();
  for (auto& p : inf) p.z = std::numeric_limits<float>::infinity();
  ExpectFailsSaying(inf, "no finite points");
}

const perception::ModelPerception& Model();  // the synthetic scene's, perceived once (below)

// The library says what is wrong through its results; PCL's own console stays silent (once
// RANSAC on three points printed a thousand "[pcl::SampleConsensusModelPlane::
// isSampleGood] Sample points too similar or collinear!" lines).
TEST(BadClouds, DegenerateCloudsLeaveStderrEmpty) {
  PointCloud three, collinear, identical;
  three.push_back(pcl::PointXYZ(0, 0, 0));
  three.push_back(pcl::PointXYZ(1, 0, 0));
  three.push_back(pcl::PointXYZ(0, 1, 0));
  for (int i = 0; i < 200; ++i)
    collinear.push_back(pcl::PointXYZ(0.01f * static_cast<float>(i), 0, 0));
  for (int i = 0; i < 200; ++i) identical.push_back(pcl::PointXYZ(1, 2, 0.5f));
  for (const PointCloud* cloud : {&three, &collinear, &identical}) {
    ::testing::internal::CaptureStderr();
    const auto found = perception::PerceiveModel(*cloud, Config{});
    (void)perception::PerceiveView(*cloud, {1.3, 0.5, 0}, Model(), Config{});
    const std::string err = ::testing::internal::GetCapturedStderr();
    EXPECT_FALSE(found.ok()) << "a vehicle in " << cloud->size() << " degenerate points";
    EXPECT_EQ(err, "") << cloud->size() << " points";
  }
}

TEST(BadClouds, GroundAloneHasNoVehicle) {
  testing::SceneLayout layout = Layout();
  layout.cabin.has_wheel = false;
  ExpectFailsSaying(testing::SyntheticScene(layout, [](double, double) { return false; }),
                    "above the ground");
}

TEST(BadClouds, NoGroundAndAWallAloneHaveNoPlane) {
  std::mt19937 rng(5);
  std::uniform_real_distribution<float> u(-1.0f, 1.0f);
  PointCloud blob;
  for (int i = 0; i < 20000; ++i) blob.push_back(pcl::PointXYZ(u(rng), u(rng), 1.0f + u(rng)));
  ExpectFailsSaying(blob, "plane");
  PointCloud wall;
  for (double y = -2; y <= 2; y += 0.01) {
    for (double z = 0; z <= 2; z += 0.01) wall.push_back(testing::Point(1.5, y, z));
  }
  ExpectFailsSaying(wall, "plane");
}

TEST(BadClouds, MillimetresAndUpsideDownAreNamed) {
  ExpectFailsSaying(Transformed(GoodScene(), Eigen::Affine3d(Eigen::Scaling(1000.0))),
                    "millimetres");
  ExpectFailsSaying(Transformed(GoodScene(), Eigen::Affine3d(Eigen::AngleAxisd(
                                                 std::numbers::pi, Eigen::Vector3d::UnitX()))),
                    "upside down");
}

TEST(BadClouds, AVehicleFarAwayIsFoundAsNearby) {
  ExpectFindsTheVehicle(
      Transformed(GoodScene(), Eigen::Affine3d(Eigen::Translation3d(100, -60, 0))));
}

TEST(BadClouds, DuplicatedPointsChangeNothing) {
  ExpectFindsTheVehicle(Repeated(GoodScene(), 5, 0.0));
}

TEST(BadClouds, TenMillionPointsAreFound) {
  // 103 copies of the 95,000-point scene, each within 2 mm of the original point.
  const PointCloud big = Repeated(GoodScene(), 10'000'000 / GoodScene().size() + 1, 0.002);
  ASSERT_GE(big.size(), 10'000'000u);
  ExpectFindsTheVehicle(big);
}

TEST(BadClouds, AVehicleCutInHalfIsBoundedNotInvented) {
  // The view ends at the vehicle's middle: only its rear half is in the cloud.
  const PointCloud half =
      testing::SyntheticScene(Layout(), [](double x, double) { return x < 0.0; });
  const auto found = perception::PerceiveModel(half, Config{});
  if (!found.ok()) {
    EXPECT_TRUE(testing::ContainsIgnoringCase(found.error().Message(), "vehicle"))
        << found.error().Message();
    return;
  }
  const Config config;
  const auto& r = found.value().scene.vehicle.rectangle;
  EXPECT_GE(r.length, config.vehicle.length_min - 1e-9);
  EXPECT_LE(r.length, config.vehicle.length_max + 1e-9);
  EXPECT_GE(r.width, config.vehicle.width_min - 1e-9);
  const perception::VehicleParts& parts = found.value().parts;
  // The front half (floor, dashboard, wheel) is not in the cloud: no wheel may be made up.
  EXPECT_NE(parts.wheel.status, perception::PartStatus::kFound);
}

TEST(BadClouds, PartsOfNothingSayNoData) {
  const perception::VehicleParts parts =
      perception::FindVehicleParts(PointCloud{}, {2.4, 1.2}, Config{});
  EXPECT_EQ(parts.floor.status, perception::PartStatus::kNoData);
  EXPECT_NE(parts.wheel.status, perception::PartStatus::kFound);
  EXPECT_FALSE(parts.front_resolved());
  EXPECT_EQ(parts.driver_side, perception::DriverSide::kUnknown);
  PointCloud nan;
  nan.push_back(pcl::PointXYZ(std::numeric_limits<float>::quiet_NaN(), 0, 0.3f));
  const perception::VehicleParts of_nan = perception::FindVehicleParts(nan, {2.4, 1.2}, Config{});
  EXPECT_EQ(of_nan.floor.status, perception::PartStatus::kNoData);
}

// --- Views registered to the scene's vehicle -----------------------------------------------------

// A head 1.4 m up, 1.2 m beside the vehicle's left side, looking at it 35 deg down.
constexpr perception::HeadReport kHead{1.4, 35 * std::numbers::pi / 180, 0};

Eigen::Isometry3d WorldFromHead() {
  const Eigen::Isometry3d vehicle = testing::WorldFromVehicle(Layout());
  // In the vehicle frame: at (0, 1.8), looking toward -y (yaw -90 deg), rough rectification's
  // own height and pitch.
  const Eigen::Isometry3d rectified_from_body = perception::RoughRectification(kHead);
  return vehicle * Eigen::Translation3d(0, 1.8, 0) *
         Eigen::AngleAxisd(-std::numbers::pi / 2, Eigen::Vector3d::UnitZ()) * rectified_from_body;
}

PointCloud ViewOf(const PointCloud& world) {
  return Transformed(world, Eigen::Affine3d(WorldFromHead().inverse().matrix()));
}

const perception::ModelPerception& Model() {
  static const perception::ModelPerception model = [] {
    auto perceived = perception::PerceiveModel(GoodScene(), Config{});
    EXPECT_TRUE(perceived.ok()) << perceived.error().Message();
    EXPECT_TRUE(perceived.value().target) << perceived.value().target_error;
    return perceived.value();
  }();
  return model;
}

perception::RegistrationStatus RegisterStatus(const PointCloud& view, std::string& why) {
  auto perceived = perception::PerceiveView(view, kHead, Model(), Config{});
  if (!perceived.ok()) {
    why = perceived.error().Message();
    return perception::RegistrationStatus::kNotRegistered;
  }
  const perception::ViewRegistration& registration = perceived.value().registration;
  why = registration.reason;
  if (registration.status == perception::RegistrationStatus::kRegistered) {
    EXPECT_TRUE(perceived.value().parts);
    EXPECT_NE(perceived.value().parts->floor.status, perception::PartStatus::kNotSearched);
  }
  return registration.status;
}

TEST(BadClouds, AGoodViewRegisters) {
  std::string why;
  EXPECT_NE(RegisterStatus(ViewOf(GoodScene()), why),
            perception::RegistrationStatus::kNotRegistered)
      << why;
}

TEST(BadClouds, BadViewsAreNotRegisteredAndSayWhy) {
  std::string why;
  EXPECT_EQ(RegisterStatus(PointCloud{}, why), perception::RegistrationStatus::kNotRegistered);
  EXPECT_TRUE(testing::ContainsIgnoringCase(why, "no finite points")) << why;

  PointCloud nan = ViewOf(GoodScene());
  for (auto& p : nan) p.y = std::numeric_limits<float>::quiet_NaN();
  EXPECT_EQ(RegisterStatus(nan, why), perception::RegistrationStatus::kNotRegistered);
  EXPECT_TRUE(testing::ContainsIgnoringCase(why, "no finite points")) << why;

  PointCloud one;
  one.push_back(pcl::PointXYZ(1, 0, 0));
  EXPECT_EQ(RegisterStatus(one, why), perception::RegistrationStatus::kNotRegistered);
  EXPECT_FALSE(why.empty());

  testing::SceneLayout empty_layout = Layout();
  empty_layout.cabin.has_wheel = false;
  const PointCloud ground_only =
      testing::SyntheticScene(empty_layout, [](double, double) { return false; });
  EXPECT_EQ(RegisterStatus(ViewOf(ground_only), why),
            perception::RegistrationStatus::kNotRegistered);
  EXPECT_FALSE(why.empty());

  EXPECT_EQ(RegisterStatus(
                Transformed(ViewOf(GoodScene()), Eigen::Affine3d(Eigen::Scaling(1000.0))), why),
            perception::RegistrationStatus::kNotRegistered);
  EXPECT_FALSE(why.empty());
}

// --- Coordinates: far, huge, tiny, all the same
// ---------------------------------------------------

// Points no sensor of this perception returns: far outliers up to the float's range.
std::vector<pcl::PointXYZ> FarOutliers() {
  constexpr float kMax = std::numeric_limits<float>::max();
  return {{1e10f, 0, 0}, {0, 1e30f, 0}, {kMax, kMax, kMax}, {-kMax, 0, -kMax}, {3, -kMax, 1}};
}

PointCloud With(PointCloud cloud, const std::vector<pcl::PointXYZ>& extra) {
  for (const auto& p : extra) cloud.push_back(p);
  return cloud;
}

TEST(BadClouds, FarOutliersLeaveTheSceneAsItIs) {
  const auto clean = perception::FindSceneVehicle(GoodScene(), Config{});
  const auto dirty = perception::FindSceneVehicle(With(GoodScene(), FarOutliers()), Config{});
  ASSERT_TRUE(clean.ok() && dirty.ok()) << (dirty.ok() ? "" : dirty.error().Message());
  EXPECT_EQ(dirty.value().ground.far_points_dropped, FarOutliers().size());
  const auto& a = clean.value().vehicle.rectangle;
  const auto& b = dirty.value().vehicle.rectangle;
  EXPECT_EQ(a.x, b.x);
  EXPECT_EQ(a.y, b.y);
  EXPECT_EQ(a.theta, b.theta);
  EXPECT_EQ(a.length, b.length);
  EXPECT_EQ(a.width, b.width);
}

// Stray returns scattered over +-40 m around the vehicle, in the air: dropped as stray, so the
// heightmap keeps the clean scene's extent, up to the fringe a kept stray can add (it lies in a
// square next to a dense one: within two squares of the scene's points, on each side), and the
// vehicle is found as in the plain cloud.
TEST(BadClouds, ScatteredStrayReturnsDoNotStretchTheScene) {
  std::mt19937 rng(23);
  std::uniform_real_distribution<float> across(-40, 40), up(0.3f, 2.5f);
  std::vector<pcl::PointXYZ> strays;
  for (int i = 0; i < 2000; ++i) strays.push_back(pcl::PointXYZ(across(rng), across(rng), up(rng)));
  const PointCloud dirty = With(GoodScene(), strays);
  const auto clean = perception::FindSceneVehicle(GoodScene(), Config{});
  const auto found = perception::FindSceneVehicle(dirty, Config{});
  ASSERT_TRUE(clean.ok() && found.ok()) << (found.ok() ? "" : found.error().Message());
  EXPECT_GE(found.value().ground.stray_points_dropped, 1990u);
  EXPECT_EQ(clean.value().ground.stray_points_dropped, 0u);
  const Config defaults;
  const int fringe = static_cast<int>(
      std::ceil(2 * 2 * defaults.ground.cluster_cell / defaults.heightmap.resolution));
  EXPECT_LE(found.value().scene_heightmap.cols(), clean.value().scene_heightmap.cols() + fringe);
  EXPECT_LE(found.value().scene_heightmap.rows(), clean.value().scene_heightmap.rows() + fringe);
  ExpectFindsTheVehicle(dirty);
}

TEST(BadClouds, DenormalCoordinatesAreOrdinaryPoints) {
  constexpr float kTiny = std::numeric_limits<float>::denorm_min();
  PointCloud tiny = GoodScene();
  for (int i = 0; i < 100; ++i) {
    const float k = static_cast<float>(i);
    tiny.push_back(pcl::PointXYZ(kTiny * k, -kTiny * k, kTiny));
  }
  ExpectFindsTheVehicle(tiny);
}

TEST(BadClouds, EveryPointAtOneSpotIsRefused) {
  PointCloud same;
  for (int i = 0; i < 20'000; ++i) same.push_back(pcl::PointXYZ(1.5f, -2.0f, 0.25f));
  const auto found = perception::FindSceneVehicle(same, Config{});
  ASSERT_FALSE(found.ok());
  EXPECT_FALSE(found.error().Message().empty());
  std::string why;
  EXPECT_EQ(RegisterStatus(same, why), perception::RegistrationStatus::kNotRegistered);
  EXPECT_FALSE(why.empty());
}

TEST(BadClouds, AViewWithFarOutliersRegistersAsWithout) {
  const auto clean = perception::PerceiveView(ViewOf(GoodScene()), kHead, Model(), Config{});
  const auto dirty =
      perception::PerceiveView(With(ViewOf(GoodScene()), FarOutliers()), kHead, Model(), Config{});
  ASSERT_TRUE(clean.ok() && dirty.ok());
  EXPECT_EQ(dirty.value().rectified.far_points_dropped, FarOutliers().size());
  EXPECT_EQ(dirty.value().registration.status, clean.value().registration.status);
  EXPECT_TRUE(dirty.value().registration.vehicle_from_rectified.matrix() ==
              clean.value().registration.vehicle_from_rectified.matrix());
}

TEST(BadClouds, AViewWithAMillionPointsAtOneSpotStillRegisters) {
  // A stuck pixel's worth of returns, repeated: a million points on one spot of the ground
  // beside the vehicle, in the view's frame.
  const PointCloud view = ViewOf(GoodScene());
  PointCloud stuck = view;
  const pcl::PointXYZ spot = view[view.size() / 2];
  stuck.reserve(view.size() + 1'000'000);
  for (int i = 0; i < 1'000'000; ++i) stuck.push_back(spot);
  std::string why;
  const auto clean = RegisterStatus(view, why);
  EXPECT_EQ(RegisterStatus(stuck, why), clean) << why;
}

}  // namespace
}  // namespace ingress
