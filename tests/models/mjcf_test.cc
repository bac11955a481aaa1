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

// A vehicle with every real-vehicle feature on (the jacket aside) compiles in MuJoCo, curved hood
// (a mesh) included; rays straight down meet the sloped floor at the truth's height plus its slope,
// the rising cushion at its middle's height, and the hood's shell; the roof covers them from above.
TEST(MjcfTest, EveryFeatureCompilesAndTheSlopesMeetTheTruth) {
  VehicleSpec spec = testing::CatalogSpec("deere_gator_hpx");
  VehicleFeatures& f = spec.features;
  f.cage = 1, f.cage_height = 2.0, f.roof = 1, f.grab_bar = 1, f.lip_depth = 0.1;
  f.column_shroud = 1, f.hump_radius = 0.15, f.gauges = 2, f.console = 1;
  f.floor_slope = 0.08, f.seat_cushions = 2, f.seat_gap = 0.1, f.cushion_rise = 0.04;
  f.headrests = 1, f.pedal_forward = 0.08, f.pedal_arms = 1, f.curved_hood = 1;
  f.bed_overhang = 0.04, f.bag_on_seat = 1, f.bottle = 1;  // no jacket: the rays need the floor
  const Status check = CheckGeometry(spec);
  ASSERT_TRUE(check.ok()) << check.error().Message();
  const VehicleModel model = BuildVehicle(spec);
  const VehicleTruth truth = ComputeTruth(spec);
  MujocoWorld world(VehicleWorldToMjcf(model), [&](const std::string& folder) {
    EXPECT_TRUE(WriteMeshFiles(model, folder).ok());
  });
  ASSERT_TRUE(world.ok()) << world.error();
  const Eigen::Vector3d down(0, 0, -1);
  constexpr double kUnderRoof = 1.5;  // rays start under the roof, over the cab
  // On the passenger's side of the console (left-hand drive), between the seat and the lip's face
  // (the truth's floor goes on under the lip, where a ray from above meets the lip).
  for (double t : {0.15, 0.5, 0.85}) {
    const double x = truth.floor.x_min + t * (truth.dashboard.rear_x - truth.floor.x_min);
    const auto hit = world.Ray({x, -0.6 * truth.floor.y_max, kUnderRoof}, down);
    EXPECT_EQ(hit.label, Label(PartLabel::kFloor)) << t << ": " << hit.geom;
    EXPECT_NEAR(kUnderRoof - hit.distance, truth.floor.HeightAt(x), 1e-6) << t;
  }
  // Under the lip, a ray from the cab's side along the footwell's floor meets the floor.
  const double footwell = (truth.dashboard.rear_x + truth.floor.x_max) / 2;
  EXPECT_GT(truth.floor.x_max, truth.dashboard.rear_x + 0.09);
  const auto under =
      world.Ray({footwell, -0.6 * truth.floor.y_max, truth.floor.HeightAt(footwell) + 0.05}, down);
  EXPECT_EQ(under.label, Label(PartLabel::kFloor)) << under.geom;
  // The seat's height where the thighs rest (kSeatHeightSetback behind the front edge).
  const double thighs = truth.seat.front_x - kSeatHeightSetback;
  const auto cushion = world.Ray({thighs, 0.6 * truth.seat.cushion.max.y(), kUnderRoof}, down);
  EXPECT_EQ(cushion.label, Label(PartLabel::kSeatCushion)) << cushion.geom;
  EXPECT_NEAR(kUnderRoof - cushion.distance, truth.seat.height, 1e-6);
  const auto roof = world.Ray({truth.floor.x_min, 0, 3.0}, down);
  EXPECT_EQ(roof.label, Label(PartLabel::kRollBar)) << roof.geom;
  const auto hood = world.Ray({spec.length / 2 - 0.05, 0, kUnderRoof}, down);
  EXPECT_EQ(hood.label, Label(PartLabel::kHood)) << hood.geom;
  EXPECT_LT(kUnderRoof - hood.distance, spec.hood_height - 0.01)
      << "the shell falls off to the front";
}

}  // namespace
}  // namespace ingress::models
