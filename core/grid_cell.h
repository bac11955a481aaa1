// A coordinate's cell on a grid, for any double: finite, infinite or NaN.
//
// Converting a floating-point value to int is undefined behaviour when the value, truncated, does
// not fit ([conv.fpint]); a point trillions of metres away, or a NaN that slipped past a check,
// would otherwise hit that at every grid that indexes points. Every grid here is far smaller than
// kGridCellLimit cells a side (heightmap.max_cells and the TSDF's voxel bound keep them under 2^31
// cells in all), so a value beyond it is saturated to +-kGridCellLimit: a cell outside every grid,
// which the callers' bounds checks then reject. The limit is 2^30 rather than INT_MAX so that a
// saturated cell plus any in-grid offset (a search window, a neighbour) still fits in an int.
#ifndef INGRESS_CORE_GRID_CELL_H_
#define INGRESS_CORE_GRID_CELL_H_

#include <cmath>

namespace ingress {

inline constexpr int kGridCellLimit = 1 << 30;

// floor(cells), saturated to [-kGridCellLimit, kGridCellLimit]; NaN gives -kGridCellLimit.
inline int FloorToCell(double cells) {
  constexpr double kLimit = kGridCellLimit;
  if (!(cells > -kLimit)) return -kGridCellLimit;  // NaN as well
  if (!(cells < kLimit)) return kGridCellLimit;
  return static_cast<int>(std::floor(cells));
}

// The nearest integer to `cells` (halves away from zero, as std::lround), saturated the same way.
inline int RoundToCell(double cells) {
  constexpr double kLimit = kGridCellLimit;
  if (!(cells > -kLimit)) return -kGridCellLimit;
  if (!(cells < kLimit)) return kGridCellLimit;
  return static_cast<int>(std::round(cells));
}

}  // namespace ingress

#endif  // INGRESS_CORE_GRID_CELL_H_
