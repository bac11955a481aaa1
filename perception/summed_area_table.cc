#include "perception/internal/summed_area_table.h"

#include <algorithm>

#include "core/check.h"

namespace ingress::perception {

SummedAreaTable SummedAreaTable::OccupiedCells(const Heightmap& heightmap) {
  return Build(heightmap, [](float height) { return Heightmap::HasData(height); });
}

SummedAreaTable SummedAreaTable::FromMask(int cols, int rows,
                                          const std::vector<std::uint8_t>& mask) {
  INGRESS_CHECK(mask.size() == static_cast<std::size_t>(cols) * static_cast<std::size_t>(rows),
                "one mask entry per cell");
  SummedAreaTable table(cols, rows);
  const std::size_t stride = static_cast<std::size_t>(cols) + 1;
  for (int row = 0; row < rows; ++row) {
    std::int32_t row_sum = 0;
    const std::uint8_t* row_mask = mask.data() + static_cast<std::size_t>(row) * cols;
    // Entry (c + 1, r + 1) = entry (c + 1, r) + the row's count up to c, over raw rows. A release
    // build inlines Sum() to the same code; the sanitizer builds (fuzzing, the ASan test pass) do
    // not, and this loop over every cell of every rotated grid was half their scene-stage time.
    const std::int32_t* above = table.sums_.data() + static_cast<std::size_t>(row) * stride + 1;
    std::int32_t* here = table.sums_.data() + (static_cast<std::size_t>(row) + 1) * stride + 1;
    for (int col = 0; col < cols; ++col) {
      row_sum += row_mask[col] != 0 ? 1 : 0;
      here[col] = above[col] + row_sum;
    }
  }
  return table;
}

CellWindow SummedAreaTable::Clip(CellWindow window) const {
  window.col_begin = std::clamp(window.col_begin, 0, cols_);
  window.col_end = std::clamp(window.col_end, window.col_begin, cols_);
  window.row_begin = std::clamp(window.row_begin, 0, rows_);
  window.row_end = std::clamp(window.row_end, window.row_begin, rows_);
  return window;
}

std::int64_t SummedAreaTable::Count(CellWindow window) const {
  const CellWindow w = Clip(window);
  return static_cast<std::int64_t>(Sum(w.col_end, w.row_end)) - Sum(w.col_begin, w.row_end) -
         Sum(w.col_end, w.row_begin) + Sum(w.col_begin, w.row_begin);
}

std::int64_t SummedAreaTable::Area(CellWindow window) const {
  const CellWindow w = Clip(window);
  return static_cast<std::int64_t>(w.col_end - w.col_begin) * (w.row_end - w.row_begin);
}

OccupancyCounts CountOccupancy(const SummedAreaTable& occupied_cells, CellWindow window) {
  const std::int64_t occupied = occupied_cells.Count(window);
  return {occupied, occupied_cells.Area(window) - occupied};
}

}  // namespace ingress::perception
