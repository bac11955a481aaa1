#include "models/vehicle_truth.h"

#include <gtest/gtest.h>

#include "models/catalog.h"
#include "models/vehicle_layout.h"
#include "tests/support/catalog.h"
#include "tests/support/temp_dir.h"

namespace ingress::models {
namespace {

using testing::TempDir;

VehicleSpec GolfCart() { return testing::CatalogSpec("golf_cart"); }

TEST(VehicleTruthTest, ClosedFormForTheGolfCart) {
  const VehicleSpec s = GolfCart();
  const VehicleTruth t = ComputeTruth(s);
  // The floor runs from the seat front to the dashboard face: x_max - x_min = floor_length, and
  // the dashboard face is hood + dashboard depth behind the front bumper.
  EXPECT_NEAR(t.floor.x_max - t.floor.x_min, s.floor_length, 1e-12);
  EXPECT_NEAR(t.floor.x_max, s.length / 2 - s.hood_length - s.dashboard_depth, 1e-12);
  EXPECT_NEAR(t.seat.front_x, t.floor.x_min, 1e-12);
  EXPECT_NEAR(t.floor.height, s.floor_height, 1e-12);
  EXPECT_NEAR(t.steering_wheel.radius, 0.173, 1e-12);
  EXPECT_NEAR(t.steering_wheel.normal.norm(), 1.0, 1e-12);
  // The normal leans back toward the driver by the tilt from vertical: angle to +z is the tilt.
  EXPECT_NEAR(std::acos(t.steering_wheel.normal.z()), s.steering_wheel_tilt, 1e-12);
  EXPECT_LT(t.steering_wheel.normal.x(), 0);
  EXPECT_GT(t.steering_wheel.centre.y(), 0) << "left-hand drive: wheel at +y";
  EXPECT_EQ(t.pedals.size(), 2u);
  for (const AxisBox& pedal : t.pedals) {
    EXPECT_NEAR(pedal.min.z(), s.floor_height, 1e-12);
    EXPECT_GT(pedal.min.x(), t.floor.x_min);
    EXPECT_LT(pedal.max.x(), t.floor.x_max);
  }
}

TEST(VehicleTruthTest, JsonRoundTrip) {
  VehicleTruth truth = ComputeTruth(GolfCart());
  truth.world_x = 1.5, truth.world_y = -2.25, truth.world_yaw = 0.3;
  TempDir dir;
  ASSERT_TRUE(WriteTruthFile(dir.File("truth.json"), truth).ok());
  auto read = ReadTruthFile(dir.File("truth.json"));
  ASSERT_TRUE(read.ok()) << read.error().Message();
  EXPECT_EQ(TruthToJson(read.value()), TruthToJson(truth));
  EXPECT_EQ(read.value().world_yaw, 0.3);
  EXPECT_EQ(read.value().steering_wheel.spoke_angles.size(), 3u);
}

TEST(VehicleTruthTest, BadJsonNamesWhatIsWrong) {
  const std::string good = TruthToJson(ComputeTruth(GolfCart()));
  auto parsed = TruthFromJson("{", "t.json");
  ASSERT_FALSE(parsed.ok());
  EXPECT_NE(parsed.error().what.find("not valid JSON"), std::string::npos);
  parsed = TruthFromJson("{\"a\": 1}", "t.json");
  ASSERT_FALSE(parsed.ok());
  EXPECT_NE(parsed.error().what.find("not an ingress truth file"), std::string::npos);
  std::string broken = good;
  broken.replace(broken.find("\"height\""), 8, "\"heigth\"");
  parsed = TruthFromJson(broken, "t.json");
  ASSERT_FALSE(parsed.ok());
  EXPECT_EQ(parsed.error().Message(), "t.json: floor.height must be present");
  broken = good;
  const auto radius = broken.find("\"radius\": ");
  broken.replace(radius, 10, "\"radius\": \"big\", \"x\": ");
  parsed = TruthFromJson(broken, "t.json");
  ASSERT_FALSE(parsed.ok());
  EXPECT_EQ(parsed.error().Message(), "t.json: steering_wheel.radius must be a number");
  EXPECT_FALSE(ReadTruthFile(TempDir().File("none.json")).ok());
}

}  // namespace
}  // namespace ingress::models
