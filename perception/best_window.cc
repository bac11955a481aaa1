#include "perception/internal/best_window.h"

#include <algorithm>
#include <cstddef>

#include "core/check.h"

namespace ingress::perception {

std::optional<CellWindow> BestWindow(const std::vector<double>& scores, int cols, int rows,
                                     const WindowColumns& columns) {
  INGRESS_CHECK(scores.size() == static_cast<std::size_t>(cols) * static_cast<std::size_t>(rows),
                "a score per cell");
  const int lo = std::max(0, columns.col_lo), hi = std::min(cols, columns.col_hi);
  const int width = hi - lo, min_length = std::max(1, columns.min_length);
  const int max_length = std::max(min_length, columns.max_length);
  if (width < min_length) return std::nullopt;
  const auto at = [&](int row, int col) {
    return scores[static_cast<std::size_t>(row) * static_cast<std::size_t>(cols) +
                  static_cast<std::size_t>(col)];
  };
  std::vector<bool> positive(static_cast<std::size_t>(rows), false);
  for (int row = 0; row < rows; ++row) {
    for (int col = lo; col < hi && !positive[static_cast<std::size_t>(row)]; ++col) {
      positive[static_cast<std::size_t>(row)] = at(row, col) > 0;
    }
  }
  std::optional<CellWindow> best;
  double best_sum = 0;
  std::vector<double> column(static_cast<std::size_t>(width)), prefix(column.size() + 1, 0.0);
  std::vector<int> candidates;  // prefix indices, their prefix sums increasing (the minimum first)
  for (int r0 = 0; r0 < rows; ++r0) {
    if (!positive[static_cast<std::size_t>(r0)]) continue;
    std::fill(column.begin(), column.end(), 0.0);
    for (int r1 = r0; r1 < rows; ++r1) {
      for (int c = 0; c < width; ++c) column[static_cast<std::size_t>(c)] += at(r1, lo + c);
      if (!positive[static_cast<std::size_t>(r1)]) continue;
      for (int c = 0; c < width; ++c) {
        prefix[static_cast<std::size_t>(c) + 1] =
            prefix[static_cast<std::size_t>(c)] + column[static_cast<std::size_t>(c)];
      }
      // The best run ending before column `end` begins at a prefix index in
      // [end - max_length, end - min_length]: the least prefix sum there.
      candidates.clear();
      std::size_t first = 0;
      for (int end = min_length; end <= width; ++end) {
        const int newest = end - min_length;
        while (candidates.size() > first && prefix[static_cast<std::size_t>(candidates.back())] >=
                                                prefix[static_cast<std::size_t>(newest)]) {
          candidates.pop_back();
        }
        candidates.push_back(newest);
        while (candidates[first] < end - max_length) ++first;
        const int begin = candidates[first];
        const double sum =
            prefix[static_cast<std::size_t>(end)] - prefix[static_cast<std::size_t>(begin)];
        if (sum > best_sum) {
          best_sum = sum;
          best = CellWindow{lo + begin, r0, lo + end, r1 + 1};
        }
      }
    }
  }
  return best;
}

}  // namespace ingress::perception
