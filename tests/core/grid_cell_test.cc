#include "core/grid_cell.h"

#include <gtest/gtest.h>

#include <cfloat>
#include <cmath>
#include <limits>

namespace ingress {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

TEST(GridCell, InRangeValuesAreFloorAndRound) {
  for (const double v : {-3.5, -2.0, -0.5, -1e-300, 0.0, 1e-300, 0.49, 0.5, 2.5, 1e6 + 0.7}) {
    EXPECT_EQ(FloorToCell(v), static_cast<int>(std::floor(v))) << v;
    EXPECT_EQ(RoundToCell(v), static_cast<int>(std::lround(v))) << v;
  }
}

TEST(GridCell, TheLargestCellsBelowTheLimitAreExact) {
  const double below = kGridCellLimit - 0.5;
  EXPECT_EQ(FloorToCell(below), kGridCellLimit - 1);
  EXPECT_EQ(FloorToCell(-below), -kGridCellLimit);
  EXPECT_EQ(RoundToCell(kGridCellLimit - 0.75), kGridCellLimit - 1);
}

TEST(GridCell, FarInfiniteAndNaNValuesSaturateOutsideEveryGrid) {
  for (const double far : {static_cast<double>(kGridCellLimit), 2.74878e12, 1e30,
                           static_cast<double>(FLT_MAX), DBL_MAX, kInf}) {
    EXPECT_EQ(FloorToCell(far), kGridCellLimit) << far;
    EXPECT_EQ(RoundToCell(far), kGridCellLimit) << far;
    EXPECT_EQ(FloorToCell(-far), -kGridCellLimit) << -far;
    EXPECT_EQ(RoundToCell(-far), -kGridCellLimit) << -far;
  }
  EXPECT_EQ(FloorToCell(kNaN), -kGridCellLimit);
  EXPECT_EQ(RoundToCell(kNaN), -kGridCellLimit);
}

TEST(GridCell, ASaturatedCellPlusAnyInGridOffsetStillFitsInAnInt) {
  // A search adds a window offset (at most a grid's side, < kGridCellLimit) to a cell.
  const long long sum = static_cast<long long>(FloorToCell(kInf)) + (kGridCellLimit - 1);
  EXPECT_LE(sum, std::numeric_limits<int>::max());
  const long long difference = static_cast<long long>(FloorToCell(-kInf)) - (kGridCellLimit - 1);
  EXPECT_GE(difference, std::numeric_limits<int>::min());
}

}  // namespace
}  // namespace ingress
