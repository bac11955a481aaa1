// The window of a grid of cell scores with the highest sum, found exactly: the floor rectangle's
// objective (floor.h: a floor cell 1, an obstacle or other cell -1, an empty one
// -floor.free_weight) over every window whose columns lie in [col_lo, col_hi) and number between
// min_length and max_length, any rows. For each pair of rows the columns' sums, and the best run of them by prefix sums against
// a sliding minimum: rows^2 / 2 x cols steps, over the row pairs that begin and end on a row with
// a positive score (a row with none adds nothing positive to a window).
//
// Written here: the maximum-sum subrectangle is a textbook problem (Bentley, Programming Pearls,
// column 8) with no implementation in the libraries we use.
#ifndef INGRESS_PERCEPTION_INTERNAL_BEST_WINDOW_H_
#define INGRESS_PERCEPTION_INTERNAL_BEST_WINDOW_H_

#include <optional>
#include <vector>

#include "perception/internal/summed_area_table.h"

namespace ingress::perception {

struct WindowColumns {
  int col_lo = 0, col_hi = 0;          // the window's columns lie in [col_lo, col_hi)
  int min_length = 1, max_length = 1;  // in columns
};

// `scores` row-major, cols x rows. The window of the highest positive sum (the first found of
// equals, rows then columns ascending); nothing when no window sums above zero.
std::optional<CellWindow> BestWindow(const std::vector<double>& scores, int cols, int rows,
                                     const WindowColumns& columns);

}  // namespace ingress::perception

#endif  // INGRESS_PERCEPTION_INTERNAL_BEST_WINDOW_H_
