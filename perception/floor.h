// The floor a robot steps onto (DESIGN.md step 5; paper IV-A, Fig. 10), in a registered and trimmed
// view or the whole vehicle model, in the vehicle frame.
//
// 1. The floor-height slice z in [z_min, z_max] and a RANSAC horizontal plane in it (normal within
//    max_tilt of vertical), refitted by least squares: the floor's height. Ours: the slice reaches
//    twice the plane threshold past its bounds, or a floor at 0.40 m loses half its points to
//    noise and the chassis 4 cm below it wins. RANSAC samples only planes within sample_max_tilt
//    of level, on at most ransac_max_points of the slice (the inliers are then all of the slice's),
//    since a plane tilted by max_tilt through the floor and a sill beside it can hold more points
//    than the floor; the refit may tilt up to max_tilt, and is repeated on its own inliers until
//    they stay the same (refit_rounds).
// 2. Cells of cell_size over the vehicle rectangle, each one of: obstacle (a point between the
//    plane and `clearance` above it, such as a pedal or the seat's front face, or a point higher
//    than that with no floor seen under it, such as the dashboard or the cushion; the steering
//    wheel over a visible floor is not one), floor (a point on the plane), other (only points
//    below the plane: the chassis beside the floor), or empty (no point).
// 3. The floor rectangle with the vehicle's axes. The paper's search: full vehicle width on the
//    centreline, free (x_floor, l_floor), particle filter of 10 iterations. The paper's score
//    (N_in - N_out) / A is the same for every rectangle that holds only floor, so it cannot choose
//    the extent; ours counts N_in - N_out - free_weight x F_in cells (empty cells cost a little,
//    which makes the rectangle stop where the data stops: conservative); the paper's score of the
//    result is reported. Then (ours) each of the four edges moves to its best position
//    given the others, until none moves: the width and the centreline are measured, not assumed.
//    The edges start both from the particle filter's rectangle and from the box around every
//    floor cell (a strip of floor seen past the seat defeats the full-width search); the better
//    end stands.
// 4. What bounds each edge (the cells just beyond it): structure, missing data, or the vehicle's
//    own edge. A floor bounded by missing data anywhere is conservative, else complete.
// 5. Impingements: the points inside the rectangle from the plane threshold up to `clearance`
//    above the plane, clustered by their cells (connected within impingement_cluster), with
//    their boxes: pedals, cup holders, the column.
#ifndef INGRESS_PERCEPTION_FLOOR_H_
#define INGRESS_PERCEPTION_FLOOR_H_

#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "perception/config.h"
#include "perception/ground_plane.h"
#include "perception/part_status.h"

namespace ingress::perception {

// An axis-aligned rectangle in the vehicle frame's ground plane.
struct PartRectangle {
  double x_min = 0, x_max = 0, y_min = 0, y_max = 0;
  double Length() const { return x_max - x_min; }
  double Width() const { return y_max - y_min; }
  double CentreX() const { return (x_min + x_max) / 2; }
  double CentreY() const { return (y_min + y_max) / 2; }
};

// What lies just beyond an edge of the floor rectangle: something that is not floor, nothing
// measured (the floor may go on: the rectangle is conservative), the vehicle rectangle's own edge,
// or more floor (the edge stopped at floor.length_max or at a limit from another part).
enum class EdgeBound { kStructure, kMissingData, kVehicleEdge, kSearchLimit };
constexpr std::string_view EdgeBoundName(EdgeBound bound) {
  switch (bound) {
    case EdgeBound::kStructure:
      return "structure";
    case EdgeBound::kMissingData:
      return "missing data";
    case EdgeBound::kVehicleEdge:
      return "vehicle edge";
    case EdgeBound::kSearchLimit:
      return "search limit";
  }
  return "unknown";
}

struct FloorImpingement {
  PartBox box;
  int points = 0;
};

// The cells' classes (step 2), exposed for figures and tests.
enum class FloorCell : std::uint8_t { kEmpty, kFloor, kObstacle, kOther };

// A floor is complete when structure or the vehicle's edge bounds each of its edges, else
// conservative (bounded by missing data or the search's limit somewhere).
inline bool EdgesAreComplete(const std::array<EdgeBound, 4>& edges) {
  for (const EdgeBound e : edges) {
    if (e != EdgeBound::kStructure && e != EdgeBound::kVehicleEdge) return false;
  }
  return true;
}

struct FloorEstimate {
  PartStatus status = PartStatus::kNoData;
  std::string reason;  // why it is not found, or empty
  double height = 0;   // the plane's height at the rectangle's centre, m
  GroundPlane plane;
  int plane_inliers = 0;
  // m; the band about the plane whose points are floor: floor.ransac_threshold, or wider where
  // the floor's points spread wider (step 2).
  double band = 0;
  PartRectangle rectangle;
  double score = 0;            // the paper's (N_in - N_out) / A, in [-1, 1]
  double inlier_fraction = 0;  // floor cells / cells in the rectangle
  double confidence = 0;       // in [0, 1] (part_status.h)
  // Edges in the order x_min, x_max, y_min, y_max.
  std::array<EdgeBound, 4> edges{EdgeBound::kMissingData, EdgeBound::kMissingData,
                                 EdgeBound::kMissingData, EdgeBound::kMissingData};
  bool complete = false;  // every edge bounded by structure or the vehicle's edge
  std::vector<FloorImpingement> impingements;
  PartRectangle particle_filter;  // the paper's search before the edges move (full width)
  double particle_filter_objective = 0;
  int scores_evaluated = 0;
  // The cell grid of step 2 over the vehicle rectangle: cols x rows of cell_size from `origin`.
  Eigen::Vector2d grid_origin = Eigen::Vector2d::Zero();
  double grid_cell = 0;
  int grid_cols = 0, grid_rows = 0;
  std::vector<FloorCell> cells;  // row-major
};

// Optional limits from the other parts (the parts inform each other): the floor's
// x extent stays within [x_min, x_max] (e.g. behind the seat's front edge), and its plane is
// sought among the slice's points within height_tolerance of `height` (e.g. the floor the whole
// vehicle model has, for one of its views).
struct FloorLimits {
  std::optional<double> x_min, x_max;
  std::optional<double> height;
  double height_tolerance = 0;
};

// `points` are the vehicle's points in the vehicle frame (any height above the ground).
FloorEstimate FindFloor(const pcl::PointCloud<pcl::PointXYZ>& points, const VehicleExtent& vehicle,
                        const FloorConfig& config, std::uint64_t seed,
                        const FloorLimits& limits = {});

// The reference for tests: the best full-width rectangle over every (x_min, x_max) pair of cell
// edges within the length bounds, by the same objective as the particle filter. Returns the
// objective; `best` receives the rectangle. Needs the cells of a FloorEstimate.
double ExhaustiveFloorObjective(const FloorEstimate& estimate, const FloorConfig& config,
                                PartRectangle* best = nullptr);

}  // namespace ingress::perception

#endif  // INGRESS_PERCEPTION_FLOOR_H_
