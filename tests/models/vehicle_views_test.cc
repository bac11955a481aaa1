// The orthographic label images against closed forms: a box, a cylinder lying across the view and
// a sphere, each alone, cover the pixels their exact silhouettes do (to a pixel's rim), and the
// nearer of two overlapping parts wins; a mesh vehicle draws as the primitives it was made from.
#include "models/vehicle_views.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "models/mesh_export.h"
#include "tests/support/catalog.h"

namespace ingress::models {
namespace {

constexpr double kPixel = 0.01;

Part OnePrimitive(PartLabel label, Shape shape, const Eigen::Vector3d& centre,
                  const Eigen::Vector3d& half_size,
                  const Eigen::Matrix3d& rotation = Eigen::Matrix3d::Identity()) {
  Primitive p;
  p.shape = shape;
  p.pose = Eigen::Translation3d(centre) * Eigen::Quaterniond(rotation);
  p.half_size = half_size;
  return {label, "part", {p}};
}

int Count(const LabelImage& image, PartLabel label) {
  int n = 0;
  for (PartLabel l : image.labels) n += l == label;
  return n;
}

// Area in pixels, within the pixels a silhouette's rim can touch (its perimeter, a pixel wide).
void ExpectArea(const LabelImage& image, PartLabel label, double area, double perimeter) {
  const double pixels = area / (kPixel * kPixel);
  const double rim = perimeter / kPixel + 4;
  EXPECT_NEAR(Count(image, label), pixels, rim) << "expected " << pixels << " pixels";
}

TEST(VehicleViewsTest, SilhouettesHaveTheirClosedFormAreas) {
  VehicleModel model;
  model.parts.push_back(
      OnePrimitive(PartLabel::kFloor, Shape::kBox, {0, 0, 0.3}, {0.4, 0.25, 0.05}));
  ExpectArea(RenderView(model, View::kTop, kPixel), PartLabel::kFloor, 0.8 * 0.5, 2 * 1.3);
  ExpectArea(RenderView(model, View::kLeftSide, kPixel), PartLabel::kFloor, 0.8 * 0.1, 2 * 0.9);

  // A cylinder of radius 0.1 along y: from the top a 0.2 x 0.6 rectangle, from the side a disc.
  model.parts = {OnePrimitive(
      PartLabel::kSeatCushion, Shape::kCylinder, {0, 0, 0.5}, {0.1, 0.1, 0.3},
      Eigen::AngleAxisd(std::numbers::pi / 2, Eigen::Vector3d::UnitX()).toRotationMatrix())};
  ExpectArea(RenderView(model, View::kTop, kPixel), PartLabel::kSeatCushion, 0.2 * 0.6, 2 * 0.8);
  ExpectArea(RenderView(model, View::kLeftSide, kPixel), PartLabel::kSeatCushion,
             std::numbers::pi * 0.01, 2 * std::numbers::pi * 0.1);

  model.parts = {
      OnePrimitive(PartLabel::kSteeringHub, Shape::kSphere, {0.2, 0.1, 1.0}, {0.15, 0.15, 0.15})};
  ExpectArea(RenderView(model, View::kTop, kPixel), PartLabel::kSteeringHub,
             std::numbers::pi * 0.15 * 0.15, 2 * std::numbers::pi * 0.15);
}

TEST(VehicleViewsTest, TheNearerPartHidesTheFartherOne) {
  VehicleModel model;
  model.parts.push_back(
      OnePrimitive(PartLabel::kFloor, Shape::kBox, {0, 0, 0.3}, {0.4, 0.4, 0.02}));
  model.parts.push_back(
      OnePrimitive(PartLabel::kPedal, Shape::kBox, {0, 0, 0.4}, {0.1, 0.1, 0.05}));
  const LabelImage top = RenderView(model, View::kTop, kPixel);
  ExpectArea(top, PartLabel::kPedal, 0.2 * 0.2, 0.8);
  ExpectArea(top, PartLabel::kFloor, 0.8 * 0.8 - 0.2 * 0.2, 3.2 + 0.8);
}

// A mesh vehicle draws as the primitives it was triangulated from: the parametric golf cart is
// the oracle for the triangle sampling.
TEST(VehicleViewsTest, TheMeshGolfCartDrawsAsTheParametricOne) {
  const VehicleModel parametric = BuildVehicle(testing::CatalogSpec("golf_cart"));
  const VehicleModel mesh = TriangulatedVehicle(parametric);
  for (const View view : {View::kTop, View::kLeftSide}) {
    const LabelImage a = RenderView(parametric, view, 0.02);
    const LabelImage b = RenderView(mesh, view, 0.02);
    ASSERT_EQ(a.width, b.width);
    ASSERT_EQ(a.height, b.height);
    std::size_t same = 0, drawn = 0;
    for (std::size_t k = 0; k < a.labels.size(); ++k) {
      drawn += a.labels[k] != PartLabel::kNone;
      same += a.labels[k] != PartLabel::kNone && a.labels[k] == b.labels[k];
    }
    EXPECT_GT(drawn, 2500u);  // the side view at 2 cm holds about 3,400 pixels of cart
    // Pixels on a part's edge may fall either way: the facets are chords of the round shapes.
    EXPECT_GE(static_cast<double>(same), 0.98 * static_cast<double>(drawn));
  }
}

}  // namespace
}  // namespace ingress::models
