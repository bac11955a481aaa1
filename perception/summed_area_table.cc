#include "perception/summed_area_table.h"

#include <algorithm>

namespace ingress::perception {

SummedAreaTable SummedAreaTable::OccupiedCells(const Heightmap& heightmap) {
  return Build(heightmap, [](float height) { return Heightmap::HasData(height); });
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
