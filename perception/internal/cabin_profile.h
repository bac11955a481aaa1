// The cabin's height profile in the vehicle rectangle's frame: the per-cell top view over the
// vehicle and the medians the seat, the dashboard and the pedals are measured with.
#ifndef INGRESS_PERCEPTION_INTERNAL_CABIN_PROFILE_H_
#define INGRESS_PERCEPTION_INTERNAL_CABIN_PROFILE_H_

#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include <optional>
#include <vector>

#include "perception/config.h"
#include "perception/floor.h"
#include "perception/heightmap.h"
#include "perception/part_status.h"

namespace ingress::perception {

// The per-cell highest point over the vehicle under the cab's roof (parts.ceiling_gap,
// ceiling_min_height), for the seat and dashboard profiles; a cell that sees only the roof holds
// no data.
Heightmap TopView(const pcl::PointCloud<pcl::PointXYZ>& points, const VehicleExtent& vehicle,
                  double cell, const PartsConfig& config);

// The upper median of `values` (reordered); nothing when there are none.
std::optional<double> MedianOf(std::vector<float>& values);

// The median of the highest points over x in [x0, x1), y in [y0, y1]; nothing when no cell has
// data.
std::optional<double> MedianHeight(const Heightmap& map, double x0, double x1, double y0,
                                   double y1);

// The median height of the points over x in [x0, x1), y in [y0, y1] that lie within `tolerance`
// of `around`: a level surface's height, which the median of its cells' highest points is not.
// The highest of a cell's many noisy points stands above the surface (on the accuracy suite's
// Xtion views, by 5-6 mm at a cushion).
std::optional<double> SurfaceHeight(const pcl::PointCloud<pcl::PointXYZ>& points, double x0,
                                    double x1, double y0, double y1, double around,
                                    double tolerance);

// The median height of the points over x in [x0, x1), y in [y0, y1] in the top view's cells that
// are level and high: at least parts.level_min_points points, their 10th to 90th percentile
// within parts.level_spread, the lowest tenth at or above `floor_of_surface`. A horizontal
// surface's height, which neither a face below its edge (every height in one cell) nor its cells'
// highest points (lifted by the noise) give; nothing when no cell is level.
std::optional<double> LevelSurfaceHeight(const pcl::PointCloud<pcl::PointXYZ>& points,
                                         const Heightmap& top, double x0, double x1, double y0,
                                         double y1, double floor_of_surface,
                                         const PartsConfig& config);

// How far up each cell of the top view (row-major) over x in [x0, x1), y in [y0, y1] reaches: its
// points' 10th to 90th percentile apart; NaN with fewer than parts.level_min_points points.
std::vector<float> CellSpreads(const pcl::PointCloud<pcl::PointXYZ>& points, const Heightmap& top,
                               double x0, double x1, double y0, double y1,
                               const PartsConfig& config);

// Where the floor ends at a part rising from it (the seat's cushion behind, the dashboard's face in
// front), scanning from x_begin toward x_end one top-view cell at a time: each row across the
// floor's width rises where its top first stands parts.seat_tolerance above the floor and stays
// raised, or unseen, or in a column with parts.rise_hold_share of its cells higher than a pedal,
// for parts.rise_depth beyond (a wall and what it holds up, not a pedal on the floor); the edge is
// the median over the rows, a row that stays level past it counting as rising beyond the scan.
// The result is the rising column's boundary on the floor's side. `saw_data` says whether a
// column past the floor's `edge` held data. Nothing when the profile stays level or holds no data.
std::optional<double> FirstRise(const Heightmap& top, const FloorEstimate& floor, double x_begin,
                                double x_end, double edge, const PartsConfig& config,
                                bool& saw_data);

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

}  // namespace ingress::perception

#endif  // INGRESS_PERCEPTION_INTERNAL_CABIN_PROFILE_H_
