#include "perception/dashboard.h"

#include <algorithm>
#include <cstddef>
#include <map>
#include <set>
#include <vector>

#include "core/format.h"
#include "perception/internal/cabin_profile.h"

namespace ingress::perception {
DashboardEstimate FindDashboard(const pcl::PointCloud<pcl::PointXYZ>& points, const Heightmap& top,
                                FloorEstimate& floor, const PartsConfig& config) {
  DashboardEstimate out;
  if (floor.status != PartStatus::kFound) {
    out.reason = "needs the floor";
    return out;
  }
  PartRectangle& r = floor.rectangle;
  bool saw_data = false;
  const std::optional<double> rear =
      FirstRise(top, floor, std::max(r.x_max - config.band, r.CentreX()),
                r.x_max + config.dashboard_gap, r.x_max, config, saw_data);
  if (!rear) {
    out.status = saw_data ? PartStatus::kNoEvidence : PartStatus::kNoData;
    out.reason = saw_data ? "nothing higher than the floor in front of it"
                          : Format(
                                "no points within parts.dashboard_gap = %.2f m in front of "
                                "the floor",
                                config.dashboard_gap);
    return out;
  }
  const double front = *rear + config.band;
  const auto raised = [&](float h) { return h > floor.height + config.seat_tolerance; };
  struct Cell {
    float height;
    int row, col;
    bool upright;  // its points reach over parts.post_min_height up: a post, a pillar, a face
  };
  const std::vector<float> spreads =
      CellSpreads(points, top, *rear, front, r.y_min, r.y_max, config);
  std::vector<Cell> cells;
  ForEachCellIn(top, *rear, front, r.y_min, r.y_max, [&](int col, int row) {
    if (top.has_data(col, row) && raised(top.at(col, row))) {
      const float spread = spreads[static_cast<std::size_t>(row) * top.cols() + col];
      cells.push_back({top.at(col, row), row, col, spread > config.post_min_height});
    }
  });
  if (cells.empty()) {  // a band narrower than a cell misses the rise's own column
    out.status = PartStatus::kNoEvidence;
    out.reason = Format(
        "no cell within parts.band = %.2f m in front of the rise stands above the "
        "floor",
        config.band);
    return out;
  }
  // The top is the band's highest level: the raised cells near their parts.top_quantile, not the
  // lower ones (a tyre in its wheel well beside the dashboard, a face whose top is hidden). A top
  // level of upright cells alone (their points over parts.post_min_height apart), across at most
  // parts.post_max_width of the vehicle, beside surfaces below it across more than that and rising
  // parts.post_min_height above their level, is posts standing above the dashboard (a roll cage's
  // A-pillars, a canopy's posts; issue 31: a real UTV's dashboard top came out 24 cm high on its
  // pillars): set aside for the level below.
  const auto level = [&](const std::vector<Cell>& of) {
    std::vector<float> heights;
    for (const Cell& c : of) heights.push_back(c.height);
    const auto upper =
        heights.begin() +
        static_cast<std::ptrdiff_t>(config.top_quantile * static_cast<double>(heights.size() - 1));
    std::nth_element(heights.begin(), upper, heights.end());
    return static_cast<double>(*upper);
  };
  const auto across = [&](const std::set<int>& rows) {
    return static_cast<double>(rows.size()) * top.resolution();
  };
  // The deepest run along x, in cells, of each row's cells in `of`.
  const auto depths = [](const std::vector<Cell>& of) {
    std::map<int, std::set<int>> cols;
    for (const Cell& c : of) cols[c.row].insert(c.col);
    std::map<int, int> deepest;
    for (const auto& [row, in_row] : cols) {
      int run = 0, best = 0, last = -2;
      for (const int col : in_row) {
        run = col == last + 1 ? run + 1 : 1;
        best = std::max(best, run);
        last = col;
      }
      deepest[row] = best;
    }
    return deepest;
  };
  double upper = level(cells), top_floor = 0;
  for (;;) {
    top_floor = upper - config.seat_tolerance;
    std::vector<Cell> below;
    // The rows of the top level's cells, and of the surfaces below it.
    std::set<int> top_rows, surface_rows;
    bool posts = true;
    for (const Cell& c : cells) {
      if (c.height >= top_floor) {
        posts = posts && c.upright;
        top_rows.insert(c.row);
      } else {
        below.push_back(c);
        if (!c.upright) surface_rows.insert(c.row);
      }
    }
    // Posts stand beside a surface wider than they are (a view that sees a strip of the dashboard
    // alone sees its face's top as narrow as a post) and well above it (a D435i's flying pixels
    // at the face's edge reach 7-15 cm above the top, on the G1 catalog sweep).
    const bool post_like = posts && across(top_rows) <= config.post_max_width &&
                           across(surface_rows) > config.post_max_width;
    // A rail (a grab bar's, a windscreen frame's) is a top level no deeper along x than
    // parts.rail_max_depth in any row, across from twice that to parts.rail_max_width, with a
    // wider surface of more cells parts.rail_min_height below it that reaches on beyond it (issue
    // 31: a grab bar lifted a UTV's dashboard top 13 cm). The top itself seen as a strip from
    // behind has nothing of the dashboard beyond it, and a face below it.
    std::vector<Cell> top_level;
    int surface_cells = 0;
    std::map<int, int> top_end, surface_end;  // per row, the farthest column toward the front
    const auto extend = [](std::map<int, int>& end, const Cell& c) {
      const auto [at, inserted] = end.emplace(c.row, c.col);
      if (!inserted) at->second = std::max(at->second, c.col);
    };
    for (const Cell& c : cells) {
      if (c.height >= top_floor) {
        top_level.push_back(c);
        extend(top_end, c);
      } else if (!c.upright) {
        ++surface_cells;
        extend(surface_end, c);
      }
    }
    bool rail_like = surface_cells > static_cast<int>(top_level.size()) &&
                     across(surface_rows) > across(top_rows) &&
                     across(top_rows) >= 2 * config.rail_max_depth &&
                     across(top_rows) <= config.rail_max_width;
    const int rail_cells = static_cast<int>(config.rail_max_depth / top.resolution());
    bool surface_beyond = false;
    for (const auto& [row, depth] : depths(top_level)) {
      rail_like = rail_like && depth <= rail_cells;
      const auto beyond = surface_end.find(row);
      surface_beyond |= beyond != surface_end.end() && beyond->second > top_end[row];
    }
    rail_like = rail_like && surface_beyond;
    // A raised part on the dashboard (a column's shroud, an instrument hump or binnacle) is a top
    // level of any cells across at most parts.hump_max_width, standing on a surface below it that
    // reaches on to both its sides, at least twice as wide as it (and wider than posts are), that
    // it rises parts.rail_min_height above (issue 31: a golf cart model's top came out on its
    // column's shroud, 89 mm high). A top seen across part of the width only, beside lower
    // surfaces on one side (a tyre in its well, a top hidden from a low sensor), is the top.
    const bool hump_like =
        !top_rows.empty() && !surface_rows.empty() && *surface_rows.begin() < *top_rows.begin() &&
        *surface_rows.rbegin() > *top_rows.rbegin() && across(top_rows) <= config.hump_max_width &&
        across(surface_rows) >= 2 * across(top_rows) &&
        across(surface_rows) > config.post_max_width;
    if (!post_like && !rail_like && !hump_like) break;
    const double under = level(below);
    if (upper - under < (post_like ? config.post_min_height : config.rail_min_height)) break;
    cells = std::move(below);
    upper = under;
  }
  std::vector<float> top_cells;
  for (const Cell& c : cells) {
    if (c.height >= top_floor) top_cells.push_back(c.height);
  }
  const double cells_top = *MedianOf(top_cells);
  // The floor ends where the dashboard begins.
  if (*rear < r.x_max) {
    r.x_max = *rear;
    floor.edges[1] = EdgeBound::kStructure;
    floor.complete = EdgesAreComplete(floor.edges);
  }
  out.status = PartStatus::kFound;
  out.rear_x = *rear;
  // Measured on the level cells' points where the top surface is seen, else the cells' highest
  // points (the face's top edge).
  out.top_z = LevelSurfaceHeight(points, top, *rear, front, r.y_min, r.y_max, top_floor, config)
                  .value_or(cells_top);
  out.confidence = ShareOfCells(top, *rear, front, r.y_min, r.y_max, raised);
  out.y_min = r.y_min;
  out.y_max = r.y_max;
  return out;
}

}  // namespace ingress::perception
