#include "perception/vehicle_parts.h"

#include <pcl/common/point_tests.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <utility>

#include "core/format.h"
#include "core/stopwatch.h"

namespace ingress::perception {
namespace {

// Votes for "the search frame's +x is the front" (see the header).
constexpr int kWheelLeanVotes = 2, kFloorVotes = 1, kWheelPositionVotes = 1;

Heightmap TurnAround(const Heightmap& map) {
  const Eigen::Vector2d size(map.cols() * map.resolution(), map.rows() * map.resolution());
  Heightmap out(-(map.origin() + size), map.resolution(), map.cols(), map.rows());
  for (int row = 0; row < map.rows(); ++row) {
    for (int col = 0; col < map.cols(); ++col) {
      out.at(map.cols() - 1 - col, map.rows() - 1 - row) = map.at(col, row);
    }
  }
  return out;
}

PartBox TurnAround(const PartBox& box) {
  return {{-box.max.x(), -box.max.y(), box.min.z()}, {-box.min.x(), -box.min.y(), box.max.z()}};
}

PartRectangle TurnAround(const PartRectangle& r) {
  return {-r.x_max, -r.x_min, -r.y_max, -r.y_min};
}

Eigen::Vector3d TurnAround(const Eigen::Vector3d& v) { return {-v.x(), -v.y(), v.z()}; }

void DecideFront(const FloorEstimate& floor, const SteeringWheelEstimate& wheel,
                 const PartsConfig& config, VehicleParts& out) {
  std::string evidence;
  auto vote = [&](int votes, const std::string& why) {
    out.front_votes += votes;
    out.front_votes_cast += std::abs(votes);
    evidence += (evidence.empty() ? "" : "; ") + why + Format(" (%+.0f)", votes);
  };
  if (wheel.status == PartStatus::kFound && wheel.fitted) {
    const double lean = std::asin(std::min(1.0, wheel.normal.head<2>().norm()));
    if (lean >= config.min_lean) {
      const int sign = wheel.normal.x() < 0 ? 1 : -1;
      vote(sign * kWheelLeanVotes,
           std::string("the wheel faces ") + (sign > 0 ? "-x" : "+x") + " (toward the driver)");
    }
  }
  if (floor.status == PartStatus::kFound && floor.rectangle.CentreX() != 0) {
    const int sign = floor.rectangle.CentreX() > 0 ? 1 : -1;
    vote(sign * kFloorVotes, std::string("the floor lies at ") + (sign > 0 ? "+x" : "-x"));
  }
  if (wheel.status == PartStatus::kFound && wheel.centre.x() != 0) {
    const int sign = wheel.centre.x() > 0 ? 1 : -1;
    vote(sign * kWheelPositionVotes, std::string("the wheel lies at ") + (sign > 0 ? "+x" : "-x"));
  }
  out.flipped = out.front_votes < 0;
  if (out.front_votes_cast == 0) {
    out.front_status = FrontStatus::kNoCues;
    out.front_evidence = "no floor and no wheel";
  } else if (out.front_votes == 0) {
    out.front_status = FrontStatus::kTied;
    out.front_evidence =
        Format("the votes cancelled (%.0f for +x, %.0f for -x): ", out.front_votes_cast / 2,
               out.front_votes_cast / 2) +
        evidence;
  } else {
    out.front_status = FrontStatus::kVoted;
    out.front_evidence = evidence;
  }
}

// The per-cell highest point over the vehicle, for the seat and dashboard profiles.
Heightmap TopView(const pcl::PointCloud<pcl::PointXYZ>& points, const VehicleExtent& vehicle,
                  double cell) {
  const int cols = std::max(1, static_cast<int>(std::ceil(vehicle.length / cell)));
  const int rows = std::max(1, static_cast<int>(std::ceil(vehicle.width / cell)));
  Heightmap map({-cols * cell / 2, -rows * cell / 2}, cell, cols, rows);
  for (const auto& p : points) {
    if (pcl::isFinite(p)) map.Insert(p.x, p.y, p.z);
  }
  return map;
}

// Calls visit(col, row) for every cell whose centre lies in x in [x0, x1), y in [y0, y1].
template <typename Visit>
void ForEachCellIn(const Heightmap& map, double x0, double x1, double y0, double y1, Visit visit) {
  for (int row = 0; row < map.rows(); ++row) {
    for (int col = 0; col < map.cols(); ++col) {
      const Eigen::Vector2d c = map.CellCenter(col, row);
      if (c.x() >= x0 && c.x() < x1 && c.y() >= y0 && c.y() <= y1) visit(col, row);
    }
  }
}

// The upper median of `values` (reordered); nothing when there are none.
std::optional<double> MedianOf(std::vector<float>& values) {
  if (values.empty()) return std::nullopt;
  std::nth_element(values.begin(), values.begin() + values.size() / 2, values.end());
  return values[values.size() / 2];
}

// The median of the highest points over x in [x0, x1), y in [y0, y1]; nothing when no cell has
// data.
std::optional<double> MedianHeight(const Heightmap& map, double x0, double x1, double y0,
                                   double y1) {
  std::vector<float> heights;
  ForEachCellIn(map, x0, x1, y0, y1, [&](int col, int row) {
    if (map.has_data(col, row)) heights.push_back(map.at(col, row));
  });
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

// The median height of the points over x in [x0, x1), y in [y0, y1] in the top view's cells that
// are level and high: at least parts.level_min_points points, their 10th to 90th percentile
// within parts.level_spread, the lowest tenth at or above `floor_of_surface`. A horizontal
// surface's height, which neither a face below its edge (every height in one cell) nor its cells'
// highest points (lifted by the noise) give; nothing when no cell is level.
std::optional<double> LevelSurfaceHeight(const pcl::PointCloud<pcl::PointXYZ>& points,
                                         const Heightmap& top, double x0, double x1, double y0,
                                         double y1, double floor_of_surface,
                                         const PartsConfig& config) {
  std::vector<std::vector<float>> cells(top.cell_count());
  for (const auto& p : points) {
    if (!(p.x >= x0 && p.x < x1 && p.y >= y0 && p.y <= y1)) continue;
    if (const auto cell = top.CellAt(p.x, p.y)) {
      const std::size_t row = static_cast<std::size_t>(cell->row);
      cells[row * static_cast<std::size_t>(top.cols()) + static_cast<std::size_t>(cell->col)]
          .push_back(p.z);
    }
  }
  std::vector<float> level;
  for (std::vector<float>& z : cells) {
    if (z.size() < static_cast<std::size_t>(config.level_min_points)) continue;
    std::sort(z.begin(), z.end());
    const float p10 = z[(z.size() - 1) / 10], p90 = z[(z.size() - 1) * 9 / 10];
    if (p90 - p10 <= config.level_spread && p10 >= floor_of_surface) {
      level.insert(level.end(), z.begin(), z.end());
    }
  }
  return MedianOf(level);
}

// The share of the cells over x in [x0, x1), y in [y0, y1] that hold data and pass `keep`.
template <typename Keep>
double ShareOfCells(const Heightmap& map, double x0, double x1, double y0, double y1, Keep keep) {
  int cells = 0, kept = 0;
  ForEachCellIn(map, x0, x1, y0, y1, [&](int col, int row) {
    ++cells;
    kept += map.has_data(col, row) && keep(map.at(col, row));
  });
  return cells == 0 ? 0.0 : static_cast<double>(kept) / cells;
}

// The first column of the top view, one cell wide across the floor's width, whose median top
// rises parts.seat_tolerance above the floor and stays above it, or unseen, for parts.rise_depth
// beyond (a wall and what it holds up, not a pedal on the floor), scanning from x_begin toward
// x_end one cell at a time (across missing data: an edge bounded by a gap in the data still finds
// the part beyond it): the column's boundary on the floor's side. `saw_data` says whether a column
// past the floor's `edge` held data. Nothing when the profile stays level or holds no data.
std::optional<double> FirstRise(const Heightmap& top, const FloorEstimate& floor, double x_begin,
                                double x_end, double edge, const PartsConfig& config,
                                bool& saw_data) {
  const PartRectangle& r = floor.rectangle;
  const double step = top.resolution();
  const double direction = x_end > x_begin ? 1.0 : -1.0;
  // The column from x one cell onward, in the scan's direction.
  const auto column = [&](double x) {
    const double far_side = x + direction * step;
    return MedianHeight(top, std::min(x, far_side), std::max(x, far_side), r.y_min, r.y_max);
  };
  const auto rises = [&](double h) { return h > floor.height + config.seat_tolerance; };
  const int hold = static_cast<int>(std::lround(config.rise_depth / step));
  saw_data = false;
  for (double x = x_begin; (x_end - x) * direction > 0; x += direction * step) {
    const auto h = column(x);
    if (!h) continue;
    saw_data = saw_data || (x - edge) * direction >= 0;
    if (!rises(*h)) continue;
    bool holds = true;
    for (int k = 1; k <= hold && holds; ++k) {
      const auto beyond = column(x + direction * k * step);
      holds = !beyond || rises(*beyond);
    }
    if (holds) return x;
  }
  return std::nullopt;
}

// The dashboard (issue 7, 3(b) and (g)): its rear face is the first rise in front of the floor,
// sought from parts.band inside the floor's front edge (at most from its middle, so that a short
// floor's scan does not start on the seat) to parts.dashboard_gap beyond it; a floor reaching
// past it is cut back to it. Its top is the highest level of the band in front of the face,
// measured on its points where they lie level.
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

// The seat's front edge (issue 7, 3(g): the seat bounds the floor): the first rise behind the
// floor, from parts.band inside its rear edge (at most from its middle) to parts.seat_gap behind
// it.
std::optional<double> SeatFrontEdge(const Heightmap& top, const FloorEstimate& floor,
                                    const PartsConfig& config, bool& saw_data) {
  const PartRectangle& r = floor.rectangle;
  return FirstRise(top, floor, std::min(r.x_min + config.band, r.CentreX()),
                   r.x_min - config.seat_gap, r.x_min, config, saw_data);
}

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

// Pedals (issue 7, 3(c) and (g)): the floor's impingements at its front edge, and when the
// wheel's place across the vehicle is known (`wheel_y`), under it: within
// parts.pedal_lateral_reach of the wheel's centre.
PedalsEstimate FindPedals(const Heightmap& top, const FloorEstimate& floor,
                          std::optional<double> wheel_y, const PartsConfig& config) {
  PedalsEstimate out;
  if (floor.status != PartStatus::kFound) {
    out.reason = "needs the floor";
    return out;
  }
  const double reach = config.pedal_lateral_reach;
  for (const FloorImpingement& i : floor.impingements) {
    const double y = (i.box.min.y() + i.box.max.y()) / 2;
    if (i.box.max.x() >= floor.rectangle.x_max - config.pedal_zone &&
        i.box.max.z() - floor.height <= config.pedal_height_max &&
        (!wheel_y || std::abs(y - *wheel_y) <= reach)) {
      out.pedals.push_back(i.box);
    }
  }
  std::sort(out.pedals.begin(), out.pedals.end(),
            [](const PartBox& a, const PartBox& b) { return a.min.y() < b.min.y(); });
  out.status = out.pedals.empty() ? PartStatus::kNoEvidence : PartStatus::kFound;
  if (!out.pedals.empty()) {
    const PartRectangle& r = floor.rectangle;
    const double y0 = wheel_y ? std::max(r.y_min, *wheel_y - reach) : r.y_min;
    const double y1 = wheel_y ? std::min(r.y_max, *wheel_y + reach) : r.y_max;
    out.confidence =
        ShareOfCells(top, r.x_max - config.pedal_zone, r.x_max, y0, y1, [](float) { return true; });
  }
  if (out.pedals.empty()) {
    out.reason = wheel_y ? "no impingement at the floor's front edge under the wheel"
                         : "no impingement at the floor's front edge";
  }
  return out;
}

// Where the pedals are sought across the vehicle, in the resolved frame: under the view's wheel,
// else under the model's (a view that misses the wheel may still see the floor's front, and
// every impingement across it would be a pedal); nothing when neither has one.
std::optional<double> PedalsWheelY(const VehicleParts& view, const VehicleParts* model,
                                   double model_sign) {
  if (view.wheel.status == PartStatus::kFound) return view.wheel.centre.y();
  if (!model || model->wheel.status != PartStatus::kFound) return std::nullopt;
  const double search_y = model_sign * model->wheel.centre.y();
  return view.flipped ? -search_y : search_y;
}

// Where the model has its parts, in the view's search frame (`sign` -1 when the model's resolved
// frame is turned around from it): a few places on each part's surface.
std::vector<Eigen::Vector3d> FloorPlaces(const FloorEstimate& f, double sign) {
  std::vector<Eigen::Vector3d> places;
  const PartRectangle& r = f.rectangle;
  for (int i = 0; i < 4; ++i) {
    for (int j = 0; j < 4; ++j) {
      const double x = r.x_min + (r.x_max - r.x_min) * (i + 0.5) / 4;
      const double y = r.y_min + (r.y_max - r.y_min) * (j + 0.5) / 4;
      places.emplace_back(sign * x, sign * y, f.height);
    }
  }
  return places;
}

std::vector<Eigen::Vector3d> RimPlaces(const SteeringWheelEstimate& w, double sign) {
  const auto [up, side] = PlaneAxes(w.normal);
  std::vector<Eigen::Vector3d> places;
  for (int k = 0; k < 12; ++k) {
    const double t = 2 * std::numbers::pi * k / 12;
    const Eigen::Vector3d p = w.centre + w.radius * (std::cos(t) * up + std::sin(t) * side);
    places.emplace_back(sign * p.x(), sign * p.y(), p.z());
  }
  return places;
}

std::vector<Eigen::Vector3d> BoxPlaces(double x0, double x1, double y0, double y1, double z,
                                       double sign) {
  std::vector<Eigen::Vector3d> places;
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) {
      places.emplace_back(sign * (x0 + (x1 - x0) * (i + 0.5) / 3),
                          sign * (y0 + (y1 - y0) * (j + 0.5) / 3), z);
    }
  }
  return places;
}

// A missing part whose places are mostly out of view or occluded says so, keeping what the
// detector said after it.
template <typename Estimate>
void ExplainMissing(const DirectionMap& map, const std::vector<Eigen::Vector3d>& places,
                    Estimate& part) {
  if (part.status == PartStatus::kFound) return;
  if (const auto why = map.WhyMissing(places)) {
    part.status = *why;
    part.reason = std::string("where the vehicle model has it is ") +
                  std::string(PartStatusName(*why)) + " from this view" +
                  (part.reason.empty() ? "" : "; " + part.reason);
  }
}

}  // namespace

void TurnAround(FloorEstimate& floor) {
  floor.plane.normal = TurnAround(floor.plane.normal);
  floor.rectangle = TurnAround(floor.rectangle);
  floor.particle_filter = TurnAround(floor.particle_filter);
  std::swap(floor.edges[0], floor.edges[1]);
  std::swap(floor.edges[2], floor.edges[3]);
  for (FloorImpingement& i : floor.impingements) i.box = TurnAround(i.box);
  const Eigen::Vector2d size(floor.grid_cols * floor.grid_cell, floor.grid_rows * floor.grid_cell);
  floor.grid_origin = -(floor.grid_origin + size);
  std::reverse(floor.cells.begin(), floor.cells.end());  // row-major: 180 deg is a reversal
}

void TurnAround(SteeringWheelEstimate& wheel) {
  wheel.footprint.x = -wheel.footprint.x;
  wheel.footprint.y = -wheel.footprint.y;
  wheel.centre = TurnAround(wheel.centre);
  wheel.normal = TurnAround(wheel.normal);
  wheel.slice = TurnAround(wheel.slice);
}

VehicleParts FindVehicleParts(const pcl::PointCloud<pcl::PointXYZ>& points,
                              const VehicleExtent& vehicle, const Config& config,
                              const VehicleParts* model, const ViewSensor* sensor) {
  VehicleParts out;
  Clock::time_point start = Clock::now();
  // The model's parts in this search frame (they are reported in the resolved one).
  const double model_sign = model && model->flipped ? -1.0 : 1.0;
  const double reach = config.parts.model_reach;
  FloorLimits floor_limits;
  if (model && model->floor.status == PartStatus::kFound) {
    const PartRectangle& r = model->floor.rectangle;
    floor_limits.x_min = std::min(model_sign * r.x_min, model_sign * r.x_max) - reach;
    floor_limits.x_max = std::max(model_sign * r.x_min, model_sign * r.x_max) + reach;
    floor_limits.height = model->floor.height;
    floor_limits.height_tolerance = config.parts.model_height_reach;
  }
  out.floor = FindFloor(points, vehicle, config.floor, config.seed, floor_limits);
  out.timing.floor_ms = MillisecondsSince(start);

  // The wheel stands over the floor (issue 7, 3(g)): search its centre over the floor's x range,
  // widened by parts.wheel_reach for a floor seen in part, when there is a floor.
  start = Clock::now();
  WheelLimits limits;
  if (model && model->wheel.status == PartStatus::kFound) {
    const Eigen::Vector3d& c = model->wheel.centre;
    limits.x_min = model_sign * c.x() - reach, limits.x_max = model_sign * c.x() + reach;
    limits.y_min = model_sign * c.y() - reach, limits.y_max = model_sign * c.y() + reach;
  } else if (out.floor.status == PartStatus::kFound) {
    limits.x_min = out.floor.rectangle.x_min - config.parts.wheel_reach;
    limits.x_max = out.floor.rectangle.x_max + config.parts.wheel_reach;
  }
  out.wheel =
      FindSteeringWheel(points, vehicle, config.wheel, config.seed, limits,
                        sensor ? std::optional<Eigen::Vector3d>(sensor->origin) : std::nullopt);
  out.timing.wheel_ms = MillisecondsSince(start);

  start = Clock::now();
  if (model && model->front_resolved()) {
    // The model's votes (its search frame is this one: the vehicle rectangle's).
    out.front_status = FrontStatus::kFromModel;
    out.front_votes = model->front_votes;
    out.front_votes_cast = model->front_votes_cast;
    out.flipped = model->flipped;
    out.front_evidence = "from the vehicle model";
  } else {
    DecideFront(out.floor, out.wheel, config.parts, out);
  }
  if (out.flipped) {
    TurnAround(out.floor);
    TurnAround(out.wheel);
  }
  pcl::PointCloud<pcl::PointXYZ> resolved;
  const pcl::PointCloud<pcl::PointXYZ>* frame = &points;
  if (out.flipped) {
    resolved.reserve(points.size());
    for (const auto& p : points) resolved.push_back(pcl::PointXYZ(-p.x, -p.y, p.z));
    frame = &resolved;
  }
  if (out.front_resolved()) {
    const Heightmap top = TopView(*frame, vehicle, config.floor.cell_size);
    out.seat = FindSeat(*frame, top, out.floor, -vehicle.length / 2, config.parts);
    out.dashboard = FindDashboard(*frame, top, out.floor, config.parts);
    out.pedals = FindPedals(top, out.floor, PedalsWheelY(out, model, model_sign), config.parts);
    if (out.wheel.status == PartStatus::kFound &&
        std::abs(out.wheel.centre.y()) >= config.parts.min_offset) {
      out.driver_side = out.wheel.centre.y() > 0 ? DriverSide::kLeft : DriverSide::kRight;
    }
  } else {
    const std::string why = "front and back are not resolved (" + out.front_evidence + ")";
    out.dashboard.reason = out.seat.reason = out.pedals.reason = why;
  }
  out.entry_side = out.driver_side;  // the robot climbs in on the driver's side

  if (model && sensor) {
    const DirectionMap map(*sensor, config.parts.visibility_bin, config.parts.visibility_margin);
    // The model's parts are in its resolved frame; the view's sensor in this search frame.
    if (model->floor.status == PartStatus::kFound) {
      const std::vector<Eigen::Vector3d> floor = FloorPlaces(model->floor, model_sign);
      ExplainMissing(map, floor, out.floor);
      ExplainMissing(map, floor, out.pedals);  // the pedals stand on the floor's front
    }
    if (model->wheel.status == PartStatus::kFound) {
      ExplainMissing(map, RimPlaces(model->wheel, model_sign), out.wheel);
    }
    if (const SeatEstimate& s = model->seat; s.status == PartStatus::kFound) {
      const PartRectangle& r = model->floor.rectangle;
      ExplainMissing(map,
                     BoxPlaces(s.front_x - std::min(s.depth, config.parts.band), s.front_x, r.y_min,
                               r.y_max, s.height, model_sign),
                     out.seat);
    }
    if (const DashboardEstimate& d = model->dashboard; d.status == PartStatus::kFound) {
      ExplainMissing(
          map,
          BoxPlaces(d.rear_x, d.rear_x + config.parts.band, d.y_min, d.y_max, d.top_z, model_sign),
          out.dashboard);
    }
  }
  out.timing.rest_ms = MillisecondsSince(start);
  return out;
}

}  // namespace ingress::perception
