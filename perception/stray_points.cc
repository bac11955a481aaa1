#include "perception/internal/stray_points.h"

#include <algorithm>
#include <cstdint>
#include <unordered_map>
#include <vector>

#include "core/grid_cell.h"

namespace ingress::perception {
namespace {

// A square's key: its column and row (each within +-2^30, core/grid_cell.h) in one integer.
std::int64_t SquareKey(int col, int row) {
  return (static_cast<std::int64_t>(col) << 32) ^ static_cast<std::uint32_t>(row);
}

struct Square {
  int col = 0, row = 0;
  std::size_t points = 0;
  int cluster = -1;   // index into the clusters' totals; -1: not dense, or not yet reached
  bool kept = false;  // in a kept cluster or next to one
};

}  // namespace

std::size_t DropStrayPoints(pcl::PointCloud<pcl::PointXYZ>& points, const GroundConfig& config) {
  if (points.empty()) return 0;
  const double per_metre = 1.0 / config.cluster_cell;
  std::unordered_map<std::int64_t, std::size_t> index;  // key -> position in `squares`
  std::vector<Square> squares;
  std::vector<std::size_t> square_of(points.size());
  for (std::size_t i = 0; i < points.size(); ++i) {
    const int col = FloorToCell(points[i].x * per_metre);
    const int row = FloorToCell(points[i].y * per_metre);
    const auto [it, added] = index.try_emplace(SquareKey(col, row), squares.size());
    if (added) squares.push_back({col, row});
    ++squares[it->second].points;
    square_of[i] = it->second;
  }
  const auto find = [&](int col, int row) -> Square* {
    const auto it = index.find(SquareKey(col, row));
    return it == index.end() ? nullptr : &squares[it->second];
  };
  const auto dense = [&](const Square& s) {
    return s.points >= static_cast<std::size_t>(config.cluster_cell_min_points);
  };

  // Clusters: flood fill over dense squares. The offsets stay within int since every column and
  // row is within +-2^30.
  std::vector<std::size_t> cluster_points;
  std::vector<std::size_t> stack;
  for (std::size_t seed = 0; seed < squares.size(); ++seed) {
    if (!dense(squares[seed]) || squares[seed].cluster >= 0) continue;
    const int cluster = static_cast<int>(cluster_points.size());
    cluster_points.push_back(0);
    squares[seed].cluster = cluster;
    stack.assign(1, seed);
    while (!stack.empty()) {
      const Square s = squares[stack.back()];
      stack.pop_back();
      cluster_points[static_cast<std::size_t>(cluster)] += s.points;
      for (int dr = -1; dr <= 1; ++dr) {
        for (int dc = -1; dc <= 1; ++dc) {
          Square* n = find(s.col + dc, s.row + dr);
          if (n == nullptr || n->cluster >= 0 || !dense(*n)) continue;
          n->cluster = cluster;
          stack.push_back(static_cast<std::size_t>(n - squares.data()));
        }
      }
    }
  }
  if (cluster_points.empty()) return 0;  // nothing dense anywhere: no cluster to prefer
  const double largest =
      static_cast<double>(*std::max_element(cluster_points.begin(), cluster_points.end()));
  for (const Square& s : squares) {
    if (s.cluster < 0 || static_cast<double>(cluster_points[static_cast<std::size_t>(s.cluster)]) <
                             config.min_cluster_share * largest) {
      continue;
    }
    for (int dr = -1; dr <= 1; ++dr) {
      for (int dc = -1; dc <= 1; ++dc) {
        if (Square* n = find(s.col + dc, s.row + dr)) n->kept = true;
      }
    }
  }

  std::size_t kept = 0;
  for (std::size_t i = 0; i < points.size(); ++i) {
    if (squares[square_of[i]].kept) points[kept++] = points[i];
  }
  const std::size_t dropped = points.size() - kept;
  points.resize(kept);
  points.width = static_cast<std::uint32_t>(kept);
  points.height = 1;
  return dropped;
}

}  // namespace ingress::perception
