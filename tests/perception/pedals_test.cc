// The pedal search on a hand-built footwell seen from behind and above, every surface sampled on
// a 1 cm grid: a floor whose rectangle stops at the dashboard lip's face, the floor going on
// under the lip to the footwell's wall, and what stands on it. The oracle is the pads as built.
#include "perception/pedals.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <optional>
#include <vector>

#include "perception/internal/cabin_profile.h"

namespace ingress::perception {
namespace {

constexpr double kFloor = 0.3;      // m, the floor's height
constexpr double kLipFace = 0.45;   // the floor rectangle's front edge (the lip's face)
constexpr double kWall = 0.6;       // the footwell's wall under the lip
constexpr double kLipBottom = 0.8;  // where the wall meets the lip
constexpr double kStep = 0.01;

struct Box {
  double x_min, x_max, y_min, y_max, z_max;
};

class Footwell {
 public:
  Footwell() {
    for (double x = 0.005; x < kWall; x += kStep) {
      for (double y = -0.495; y < 0.5; y += kStep) Add(x, y, kFloor);
    }
    for (double y = -0.495; y < 0.5; y += kStep) {
      for (double z = kFloor + kStep; z < kLipBottom; z += kStep) Add(kWall, y, z);
    }
  }
  // A box standing on the floor: its top and its rear face (what a view from behind sees).
  void Stand(const Box& b) {
    for (double x = b.x_min; x <= b.x_max + 1e-9; x += kStep) {
      for (double y = b.y_min; y <= b.y_max + 1e-9; y += kStep) Add(x, y, b.z_max);
    }
    for (double y = b.y_min; y <= b.y_max + 1e-9; y += kStep) {
      for (double z = kFloor + kStep; z < b.z_max; z += kStep) Add(b.x_min, y, z);
    }
  }
  // A toe board rising at 45 deg from the floor at x = toe to the wall (a kick panel).
  void Board(double toe) {
    for (double x = toe; x < kWall; x += kStep) {
      for (double y = -0.495; y < 0.5; y += kStep) Add(x, y, kFloor + (x - toe));
    }
  }
  // A rod from `z0` up to `z1` at (x, y): an arm, a pillar.
  void Rod(double x, double y, double z0, double z1) {
    const int steps = static_cast<int>(std::lround((z1 - z0) / kStep));
    for (int k = 0; k <= steps; ++k) Add(x, y, z0 + (z1 - z0) * k / std::max(1, steps));
  }
  const pcl::PointCloud<pcl::PointXYZ>& cloud() const { return cloud_; }

 private:
  void Add(double x, double y, double z) {
    cloud_.push_back(
        pcl::PointXYZ(static_cast<float>(x), static_cast<float>(y), static_cast<float>(z)));
  }
  pcl::PointCloud<pcl::PointXYZ> cloud_;
};

FloorEstimate FloorTo(double x_max) {
  FloorEstimate f;
  f.status = PartStatus::kFound;
  f.plane.offset = -kFloor;
  f.height = kFloor;
  f.band = 0.01;
  f.rectangle = {0.0, x_max, -0.5, 0.5};
  return f;
}

PedalsEstimate Find(const Footwell& well, double floor_front,
                    std::optional<double> wheel_y = std::nullopt) {
  const PartsConfig config;
  const Heightmap top = TopView(well.cloud(), {2.4, 1.2}, FloorConfig{}.cell_size, config);
  return FindPedals(well.cloud(), top, FloorTo(floor_front), {std::nullopt, wheel_y}, config);
}

// `across` is how far a box's sides may lie from the pad's: the points of its cells, 2 cm across.
void ExpectPads(const PedalsEstimate& found, const std::vector<Box>& pads, double across = 0.011) {
  ASSERT_EQ(found.status, PartStatus::kFound) << found.reason;
  ASSERT_EQ(found.pedals.size(), pads.size());
  for (std::size_t i = 0; i < pads.size(); ++i) {
    EXPECT_NEAR(found.pedals[i].min.y(), pads[i].y_min, across);
    EXPECT_NEAR(found.pedals[i].max.y(), pads[i].y_max, across);
    EXPECT_NEAR(found.pedals[i].max.z(), pads[i].z_max, 1e-6);
  }
}

TEST(PedalsTest, PadsUnderTheLipAheadOfTheFloorsFrontEdgeAreFound) {
  Footwell well;
  const std::vector<Box> pads = {{0.52, 0.55, 0.10, 0.18, 0.42}, {0.52, 0.55, 0.26, 0.34, 0.42}};
  for (const Box& p : pads) well.Stand(p);
  ExpectPads(Find(well, kLipFace, 0.22), pads);
}

TEST(PedalsTest, TheFootwellsWallIsNoPedalNorIsAStripOfItsFoot) {
  Footwell well;
  // Only the wall's foot seen over part of the width (its upper part hidden under the lip).
  for (double y = -0.2; y < 0.0; y += kStep) well.Rod(kWall - 0.003, y, kFloor + kStep, 0.45);
  const PedalsEstimate found = Find(well, kLipFace);
  EXPECT_EQ(found.status, PartStatus::kNoEvidence);
  EXPECT_TRUE(found.pedals.empty());
}

// The board is a surface across the whole footwell, rising to the wall: no pad. Pads 3 cm behind
// its foot (the generator keeps them 2 cm clear) stand apart from it; pads standing on it stand
// out of it.
TEST(PedalsTest, AKickPanelIsNoPedalAndPadsBehindItsFootAreFound) {
  constexpr double kToe = kWall - 0.1;
  Footwell well;
  well.Board(kToe);
  EXPECT_TRUE(Find(well, kToe, 0.22).pedals.empty());
  const std::vector<Box> pads = {{0.44, 0.47, 0.10, 0.18, 0.42}, {0.44, 0.47, 0.26, 0.34, 0.42}};
  for (const Box& p : pads) well.Stand(p);
  ExpectPads(Find(well, kToe, 0.22), pads);
}

TEST(PedalsTest, PadsStandingOnAKickPanelStandOutOfIt) {
  constexpr double kToe = kWall - 0.1;
  Footwell well;
  well.Board(kToe);
  // Standing 2 cm up the board, their tops 12 cm over the floor. The cells at a pad's sides hold
  // the board's points beside it too, and its box takes them: up to a cell's width more.
  const std::vector<Box> pads = {{0.47, 0.52, 0.10, 0.18, 0.42}, {0.47, 0.52, 0.26, 0.34, 0.42}};
  for (const Box& p : pads) well.Stand(p);
  ExpectPads(Find(well, kToe, 0.22), pads, 0.021);
}

// A lip's face hangs over the footwell from 27 cm over the floor: the cells under it hold points
// only above a pad's height, and the pads stand under it, 7-10 cm ahead of the floor's front edge.
// Taking the face for the wall cleared them.
TEST(PedalsTest, ALipsHangingFaceIsNoWallThePadsUnderItAreFound) {
  Footwell well;
  for (double y = -0.495; y < 0.5; y += kStep) {
    well.Rod(kLipFace + 0.005, y, kFloor + 0.27, kFloor + 0.5);
  }
  const std::vector<Box> pads = {{0.52, 0.55, 0.10, 0.18, 0.42}, {0.52, 0.55, 0.26, 0.34, 0.42}};
  for (const Box& p : pads) well.Stand(p);
  ExpectPads(Find(well, kLipFace, 0.22), pads);
}

// Between two pads 6 cm apart, a point every centimetre at a pad's height (a laser's mixed
// pixels at their edges, an arm's shadow) joins them into one cluster too wide for a pad; it is
// split where it thins out.
TEST(PedalsTest, TwoPadsJoinedByStrayPointsBetweenThemAreTwoPads) {
  Footwell well;
  const std::vector<Box> pads = {{0.40, 0.43, 0.06, 0.16, 0.42}, {0.40, 0.43, 0.22, 0.32, 0.42}};
  for (const Box& p : pads) well.Stand(p);
  for (double y = 0.165; y < 0.22; y += kStep) well.Rod(0.415, y, kFloor + 0.06, kFloor + 0.06);
  // A pad's edge cell holds the stray points beside it too: its box may reach a cell further.
  ExpectPads(Find(well, kLipFace, 0.19), pads, 0.021);
}

// A fender's arch in the cab's front corner rises from the floor toward the floor's side edge
// over 10 cm, 10 cm deep and as high as a pad: it runs on past the zone's side, and a pad is seen
// whole.
TEST(PedalsTest, AFendersArchAtTheFloorsSideIsNoPedal) {
  Footwell well;
  for (double x = 0.34; x < 0.44; x += kStep) {
    for (double y = 0.405; y < 0.5; y += kStep)
      well.Rod(x, y, kFloor + 2 * (y - 0.40), kFloor + 2 * (y - 0.40));
  }
  const Box pad{0.40, 0.43, 0.10, 0.18, 0.42};
  well.Stand(pad);
  ExpectPads(Find(well, kLipFace), {pad});
}

// A strand of points in one 2 cm cell, 5 to 20 cm over the floor (a laser's mixed pixels down a
// rim's or a column's edge onto the floor behind it): no pad.
TEST(PedalsTest, AStrandOfPointsInOneCellIsNoPedal) {
  Footwell well;
  well.Rod(0.405, 0.105, kFloor + 0.05, kFloor + 0.2);
  EXPECT_TRUE(Find(well, kLipFace).pedals.empty());
}

TEST(PedalsTest, AConsoleAPillarAndABottleAreNoPedalsAHangingPadIs) {
  Footwell well;
  well.Stand({0.05, 0.44, -0.11, 0.11, kFloor + 0.18});  // a console along the floor
  for (double y = -0.47; y <= -0.43; y += kStep) well.Rod(0.44, y, kFloor + kStep, 1.4);
  // A bottle hanging under the dashboard (its bottom 17 cm over the floor, 22 cm tall).
  for (double x = 0.40; x <= 0.44; x += kStep) {
    for (double y = -0.33; y <= -0.27; y += kStep) well.Rod(x, y, kFloor + 0.17, kFloor + 0.39);
  }
  // A pad on an arm from the dashboard above: the pad 4-12 cm over the floor, the arm a rod.
  const Box hanging{0.40, 0.42, 0.22, 0.30, kFloor + 0.12};
  for (double x = hanging.x_min; x <= hanging.x_max + 1e-9; x += kStep) {
    for (double y = hanging.y_min; y <= hanging.y_max + 1e-9; y += kStep) {
      well.Rod(x, y, kFloor + 0.04, hanging.z_max);
    }
  }
  well.Rod(0.42, 0.26, hanging.z_max + kStep, kLipBottom);
  ExpectPads(Find(well, kLipFace), {hanging});
}

// A pad whose centre lies 0.45 m across from the wheel's (issue 31's farthest) reaches past the
// 0.5 m reach by 2 cm: it is measured whole, not cut at the reach and taken for something that
// runs on past the zone's side.
TEST(PedalsTest, APadAtTheLateralReachIsMeasuredWhole) {
  Footwell well;
  const Box gas{0.40, 0.43, -0.27, -0.19, 0.42};  // its centre 0.45 m from a wheel at y = 0.22
  well.Stand(gas);
  ExpectPads(Find(well, kLipFace, 0.22), {gas});
}

TEST(PedalsTest, APadOffTheWheelsLineIsSoughtWithinTheLateralReach) {
  Footwell well;
  const Box gas{0.40, 0.43, -0.20, -0.12, 0.42};  // 0.41 m across from a wheel at y = 0.25
  well.Stand(gas);
  ExpectPads(Find(well, kLipFace, 0.25), {gas});
  const PartsConfig config;
  const Heightmap top = TopView(well.cloud(), {2.4, 1.2}, FloorConfig{}.cell_size, config);
  PartsConfig narrow = config;
  narrow.pedal_lateral_reach = 0.3;  // the catalog's old reach misses it
  EXPECT_TRUE(FindPedals(well.cloud(), top, FloorTo(kLipFace), {std::nullopt, 0.25}, narrow)
                  .pedals.empty());
}

}  // namespace
}  // namespace ingress::perception
