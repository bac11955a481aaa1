#include "perception/dashboard.h"

#include <algorithm>
#include <cstddef>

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
  std::vector<float> heights;
  ForEachCellIn(top, *rear, front, r.y_min, r.y_max, [&](int col, int row) {
    if (top.has_data(col, row) && raised(top.at(col, row))) heights.push_back(top.at(col, row));
  });
  if (heights.empty()) {  // a band narrower than a cell misses the rise's own column
    out.status = PartStatus::kNoEvidence;
    out.reason = Format(
        "no cell within parts.band = %.2f m in front of the rise stands above the "
        "floor",
        config.band);
    return out;
  }
  // The top is the band's highest level: the raised cells near their parts.top_quantile, not the
  // lower ones (a tyre in its wheel well beside the dashboard, a face whose top is hidden).
  const auto upper =
      heights.begin() +
      static_cast<std::ptrdiff_t>(config.top_quantile * static_cast<double>(heights.size() - 1));
  std::nth_element(heights.begin(), upper, heights.end());
  const double top_floor = *upper - config.seat_tolerance;
  std::vector<float> top_cells;
  for (const float h : heights) {
    if (h >= top_floor) top_cells.push_back(h);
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
