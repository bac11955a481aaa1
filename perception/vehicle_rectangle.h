// The vehicle rectangle R = (x, y, theta, l, w) in the rectified scene heightmap (DESIGN.md step 3;
// paper III-A): the rectangle that best explains the occupied cells, scored
//   P = O_in - w (F_in + O_frame)
// with O the cells that hold data, F the cells without, "in" the rectangle and "frame" the band
// of frame_width around it (w = 0.5, 0.2 m in the paper). Front and back are not resolved here:
// theta is in [0, pi).
//
// Scoring is O(1): the occupancy grid (the heightmap OR-pooled to vehicle.cell_size) is resampled
// once per angle bin into a grid aligned with that angle, and a summed-area table over each makes
// any rectangle at that angle four lookups. A rectangle at theta + 90 deg is the same as one at
// theta with length and width swapped, so bins span [0, 90) deg.
//
// The search is the paper's particle filter (200 particles, 250 iterations, uniform prior,
// out-of-bounds hypotheses redrawn from the prior), then a local refinement on the exact score
// (continuous angle, each occupied cell tested) that fixes the binned angle and the coarse grid.
// An exhaustive search over the binned score is the reference for tests.
#ifndef INGRESS_PERCEPTION_VEHICLE_RECTANGLE_H_
#define INGRESS_PERCEPTION_VEHICLE_RECTANGLE_H_

#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include <Eigen/Geometry>
#include <cstdint>
#include <string>
#include <vector>

#include "core/result.h"
#include "perception/config.h"
#include "perception/heightmap.h"

namespace ingress::perception {

struct VehicleRectangle {
  double x = 0, y = 0;  // centre, m, in the rectified frame
  double theta = 0;     // rad in [0, pi): the length axis from +x
  double length = 0, width = 0;
};

// Whether the dimensions are inside the configured bounds on l, w and l/w.
bool WithinBounds(const VehicleRectangle& r, const VehicleConfig& config);

// The rectangle's rigid frame: vehicle frame (origin at the centre on the ground, +x along the
// length) to rectified frame.
Eigen::Isometry3d RectifiedFromVehicle(const VehicleRectangle& r);

struct VehicleSearch {
  VehicleRectangle rectangle;        // after the refinement
  double score = 0;                  // its exact P, m^2
  VehicleRectangle particle_filter;  // the particle filter's best, before refinement
  double particle_filter_score = 0;  // its binned P, m^2
  int scores_evaluated = 0;
};

// The paper's particle filter and the refinement. Deterministic for a seed.
Result<VehicleSearch> FindVehicleRectangle(const Heightmap& scene, const VehicleConfig& config,
                                           std::uint64_t seed);

// The reference: every rectangle on a grid of centres (step `position_step`), every
// `bin_stride`-th angle bin, lengths and widths in steps of `size_step` within the bounds, scored
// by the binned score. Returns the best and its score.
struct ExhaustiveSteps {
  double position_step = 0.1;
  int bin_stride = 2;
  double size_step = 0.05;
};
Result<VehicleSearch> ExhaustiveVehicleSearch(const Heightmap& scene, const VehicleConfig& config,
                                              const ExhaustiveSteps& steps);

// The paper's Fig. 4(b): the scene heightmap resampled in the vehicle frame over the rectangle
// (cells of the scene's resolution, +x along the length).
Heightmap VehicleHeightmap(const Heightmap& scene, const VehicleRectangle& r);

// The points inside the rectangle (any height), in the rectified frame.
pcl::PointCloud<pcl::PointXYZ> TrimToRectangle(const pcl::PointCloud<pcl::PointXYZ>& rectified,
                                               const VehicleRectangle& r);

}  // namespace ingress::perception

#endif  // INGRESS_PERCEPTION_VEHICLE_RECTANGLE_H_
