// The MJCF that MuJoCo 2.2.2 compiles, checked against truth.json by casting rays with mj_ray.
#include "models/mjcf.h"

#include <gtest/gtest.h>

#include <cmath>

#include "models/catalog.h"
#include "models/part_label.h"
#include "models/vehicle_truth.h"
#include "tests/support/catalog.h"
#include "tests/support/mujoco_world.h"

namespace ingress::models {
namespace {

using testing::MujocoWorld;

using testing::Catalog;

int Label(PartLabel label) { return static_cast<int>(label); }

TEST(MjcfTest, EveryCatalogVehicleCompilesWithLabelledGeoms) {
  for (const CatalogEntry& entry : Catalog()) {
    const VehicleModel model = BuildVehicle(entry.spec);
    MujocoWorld world(VehicleWorldToMjcf(model));
    ASSERT_TRUE(world.ok()) << entry.spec.name << ": " << world.error();
    std::size_t primitives = 0;
    for (const Part& part : model.parts) primitives += part.primitives.size();
    EXPECT_EQ(world.model()->ngeom, static_cast<int>(primitives) + 1) << "one geom each + ground";
    for (int g = 0; g < world.model()->ngeom; ++g) {
      const int user = static_cast<int>(world.model()->geom_user[g]);
      const std::string name = mj_id2name(world.model(), mjOBJ_GEOM, g);
      ASSERT_TRUE(PartLabelFromValue(user).has_value()) << name;
      const std::string part = name.substr(0, name.find('/'));
      EXPECT_EQ(PartLabelFromPartName(part), PartLabelFromValue(user)) << name;
    }
  }
}

// Rays straight down onto the floor rectangle's interior hit the floor at its height, away from
// pedals and the steering wheel; rays just outside its x range hit the seat or the dashboard.
TEST(MjcfTest, FloorMatchesTruth) {
  for (const CatalogEntry& entry : Catalog()) {
    const VehicleModel model = BuildVehicle(entry.spec);
    const VehicleTruth truth = ComputeTruth(model.spec);
    MujocoWorld world(VehicleWorldToMjcf(model));
    ASSERT_TRUE(world.ok()) << world.error();
    const double passenger_y = -0.25 * (truth.floor.y_max - truth.floor.y_min) *
                               (truth.drive == DriveSide::kLeft ? 1 : -1);
    const Eigen::Vector3d down(0, 0, -1);
    for (double f : {0.1, 0.5, 0.9}) {
      const double x = truth.floor.x_min + f * (truth.floor.x_max - truth.floor.x_min);
      const auto hit = world.Ray({x, passenger_y, 3.0}, down);
      EXPECT_EQ(hit.label, Label(PartLabel::kFloor))
          << entry.spec.name << " at " << f << ": " << hit.geom;
      EXPECT_NEAR(3.0 - hit.distance, truth.floor.height, 1e-9) << entry.spec.name;
    }
    const auto seat = world.Ray({truth.floor.x_min - 0.02, passenger_y, 3.0}, down);
    EXPECT_EQ(seat.label, Label(PartLabel::kSeatCushion)) << entry.spec.name << ": " << seat.geom;
    EXPECT_NEAR(3.0 - seat.distance, truth.seat.height, 1e-9);
    const auto dash = world.Ray({truth.floor.x_max + 0.02, passenger_y, 3.0}, down);
    EXPECT_EQ(dash.label, Label(PartLabel::kDashboard)) << entry.spec.name << ": " << dash.geom;
    EXPECT_NEAR(3.0 - dash.distance, truth.dashboard.top_z, 1e-9);
  }
}

// A ray along the wheel's normal through a point of the rim centreline hits the rim one tube
// radius before the centreline; a ray through the centre of the wheel hits the hub.
TEST(MjcfTest, SteeringWheelMatchesTruth) {
  for (const CatalogEntry& entry : Catalog()) {
    for (DriveSide drive : {DriveSide::kLeft, DriveSide::kRight}) {
      VehicleSpec spec = entry.spec;
      spec.drive = drive;
      const VehicleModel model = BuildVehicle(spec);
      const VehicleTruth truth = ComputeTruth(spec);
      MujocoWorld world(VehicleWorldToMjcf(model));
      ASSERT_TRUE(world.ok()) << world.error();
      const auto& wheel = truth.steering_wheel;
      EXPECT_EQ(wheel.centre.y() > 0, drive == DriveSide::kLeft);
      const Eigen::Vector3d u = Eigen::Vector3d::UnitY().cross(wheel.normal).normalized();
      const Eigen::Vector3d v = wheel.normal.cross(u);
      // Angles between the spokes, at the 24 rim capsules' joints. The chain lies within 1.1 mm
      // of the truth's circle (its joints just outside, its chords' middles just inside, so that
      // it is the circle on average: vehicle_geometry.cc), so the tube's top, seen along the
      // normal, is within 0.1 mm of where the truth puts it.
      for (double angle : {M_PI / 12 * 1, M_PI / 12 * 5, M_PI / 12 * 9, M_PI / 12 * 13}) {
        const Eigen::Vector3d on_rim =
            wheel.centre + wheel.radius * (std::cos(angle) * u + std::sin(angle) * v);
        const Eigen::Vector3d from = on_rim + 0.5 * wheel.normal;
        const auto hit = world.Ray(from, -wheel.normal);
        EXPECT_EQ(hit.label, Label(PartLabel::kSteeringRim)) << spec.name << ": " << hit.geom;
        EXPECT_NEAR(hit.distance, 0.5 - wheel.tube_radius, 1e-4) << spec.name;
      }
      const auto hub = world.Ray(wheel.centre + 0.5 * wheel.normal, -wheel.normal);
      EXPECT_EQ(hub.label, Label(PartLabel::kSteeringHub)) << spec.name;
    }
  }
}

// The floor is reachable from the side: no doors. A ray from beside the vehicle, aimed down at the
// floor between the seat and the dashboard, reaches the floor first.
TEST(MjcfTest, FloorIsVisibleFromTheSide) {
  for (const CatalogEntry& entry : Catalog()) {
    const VehicleModel model = BuildVehicle(entry.spec);
    const VehicleTruth truth = ComputeTruth(model.spec);
    MujocoWorld world(VehicleWorldToMjcf(model));
    ASSERT_TRUE(world.ok());
    const double x = (truth.floor.x_min + truth.floor.x_max) / 2;
    const Eigen::Vector3d target(x, -0.3 * truth.floor.y_max, truth.floor.height);
    const Eigen::Vector3d eye(x, -(truth.footprint.width / 2 + 1.0), 1.4);  // passenger side
    const auto hit = world.Ray(eye, target - eye);
    EXPECT_EQ(hit.label, Label(PartLabel::kFloor)) << entry.spec.name << ": " << hit.geom;
    EXPECT_NEAR(hit.distance, (target - eye).norm(), 1e-6);
  }
}

TEST(MjcfTest, PlacementMovesTheVehicle) {
  const auto catalog = Catalog();
  ASSERT_FALSE(catalog.empty());
  const VehicleModel model = BuildVehicle(catalog.front().spec);
  const VehicleTruth truth = ComputeTruth(model.spec);
  WorldPlacement placement;
  placement.x = 2.0, placement.y = -1.0, placement.yaw = M_PI / 2;
  MujocoWorld world(VehicleWorldToMjcf(model, placement));
  ASSERT_TRUE(world.ok());
  // The floor centre (x, 0.x) in the vehicle frame is at (2 - y, -1 + x) in the world.
  const double x = (truth.floor.x_min + truth.floor.x_max) / 2;
  const double y = -0.25 * truth.floor.y_max;
  const auto hit = world.Ray({2.0 - y, -1.0 + x, 3.0}, {0, 0, -1});
  EXPECT_EQ(hit.label, Label(PartLabel::kFloor)) << hit.geom;
}

}  // namespace
}  // namespace ingress::models
