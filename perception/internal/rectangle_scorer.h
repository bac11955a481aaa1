// The vehicle rectangle's score P = O_in - w (F_in + O_frame) (vehicle_rectangle.h, paper
// III-A): O(1) per hypothesis from one summed-area table per angle bin, and exact at any angle.
#ifndef INGRESS_PERCEPTION_INTERNAL_RECTANGLE_SCORER_H_
#define INGRESS_PERCEPTION_INTERNAL_RECTANGLE_SCORER_H_

#include <Eigen/Core>
#include <vector>

#include "core/result.h"
#include "perception/config.h"
#include "perception/heightmap.h"
#include "perception/internal/summed_area_table.h"
#include "perception/vehicle_rectangle.h"

namespace ingress::perception {

class RectangleScorer {
 public:
  // Fails when the heightmap holds no data.
  static Result<RectangleScorer> Build(const Heightmap& scene, const VehicleConfig& config);

  // P in square metres, the angle rounded to the nearest bin: O(1).
  double Score(const VehicleRectangle& r) const;
  // P in square metres at the exact angle, each occupied cell's centre tested: O(occupied).
  // `free_weight` replaces the configured w (the refinement uses its own).
  double ExactScore(const VehicleRectangle& r) const;
  double ExactScore(const VehicleRectangle& r, double free_weight) const;

  // The region with data: where the prior draws centres.
  GroundBox OccupiedExtent() const { return occupied_extent_; }
  double cell_size() const { return cell_; }
  int angle_bins() const { return static_cast<int>(tables_.size()); }
  double BinAngle(int bin) const;

 private:
  RectangleScorer() = default;
  double FromCounts(double area_in, double occupied_in, double occupied_outer,
                    double free_weight) const;

  VehicleConfig config_;
  double cell_ = 0;
  Eigen::Vector2d centre_;  // the pivot of every rotated grid
  double half_extent_ = 0;  // rotated grids span [-h, h]^2 around the pivot
  std::vector<SummedAreaTable> tables_;
  std::vector<Eigen::Vector2d> bin_directions_;  // (cos, sin) of each bin's angle
  std::vector<Eigen::Vector2d> occupied_;        // centres of occupied pooled cells
  GroundBox occupied_extent_;
};

}  // namespace ingress::perception

#endif  // INGRESS_PERCEPTION_INTERNAL_RECTANGLE_SCORER_H_
