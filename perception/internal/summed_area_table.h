// Summed-area tables (integral images) over heightmap cells, so that counting the cells with some
// property in any axis-aligned window costs four lookups instead of one per cell. The vehicle
// rectangle score (paper III-A: occupied and free cells inside a rectangle and in its frame) is
// evaluated thousands of times per particle-filter run, which is what this is for.
#ifndef INGRESS_PERCEPTION_INTERNAL_SUMMED_AREA_TABLE_H_
#define INGRESS_PERCEPTION_INTERNAL_SUMMED_AREA_TABLE_H_

#include <cassert>
#include <cstdint>
#include <vector>

#include "perception/heightmap.h"

namespace ingress::perception {

// A window of cells: columns [col_begin, col_end) and rows [row_begin, row_end). It may reach
// outside the grid; only the cells inside count.
struct CellWindow {
  int col_begin = 0, row_begin = 0, col_end = 0, row_end = 0;
};

class SummedAreaTable {
 public:
  // Counts the cells for which `predicate(height)` is true. Grids are limited to fewer than 2^31
  // cells (HeightmapConfig::max_cells), so 32-bit counts cannot overflow.
  template <typename Predicate>
  static SummedAreaTable Build(const Heightmap& heightmap, Predicate predicate);

  // The cells that hold data.
  static SummedAreaTable OccupiedCells(const Heightmap& heightmap);
  // The nonzero entries of a row-major cols x rows mask (a grid that is not a heightmap, such as
  // a rotated occupancy grid). Contract: mask.size() == cols * rows.
  static SummedAreaTable FromMask(int cols, int rows, const std::vector<std::uint8_t>& mask);

  int cols() const { return cols_; }
  int rows() const { return rows_; }

  // How many counted cells lie inside `window`, clipped to the grid.
  std::int64_t Count(CellWindow window) const;
  // How many grid cells lie inside `window`, clipped to the grid.
  std::int64_t Area(CellWindow window) const;

 private:
  SummedAreaTable(int cols, int rows)
      : cols_(cols),
        rows_(rows),
        sums_(static_cast<std::size_t>(cols + 1) * static_cast<std::size_t>(rows + 1), 0) {}

  // sums_ has a zero first row and column: entry (c, r) is the count over cols [0, c), rows [0, r).
  std::int32_t& Sum(int col, int row) {
    return sums_[static_cast<std::size_t>(row) * (cols_ + 1) + col];
  }
  std::int32_t Sum(int col, int row) const {
    return sums_[static_cast<std::size_t>(row) * (cols_ + 1) + col];
  }
  CellWindow Clip(CellWindow window) const;

  int cols_;
  int rows_;
  std::vector<std::int32_t> sums_;
};

// Occupied and free cells in a window, the two counts the paper's rectangle scores use. "Free"
// means a cell of the grid without data: after ground removal, a cell where only ground was seen
// or nothing was seen.
struct OccupancyCounts {
  std::int64_t occupied = 0;
  std::int64_t free = 0;
};
OccupancyCounts CountOccupancy(const SummedAreaTable& occupied_cells, CellWindow window);

template <typename Predicate>
SummedAreaTable SummedAreaTable::Build(const Heightmap& heightmap, Predicate predicate) {
  SummedAreaTable table(heightmap.cols(), heightmap.rows());
  const float* heights = heightmap.heights().data();
  for (int row = 0; row < heightmap.rows(); ++row) {
    std::int32_t row_sum = 0;
    const float* row_heights = heights + static_cast<std::size_t>(row) * heightmap.cols();
    for (int col = 0; col < heightmap.cols(); ++col) {
      row_sum += predicate(row_heights[col]) ? 1 : 0;
      table.Sum(col + 1, row + 1) = table.Sum(col + 1, row) + row_sum;
    }
  }
  return table;
}

}  // namespace ingress::perception

#endif  // INGRESS_PERCEPTION_INTERNAL_SUMMED_AREA_TABLE_H_
