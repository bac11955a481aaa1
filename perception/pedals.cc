#include "perception/pedals.h"

#include <pcl/common/point_tests.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <utility>

#include "perception/internal/cabin_profile.h"

namespace ingress::perception {
namespace {

// The points of one cell of the pedal grid: those at a pad's height (and the highest of them over
// the floor), whether any lies just above that (something going on upward), and how many lie on
// the floor. Merged into a cluster, it also counts its cells and whether one is at the grid's side.
struct PadCell {
  int count = 0;
  Eigen::Vector3f min = Eigen::Vector3f::Zero(), max = Eigen::Vector3f::Zero();
  float top = 0;
  bool above = false;
  int floor_count = 0;
  int cells = 0;
  bool at_side = false;
  void Add(const Eigen::Vector3f& p, float height) {
    top = count == 0 ? height : std::max(top, height);
    min = count == 0 ? p : min.cwiseMin(p);
    max = count == 0 ? p : max.cwiseMax(p);
    ++count;
  }
  void Merge(const PadCell& other) {
    if (other.count == 0) return;
    min = count == 0 ? other.min : min.cwiseMin(other.min);
    max = count == 0 ? other.max : max.cwiseMax(other.max);
    count += other.count;
    ++cells;
    at_side = at_side || other.at_side;
  }
};

// The grid over the pedals' zone, along x (columns) and across (rows).
struct PadGrid {
  int cols = 0, rows = 0;
  std::vector<PadCell> cells;
  PadCell& at(int col, int row) { return cells[static_cast<std::size_t>(row) * cols + col]; }
  const PadCell& at(int col, int row) const {
    return cells[static_cast<std::size_t>(row) * cols + col];
  }
};

// The wall ahead (the dashboard's face, or the footwell's under a lip): the first column from
// `front_col` on whose cells with points most stand on upward, from a pad's height to above it. A
// lip's face hanging over the footwell holds points only above (issue 31: the pads stand under it)
// and is no wall. `grid.cols` when there is none.
int WallColumn(const PadGrid& grid, int front_col, double share) {
  for (int col = front_col; col < grid.cols; ++col) {
    int filled = 0, standing = 0;
    for (int row = 0; row < grid.rows; ++row) {
      const PadCell& c = grid.at(col, row);
      filled += c.count > 0 || c.above;
      standing += c.above && c.count > 0;
    }
    if (filled > 0 && standing >= share * filled) return col;
  }
  return grid.cols;
}

// Clears the cells of the surfaces the pads stand out of. A column's surface is its median top
// over the rows that see it (0 where only the floor is seen), and no higher than any column's
// ahead of it. Across the vehicle the floor, a kick panel rising to the dashboard or a footwell's
// wall keep their height and rise toward the wall; a pad does neither and is a few of the rows. It
// can be most of what one column sees where the floor around the pads is hidden: the columns
// ahead bring the floor back. A cell whose top is not `stand_out` over its column's surface is
// the surface's.
void ClearSurfaces(PadGrid& grid, double stand_out) {
  constexpr float kUnseen = std::numeric_limits<float>::max();
  std::vector<float> tops, surface(static_cast<std::size_t>(grid.cols), kUnseen);
  for (int col = 0; col < grid.cols; ++col) {
    tops.clear();
    for (int row = 0; row < grid.rows; ++row) {
      const PadCell& c = grid.at(col, row);
      if (c.above) continue;
      if (c.count > 0) {
        tops.push_back(c.top);
      } else if (c.floor_count > 0) {
        tops.push_back(0);
      }
    }
    if (tops.empty()) continue;
    const auto mid = tops.begin() + static_cast<std::ptrdiff_t>(tops.size() / 2);
    std::nth_element(tops.begin(), mid, tops.end());
    surface[col] = *mid;
  }
  for (int col = grid.cols - 2; col >= 0; --col) {
    surface[col] = std::min(surface[col], surface[col + 1]);
  }
  for (int col = 0; col < grid.cols; ++col) {
    if (surface[col] == kUnseen) continue;
    for (int row = 0; row < grid.rows; ++row) {
      PadCell& c = grid.at(col, row);
      if (c.count > 0 && c.top <= surface[col] + stand_out) c = PadCell{};
    }
  }
}

// The grid's connected clusters of pad cells (with points at a pad's height and none above it),
// a cell joined to those within `reach` cells; each cluster is the list of its cells. Written here
// rather than PCL's Euclidean clustering for the reason of floor.cc's impingements: the cells are
// filled by the one pass over the points already.
std::vector<std::vector<std::size_t>> Clusters(const PadGrid& grid, int reach) {
  const int cols = grid.cols, rows = grid.rows;
  std::vector<std::uint8_t> seen(grid.cells.size(), 0);
  std::vector<std::vector<std::size_t>> out;
  std::vector<std::pair<int, int>> stack;
  const auto at = [&](int col, int row) { return static_cast<std::size_t>(row) * cols + col; };
  const auto pad = [&](std::size_t i) { return grid.cells[i].count > 0 && !grid.cells[i].above; };
  for (int row = 0; row < rows; ++row) {
    for (int col = 0; col < cols; ++col) {
      if (!pad(at(col, row)) || seen[at(col, row)]) continue;
      std::vector<std::size_t>& cluster = out.emplace_back();
      seen[at(col, row)] = 1;
      stack.assign(1, {col, row});
      while (!stack.empty()) {
        const auto [c, r] = stack.back();
        stack.pop_back();
        cluster.push_back(at(c, r));
        for (int rr = std::max(0, r - reach); rr <= std::min(rows - 1, r + reach); ++rr) {
          for (int cc = std::max(0, c - reach); cc <= std::min(cols - 1, c + reach); ++cc) {
            if (!pad(at(cc, rr)) || seen[at(cc, rr)]) continue;
            seen[at(cc, rr)] = 1;
            stack.emplace_back(cc, rr);
          }
        }
      }
    }
  }
  return out;
}

// A cluster's cells merged, split across the vehicle where it thins out when it is wider than
// `max_width`: the runs of grid rows each holding at least `share` of its fullest row's points.
// Two pads side by side are joined by what stands between them (an arm, a laser's mixed pixels at
// the pads' edges), and that holds far fewer points than a pad.
std::vector<PadCell> SplitAcross(const PadGrid& grid, const std::vector<std::size_t>& cells,
                                 double max_width, double share) {
  PadCell whole;
  for (const std::size_t i : cells) whole.Merge(grid.cells[i]);
  if (whole.max.y() - whole.min.y() <= max_width) return {whole};
  const auto row_of = [&](std::size_t i) { return static_cast<int>(i) / grid.cols; };
  int row_min = grid.rows, row_max = 0;
  for (const std::size_t i : cells) {
    row_min = std::min(row_min, row_of(i));
    row_max = std::max(row_max, row_of(i));
  }
  std::vector<int> per_row(static_cast<std::size_t>(row_max - row_min + 1), 0);
  for (const std::size_t i : cells) per_row[row_of(i) - row_min] += grid.cells[i].count;
  const int fullest = *std::max_element(per_row.begin(), per_row.end());
  std::vector<PadCell> parts;
  PadCell part;
  for (std::size_t r = 0; r <= per_row.size(); ++r) {
    if (r < per_row.size() && per_row[r] >= share * fullest) {
      for (const std::size_t i : cells) {
        if (row_of(i) - row_min == static_cast<int>(r)) part.Merge(grid.cells[i]);
      }
    } else if (part.count > 0) {
      parts.push_back(part);
      part = PadCell{};
    }
  }
  return parts;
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
  // The grid reaches a pad's width past the wheel's reach (within the floor's sides), so that a
  // pad at the reach is measured whole; its centre must lie within the reach (below).
  double gy0 = y0, gy1 = y1;
  if (search.wheel_y) {
    gy0 = std::min(y0, std::max(r.y_min, *search.wheel_y - reach - config.pedal_max_width));
    gy1 = std::max(y1, std::min(r.y_max, *search.wheel_y + reach + config.pedal_max_width));
  }
  // The zone reaches pedal_forward past the floor's front edge (pads under a dashboard's lip,
  // over a footwell the floor is not seen into), and the grid pedal_max_depth behind the zone, so
  // that what runs back out of it (a console, a jacket) is measured whole.
  const double cell = top.resolution();
  // Two cells more let the wall at the zone's front end be seen (below).
  const double x0 = front - config.pedal_zone - config.pedal_max_depth;
  const double x1 = front + config.pedal_forward + 2 * cell;
  PadGrid grid;
  grid.cols = std::max(1, static_cast<int>(std::ceil((x1 - x0) / cell)));
  grid.rows = gy1 > gy0 ? std::max(1, static_cast<int>(std::ceil((gy1 - gy0) / cell))) : 0;
  grid.cells.resize(static_cast<std::size_t>(grid.cols) * grid.rows);
  const double pad_top = config.pedal_height_max, above_top = pad_top + config.pedal_above;
  for (const auto& p : points) {
    if (grid.rows == 0 || !pcl::isFinite(p) || p.x < x0 || p.x >= x1 || p.y < gy0 || p.y >= gy1) {
      continue;
    }
    const double h = p.z - floor.plane.HeightAt(p.x, p.y);
    if (h < -floor.band || h > above_top) continue;
    PadCell& c = grid.at(std::min(grid.cols - 1, static_cast<int>((p.x - x0) / cell)),
                         std::min(grid.rows - 1, static_cast<int>((p.y - gy0) / cell)));
    if (h <= floor.band) {
      ++c.floor_count;
    } else if (h <= pad_top) {
      c.Add(p.getVector3fMap(), static_cast<float>(h));
    } else {
      c.above = true;
    }
  }
  // Nothing in the wall's column, in the one before it (the wall's points spread over two) or
  // beyond is a pad, not even a strip of the wall whose upper part the view missed.
  const int front_col = std::clamp(static_cast<int>((front - x0) / cell), 0, grid.cols - 1);
  const int wall_col = WallColumn(grid, front_col, config.pedal_wall_share);
  for (int row = 0; row < grid.rows; ++row) {
    for (int col = std::max(0, wall_col - 1); col < grid.cols; ++col) grid.at(col, row) = PadCell{};
  }
  ClearSurfaces(grid, config.pedal_stand_out);
  // What reaches the grid's sides (the floor's, or a pad's width past the wheel's reach) runs on
  // beyond them, like a fender's arch in the cab's corner or a console; a pad is seen whole.
  for (int col = 0; col < grid.cols && grid.rows > 0; ++col) {
    grid.at(col, 0).at_side = true;
    grid.at(col, grid.rows - 1).at_side = true;
  }
  const int cluster_reach = std::max(1, static_cast<int>(config.pedal_cluster / cell));
  std::vector<PadCell> candidates;
  for (const std::vector<std::size_t>& cells : Clusters(grid, cluster_reach)) {
    for (const PadCell& part :
         SplitAcross(grid, cells, config.pedal_max_width, config.pedal_split_share)) {
      candidates.push_back(part);
    }
  }
  for (const PadCell& c : candidates) {
    const Eigen::Vector3d min = c.min.cast<double>(), max = c.max.cast<double>();
    if (c.count < config.pedal_min_points) continue;
    if (c.cells * cell * cell < config.pedal_min_area) continue;
    if (c.at_side) continue;
    if (max.x() - min.x() > config.pedal_max_depth) continue;
    if (max.y() - min.y() > config.pedal_max_width) continue;
    const double centre_x = (min.x() + max.x()) / 2;
    if (centre_x < front - config.pedal_zone || centre_x > front + config.pedal_forward) continue;
    if (search.wheel_y && std::abs((min.y() + max.y()) / 2 - *search.wheel_y) > reach) continue;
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
