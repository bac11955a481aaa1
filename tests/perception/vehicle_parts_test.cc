// The whole-vehicle result on synthetic cabins with exactly known parts: front and back told apart
// either way round, left- and right-hand drive, a vehicle seen from behind (no wheel, no
// dashboard), seat, dashboard and pedals measured (pedals under the wheel, the model's when a view
// misses it; the seat and the dashboard beyond unseen strips of floor; the face beside fenders and
// the seat's front under the model's wheel where a view misses it), and a given front overriding
// the votes.
#include "perception/vehicle_parts.h"

#include <gtest/gtest.h>

#include <iostream>
#include <numbers>
#include <random>

#include "tests/support/synthetic_cabin.h"

namespace ingress::perception {
namespace {

using testing::CabinCloud;
using testing::SyntheticCabin;
using testing::TurnedAround;

constexpr double kCell = FloorConfig{}.cell_size;

VehicleParts Find(const SyntheticCabin& cabin, const pcl::PointCloud<pcl::PointXYZ>& cloud,
                  const VehicleParts* model = nullptr) {
  return FindVehicleParts(cloud, {cabin.length, cabin.width}, Config{}, model);
}

void ExpectCabin(const SyntheticCabin& cabin, const VehicleParts& p) {
  ASSERT_TRUE(p.front_resolved()) << p.front_evidence;
  ASSERT_EQ(p.floor.status, PartStatus::kFound) << p.floor.reason;
  EXPECT_NEAR(p.floor.rectangle.x_min, cabin.floor_x_min, kCell);
  EXPECT_NEAR(p.floor.rectangle.x_max, cabin.floor_x_max, kCell);
  EXPECT_NEAR(p.floor.height, cabin.floor_height, 1e-6);
  ASSERT_EQ(p.wheel.status, PartStatus::kFound) << p.wheel.reason;
  EXPECT_LT((p.wheel.centre - cabin.wheel_centre).norm(), 0.005);
  EXPECT_LT(p.wheel.normal.x(), 0);  // toward the driver, at the back
  ASSERT_EQ(p.dashboard.status, PartStatus::kFound) << p.dashboard.reason;
  EXPECT_NEAR(p.dashboard.rear_x, cabin.floor_x_max, kCell);
  EXPECT_NEAR(p.dashboard.top_z, cabin.dash_height, 1e-6);
  ASSERT_EQ(p.seat.status, PartStatus::kFound) << p.seat.reason;
  EXPECT_NEAR(p.seat.front_x, cabin.floor_x_min, kCell);
  EXPECT_NEAR(p.seat.height, cabin.seat_height, 1e-6);
  EXPECT_TRUE(p.seat.back_found);
  EXPECT_NEAR(p.seat.depth, cabin.floor_x_min - cabin.seat_x_min, 2 * kCell);
  ASSERT_EQ(p.pedals.status, PartStatus::kFound) << p.pedals.reason;
  ASSERT_EQ(p.pedals.pedals.size(), cabin.pedals.size());
  for (std::size_t i = 0; i < cabin.pedals.size(); ++i) {
    EXPECT_NEAR(p.pedals.pedals[i].min.y(), cabin.pedals[i].y_min, 0.011);
    EXPECT_NEAR(p.pedals.pedals[i].max.y(), cabin.pedals[i].y_max, 0.011);
  }
  // Everything in full view: each part's own measure holds nearly all of its evidence.
  EXPECT_GT(p.floor.confidence, 0.9);
  EXPECT_GE(p.wheel.confidence, 0.75);
  EXPECT_LE(p.wheel.confidence, 1.0);
  EXPECT_GT(p.seat.confidence, 0.9);
  EXPECT_GT(p.dashboard.confidence, 0.9);
  EXPECT_GT(p.pedals.confidence, 0.9);
}

TEST(VehiclePartsTest, FindsEveryPartOfALeftHandDriveCabin) {
  const SyntheticCabin cabin;
  const VehicleParts p = Find(cabin, CabinCloud(cabin));
  ExpectCabin(cabin, p);
  EXPECT_FALSE(p.flipped);
  EXPECT_EQ(p.driver_side, DriverSide::kLeft);
  EXPECT_EQ(p.entry_side, DriverSide::kLeft);
}

TEST(VehiclePartsTest, TellsFrontFromBackWhenTheRectangleFacesTheOtherWay) {
  const SyntheticCabin cabin;
  const VehicleParts p = Find(cabin, TurnedAround(CabinCloud(cabin)));
  EXPECT_TRUE(p.flipped);
  ExpectCabin(cabin, p);  // reported in the resolved frame: the same numbers
  EXPECT_EQ(p.driver_side, DriverSide::kLeft);
}

TEST(VehiclePartsTest, RightHandDrive) {
  SyntheticCabin cabin;
  cabin.wheel_centre.y() = -0.25;
  for (auto& pedal : cabin.pedals) {
    std::swap(pedal.y_min, pedal.y_max);
    pedal.y_min = -pedal.y_min, pedal.y_max = -pedal.y_max;
  }
  std::reverse(cabin.pedals.begin(), cabin.pedals.end());
  const VehicleParts p = Find(cabin, TurnedAround(CabinCloud(cabin)));
  ExpectCabin(cabin, p);
  EXPECT_EQ(p.driver_side, DriverSide::kRight);
  EXPECT_EQ(p.entry_side, DriverSide::kRight);
}

TEST(VehiclePartsTest, SeenFromBehindTheFloorStillSaysWhichWayIsFront) {
  const SyntheticCabin cabin;
  // The rear only: the seat and the back of the floor, no wheel, no dashboard.
  const auto cloud = CabinCloud(cabin, [](double x, double) { return x < 0.07; });
  const VehicleParts p = Find(cabin, TurnedAround(cloud));
  ASSERT_EQ(p.floor.status, PartStatus::kFound) << p.floor.reason;
  EXPECT_NE(p.wheel.status, PartStatus::kFound)
      << "P " << p.wheel.score << " at (" << p.wheel.footprint.x << ", " << p.wheel.footprint.y
      << ") r " << p.wheel.footprint.radius << " tilt " << p.wheel.footprint.tilt;
  EXPECT_TRUE(p.front_resolved());
  EXPECT_TRUE(p.flipped);
  EXPECT_EQ(p.floor.edges[1], EdgeBound::kMissingData);
  EXPECT_FALSE(p.floor.complete);
  EXPECT_EQ(p.dashboard.status, PartStatus::kNoData);
  EXPECT_EQ(p.seat.status, PartStatus::kFound) << p.seat.reason;
  EXPECT_EQ(p.driver_side, DriverSide::kUnknown);
}

TEST(VehiclePartsTest, PedalsAreTheImpingementsUnderTheWheel) {
  // A box at the floor's front edge on the passenger side (a cup holder, a bag): 0.56 m across
  // from the wheel's centre, so not a pedal; without a wheel nothing says it is not one.
  SyntheticCabin cabin;
  cabin.pedals.push_back({0.36, 0.39, -0.35, -0.27, 0.12});
  const VehicleParts p = Find(cabin, CabinCloud(cabin));
  ASSERT_EQ(p.wheel.status, PartStatus::kFound) << p.wheel.reason;
  ASSERT_EQ(p.pedals.status, PartStatus::kFound) << p.pedals.reason;
  ASSERT_EQ(p.pedals.pedals.size(), 2u);
  EXPECT_GT(p.pedals.pedals[0].min.y(), 0.1);
  cabin.has_wheel = false;
  const VehicleParts no_wheel = Find(cabin, CabinCloud(cabin));
  ASSERT_TRUE(no_wheel.front_resolved()) << no_wheel.front_evidence;
  EXPECT_EQ(no_wheel.pedals.pedals.size(), 3u);
}

TEST(VehiclePartsTest, TheSeatIsFoundBehindAFloorWhoseRearEdgeIsUnseen) {
  // The floor's rear 10 cm hidden (the cushion's shadow from a low view): the floor ends at
  // missing data, and the seat's front edge is found behind the gap.
  const SyntheticCabin cabin;
  const auto cloud = CabinCloud(cabin, [&](double x, double) {
    return x < cabin.floor_x_min || x >= cabin.floor_x_min + 0.1;
  });
  const VehicleParts p = Find(cabin, cloud);
  ASSERT_EQ(p.floor.status, PartStatus::kFound) << p.floor.reason;
  EXPECT_EQ(p.floor.edges[0], EdgeBound::kMissingData);
  EXPECT_NEAR(p.floor.rectangle.x_min, cabin.floor_x_min + 0.1, kCell);
  ASSERT_EQ(p.seat.status, PartStatus::kFound) << p.seat.reason;
  EXPECT_NEAR(p.seat.front_x, cabin.floor_x_min, kCell);
  EXPECT_NEAR(p.seat.height, cabin.seat_height, 1e-6);
}

TEST(VehiclePartsTest, TheDashboardIsFoundBeyondAFloorWhoseFrontEdgeIsUnseen) {
  // The floor's front 15 cm hidden (the pedals' shadow from behind): the floor ends at missing
  // data, and the dashboard's face is found beyond the gap.
  const SyntheticCabin cabin;
  const auto cloud = CabinCloud(cabin, [&](double x, double) {
    return x < cabin.floor_x_max - 0.15 || x >= cabin.floor_x_max;
  });
  const VehicleParts p = Find(cabin, cloud);
  ASSERT_EQ(p.floor.status, PartStatus::kFound) << p.floor.reason;
  EXPECT_EQ(p.floor.edges[1], EdgeBound::kMissingData);
  EXPECT_NEAR(p.floor.rectangle.x_max, cabin.floor_x_max - 0.15, kCell);
  ASSERT_EQ(p.dashboard.status, PartStatus::kFound) << p.dashboard.reason;
  EXPECT_NEAR(p.dashboard.rear_x, cabin.floor_x_max, kCell);
  EXPECT_NEAR(p.dashboard.top_z, cabin.dash_height, 1e-6);
}

TEST(VehiclePartsTest, APedalIsNotTheDashboardsFace) {
  // Only the driver's strip of the cabin in view, half of it pedals across: the profile rises at
  // the pedals, but falls back to the floor behind them; the face is further on.
  const SyntheticCabin cabin;
  const auto cloud = CabinCloud(cabin, [](double, double y) { return y >= 0.1 && y <= 0.4; });
  const VehicleParts p = Find(cabin, cloud);
  ASSERT_EQ(p.dashboard.status, PartStatus::kFound) << p.dashboard.reason;
  EXPECT_NEAR(p.dashboard.rear_x, cabin.floor_x_max, kCell);
  EXPECT_NEAR(p.dashboard.top_z, cabin.dash_height, 1e-6);
  ASSERT_EQ(p.floor.status, PartStatus::kFound) << p.floor.reason;
  EXPECT_NEAR(p.floor.rectangle.x_max, cabin.floor_x_max, kCell);
  ASSERT_EQ(p.pedals.status, PartStatus::kFound) << p.pedals.reason;
  EXPECT_EQ(p.pedals.pedals.size(), cabin.pedals.size());
}

TEST(VehiclePartsTest, TheDashboardsTopIsItsHighestLevel) {
  // Over two thirds of the dashboard's width, lower surfaces stand in front of its face instead
  // of its top (tyres in their wells, a top hidden from a low sensor): they are raised above the
  // floor, but the top is the highest level.
  const SyntheticCabin cabin;
  const auto lower = [&](double x, double y) {
    return x >= cabin.floor_x_max && x < cabin.dash_x_max && y < 0.2;
  };
  auto cloud = CabinCloud(cabin, [&](double x, double y) { return !lower(x, y); });
  for (double x = cabin.floor_x_max + 0.005; x < cabin.dash_x_max; x += 0.01) {
    for (double y = -cabin.width / 2 + 0.005; y < 0.2; y += 0.01) {
      cloud.push_back(testing::Point(x, y, cabin.floor_height + 0.3));
    }
  }
  const VehicleParts p = Find(cabin, cloud);
  ASSERT_EQ(p.dashboard.status, PartStatus::kFound) << p.dashboard.reason;
  EXPECT_NEAR(p.dashboard.rear_x, cabin.floor_x_max, kCell);
  EXPECT_NEAR(p.dashboard.top_z, cabin.dash_height, 1e-6);
}

// Issue 31: on a real UTV the dashboard's top came out 24 cm high, the roll cage's A-pillars
// rising beside it to 1.39 m. Here two posts a quarter of the band's cells wide stand on the
// dashboard's sides: its top is its level surface, not theirs.
TEST(VehiclePartsTest, TheDashboardsTopIgnoresThePillarsBesideIt) {
  SyntheticCabin cabin;
  for (const double side : {1.0, -1.0}) {
    const double inner = side * 0.38, outer = side * cabin.floor_half_width;
    cabin.posts.push_back({cabin.floor_x_max, cabin.floor_x_max + 0.14, std::min(inner, outer),
                           std::max(inner, outer), 1.39});
  }
  const VehicleParts p = Find(cabin, CabinCloud(cabin));
  ASSERT_EQ(p.dashboard.status, PartStatus::kFound) << p.dashboard.reason;
  EXPECT_NEAR(p.dashboard.top_z, cabin.dash_height, 0.005);
  EXPECT_NEAR(p.dashboard.rear_x, cabin.floor_x_max, kCell);
}

// A roof over the whole cab at 1.9 m, seen from below as well as the cab under it (a golf cart's
// canopy, a UTV's roof): the seat and the dashboard are the cab's, not the roof's; a top view
// without the ceiling (parts.ceiling_min_height above the roof) takes the roof for them.
TEST(VehiclePartsTest, TheSeatAndTheDashboardAreTheCabsUnderARoof) {
  SyntheticCabin cabin;
  cabin.slabs_beneath.push_back(
      {cabin.back_x - 0.1, cabin.dash_x_max, -cabin.width / 2, cabin.width / 2, 1.9});
  const pcl::PointCloud<pcl::PointXYZ> cloud = CabinCloud(cabin);
  const VehicleParts p = Find(cabin, cloud);
  ExpectCabin(cabin, p);
  Config no_ceiling;
  no_ceiling.parts.ceiling_min_height = 2.5;
  const VehicleParts roofed =
      FindVehicleParts(cloud, {cabin.length, cabin.width}, no_ceiling, nullptr);
  EXPECT_FALSE(roofed.seat.status == PartStatus::kFound &&
               std::abs(roofed.seat.height - cabin.seat_height) < 0.01 &&
               roofed.dashboard.status == PartStatus::kFound &&
               std::abs(roofed.dashboard.top_z - cabin.dash_height) < 0.01)
      << "the control: without the ceiling the roof hides the cab";
}

// The same roof seen where the cab under it is hidden (a laser's view sees the dashboard's face
// edge-on and the roof over it): every other 2 cm strip across the seat and the dashboard holds
// the roof alone. Those cells say nothing of the cab (issue 31: a Hokuyo view's dashboard top
// came out on a UTV's roof, 1.08 m high); the control counts the roof as their top.
TEST(VehiclePartsTest, CellsThatSeeOnlyTheRoofSayNothingOfTheCab) {
  SyntheticCabin cabin;
  cabin.has_wheel = false;
  const double roof = 1.9, strip = 0.02;
  const auto hidden = [&](double x, double y) {
    return x >= cabin.seat_x_min && x < cabin.dash_x_max &&
           static_cast<int>(std::floor((y + cabin.width / 2) / strip)) % 2 == 0;
  };
  pcl::PointCloud<pcl::PointXYZ> cloud =
      CabinCloud(cabin, [&](double x, double y) { return !hidden(x, y); });
  for (double x = cabin.back_x - 0.1 + 0.0025; x < cabin.dash_x_max; x += 0.005) {
    for (double y = -cabin.width / 2 + 0.0025; y < cabin.width / 2; y += 0.005) {
      cloud.push_back(testing::Point(x, y, roof));
    }
  }
  const VehicleParts p = Find(cabin, cloud);
  ASSERT_EQ(p.dashboard.status, PartStatus::kFound) << p.dashboard.reason;
  EXPECT_NEAR(p.dashboard.top_z, cabin.dash_height, 0.005);
  EXPECT_NEAR(p.dashboard.rear_x, cabin.floor_x_max, kCell);
  ASSERT_EQ(p.seat.status, PartStatus::kFound) << p.seat.reason;
  EXPECT_NEAR(p.seat.height, cabin.seat_height, 0.005);
  Config roof_counts;
  roof_counts.parts.ceiling_min_height = 2.5;
  const VehicleParts roofed =
      FindVehicleParts(cloud, {cabin.length, cabin.width}, roof_counts, nullptr);
  EXPECT_FALSE(roofed.dashboard.status == PartStatus::kFound &&
               std::abs(roofed.dashboard.top_z - cabin.dash_height) < 0.01)
      << "the control: counted as the cells' top, the roof lifts the dashboard";
}

// A lip over a footwell seen from the side: beyond the lip's face its top is seen in two of every
// five 2 cm strips across, the footwell's floor under it in the others, for 10 cm to the wall
// (issue 31: a UTV model's face came out 7 cm deep, at the footwell's wall). The face is the lip's;
// the control, with no share of high cells holding a rise, takes the wall.
TEST(VehiclePartsTest, TheDashboardsFaceIsTheLipsWhereItsTopIsSeenInPart) {
  SyntheticCabin cabin;
  const double face = cabin.floor_x_max, wall = face + 0.1, strip = 0.02;
  const auto under_lip = [&](double x, double y) {
    const int k = static_cast<int>(std::floor((y + cabin.width / 2) / strip));
    return x >= face + strip && x < wall && k % 5 >= 2;
  };
  pcl::PointCloud<pcl::PointXYZ> cloud =
      CabinCloud(cabin, [&](double x, double y) { return !under_lip(x, y); });
  for (double x = face + 0.005; x < wall; x += 0.01) {
    for (double y = -cabin.floor_half_width + 0.005; y < cabin.floor_half_width; y += 0.01) {
      if (under_lip(x, y)) cloud.push_back(testing::Point(x, y, cabin.floor_height));
    }
  }
  const VehicleParts p = Find(cabin, cloud);
  ASSERT_EQ(p.dashboard.status, PartStatus::kFound) << p.dashboard.reason;
  EXPECT_NEAR(p.dashboard.rear_x, face, kCell);
  EXPECT_NEAR(p.dashboard.top_z, cabin.dash_height, 0.005);
  Config medians_only;
  medians_only.parts.rise_hold_share = 1;
  const VehicleParts walled = FindVehicleParts(cloud, {cabin.length, cabin.width}, medians_only);
  ASSERT_EQ(walled.dashboard.status, PartStatus::kFound) << walled.dashboard.reason;
  EXPECT_GT(walled.dashboard.rear_x, face + 0.05) << "the control: the footwell's wall";
}

// Fenders over the front wheels rising from the floor's sides to the dashboard (issue 31: a UTV
// model's face came out 11 cm early, on its arches): 16 cm across on each side, sloping from 8 to
// 25 cm over the floor in the last 20 cm before the face, seen in full, while the floor between
// them there is seen in one cell of three (a fused model's sparse floor near the dashboard). A
// column there holds more arch than floor; the rows say where the face is.
TEST(VehiclePartsTest, TheDashboardsFaceIsNotWhereFendersRiseBesideTheFloor) {
  const SyntheticCabin cabin;
  const double face = cabin.floor_x_max, arch_start = face - 0.2, arch_inner = 0.34;
  const auto in_arch = [&](double x, double y) {
    return x >= arch_start && x < face && std::abs(y) >= arch_inner &&
           std::abs(y) <= cabin.floor_half_width;
  };
  const auto sparse = [&](double x, double y) {
    const auto cell = [](double v) { return static_cast<int>(std::floor(v / kCell)); };
    return x >= arch_start && x < face && std::abs(y) < arch_inner && (cell(x) + cell(y)) % 3 != 0;
  };
  pcl::PointCloud<pcl::PointXYZ> cloud =
      CabinCloud(cabin, [&](double x, double y) { return !in_arch(x, y) && !sparse(x, y); });
  for (double x = arch_start + 0.005; x < face; x += 0.01) {
    for (double y = -cabin.floor_half_width + 0.005; y < cabin.floor_half_width; y += 0.01) {
      if (in_arch(x, y)) {
        const double rise = 0.08 + 0.17 * (x - arch_start) / (face - arch_start);
        cloud.push_back(testing::Point(x, y, cabin.floor_height + rise));
      }
    }
  }
  const VehicleParts p = Find(cabin, cloud);
  ASSERT_EQ(p.dashboard.status, PartStatus::kFound) << p.dashboard.reason;
  EXPECT_NEAR(p.dashboard.rear_x, face, kCell);
  EXPECT_NEAR(p.dashboard.top_z, cabin.dash_height, 0.005);
}

// A grab bar over the dashboard in front of the passenger: a 3 cm rail 12 cm over the top, 0.3 m
// across, on two posts; the top is the dashboard's, not the rail's.
TEST(VehiclePartsTest, TheDashboardsTopIgnoresAGrabBarOverIt) {
  SyntheticCabin cabin;
  const double x0 = cabin.floor_x_max + 0.035, x1 = x0 + 0.03, rail = cabin.dash_height + 0.12;
  cabin.slabs_beneath.push_back({x0, x1, -0.45, -0.15, rail});
  for (const double y : {-0.45, -0.15}) cabin.posts.push_back({x0, x1, y - 0.015, y + 0.015, rail});
  const pcl::PointCloud<pcl::PointXYZ> cloud = CabinCloud(cabin);
  const VehicleParts p = Find(cabin, cloud);
  ASSERT_EQ(p.dashboard.status, PartStatus::kFound) << p.dashboard.reason;
  EXPECT_NEAR(p.dashboard.top_z, cabin.dash_height, 0.005);
  EXPECT_NEAR(p.dashboard.rear_x, cabin.floor_x_max, kCell);
  Config no_rails;  // the control: a rail no deeper than 1 mm is none, and no raised part either
  no_rails.parts.rail_max_depth = 0.001;
  no_rails.parts.hump_max_width = 0;
  const VehicleParts railed = FindVehicleParts(cloud, {cabin.length, cabin.width}, no_rails);
  ASSERT_EQ(railed.dashboard.status, PartStatus::kFound) << railed.dashboard.reason;
  EXPECT_GT(railed.dashboard.top_z, cabin.dash_height + 0.1);
}

// A steering column's shroud where the column leaves the dashboard: 12 cm across, 13 cm over the
// top, from the face 10 cm on, with the dashboard's top on both its sides (issue 31: a golf cart
// model's top came out on it, 89 mm high). The top is the dashboard's; the control, with no raised
// part set aside, takes the shroud.
TEST(VehiclePartsTest, TheDashboardsTopIgnoresTheColumnsShroudOnIt) {
  SyntheticCabin cabin;
  cabin.slabs_beneath.push_back(
      {cabin.floor_x_max, cabin.floor_x_max + 0.1, 0.19, 0.31, cabin.dash_height + 0.13});
  const pcl::PointCloud<pcl::PointXYZ> cloud = CabinCloud(cabin);
  const VehicleParts p = Find(cabin, cloud);
  ASSERT_EQ(p.dashboard.status, PartStatus::kFound) << p.dashboard.reason;
  EXPECT_NEAR(p.dashboard.top_z, cabin.dash_height, 0.005);
  EXPECT_NEAR(p.dashboard.rear_x, cabin.floor_x_max, kCell);
  Config no_humps;
  no_humps.parts.hump_max_width = 0;
  const VehicleParts shrouded = FindVehicleParts(cloud, {cabin.length, cabin.width}, no_humps);
  ASSERT_EQ(shrouded.dashboard.status, PartStatus::kFound) << shrouded.dashboard.reason;
  EXPECT_GT(shrouded.dashboard.top_z, cabin.dash_height + 0.1);
}

// A round instrument hump on the dashboard in front of where a wheel would be (issue 31: one was
// taken for a wheel 0.20 m across, tilted 76 deg): a half-cylinder 0.16 m in radius running along
// the vehicle over the driver's gauges, its curved top and its rear face (a half-disc facing the
// driver, the round shape a wheel's search might take) seen from above and behind. It is no
// wheel; the real wheel in front of it is still found.
TEST(VehiclePartsTest, ARoundHumpOnTheDashboardIsNoWheel) {
  SyntheticCabin cabin;
  cabin.has_wheel = false;
  pcl::PointCloud<pcl::PointXYZ> hump;
  const double radius = 0.16, y_axis = 0.25, z_axis = cabin.dash_height;
  const double x_rear = cabin.floor_x_max + 0.03, x_front = x_rear + 0.2;
  for (double a = 0; a <= std::numbers::pi; a += 0.02) {
    for (double x = x_rear; x <= x_front; x += 0.01) {
      hump.push_back(
          testing::Point(x, y_axis + radius * std::cos(a), z_axis + radius * std::sin(a)));
    }
    for (double r = 0; r < radius; r += 0.01) {
      hump.push_back(testing::Point(x_rear, y_axis + r * std::cos(a), z_axis + r * std::sin(a)));
    }
  }
  pcl::PointCloud<pcl::PointXYZ> cloud = CabinCloud(cabin);
  cloud += hump;
  const VehicleParts p = Find(cabin, cloud);
  EXPECT_NE(p.wheel.status, PartStatus::kFound)
      << "a wheel of radius " << p.wheel.radius << " at " << p.wheel.centre.transpose();
  cabin.has_wheel = true;
  pcl::PointCloud<pcl::PointXYZ> with_wheel = CabinCloud(cabin);
  with_wheel += hump;
  const VehicleParts q = Find(cabin, with_wheel);
  ASSERT_EQ(q.wheel.status, PartStatus::kFound) << q.wheel.reason;
  EXPECT_LT((q.wheel.centre - cabin.wheel_centre).norm(), 0.01);
}

TEST(VehiclePartsTest, TheCushionAndTheDashboardAreMeasuredByTheirPointsNotTheirCellsHighest) {
  // A dense cloud (25 points in each 2 cm cell) with 3 mm of noise in height, as an Xtion's at
  // 1.5 m: each cell's highest point stands about 6 mm above the surface.
  const SyntheticCabin cabin;
  pcl::PointCloud<pcl::PointXYZ> cloud = CabinCloud(cabin, nullptr, 0.004);
  std::mt19937 rng(7);
  std::normal_distribution<float> noise(0.0f, 0.003f);
  for (auto& p : cloud) p.z += noise(rng);
  const VehicleParts p = Find(cabin, cloud);
  ASSERT_EQ(p.seat.status, PartStatus::kFound) << p.seat.reason;
  EXPECT_NEAR(p.seat.height, cabin.seat_height, 0.001);
  ASSERT_EQ(p.dashboard.status, PartStatus::kFound) << p.dashboard.reason;
  EXPECT_NEAR(p.dashboard.top_z, cabin.dash_height, 0.001);
  ASSERT_EQ(p.floor.status, PartStatus::kFound) << p.floor.reason;
  EXPECT_NEAR(p.floor.height, cabin.floor_height, 0.001);
}

TEST(VehiclePartsTest, NothingFoundLeavesFrontUnresolvedAndSaysWhy) {
  const SyntheticCabin cabin;
  const VehicleParts p = Find(cabin, pcl::PointCloud<pcl::PointXYZ>{});
  EXPECT_FALSE(p.front_resolved());
  EXPECT_EQ(p.front_status, FrontStatus::kNoCues);
  EXPECT_EQ(p.front_votes_cast, 0);
  EXPECT_EQ(p.floor.status, PartStatus::kNoData);
  EXPECT_EQ(p.wheel.status, PartStatus::kNoData);
  EXPECT_EQ(p.seat.status, PartStatus::kNotSearched);
  EXPECT_FALSE(p.seat.reason.empty());
  EXPECT_EQ(p.floor.confidence, 0);
  EXPECT_EQ(p.wheel.confidence, 0);
}

// Floor and wheel behind the vehicle's middle (2 + 2 votes for -x), the wheel leaning toward -x
// as a driver's does (3 votes for +x): contradicting cues.
SyntheticCabin ContradictingCabin() {
  SyntheticCabin cabin;
  cabin.floor_x_min = -0.6, cabin.floor_x_max = -0.15;
  cabin.seat_x_min = -0.95, cabin.back_x = -0.95;
  cabin.dash_x_max = 0.1;
  cabin.pedals.clear();
  cabin.wheel_centre = {-0.35, 0.25, 1.1};
  return cabin;
}

TEST(VehiclePartsTest, TwoCuesThatAgreeOutvoteAThirdThatDoesNot) {
  const SyntheticCabin cabin = ContradictingCabin();
  const VehicleParts p = Find(cabin, CabinCloud(cabin));
  ASSERT_EQ(p.floor.status, PartStatus::kFound) << p.floor.reason;
  ASSERT_EQ(p.wheel.status, PartStatus::kFound) << p.wheel.reason;
  ASSERT_TRUE(p.front_resolved()) << p.front_evidence;
  EXPECT_TRUE(p.flipped);  // the floor's and the wheel's place: the front is at -x
  EXPECT_EQ(p.front_votes, -1);
  EXPECT_EQ(p.front_votes_cast, 7);
  EXPECT_NE(p.front_evidence.find("the wheel faces -x (toward the driver) (+3)"), std::string::npos)
      << p.front_evidence;
}

TEST(VehiclePartsTest, CuesThatCancelLeaveFrontUnresolvedAndSayWhichWay) {
  // The same cabin with the lean weighing as much as the other two together.
  const SyntheticCabin cabin = ContradictingCabin();
  Config config;
  config.parts.front_votes_wheel_lean = 2;
  config.parts.front_votes_floor = 1, config.parts.front_votes_wheel_position = 1;
  const VehicleParts p =
      FindVehicleParts(CabinCloud(cabin), {cabin.length, cabin.width}, config, nullptr);
  ASSERT_EQ(p.floor.status, PartStatus::kFound) << p.floor.reason;
  ASSERT_EQ(p.wheel.status, PartStatus::kFound) << p.wheel.reason;
  EXPECT_FALSE(p.front_resolved());
  EXPECT_EQ(p.front_status, FrontStatus::kTied);
  EXPECT_EQ(p.front_votes, 0);
  EXPECT_EQ(p.front_votes_cast, 4);
  EXPECT_NE(p.front_evidence.find("the votes cancelled (2 for +x, 2 for -x)"), std::string::npos)
      << p.front_evidence;
  EXPECT_NE(p.front_evidence.find("the wheel faces -x (toward the driver) (+2)"), std::string::npos)
      << p.front_evidence;
  for (const std::string* reason : {&p.seat.reason, &p.dashboard.reason, &p.pedals.reason}) {
    EXPECT_NE(reason->find("front and back are not resolved (the votes cancelled"),
              std::string::npos)
        << *reason;
  }
  EXPECT_EQ(p.seat.status, PartStatus::kNotSearched);
  EXPECT_EQ(p.driver_side, DriverSide::kUnknown);
}

TEST(VehiclePartsTest, AViewTakesFrontAndBackFromTheModel) {
  const SyntheticCabin cabin;
  const auto turned = TurnedAround(CabinCloud(cabin));
  const VehicleParts model = Find(cabin, turned);
  ASSERT_TRUE(model.flipped);
  // A view of the rear only: nothing in it tells the front, the model does.
  const VehicleParts view = Find(
      cabin, TurnedAround(CabinCloud(cabin, [](double x, double) { return x < 0.07; })), &model);
  EXPECT_TRUE(view.flipped);
  EXPECT_EQ(view.front_evidence, "from the vehicle model");
  EXPECT_EQ(view.front_status, FrontStatus::kFromModel);
  EXPECT_EQ(view.front_votes, model.front_votes);
  ASSERT_EQ(view.floor.status, PartStatus::kFound);
  EXPECT_NEAR(view.floor.height, cabin.floor_height, 1e-6);
}

// A view registered to the model whose dashboard rise is another surface, here a dashboard 0.2 m
// lower than the model's (as a view that sees a lip edge-on measures the lip's underside), keeps
// no dashboard and says where each was; its seat, where the model's is, stands.
TEST(VehiclePartsTest, AViewKeepsNoDashboardWhereTheModelsIsNot) {
  const SyntheticCabin cabin;
  const VehicleParts model = Find(cabin, TurnedAround(CabinCloud(cabin)));
  ASSERT_EQ(model.dashboard.status, PartStatus::kFound) << model.dashboard.reason;
  SyntheticCabin lower = cabin;
  lower.dash_height -= 0.2;
  const VehicleParts alone = Find(lower, TurnedAround(CabinCloud(lower)));
  ASSERT_EQ(alone.dashboard.status, PartStatus::kFound) << "the control: alone, it is found";
  const VehicleParts view = Find(lower, TurnedAround(CabinCloud(lower)), &model);
  EXPECT_EQ(view.dashboard.status, PartStatus::kNoEvidence);
  EXPECT_NE(view.dashboard.reason.find("is not where the model's is"), std::string::npos)
      << view.dashboard.reason;
  ASSERT_EQ(view.seat.status, PartStatus::kFound) << view.seat.reason;
  EXPECT_NEAR(view.seat.height, cabin.seat_height, 0.005);
}

// A wheel leaning over the dashboard's band, its rim 2-28 cm over the top: the top is the
// dashboard's with raised parts not set aside (parts.hump_max_width 0), as the wheel's disc is
// out of the top view.
TEST(VehiclePartsTest, TheDashboardsTopIgnoresAWheelLeaningOverIt) {
  SyntheticCabin cabin;
  cabin.wheel_centre = {cabin.floor_x_max - 0.02, 0.25, cabin.dash_height + 0.15};
  Config config;
  config.parts.hump_max_width = 0;
  const VehicleParts p =
      FindVehicleParts(CabinCloud(cabin), {cabin.length, cabin.width}, config, nullptr);
  ASSERT_EQ(p.wheel.status, PartStatus::kFound) << p.wheel.reason;
  ASSERT_EQ(p.dashboard.status, PartStatus::kFound) << p.dashboard.reason;
  EXPECT_NEAR(p.dashboard.top_z, cabin.dash_height, 0.005);
}

// Doors hide the floor from a standing head: the view finds none of its own, and the seat and the
// dashboard are sought behind and before the model's floor.
TEST(VehiclePartsTest, AViewThatCannotSeeTheFloorSeeksTheSeatAndTheDashboardFromTheModels) {
  const SyntheticCabin cabin;
  const VehicleParts model = Find(cabin, TurnedAround(CabinCloud(cabin)));
  ASSERT_TRUE(model.flipped);
  ASSERT_EQ(model.floor.status, PartStatus::kFound);
  const auto outside_floor = [&](double x, double) {
    return x < cabin.floor_x_min || x > cabin.floor_x_max;
  };
  const VehicleParts alone = Find(cabin, TurnedAround(CabinCloud(cabin, outside_floor)));
  EXPECT_NE(alone.seat.status, PartStatus::kFound);
  const VehicleParts view = Find(cabin, TurnedAround(CabinCloud(cabin, outside_floor)), &model);
  EXPECT_NE(view.floor.status, PartStatus::kFound);
  EXPECT_TRUE(view.cabin_from_model_floor);
  ASSERT_EQ(view.seat.status, PartStatus::kFound) << view.seat.reason;
  EXPECT_NEAR(view.seat.front_x, cabin.floor_x_min, kCell);
  EXPECT_NEAR(view.seat.height, cabin.seat_height, 1e-6);
  ASSERT_EQ(view.dashboard.status, PartStatus::kFound) << view.dashboard.reason;
  EXPECT_NEAR(view.dashboard.rear_x, cabin.floor_x_max, kCell);
  EXPECT_NEAR(view.dashboard.top_z, cabin.dash_height, 1e-6);
  EXPECT_FALSE(Find(cabin, TurnedAround(CabinCloud(cabin)), &model).cabin_from_model_floor);
}

TEST(VehiclePartsTest, AViewWithoutItsWheelSeeksThePedalsUnderTheModels) {
  // The cup holder of PedalsAreTheImpingementsUnderTheWheel, in a view that does not see the
  // wheel, with front and back given by a model seen the other way round.
  SyntheticCabin cabin;
  cabin.pedals.push_back({0.36, 0.39, -0.35, -0.27, 0.12});
  const VehicleParts model = Find(cabin, TurnedAround(CabinCloud(cabin)));
  ASSERT_TRUE(model.flipped);
  ASSERT_EQ(model.wheel.status, PartStatus::kFound) << model.wheel.reason;
  cabin.has_wheel = false;
  const VehicleParts view = Find(cabin, TurnedAround(CabinCloud(cabin)), &model);
  ASSERT_TRUE(view.flipped);
  ASSERT_NE(view.wheel.status, PartStatus::kFound);
  ASSERT_EQ(view.pedals.status, PartStatus::kFound) << view.pedals.reason;
  ASSERT_EQ(view.pedals.pedals.size(), 2u);
  EXPECT_NEAR(view.pedals.pedals[0].min.y(), cabin.pedals[0].y_min, 0.011);
  EXPECT_NEAR(view.pedals.pedals[1].max.y(), cabin.pedals[1].y_max, 0.011);
}

// A view of the driver's side that sees only the rear of a wheel leaning over the seat's front,
// and not the floor under it: too little rim to find the wheel, enough to stand over most of the
// view's rows where the seat's front is sought (a Hokuyo view of a golf cart put the front 8 cm
// forward, on the rim). The model's wheel is left out of the view's top view; the control, a model
// whose wheel is elsewhere, takes the rim for the front.
TEST(VehiclePartsTest, AViewThatMissesItsWheelLeavesTheModelsOutOfItsTopView) {
  SyntheticCabin cabin;
  cabin.wheel_centre = {cabin.floor_x_min + 0.15, 0.25, 1.0};
  const VehicleParts model = Find(cabin, CabinCloud(cabin));
  ASSERT_EQ(model.wheel.status, PartStatus::kFound) << model.wheel.reason;
  const double rim_rear = 0.1, under_rim = 0.15;
  SyntheticCabin no_wheel = cabin;
  no_wheel.has_wheel = false;
  pcl::PointCloud<pcl::PointXYZ> view_cloud = CabinCloud(no_wheel, [&](double x, double y) {
    const bool hidden = x >= cabin.floor_x_min && x < under_rim && y >= 0.07 && y <= 0.43;
    return y >= 0.1 && !hidden;
  });
  for (const auto& p :
       CabinCloud(cabin, [&](double x, double y) { return y >= 0.1 && x < rim_rear; })) {
    if (p.z > cabin.seat_height + 0.2) view_cloud.push_back(p);  // the rim, not the cushion
  }
  const VehicleParts view = Find(cabin, view_cloud, &model);
  ASSERT_NE(view.wheel.status, PartStatus::kFound) << "the view must miss its wheel";
  ASSERT_EQ(view.seat.status, PartStatus::kFound) << view.seat.reason;
  EXPECT_NEAR(view.seat.front_x, cabin.floor_x_min, kCell);
  VehicleParts elsewhere = model;
  elsewhere.wheel.centre.y() = -0.3;
  const VehicleParts control = Find(cabin, view_cloud, &elsewhere);
  ASSERT_NE(control.wheel.status, PartStatus::kFound);
  ASSERT_EQ(control.seat.status, PartStatus::kFound) << control.seat.reason;
  EXPECT_GT(control.seat.front_x, cabin.floor_x_min + 1.5 * kCell) << "the control: on the rim";
}

TEST(VehiclePartsTest, AViewSeeksItsWheelWhereTheModelHasIt) {
  const SyntheticCabin cabin;
  const VehicleParts model = Find(cabin, CabinCloud(cabin));
  ASSERT_EQ(model.wheel.status, PartStatus::kFound);
  const VehicleParts view = Find(cabin, CabinCloud(cabin), &model);
  ASSERT_EQ(view.wheel.status, PartStatus::kFound) << view.wheel.reason;
  EXPECT_LT((view.wheel.centre - cabin.wheel_centre).norm(), 0.005);
  // A model whose wheel is elsewhere keeps the view from finding this one.
  VehicleParts elsewhere = model;
  elsewhere.wheel.centre.y() = -0.3;
  EXPECT_NE(Find(cabin, CabinCloud(cabin), &elsewhere).wheel.status, PartStatus::kFound);
  // One that leans 25 deg more keeps the view's wheel within its reach of that tilt (and the fit
  // within its slack past it), or finds none.
  VehicleParts leaning = model;
  leaning.wheel.tilt += 25 * std::numbers::pi / 180;
  const Config config;
  const SteeringWheelEstimate w = Find(cabin, CabinCloud(cabin), &leaning).wheel;
  if (w.status == PartStatus::kFound) {
    EXPECT_LE(std::abs(w.tilt - leaning.wheel.tilt),
              config.parts.model_tilt_reach + config.wheel.fit_tilt_slack + 1e-9);
    // Drawn toward the model's lean, not left at the view's own tilt.
    EXPECT_GT(std::abs(w.tilt - model.wheel.tilt), 5 * std::numbers::pi / 180);
  } else {
    EXPECT_FALSE(w.reason.empty());  // a wheel not found says why
  }
  std::cout << "a model leaning 25 deg more: the view's wheel "
            << (w.status == PartStatus::kFound ? "found" : "not found: " + w.reason) << "\n";
}

}  // namespace
}  // namespace ingress::perception
