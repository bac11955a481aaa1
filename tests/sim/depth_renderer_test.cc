// Rendered depth and labels against closed-form geometry and against mj_ray.
#include "sim/depth_renderer.h"

#include <gtest/gtest.h>

#include <cmath>
#include <set>

#include "models/vehicle_geometry.h"
#include "tests/support/catalog.h"

namespace ingress::sim {
namespace {

using models::PartLabel;

SceneDescription GolfCartScene(double vehicle_x) {
  SceneDescription scene;
  scene.vehicle = models::BuildVehicle(testing::CatalogSpec("golf_cart"));
  scene.placement.x = vehicle_x;
  return scene;
}

class DepthRendererTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    auto context = OffscreenContext::Create(640, 480);
    ASSERT_TRUE(context.ok()) << context.error().Message();
    context_ = std::move(context).value().release();
  }
  static void TearDownTestSuite() { delete context_; }
  static OffscreenContext* context_;
};
OffscreenContext* DepthRendererTest::context_ = nullptr;

// Camera at height h pitched down by alpha over flat ground (the vehicle far behind it): the
// optical depth of pixel row v is h / (sin(alpha) + y_n cos(alpha)), y_n = (v + 0.5 - cy) / f.
TEST_F(DepthRendererTest, GroundPlaneDepthMatchesClosedForm) {
  auto world = SimWorld::Create(GolfCartScene(-25.0));
  ASSERT_TRUE(world.ok()) << world.error().Message();
  auto renderer = DepthRenderer::Create(*world.value(), *context_);
  ASSERT_TRUE(renderer.ok()) << renderer.error().Message();
  for (double pitch_deg : {20.0, 35.0, 60.0}) {
    const double h = 1.3, alpha = pitch_deg * M_PI / 180;
    world.value()->SetSensorPose(Eigen::Translation3d(0, 0, h) *
                                 Eigen::AngleAxisd(alpha, Eigen::Vector3d::UnitY()));
    auto image = renderer.value()->Render();
    ASSERT_TRUE(image.ok()) << image.error().Message();
    const PinholeCamera& camera = image.value().camera;
    double sum_error = 0, max_error = 0;
    int count = 0;
    for (int row = 0; row < camera.height; ++row) {
      const double yn = (row + 0.5 - camera.cy()) / camera.focal();
      const double denominator = std::sin(alpha) + yn * std::cos(alpha);
      if (denominator <= 0) continue;
      const double expected = h / denominator;
      if (expected > 4.0) continue;  // the Xtion's range
      for (int column = 0; column < camera.width; column += 7) {
        const float depth = image.value().at(column, row);
        ASSERT_FALSE(std::isnan(depth)) << column << ", " << row;
        const double error = std::abs(depth - expected);
        sum_error += error, max_error = std::max(max_error, error), ++count;
        EXPECT_EQ(image.value().label(column, row), PartLabel::kGround);
      }
    }
    ASSERT_GT(count, 1000);
    EXPECT_LT(sum_error / count, 1e-3) << "mean depth error at pitch " << pitch_deg;
    EXPECT_LT(max_error, 2e-3) << "pitch " << pitch_deg;
  }
}

// A wall (a clutter box) square to the camera at a known distance.
TEST_F(DepthRendererTest, WallAtKnownDistance) {
  SceneDescription scene = GolfCartScene(-25.0);
  const double wall_face = 2.5;
  scene.clutter.push_back({models::Shape::kBox, wall_face + 0.05, 0, 0, {0.05, 3.0, 2.5}});
  auto world = SimWorld::Create(scene);
  ASSERT_TRUE(world.ok()) << world.error().Message();
  auto renderer = DepthRenderer::Create(*world.value(), *context_);
  ASSERT_TRUE(renderer.ok());
  world.value()->SetSensorPose(Eigen::Isometry3d(Eigen::Translation3d(0, 0, 1.3)));
  auto image = renderer.value()->Render();
  ASSERT_TRUE(image.ok());
  // Rows above the horizon see only the wall: depth is the wall's distance everywhere.
  double sum_error = 0;
  int count = 0;
  for (int row = 0; row < 200; row += 5) {
    for (int column = 0; column < 640; column += 5) {
      EXPECT_EQ(image.value().label(column, row), PartLabel::kClutter);
      sum_error += std::abs(image.value().at(column, row) - wall_face), ++count;
    }
  }
  EXPECT_LT(sum_error / count, 1e-3);
}

// Every label of the golf cart view agrees with mj_ray cast through the pixel centre.
TEST_F(DepthRendererTest, LabelsAndDepthAgreeWithRayCasting) {
  auto world = SimWorld::Create(GolfCartScene(0.0));
  ASSERT_TRUE(world.ok());
  auto renderer = DepthRenderer::Create(*world.value(), *context_);
  ASSERT_TRUE(renderer.ok());
  // Beside the cart on the passenger side, at head height, looking at the floor.
  const Eigen::Isometry3d pose = Eigen::Translation3d(0.2, -1.6, 1.3) *
                                 Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitZ()) *
                                 Eigen::AngleAxisd(0.6, Eigen::Vector3d::UnitY());
  world.value()->SetSensorPose(pose);
  auto image = renderer.value()->Render();
  ASSERT_TRUE(image.ok());
  const PinholeCamera& camera = image.value().camera;
  int agree = 0, total = 0;
  std::set<PartLabel> seen;
  for (int row = 3; row < camera.height; row += 11) {
    for (int column = 3; column < camera.width; column += 11) {
      const Eigen::Vector3d optical = BackProject(camera, column, row, 1.0);
      const Eigen::Vector3d direction = pose.rotation() * BodyFromOptical() * optical;
      const RayHit hit = world.value()->CastRay(pose.translation(), direction);
      const float depth = image.value().at(column, row);
      if (hit.distance < 0) {
        EXPECT_TRUE(std::isnan(depth));
        continue;
      }
      ++total;
      seen.insert(hit.label);
      // Depth along the optical axis = ray distance x the cosine to the axis.
      const double expected = hit.distance / optical.norm();
      agree += image.value().label(column, row) == hit.label && std::abs(depth - expected) < 2e-3;
    }
  }
  ASSERT_GT(total, 1500);
  // Pixels on an edge between two parts may go either way; nearly all must agree.
  EXPECT_GT(agree, 0.99 * total) << agree << " of " << total;
  EXPECT_TRUE(seen.count(PartLabel::kFloor)) << "the view sees the floor";
  EXPECT_TRUE(seen.count(PartLabel::kSeatCushion));
}

}  // namespace
}  // namespace ingress::sim
