#include "perception/internal/summed_area_table.h"

#include <gtest/gtest.h>

#include <random>

namespace ingress::perception {
namespace {

Heightmap RandomHeightmap(int cols, int rows, double fill, std::uint32_t seed) {
  Heightmap map(Eigen::Vector2d::Zero(), 0.01, cols, rows);
  std::mt19937 rng(seed);
  std::bernoulli_distribution occupied(fill);
  std::uniform_real_distribution<float> height(0.0f, 2.0f);
  for (int r = 0; r < rows; ++r) {
    for (int c = 0; c < cols; ++c) {
      if (occupied(rng)) map.at(c, r) = height(rng);
    }
  }
  return map;
}

// The oracle: visit every cell of the window that is inside the grid.
template <typename Predicate>
std::int64_t BruteForceCount(const Heightmap& map, CellWindow w, Predicate predicate) {
  std::int64_t count = 0;
  for (int r = w.row_begin; r < w.row_end; ++r) {
    for (int c = w.col_begin; c < w.col_end; ++c) {
      if (map.Contains(c, r) && predicate(map.at(c, r))) ++count;
    }
  }
  return count;
}

TEST(SummedAreaTableTest, CountsMatchBruteForceInRandomWindows) {
  const Heightmap map = RandomHeightmap(173, 91, 0.4, 3);
  const auto occupied = SummedAreaTable::OccupiedCells(map);
  const auto tall = SummedAreaTable::Build(map, [](float z) { return z > 1.2f; });
  std::mt19937 rng(5);
  // Windows reach past every edge of the grid, and some are empty or inverted.
  std::uniform_int_distribution<int> col(-20, 190), row(-20, 110);
  for (int trial = 0; trial < 2000; ++trial) {
    const CellWindow w{col(rng), row(rng), col(rng), row(rng)};
    const auto has_data = [](float z) { return Heightmap::HasData(z); };
    ASSERT_EQ(occupied.Count(w), BruteForceCount(map, w, has_data)) << "trial " << trial;
    ASSERT_EQ(tall.Count(w), BruteForceCount(map, w, [](float z) { return z > 1.2f; }));
    const auto all = [](float) { return true; };
    const OccupancyCounts counts = CountOccupancy(occupied, w);
    ASSERT_EQ(counts.occupied + counts.free, BruteForceCount(map, w, all));
    ASSERT_EQ(counts.free, BruteForceCount(map, w, [](float z) { return !Heightmap::HasData(z); }));
  }
}

TEST(SummedAreaTableTest, WholeGridAndSingleCells) {
  const Heightmap map = RandomHeightmap(50, 40, 0.3, 8);
  const auto occupied = SummedAreaTable::OccupiedCells(map);
  std::int64_t total = 0;
  for (int r = 0; r < map.rows(); ++r) {
    for (int c = 0; c < map.cols(); ++c) {
      const bool has = map.has_data(c, r);
      total += has;
      ASSERT_EQ(occupied.Count({c, r, c + 1, r + 1}), has ? 1 : 0);
    }
  }
  EXPECT_EQ(occupied.Count({0, 0, map.cols(), map.rows()}), total);
  EXPECT_EQ(occupied.Area({-5, -5, 1000, 1000}), 50 * 40);
}

TEST(SummedAreaTableTest, EmptyGrid) {
  const Heightmap map(Eigen::Vector2d::Zero(), 0.01, 0, 0);
  const auto occupied = SummedAreaTable::OccupiedCells(map);
  EXPECT_EQ(occupied.Count({-3, -3, 3, 3}), 0);
  EXPECT_EQ(occupied.Area({-3, -3, 3, 3}), 0);
}

}  // namespace
}  // namespace ingress::perception
