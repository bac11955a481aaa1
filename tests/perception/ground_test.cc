// Ground plane and rectification against closed forms: synthetic tilted planes with outliers and
// noise, whose normal and offset are known, and the clouds the stage must refuse.
#include "perception/ground.h"

#include <gtest/gtest.h>

#include <cfloat>
#include <cmath>
#include <numbers>
#include <random>
#include <vector>

namespace ingress::perception {
namespace {

constexpr double kDeg = std::numbers::pi / 180;

double AngleBetween(const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  return std::acos(std::clamp(a.normalized().dot(b.normalized()), -1.0, 1.0));
}

// A ground patch of `ground` points with 3 mm noise, tilted by `tilt` about the axis (1, 1, 0),
// `height` above the origin; plus `objects` points in a box standing on it (the outliers).
struct Scene {
  pcl::PointCloud<pcl::PointXYZ> cloud;
  Eigen::Isometry3d world_from_ground;  // ground frame: the plane z = 0
  std::size_t above = 0;                // object points higher than 0.05 m over the plane
};
Scene TiltedScene(double tilt, double height, int ground, int objects, std::uint32_t seed) {
  Scene scene;
  scene.world_from_ground = Eigen::Translation3d(0.3, -0.2, height) *
                            Eigen::AngleAxisd(tilt, Eigen::Vector3d(1, 1, 0).normalized());
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-3.0, 3.0), box(-0.6, 0.6), up(0.0, 1.5);
  std::normal_distribution<double> noise(0.0, 0.003);
  for (int i = 0; i < ground; ++i) {
    const Eigen::Vector3d p = scene.world_from_ground * Eigen::Vector3d(u(rng), u(rng), noise(rng));
    scene.cloud.push_back(
        pcl::PointXYZ(p.cast<float>().x(), p.cast<float>().y(), p.cast<float>().z()));
  }
  for (int i = 0; i < objects; ++i) {
    const Eigen::Vector3d g(box(rng), box(rng), up(rng));
    if (g.z() > 0.05 + 1e-3) ++scene.above;
    const Eigen::Vector3f p = (scene.world_from_ground * g).cast<float>();
    scene.cloud.push_back(pcl::PointXYZ(p.x(), p.y(), p.z()));
  }
  return scene;
}

TEST(GroundTest, RansacFindsTiltedPlanesThroughOutliersWithinAFifthOfADegree) {
  for (const double tilt_deg : {0.0, 2.0, 5.0, 10.0}) {
    const Scene scene = TiltedScene(tilt_deg * kDeg, 0.4, 20000, 8000, 7);
    auto result = RectifyScene(scene.cloud, GroundConfig{});
    ASSERT_TRUE(result.ok()) << result.error().Message();
    const Eigen::Vector3d truth = scene.world_from_ground.linear().col(2);
    EXPECT_LT(AngleBetween(result.value().plane.normal, truth), 0.2 * kDeg) << tilt_deg;
    // The plane passes through the patch's origin.
    EXPECT_NEAR(result.value().plane.Distance(scene.world_from_ground.translation()), 0, 0.002);
    EXPECT_GE(result.value().ground_inliers, 19000u);
  }
}

TEST(GroundTest, RectificationIsRigidPutsTheGroundAtZeroAndKeepsYaw) {
  const Scene scene = TiltedScene(6 * kDeg, -0.7, 10000, 3000, 3);
  auto result = RectifyScene(scene.cloud, GroundConfig{});
  ASSERT_TRUE(result.ok()) << result.error().Message();
  const Eigen::Isometry3d& t = result.value().rectified_from_input;
  EXPECT_NEAR(t.linear().determinant(), 1.0, 1e-9);
  EXPECT_TRUE((t.linear().transpose() * t.linear()).isIdentity(1e-9));
  EXPECT_LT(AngleBetween(t.linear() * result.value().plane.normal, Eigen::Vector3d::UnitZ()), 1e-9);
  // Ground points land on z = 0 (within the noise), and the rotation's axis is horizontal:
  // the smallest rotation, so a horizontal direction normal to the tilt axis keeps its heading.
  for (const double gx : {-2.0, 0.0, 2.5}) {
    const Eigen::Vector3d p = t * (scene.world_from_ground * Eigen::Vector3d(gx, 1.0, 0));
    EXPECT_NEAR(p.z(), 0, 0.003);
  }
  const Eigen::AngleAxisd rotation(t.linear());
  EXPECT_NEAR(rotation.axis().z(), 0, 1e-9);
  // Ground removal: exactly the object points above 0.05 m remain (ground noise is 3 mm).
  EXPECT_NEAR(static_cast<double>(result.value().above_ground.size()),
              static_cast<double>(scene.above), 0.01 * static_cast<double>(scene.above));
  for (const auto& p : result.value().above_ground) EXPECT_GT(p.z, 0.05f);
}

TEST(GroundTest, SameCloudGivesTheSamePlane) {
  const Scene scene = TiltedScene(3 * kDeg, 0.1, 5000, 2000, 11);
  auto a = RectifyScene(scene.cloud, GroundConfig{});
  auto b = RectifyScene(scene.cloud, GroundConfig{});
  ASSERT_TRUE(a.ok() && b.ok());
  EXPECT_TRUE(a.value().rectified_from_input.isApprox(b.value().rectified_from_input, 0));
}

TEST(GroundTest, EmptyAllNanNoPlaneUpsideDownAndMillimetreCloudsSaySo) {
  pcl::PointCloud<pcl::PointXYZ> empty;
  auto result = RectifyScene(empty, GroundConfig{});
  ASSERT_FALSE(result.ok());
  EXPECT_NE(result.error().what.find("no finite points"), std::string::npos);

  pcl::PointCloud<pcl::PointXYZ> nans(100, 1);
  const float nan = std::numeric_limits<float>::quiet_NaN();
  for (auto& p : nans) p = pcl::PointXYZ(nan, nan, nan);
  EXPECT_FALSE(RectifyScene(nans, GroundConfig{}).ok());

  pcl::PointCloud<pcl::PointXYZ> wall;  // a vertical wall only: no horizontal plane
  for (int i = 0; i < 2000; ++i) {
    wall.push_back(pcl::PointXYZ(0.01f * static_cast<float>(i % 40), 2.0f,
                                 0.01f * static_cast<float>(i / 40)));
  }
  result = RectifyScene(wall, GroundConfig{});
  ASSERT_FALSE(result.ok());
  EXPECT_NE(result.error().what.find("no horizontal ground plane"), std::string::npos)
      << result.error().what;

  Scene flipped = TiltedScene(0, 0, 5000, 8000, 5);
  for (auto& p : flipped.cloud) p.z = -p.z;
  result = RectifyScene(flipped.cloud, GroundConfig{});
  ASSERT_FALSE(result.ok());
  EXPECT_NE(result.error().what.find("upside down"), std::string::npos) << result.error().what;

  Scene millimetres = TiltedScene(0, 0, 5000, 2000, 5);
  for (auto& p : millimetres.cloud) p.getVector3fMap() *= 1000.0f;
  result = RectifyScene(millimetres.cloud, GroundConfig{});
  ASSERT_FALSE(result.ok());
  EXPECT_NE(result.error().what.find("millimetres"), std::string::npos) << result.error().what;
}

// A view: a sensor 1.3 m up, pitched 35 deg down, seeing a ground patch and a box ahead.
pcl::PointCloud<pcl::PointXYZ> ViewCloud(const Eigen::Isometry3d& world_from_sensor) {
  pcl::PointCloud<pcl::PointXYZ> world;
  std::mt19937 rng(9);
  std::uniform_real_distribution<float> x(0.3f, 4.0f), y(-2.0f, 2.0f), u(0.0f, 1.0f);
  std::normal_distribution<float> noise(0.0f, 0.002f);
  for (int i = 0; i < 20000; ++i) world.push_back(pcl::PointXYZ(x(rng), y(rng), noise(rng)));
  for (int i = 0; i < 5000; ++i) {
    world.push_back(
        pcl::PointXYZ(1.2f + 0.5f * u(rng), -0.3f + 0.6f * u(rng), 0.06f + 0.8f * u(rng)));
  }
  pcl::PointCloud<pcl::PointXYZ> sensor;
  const Eigen::Isometry3f sensor_from_world = world_from_sensor.inverse().cast<float>();
  for (const auto& p : world) {
    const Eigen::Vector3f q = sensor_from_world * p.getVector3fMap();
    sensor.push_back(pcl::PointXYZ(q.x(), q.y(), q.z()));
  }
  return sensor;
}

TEST(GroundTest, ViewIsRoughlyRectifiedThenCorrectedAndCropped) {
  const Eigen::Isometry3d world_from_sensor =
      Eigen::Translation3d(0, 0, 1.3) * Eigen::AngleAxisd(0.02, Eigen::Vector3d::UnitX()) *
      Eigen::AngleAxisd(35 * kDeg, Eigen::Vector3d::UnitY());
  const pcl::PointCloud<pcl::PointXYZ> view = ViewCloud(world_from_sensor);
  // The true pitch and roll as a robot would report them, with a 3 cm and 0.7 deg error.
  HeadReport head;
  head.pitch = std::asin(-world_from_sensor.linear().col(0).z()) + 0.7 * kDeg;
  head.roll = std::asin(world_from_sensor.linear().col(1).z()) - 0.7 * kDeg;
  head.height = 1.33;
  // The rough rectification alone reproduces a perfect report exactly (yaw aside).
  HeadReport exact = head;
  exact.pitch -= 0.7 * kDeg, exact.roll += 0.7 * kDeg, exact.height = 1.3;
  const Eigen::Isometry3d rough = RoughRectification(exact);
  EXPECT_NEAR(rough.linear().col(0).z(), world_from_sensor.linear().col(0).z(), 1e-12);
  EXPECT_NEAR(rough.linear().col(1).z(), world_from_sensor.linear().col(1).z(), 1e-12);

  GroundConfig config;
  auto result = RectifyView(view, head, config);
  ASSERT_TRUE(result.ok()) << result.error().Message();
  EXPECT_TRUE(result.value().ransac_used);
  const Eigen::Isometry3d& t = result.value().rectified_from_input;
  // The sensor's up vector and height after correction match the truth.
  EXPECT_LT(AngleBetween(t.linear().transpose() * Eigen::Vector3d::UnitZ(),
                         world_from_sensor.linear().transpose() * Eigen::Vector3d::UnitZ()),
            0.2 * kDeg);
  EXPECT_NEAR(t.translation().z(), 1.3, 0.005);
  for (const auto& p : result.value().above_ground) {
    EXPECT_GT(p.z, 0.05f);
    EXPECT_LE((p.getVector3fMap() - t.translation().cast<float>()).norm(), 2.0f + 1e-4f);
  }
  EXPECT_GT(result.value().above_ground.size(), 1000u);

  // A head report 1.2 m too high: nothing within 0.1 m of the rough ground, so it stands.
  head.height = 2.5;
  result = RectifyView(view, head, config);
  ASSERT_TRUE(result.ok());
  EXPECT_FALSE(result.value().ransac_used);
  EXPECT_NEAR(result.value().rectified_from_input.translation().z(), 2.5, 1e-12);

  head.height = std::numeric_limits<double>::quiet_NaN();
  EXPECT_FALSE(RectifyView(view, head, config).ok());
}

// A stray return, a corrupted point or a lidar's maximum-range reading is dropped and counted
// before anything else: the rest of the cloud gives exactly what it gives alone.
TEST(GroundTest, AnUpsideDownSensorsReportRectifiesItAndItsViewToo) {
  // The G1's lidar hangs upside down: body +z points down, the roll is past 90 deg. Its report
  // (pitch from body +x, roll with the sine of body +y's rise and the sign of body +z's)
  // reproduces its tilt exactly, and its view rectifies as an upright one does.
  for (const double roll : {180.0, 170.0, -165.0}) {
    SCOPED_TRACE(roll);
    const Eigen::Isometry3d world_from_sensor =
        Eigen::Translation3d(0, 0, 1.2) * Eigen::AngleAxisd(0.4, Eigen::Vector3d::UnitZ()) *
        Eigen::AngleAxisd(20 * kDeg, Eigen::Vector3d::UnitY()) *
        Eigen::AngleAxisd(roll * kDeg, Eigen::Vector3d::UnitX());
    HeadReport head;
    head.height = 1.2;
    head.pitch = std::asin(-world_from_sensor.linear().col(0).z());
    const double rise = std::asin(world_from_sensor.linear().col(1).z());
    head.roll = (rise >= 0 ? M_PI : -M_PI) - rise;
    ASSERT_LT(std::cos(head.roll), 0);
    const Eigen::Isometry3d rough = RoughRectification(head);
    for (int axis = 0; axis < 3; ++axis) {
      EXPECT_NEAR(rough.linear().col(axis).z(), world_from_sensor.linear().col(axis).z(), 1e-12)
          << axis;
    }
    auto result = RectifyView(ViewCloud(world_from_sensor), head, GroundConfig{});
    ASSERT_TRUE(result.ok()) << result.error().Message();
    EXPECT_NEAR(result.value().rectified_from_input.translation().z(), 1.2, 0.005);
  }
}

TEST(GroundTest, FarPointsAreDroppedAndCountedAndChangeNothing) {
  const std::vector<pcl::PointXYZ> far = {
      {1e10f, 0, 0}, {0, -1e30f, 1}, {FLT_MAX, FLT_MAX, FLT_MAX}, {-FLT_MAX, 0, -FLT_MAX}};
  const Scene scene = TiltedScene(3 * kDeg, 0.1, 5000, 2000, 3);
  pcl::PointCloud<pcl::PointXYZ> with_far = scene.cloud;
  for (const auto& p : far) with_far.push_back(p);
  const auto clean = RectifyScene(scene.cloud, GroundConfig{});
  const auto dirty = RectifyScene(with_far, GroundConfig{});
  ASSERT_TRUE(clean.ok() && dirty.ok()) << (dirty.ok() ? "" : dirty.error().Message());
  EXPECT_EQ(dirty.value().far_points_dropped, far.size());
  EXPECT_EQ(clean.value().far_points_dropped, 0u);
  EXPECT_EQ(dirty.value().plane.normal, clean.value().plane.normal);
  EXPECT_EQ(dirty.value().plane.offset, clean.value().plane.offset);
  EXPECT_EQ(dirty.value().above_ground.size(), clean.value().above_ground.size());

  const Eigen::Isometry3d world_from_sensor =
      Eigen::Translation3d(0, 0, 1.3) * Eigen::AngleAxisd(35 * kDeg, Eigen::Vector3d::UnitY());
  const pcl::PointCloud<pcl::PointXYZ> view = ViewCloud(world_from_sensor);
  pcl::PointCloud<pcl::PointXYZ> view_with_far = view;
  for (const auto& p : far) view_with_far.push_back(p);
  const HeadReport head{1.3, 35 * kDeg, 0};
  const auto clean_view = RectifyView(view, head, GroundConfig{});
  const auto dirty_view = RectifyView(view_with_far, head, GroundConfig{});
  ASSERT_TRUE(clean_view.ok() && dirty_view.ok());
  EXPECT_EQ(dirty_view.value().far_points_dropped, far.size());
  EXPECT_TRUE(dirty_view.value().rectified_from_input.matrix() ==
              clean_view.value().rectified_from_input.matrix());
  // Only far points: nothing to rectify, and the message says why.
  pcl::PointCloud<pcl::PointXYZ> only_far;
  for (const auto& p : far) only_far.push_back(p);
  const auto refused = RectifyView(only_far, head, GroundConfig{});
  ASSERT_FALSE(refused.ok());
  EXPECT_NE(refused.error().what.find("within ground.max_point_range = 100 m"), std::string::npos)
      << refused.error().what;
}

}  // namespace
}  // namespace ingress::perception
