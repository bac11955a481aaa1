#include "perception/pedals.h"

#include <pcl/common/point_tests.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <utility>

#include "perception/internal/cabin_profile.h"

namespace ingress::perception {
namespace {

// The points of one cell of the pedal grid: those at a pad's height, and whether any lies just
// above that (something going on upward).
struct PadCell {
  int count = 0;
  Eigen::Vector3f min = Eigen::Vector3f::Zero(), max = Eigen::Vector3f::Zero();
  bool above = false;
  void Add(const Eigen::Vector3f& p) { Merge({1, p, p}); }
  void Merge(const PadCell& other) {
    if (other.count == 0) return;
    min = count == 0 ? other.min : min.cwiseMin(other.min);
    max = count == 0 ? other.max : max.cwiseMax(other.max);
    count += other.count;
  }
};

// The grid's connected clusters of pad cells (with points at a pad's height and none above it),
// a cell joined to those within `reach` cells. Written here rather than PCL's Euclidean
// clustering for the reason of floor.cc's impingements: the cells are filled by the one pass over
// the points already.
std::vector<PadCell> Clusters(const std::vector<PadCell>& grid, int cols, int rows, int reach) {
  std::vector<std::uint8_t> seen(grid.size(), 0);
  std::vector<PadCell> out;
  std::vector<std::pair<int, int>> stack;
  const auto at = [&](int col, int row) { return static_cast<std::size_t>(row) * cols + col; };
  const auto pad = [&](std::size_t i) { return grid[i].count > 0 && !grid[i].above; };
  for (int row = 0; row < rows; ++row) {
    for (int col = 0; col < cols; ++col) {
      if (!pad(at(col, row)) || seen[at(col, row)]) continue;
      PadCell cluster;
      seen[at(col, row)] = 1;
      stack.assign(1, {col, row});
      while (!stack.empty()) {
        const auto [c, r] = stack.back();
        stack.pop_back();
        cluster.Merge(grid[at(c, r)]);
        for (int rr = std::max(0, r - reach); rr <= std::min(rows - 1, r + reach); ++rr) {
          for (int cc = std::max(0, c - reach); cc <= std::min(cols - 1, c + reach); ++cc) {
            if (!pad(at(cc, rr)) || seen[at(cc, rr)]) continue;
            seen[at(cc, rr)] = 1;
            stack.emplace_back(cc, rr);
          }
        }
      }
      out.push_back(cluster);
    }
  }
  return out;
}

}  // namespace

PedalsEstimate FindPedals(const pcl::PointCloud<pcl::PointXYZ>& points, const Heightmap& top,
                          const FloorEstimate& floor, const PedalSearch& search,
                          const PartsConfig& config) {
  PedalsEstimate out;
  if (floor.status != PartStatus::kFound) {
    out.reason = "needs the floor";
    return out;
  }
  const PartRectangle& r = search.model_floor ? *search.model_floor : floor.rectangle;
  const double reach = config.pedal_lateral_reach;
  const double front = r.x_max;
  double y0 = search.wheel_y ? std::max(r.y_min, *search.wheel_y - reach) : r.y_min;
  double y1 = search.wheel_y ? std::min(r.y_max, *search.wheel_y + reach) : r.y_max;
  // Under the wheel even where the floor's rectangle does not reach: a console splits the floor in
  // two and the rectangle holds one side of it (issue 31).
  if (search.wheel_y) {
    y0 = std::min(y0, *search.wheel_y - config.pedal_under_wheel);
    y1 = std::max(y1, *search.wheel_y + config.pedal_under_wheel);
  }
  // The zone reaches pedal_forward past the floor's front edge (pads under a dashboard's lip,
  // over a footwell the floor is not seen into), and the grid pedal_max_depth behind the zone, so
  // that what runs back out of it (a console, a jacket) is measured whole.
  const double cell = top.resolution();
  // Two cells more let the wall at the zone's front end be seen (below).
  const double x0 = front - config.pedal_zone - config.pedal_max_depth;
  const double x1 = front + config.pedal_forward + 2 * cell;
  const int cols = std::max(1, static_cast<int>(std::ceil((x1 - x0) / cell)));
  const int rows = std::max(1, static_cast<int>(std::ceil((y1 - y0) / cell)));
  std::vector<PadCell> grid(y1 > y0 ? static_cast<std::size_t>(cols) * rows : 0);
  const double pad_top = config.pedal_height_max, above_top = pad_top + config.pedal_above;
  for (const auto& p : points) {
    if (grid.empty() || !pcl::isFinite(p) || p.x < x0 || p.x >= x1 || p.y < y0 || p.y >= y1) {
      continue;
    }
    const double h = p.z - floor.plane.HeightAt(p.x, p.y);
    if (h <= floor.band || h > above_top) continue;
    const int col = std::min(cols - 1, static_cast<int>((p.x - x0) / cell));
    const int row = std::min(rows - 1, static_cast<int>((p.y - y0) / cell));
    PadCell& c = grid[static_cast<std::size_t>(row) * cols + col];
    if (h <= pad_top) {
      c.Add(p.getVector3fMap());
    } else {
      c.above = true;
    }
  }
  // The wall ahead (the dashboard's face, or the footwell's under a lip): the first column from
  // the floor's front edge on whose cells with points most go on upward. Nothing there, in the
  // column before it (the wall's points spread over two) or beyond is a pad, not even a strip of
  // the wall whose upper part the view missed.
  const int front_col = std::clamp(static_cast<int>((front - x0) / cell), 0, cols - 1);
  int wall_col = cols;
  for (int col = front_col; col < cols && wall_col == cols; ++col) {
    int filled = 0, upright = 0;
    for (int row = 0; row < rows; ++row) {
      const PadCell& c = grid[static_cast<std::size_t>(row) * cols + col];
      filled += c.count > 0 || c.above;
      upright += c.above;
    }
    if (filled > 0 && upright >= config.pedal_wall_share * filled) wall_col = col;
  }
  for (int row = 0; row < rows; ++row) {
    for (int col = std::max(0, wall_col - 1); col < cols; ++col) {
      grid[static_cast<std::size_t>(row) * cols + col] = PadCell{};
    }
  }
  const int cluster_reach = std::max(1, static_cast<int>(config.pedal_cluster / cell));
  for (const PadCell& c : Clusters(grid, cols, rows, cluster_reach)) {
    const Eigen::Vector3d min = c.min.cast<double>(), max = c.max.cast<double>();
    if (c.count < config.pedal_min_points) continue;
    if (max.x() - min.x() > config.pedal_max_depth) continue;
    if (max.y() - min.y() > config.pedal_max_width) continue;
    const double centre_x = (min.x() + max.x()) / 2;
    if (centre_x < front - config.pedal_zone || centre_x > front + config.pedal_forward) continue;
    out.pedals.push_back({min, max});
  }
  std::sort(out.pedals.begin(), out.pedals.end(),
            [](const PartBox& a, const PartBox& b) { return a.min.y() < b.min.y(); });
  out.status = out.pedals.empty() ? PartStatus::kNoEvidence : PartStatus::kFound;
  if (out.pedals.empty()) {
    out.reason = search.wheel_y ? "no pad over the floor's front zone under the wheel"
                                : "no pad over the floor's front zone";
  } else {
    out.confidence = ShareOfCells(top, front - config.pedal_zone, front + config.pedal_forward, y0,
                                  y1, [](float) { return true; });
  }
  return out;
}

}  // namespace ingress::perception
