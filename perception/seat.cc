#include "perception/seat.h"

#include <algorithm>
#include <cmath>

#include "core/format.h"
#include "perception/internal/cabin_profile.h"

namespace ingress::perception {
namespace {

// The seat's front edge: the first rise behind the floor, from parts.band inside its rear edge
// (at most from its middle) to parts.seat_gap behind it.
std::optional<double> SeatFrontEdge(const Heightmap& top, const FloorEstimate& floor,
                                    const PartsConfig& config, bool& saw_data) {
  const PartRectangle& r = floor.rectangle;
  return FirstRise(top, floor, std::min(r.x_min + config.band, r.CentreX()),
                   r.x_min - config.seat_gap, r.x_min, config, saw_data);
}

}  // namespace

SeatEstimate FindSeat(const pcl::PointCloud<pcl::PointXYZ>& points, const Heightmap& top,
                      FloorEstimate& floor, double vehicle_rear, const PartsConfig& config) {
  SeatEstimate out;
  if (floor.status != PartStatus::kFound) {
    out.reason = "needs the floor";
    return out;
  }
  bool saw_data = false;
  const std::optional<double> front = SeatFrontEdge(top, floor, config, saw_data);
  if (!front) {
    out.status = saw_data ? PartStatus::kNoEvidence : PartStatus::kNoData;
    out.reason = saw_data ? "nothing higher than the floor behind it"
                          : Format("no points within parts.seat_gap = %.2f m behind the floor",
                                   config.seat_gap);
    return out;
  }
  PartRectangle& r = floor.rectangle;
  const auto cushion = MedianHeight(top, *front - config.band, *front, r.y_min, r.y_max);
  if (!cushion || *cushion < floor.height + config.seat_tolerance) {
    out.status = PartStatus::kNoEvidence;
    out.reason = "the rise behind the floor is not a cushion";
    return out;
  }
  // The floor ends where the seat begins.
  if (*front > r.x_min) {
    r.x_min = *front;
    floor.edges[0] = EdgeBound::kStructure;
    floor.complete = EdgesAreComplete(floor.edges);
  }
  out.status = PartStatus::kFound;
  out.front_x = *front;
  // The top view's cells find the cushion; its points measure it.
  out.height = SurfaceHeight(points, *front - config.band, *front, r.y_min, r.y_max, *cushion,
                             config.seat_tolerance)
                   .value_or(*cushion);
  out.confidence = ShareOfCells(top, *front - config.band, *front, r.y_min, r.y_max, [&](float h) {
    return std::abs(h - *cushion) <= config.seat_tolerance;
  });
  // Follow the profile back, one column at a time, while it stays the cushion.
  const double step = top.resolution();
  const double stop = std::max(vehicle_rear, out.front_x - config.seat_depth_max);
  double last_cushion = out.front_x;
  for (double x = out.front_x - step; x >= stop; x -= step) {
    const auto h = MedianHeight(top, x, x + step, r.y_min, r.y_max);
    if (!h) continue;
    if (*h > *cushion + config.back_rise) {
      out.back_found = true;
      out.back_x = x + step;
      break;
    }
    if (std::abs(*h - *cushion) > config.seat_tolerance) break;
    last_cushion = x;
  }
  out.depth = out.front_x - (out.back_found ? out.back_x : last_cushion);
  return out;
}

}  // namespace ingress::perception
