#include "perception/internal/cabin_profile.h"

#include <pcl/common/point_tests.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <span>

#include "perception/internal/heights_by_cell.h"

namespace ingress::perception {

// The per-cell highest point over the vehicle under the cab's roof, for the seat and dashboard
// profiles: each cell's heights are climbed from the lowest, and a gap of parts.ceiling_gap up to
// a point over parts.ceiling_min_height ends the climb (issue 31: a golf cart's canopy or a UTV's
// roof over the seat was taken for a cushion 1.2 m high from the laser's views). A cell whose
// every point is over parts.ceiling_min_height sees the roof alone, what lies under it hidden,
// and holds no data (a Hokuyo view over a UTV's dashboard, seeing its face edge-on and the roof
// above it, took the roof for the dashboard's top: 1.08 m high on realistic_sweep).
Heightmap TopView(const pcl::PointCloud<pcl::PointXYZ>& points, const VehicleExtent& vehicle,
                  double cell, const PartsConfig& config) {
  const int cols = std::max(1, static_cast<int>(std::ceil(vehicle.length / cell)));
  const int rows = std::max(1, static_cast<int>(std::ceil(vehicle.width / cell)));
  Heightmap map({-cols * cell / 2, -rows * cell / 2}, cell, cols, rows);
  HeightsByCell by_cell(points, map.cell_count(), [&](const pcl::PointXYZ& p) {
    return pcl::isFinite(p) ? map.FlatCellAt(p.x, p.y) : std::nullopt;
  });
  for (std::size_t c = 0; c < by_cell.cells(); ++c) {
    const std::span<float> z = by_cell.Heights(c);
    if (z.empty()) continue;
    const auto [low, high] = std::minmax_element(z.begin(), z.end());
    if (*low > config.ceiling_min_height) continue;
    float top = *high;
    // Only a cell spanning more than the gap with a point over the ceiling's height can hold a
    // ceiling; the rest (most) need no sort.
    if (*high - *low > config.ceiling_gap && *high > config.ceiling_min_height) {
      std::sort(z.begin(), z.end());
      top = z.front();
      for (const float h : z.subspan(1)) {
        if (h - top > config.ceiling_gap && h > config.ceiling_min_height) break;
        top = h;
      }
    }
    map.at(static_cast<int>(c % cols), static_cast<int>(c / cols)) = top;
  }
  return map;
}

// The upper median of `values` (reordered); nothing when there are none.
std::optional<double> MedianOf(std::vector<float>& values) {
  if (values.empty()) return std::nullopt;
  std::nth_element(values.begin(), values.begin() + values.size() / 2, values.end());
  return values[values.size() / 2];
}

namespace {

// The highest points of the cells with data over x in [x0, x1), y in [y0, y1].
std::vector<float> CellTops(const Heightmap& map, double x0, double x1, double y0, double y1) {
  std::vector<float> heights;
  ForEachCellIn(map, x0, x1, y0, y1, [&](int col, int row) {
    if (map.has_data(col, row)) heights.push_back(map.at(col, row));
  });
  return heights;
}

}  // namespace

// The median of the highest points over x in [x0, x1), y in [y0, y1]; nothing when no cell has
// data.
std::optional<double> MedianHeight(const Heightmap& map, double x0, double x1, double y0,
                                   double y1) {
  std::vector<float> heights = CellTops(map, x0, x1, y0, y1);
  return MedianOf(heights);
}

// The median height of the points over x in [x0, x1), y in [y0, y1] that lie within `tolerance`
// of `around`: a level surface's height, which the median of its cells' highest points is not.
// The highest of a cell's many noisy points stands above the surface (on the accuracy suite's
// Xtion views, by 5-6 mm at a cushion).
std::optional<double> SurfaceHeight(const pcl::PointCloud<pcl::PointXYZ>& points, double x0,
                                    double x1, double y0, double y1, double around,
                                    double tolerance) {
  std::vector<float> heights;
  for (const auto& p : points) {
    if (p.x >= x0 && p.x < x1 && p.y >= y0 && p.y <= y1 && std::abs(p.z - around) <= tolerance) {
      heights.push_back(p.z);
    }
  }
  return MedianOf(heights);
}

namespace {

// The heights of the points over x in [x0, x1), y in [y0, y1], by the top view's cell (row-major),
// up to the cell's top: a roof's points over it are left out, as the top view leaves them out.
HeightsByCell PointHeightsByCell(const pcl::PointCloud<pcl::PointXYZ>& points, const Heightmap& top,
                                 double x0, double x1, double y0, double y1) {
  HeightsByCell cells(points, top.cell_count(), [&](const pcl::PointXYZ& p) {
    const bool inside = p.x >= x0 && p.x < x1 && p.y >= y0 && p.y <= y1;
    const std::optional<std::size_t> cell = inside ? top.FlatCellAt(p.x, p.y) : std::nullopt;
    // A cell without data is at Heightmap::kNoData, under every point.
    return cell && p.z <= top.heights()[*cell] ? cell : std::nullopt;
  });
  return cells;
}

// The 10th and 90th percentiles of a cell's heights (reordered): the elements at (n - 1) / 10 and
// (n - 1) * 9 / 10 of them sorted.
std::pair<float, float> Deciles(std::span<float> z) {
  const auto low = z.begin() + static_cast<std::ptrdiff_t>((z.size() - 1) / 10);
  const auto high = z.begin() + static_cast<std::ptrdiff_t>((z.size() - 1) * 9 / 10);
  std::nth_element(z.begin(), high, z.end());
  std::nth_element(z.begin(), low, high);
  return {*low, *high};
}

}  // namespace

// The median height of the points over x in [x0, x1), y in [y0, y1] in the top view's cells that
// are level and high: at least parts.level_min_points points, their 10th to 90th percentile
// within parts.level_spread, the lowest tenth at or above `floor_of_surface`. A horizontal
// surface's height, which neither a face below its edge (every height in one cell) nor its cells'
// highest points (lifted by the noise) give; nothing when no cell is level.
std::optional<double> LevelSurfaceHeight(const pcl::PointCloud<pcl::PointXYZ>& points,
                                         const Heightmap& top, double x0, double x1, double y0,
                                         double y1, double floor_of_surface,
                                         const PartsConfig& config) {
  std::vector<float> level;
  HeightsByCell cells = PointHeightsByCell(points, top, x0, x1, y0, y1);
  for (std::size_t c = 0; c < cells.cells(); ++c) {
    const std::span<float> z = cells.Heights(c);
    if (z.size() < static_cast<std::size_t>(config.level_min_points)) continue;
    const auto [p10, p90] = Deciles(z);
    if (p90 - p10 <= config.level_spread && p10 >= floor_of_surface) {
      level.insert(level.end(), z.begin(), z.end());
    }
  }
  return MedianOf(level);
}

std::vector<float> CellSpreads(const pcl::PointCloud<pcl::PointXYZ>& points, const Heightmap& top,
                               double x0, double x1, double y0, double y1,
                               const PartsConfig& config) {
  HeightsByCell cells = PointHeightsByCell(points, top, x0, x1, y0, y1);
  std::vector<float> spreads(cells.cells(), std::numeric_limits<float>::quiet_NaN());
  for (std::size_t k = 0; k < cells.cells(); ++k) {
    if (cells.Heights(k).size() < static_cast<std::size_t>(config.level_min_points)) continue;
    const auto [p10, p90] = Deciles(cells.Heights(k));
    spreads[k] = p90 - p10;
  }
  return spreads;
}

namespace {

// The top view's column whose cells' centres lie in x in [x0, x1), or nothing.
std::optional<int> ColumnIn(const Heightmap& map, double x0, double x1) {
  const int col = static_cast<int>(std::ceil((x0 - map.origin().x()) / map.resolution() - 0.5));
  if (col < 0 || col >= map.cols() || map.CellCenter(col, 0).x() >= x1) return std::nullopt;
  return col;
}

}  // namespace

// Each row of the top view across the floor's width is scanned from x_begin toward x_end one cell
// at a time (across missing data: an edge bounded by a gap in the data still finds the part
// beyond it) for its first cell that rises parts.seat_tolerance above the floor and holds for
// parts.rise_depth beyond: every cell there unseen, raised, or in a column with
// parts.rise_hold_share of its cells with data higher than a pedal (parts.pedal_height_max). A
// lip over a footwell seen from the side shows its top in some cells and the footwell's floor under
// it in others; a pedal on the floor, sills and a sparse floor beside them, and a face's range
// noise smeared over the cells just before it lift no such share of every column. The part's edge
// is the median of the rows' rises: a wheel arch or a fender rising over the floor's sides, a
// console, a pedal's pad and arm raise a few rows early, the dashboard's face or the seat's
// cushion most of them (issue 31: on a UTV with fenders, the columns' median heights rose at the
// arches and the pedals and put the face 11 cm early).
std::optional<double> FirstRise(const Heightmap& top, const FloorEstimate& floor, double x_begin,
                                double x_end, double edge, const PartsConfig& config,
                                bool& saw_data) {
  const PartRectangle& r = floor.rectangle;
  const double step = top.resolution();
  const double direction = x_end > x_begin ? 1.0 : -1.0;
  std::vector<int> rows;
  for (int row = 0; row < top.rows(); ++row) {
    const double y = top.CellCenter(0, row).y();
    if (y >= r.y_min && y <= r.y_max) rows.push_back(row);
  }
  // The scan's columns in order: the one from x one cell onward, in the scan's direction; nothing
  // where x is off the map.
  std::vector<std::optional<int>> columns;
  std::vector<bool> share_holds;  // the column's cells higher than a pedal hold the rise
  saw_data = false;
  for (double x = x_begin; (x_end - x) * direction > 0; x += direction * step) {
    const double far_side = x + direction * step;
    const std::optional<int> col = ColumnIn(top, std::min(x, far_side), std::max(x, far_side));
    int seen = 0, high = 0;
    for (const int row : rows) {
      if (!col || !top.has_data(*col, row)) continue;
      ++seen;
      high += top.at(*col, row) > floor.height + config.pedal_height_max;
    }
    saw_data = saw_data || (seen > 0 && (x - edge) * direction >= 0);
    columns.push_back(col);
    share_holds.push_back(seen > 0 && static_cast<double>(high) >= config.rise_hold_share * seen);
  }
  const auto rises = [&](int col, int row) {
    return top.has_data(col, row) && top.at(col, row) > floor.height + config.seat_tolerance;
  };
  const auto holds_at = [&](std::size_t k, int row) {
    if (k >= columns.size()) return true;  // past the scan: unseen
    const std::optional<int> col = columns[k];
    return !col || !top.has_data(*col, row) || rises(*col, row) || share_holds[k];
  };
  const auto hold = static_cast<std::size_t>(std::lround(config.rise_depth / step));
  std::vector<std::size_t> row_rises;    // the scan's column index of each row's rise
  std::vector<std::size_t> level_reach;  // of each row without one, its farthest cell with data
  for (const int row : rows) {
    std::optional<std::size_t> rise, farthest;
    for (std::size_t k = 0; k < columns.size() && !rise; ++k) {
      if (!columns[k] || !top.has_data(*columns[k], row)) continue;
      farthest = k;
      if (!rises(*columns[k], row)) continue;
      bool holds = true;
      for (std::size_t j = 1; j <= hold && holds; ++j) holds = holds_at(k + j, row);
      if (holds) rise = k;
    }
    if (rise) {
      row_rises.push_back(*rise);
    } else if (farthest) {
      level_reach.push_back(*farthest);
    }
  }
  if (row_rises.empty()) return std::nullopt;
  std::sort(row_rises.begin(), row_rises.end());
  // A row that stays level past the rows' median rise says the part is not there: it counts as
  // rising beyond the scan, so that a pedal or an arch where the rest of the floor goes on is no
  // face.
  const std::size_t candidate = row_rises[row_rises.size() / 2];
  const auto beyond = static_cast<std::size_t>(std::count_if(
      level_reach.begin(), level_reach.end(), [&](std::size_t k) { return k >= candidate; }));
  const std::size_t middle = (row_rises.size() + beyond) / 2;
  if (middle >= row_rises.size()) return std::nullopt;
  return x_begin + direction * static_cast<double>(row_rises[middle]) * step;
}

}  // namespace ingress::perception
