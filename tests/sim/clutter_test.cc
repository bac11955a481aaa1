#include "sim/clutter.h"

#include <gtest/gtest.h>

#include <cmath>

#include "models/vehicle_geometry.h"
#include "tests/support/catalog.h"

namespace ingress::sim {
namespace {

struct Scene {
  SceneDescription description;
  models::VehicleTruth truth;
};

Scene GolfCart() {
  Scene scene;
  scene.description.vehicle = models::BuildVehicle(testing::CatalogSpec("golf_cart"));
  scene.description.placement = {1.5, -2.0, 0.8, 30};
  scene.truth = models::ComputeTruth(scene.description.vehicle.spec);
  return scene;
}

// Distance from a world point to the footprint rectangle, computed in the vehicle frame.
double DistanceToFootprint(const Scene& scene, double x, double y) {
  const auto& p = scene.description.placement;
  const double c = std::cos(p.yaw), s = std::sin(p.yaw);
  const double vx = c * (x - p.x) + s * (y - p.y), vy = -s * (x - p.x) + c * (y - p.y);
  const double dx = std::max(0.0, std::abs(vx) - scene.truth.footprint.length / 2);
  const double dy = std::max(0.0, std::abs(vy) - scene.truth.footprint.width / 2);
  return std::hypot(dx, dy);
}

TEST(ClutterTest, ObjectsKeepClearOfTheVehicleAndOfEachOther) {
  const Scene scene = GolfCart();
  const ClutterRequest request{.count = 12};
  auto clutter = PlaceClutter(request, scene.truth, scene.description.placement, 4);
  ASSERT_TRUE(clutter.ok()) << clutter.error().Message();
  ASSERT_EQ(clutter.value().size(), 12u);
  for (std::size_t i = 0; i < clutter.value().size(); ++i) {
    const ClutterObject& a = clutter.value()[i];
    EXPECT_GE(DistanceToFootprint(scene, a.x, a.y), request.clearance + ClutterRadius(a) - 1e-9);
    for (std::size_t j = i + 1; j < clutter.value().size(); ++j) {
      const ClutterObject& b = clutter.value()[j];
      EXPECT_GE(std::hypot(a.x - b.x, a.y - b.y),
                ClutterRadius(a) + ClutterRadius(b) + request.spacing - 1e-9);
    }
  }
  auto again = PlaceClutter(request, scene.truth, scene.description.placement, 4);
  ASSERT_TRUE(again.ok());
  EXPECT_EQ(again.value().front().x, clutter.value().front().x) << "same seed, same clutter";
}

// Rays straight down onto each object hit it at its top, labelled clutter.
TEST(ClutterTest, ObjectsAreInTheWorldWhereTheySayTheyAre) {
  Scene scene = GolfCart();
  auto clutter = PlaceClutter({.count = 10}, scene.truth, scene.description.placement, 9);
  ASSERT_TRUE(clutter.ok());
  scene.description.clutter = clutter.value();
  auto world = SimWorld::Create(scene.description);
  ASSERT_TRUE(world.ok()) << world.error().Message();
  for (const ClutterObject& object : clutter.value()) {
    const RayHit hit = world.value()->CastRay({object.x, object.y, 5.0}, {0, 0, -1});
    EXPECT_EQ(hit.label, models::PartLabel::kClutter);
    // The MJCF carries 9 significant digits.
    EXPECT_NEAR(5.0 - hit.distance, 2 * object.half_size.z(), 1e-7);
  }
}

TEST(ClutterTest, PeopleArePersonSized) {
  const Scene scene = GolfCart();
  auto people = PlaceClutter({.count = 5, .kinds = {ClutterKind::kPerson}}, scene.truth,
                             scene.description.placement, 2);
  ASSERT_TRUE(people.ok());
  for (const ClutterObject& person : people.value()) {
    EXPECT_EQ(person.shape, models::Shape::kCylinder);
    EXPECT_DOUBLE_EQ(2 * person.half_size.z(), 1.7);
  }
}

TEST(ClutterTest, AFullRingIsAnError) {
  const Scene scene = GolfCart();
  auto crowded = PlaceClutter({.count = 400, .max_distance = 1.5}, scene.truth,
                              scene.description.placement, 1);
  ASSERT_FALSE(crowded.ok());
  EXPECT_NE(crowded.error().what.find("no room left"), std::string::npos);
}

}  // namespace
}  // namespace ingress::sim
