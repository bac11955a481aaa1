// Why a part is missing from a view, along the sensor's rays: closed-form cases for the direction
// map, and a synthetic cabin whose wheel is hidden by a board or lies outside what was seen.
#include "perception/part_visibility.h"

#include <gtest/gtest.h>

#include "perception/vehicle_parts.h"
#include "tests/support/synthetic_cabin.h"

namespace ingress::perception {
namespace {

using testing::CabinCloud;
using testing::Point;
using testing::SyntheticCabin;

constexpr double kBin = 0.017453292519943295;  // 1 deg
constexpr double kMargin = 0.05;

// A board across +x at x = 1 (y in [-0.5, 0.5], z in [0.5, 1.5]) seen from 1.5 m up at the origin.
ViewSensor BoardView(double max_range) {
  ViewSensor sensor;
  sensor.origin = {0, 0, 1.5};
  sensor.max_range = max_range;
  for (double y = -0.5; y <= 0.5; y += 0.01) {
    for (double z = 0.5; z <= 1.5; z += 0.01) sensor.points.push_back(Point(1, y, z));
  }
  return sensor;
}

TEST(PartVisibilityTest, BehindTheBoardIsOccludedBeforeItSeenAndElsewhereOutOfView) {
  const DirectionMap map(BoardView(3), kBin, kMargin);
  EXPECT_EQ(map.At({2, 0, 1}), Visibility::kOccluded);    // behind the board
  EXPECT_EQ(map.At({1.02, 0, 1}), Visibility::kSeen);     // on it, within the margin
  EXPECT_EQ(map.At({0.8, 0, 1}), Visibility::kSeen);      // in front of it
  EXPECT_EQ(map.At({-1, 0, 1}), Visibility::kOutOfView);  // behind the sensor, the ground too far
  // Nothing in that direction, but the ray meets the ground 2.98 m away, which the view would
  // have kept: the place was seen through (empty).
  EXPECT_EQ(map.At({0.5, 2, 0.3}), Visibility::kSeen);
  EXPECT_EQ(map.At({3.5, 0, 1.5}), Visibility::kOutOfView);  // beyond the view's range
  EXPECT_EQ(DirectionMap(BoardView(2), kBin, kMargin).At({0.5, 2, 0.3}), Visibility::kOutOfView);
}

TEST(PartVisibilityTest, APartIsWhatMostOfItsPlacesAre) {
  const DirectionMap map(BoardView(3), kBin, kMargin);
  EXPECT_EQ(map.WhyMissing({{2, 0, 1}, {2, 0.1, 1}, {0.8, 0, 1}}), PartStatus::kOccluded);
  EXPECT_EQ(map.WhyMissing({{-1, 0, 1}, {-1, 0.2, 1}, {2, 0, 1}}), PartStatus::kOutOfView);
  EXPECT_EQ(map.WhyMissing({{0.8, 0, 1}, {0.8, 0.1, 1}, {2, 0, 1}}), std::nullopt);
  EXPECT_EQ(map.WhyMissing({{-1, 0, 1}, {2, 0, 1}}), PartStatus::kOutOfView);  // a tie
}

TEST(PartVisibilityTest, AViewSaysItsWheelIsOccludedOrOutOfView) {
  const SyntheticCabin cabin;
  const VehicleExtent extent{cabin.length, cabin.width};
  const VehicleParts model = FindVehicleParts(CabinCloud(cabin), extent, Config{});
  ASSERT_EQ(model.wheel.status, PartStatus::kFound) << model.wheel.reason;

  // A board at the back of the cabin, between the sensor and the wheel, which the view did not
  // see: occluded.
  SyntheticCabin no_wheel = cabin;
  no_wheel.has_wheel = false;
  ViewSensor behind;
  behind.origin = {-1.5, 0.25, 1.3};
  behind.max_range = 3;
  behind.points = CabinCloud(no_wheel);
  for (double y = -0.6; y <= 0.6; y += 0.01) {
    for (double z = 0.9; z <= 1.6; z += 0.01) behind.points.push_back(Point(-0.8, y, z));
  }
  const VehicleParts hidden = FindVehicleParts(behind.points, extent, Config{}, &model, &behind);
  EXPECT_EQ(hidden.wheel.status, PartStatus::kOccluded) << hidden.wheel.reason;
  EXPECT_NE(hidden.wheel.reason.find("occluded"), std::string::npos) << hidden.wheel.reason;
  EXPECT_EQ(hidden.floor.status, PartStatus::kFound) << hidden.floor.reason;

  // Only the rear of the cabin seen, from high above it: the wheel's directions hold nothing and
  // the rays would not have met the ground within range: out of view.
  ViewSensor above;
  above.origin = {-1.2, 0, 3.0};
  above.max_range = 3;
  above.points = CabinCloud(cabin, [](double x, double) { return x < 0; });
  const VehicleParts rear = FindVehicleParts(above.points, extent, Config{}, &model, &above);
  EXPECT_EQ(rear.wheel.status, PartStatus::kOutOfView) << rear.wheel.reason;
  EXPECT_NE(rear.wheel.reason.find("out of view"), std::string::npos) << rear.wheel.reason;

  // Without a sensor the same view says only what its detector says.
  EXPECT_NE(FindVehicleParts(above.points, extent, Config{}, &model).wheel.status,
            PartStatus::kOutOfView);
}

}  // namespace
}  // namespace ingress::perception
