// BestWindow against an exhaustive search of every window on random score grids, with the column
// bounds and lengths the floor's rectangle search gives it, and the cases with no positive window.
#include "perception/internal/best_window.h"

#include <gtest/gtest.h>

#include <random>
#include <vector>

namespace ingress::perception {
namespace {

double Sum(const std::vector<double>& scores, int cols, const CellWindow& w) {
  double sum = 0;
  for (int row = w.row_begin; row < w.row_end; ++row) {
    for (int col = w.col_begin; col < w.col_end; ++col) sum += scores[row * cols + col];
  }
  return sum;
}

// Every window, the oracle: the highest sum above zero, if any.
double BruteForceBest(const std::vector<double>& scores, int cols, int rows,
                      const WindowColumns& c) {
  double best = 0;
  for (int r0 = 0; r0 < rows; ++r0) {
    for (int r1 = r0 + 1; r1 <= rows; ++r1) {
      for (int c0 = c.col_lo; c0 < c.col_hi; ++c0) {
        for (int c1 = c0 + c.min_length; c1 <= std::min(c.col_hi, c0 + c.max_length); ++c1) {
          best = std::max(best, Sum(scores, cols, {c0, r0, c1, r1}));
        }
      }
    }
  }
  return best;
}

TEST(BestWindowTest, FindsTheSameOptimumAsEveryWindowOnRandomFloorCells) {
  std::mt19937 rng(7);
  // A floor cell, an obstacle or other cell, an empty cell (floor.free_weight 0.1), and a score of
  // zero (rows that add nothing).
  const std::vector<double> values = {1.0, -1.0, -0.1, 0.0};
  for (int trial = 0; trial < 200; ++trial) {
    const int cols = 4 + static_cast<int>(rng() % 10), rows = 1 + static_cast<int>(rng() % 8);
    std::discrete_distribution<int> kind({4, 3, 3, 1});
    std::vector<double> scores(static_cast<std::size_t>(cols) * rows);
    for (double& s : scores) s = values[kind(rng)];
    WindowColumns c;
    c.col_lo = static_cast<int>(rng() % 3);
    c.col_hi = cols - static_cast<int>(rng() % 3);
    c.min_length = 1 + static_cast<int>(rng() % 3);
    c.max_length = c.min_length + static_cast<int>(rng() % 6);
    const double oracle = BruteForceBest(scores, cols, rows, c);
    const auto found = BestWindow(scores, cols, rows, c);
    if (oracle <= 0) {
      EXPECT_FALSE(found) << "trial " << trial;
      continue;
    }
    ASSERT_TRUE(found) << "trial " << trial;
    EXPECT_NEAR(Sum(scores, cols, *found), oracle, 1e-9) << "trial " << trial;
    const int length = found->col_end - found->col_begin;
    EXPECT_GE(found->col_begin, c.col_lo);
    EXPECT_LE(found->col_end, c.col_hi);
    EXPECT_GE(length, c.min_length);
    EXPECT_LE(length, c.max_length);
  }
}

TEST(BestWindowTest, AFloorSplitByAConsoleIsTheWiderSideNotAStripBesideIt) {
  // 20 columns x 12 rows: a strip of floor along row 11 (a side step), obstacles on row 10, a
  // floor of 6 x 8 cells with every other cell empty (a fused model's sparse floor) on rows 0-7 at
  // columns 4-9, a console of obstacles at columns 10-11.
  const int cols = 20, rows = 12;
  std::vector<double> scores(cols * rows, -1.0);
  for (int col = 0; col < cols; ++col) scores[11 * cols + col] = 1.0;
  for (int row = 0; row < 8; ++row) {
    for (int col = 4; col < 10; ++col) scores[row * cols + col] = (row + col) % 2 ? 1.0 : -0.1;
  }
  const auto found = BestWindow(scores, cols, rows, {0, cols, 2, 12});
  ASSERT_TRUE(found);
  EXPECT_EQ(found->col_begin, 4);
  EXPECT_EQ(found->col_end, 10);
  EXPECT_EQ(found->row_begin, 0);
  EXPECT_EQ(found->row_end, 8);
}

TEST(BestWindowTest, NothingWithoutAPositiveWindowOrRoomForTheShortest) {
  const std::vector<double> obstacles(6 * 3, -1.0);
  EXPECT_FALSE(BestWindow(obstacles, 6, 3, {0, 6, 1, 6}));
  const std::vector<double> floor(6 * 3, 1.0);
  EXPECT_FALSE(BestWindow(floor, 6, 3, {2, 4, 3, 6})) << "two columns allowed, three needed";
}

}  // namespace
}  // namespace ingress::perception
