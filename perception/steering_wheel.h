// The steering wheel (DESIGN.md step 6; paper IV-B, Fig. 11), in a registered and trimmed view or
// the whole vehicle model, in the vehicle frame.
//
// A hypothesis (x, y, r, phi) is a circle of radius r on a plane tilted phi from the ground; seen
// from above it is an ellipse with semi-axes r cos(phi) along x and r along y, whose bounding
// rectangle is 2 r cos(phi) by 2 r (the paper's R_sw). On the heightmap of the wheel-height slice,
// N points on the ellipse are paired with points contrast_offset outside it; a pair counts for the
// wheel (N_in) when the inside is at least height_contrast higher than the outside or the outside
// has no data, against it (N_out) when they are about the same height, and not at all when the
// inside has no data. P = (N_in - N_out) / N. Ours (wheel.ridge_test, on by default): the rim
// sample must stand above the point as far inside the ellipse as well, or a steep face such as a
// seat back scores like a rim (measured: P = 0.70 on the golf cart's seat back). The paper's
// particle filter (200 iterations) finds the best hypothesis; a pattern search polishes it; P below
// min_score is no wheel.
//
// Then (ours) the rim in 3-D: a torus (torus_fit.h) started on the rim's evidence (the samples
// that voted for the wheel, at their cells' heights, leaning the way they say) is fitted to the
// slice's points near that start, which gives the centre, the plane's normal, the radius and the
// tube radius off the grid; for one view's points, by their depth below the surface their rays from
// the sensor enter, not by their distance to the nearest surface. The normal is reported pointing
// up; its horizontal part points toward the driver (the rim's front edge is the higher one), which
// is what tells front from back.
//
// Then (ours) the spokes, so a hand can grip between them: the slice's points in the
// fitted rim's plane between the hub and the tube, binned by their direction in the plane; each
// well-filled bin that is the fullest within wheel.spoke_separation is a spoke, its angle the
// principal axis of its points, which must lie as a rod to the hub (wheel.spoke_max_width and
// spoke_max_offset). The angles are the wheel's own (from its normal), so they do not
// change when the vehicle frame is turned around.
#ifndef INGRESS_PERCEPTION_STEERING_WHEEL_H_
#define INGRESS_PERCEPTION_STEERING_WHEEL_H_

#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include <Eigen/Core>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "perception/config.h"
#include "perception/heightmap.h"
#include "perception/part_status.h"

namespace ingress::perception {

struct WheelHypothesis {
  double x = 0, y = 0;  // centre of the footprint ellipse, m
  double radius = 0;    // m
  double tilt = 0;      // rad, phi
};

struct SteeringWheelEstimate {
  PartStatus status = PartStatus::kNoData;
  std::string reason;
  WheelHypothesis footprint;  // the search's best
  double score = 0;           // its P
  double confidence = 0;      // in [0, 1] (part_status.h)
  // The 3-D rim (when fitted; else the footprint's circle at the height and lean its rim's
  // evidence gives).
  bool fitted = false;
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();
  Eigen::Vector3d normal = Eigen::Vector3d::UnitZ();  // unit, pointing up
  double radius = 0;
  double tilt = 0;         // rad: the plane from the ground
  double tube_radius = 0;  // 0 when not fitted
  // The spokes seen (fitted rims only), ascending: rad in the rim's plane from its 12 o'clock
  // (the in-plane direction pointing up, i.e. forward, away from the driver) toward +y, as the
  // vehicle models' truth gives them. Empty when none is seen.
  std::vector<double> spoke_angles;
  int fit_points = 0;
  double fit_rms = 0;
  int scores_evaluated = 0;
  struct Timing {
    double slice_ms = 0, search_ms = 0, fit_ms = 0;
  } timing;
  Heightmap slice{{0, 0}, 1, 0, 0};  // the wheel-height slice's heightmap (paper Fig. 11)
};

// The rim plane's axes for a wheel `normal` that points up (not vertical): `up` is 12 o'clock, the
// in-plane direction pointing up (forward, away from the driver), `side` the direction at 90 deg
// from it (+y for a wheel facing -x); spoke angles run from `up` toward `side`.
struct WheelPlaneAxes {
  Eigen::Vector3d up, side;
};
WheelPlaneAxes PlaneAxes(const Eigen::Vector3d& normal);

// Optional limits from the other parts: the footprint's centre within [x_min, x_max] (e.g. over
// the floor) and [y_min, y_max] (e.g. near where the whole vehicle model has its wheel).
struct WheelLimits {
  std::optional<double> x_min, x_max, y_min, y_max;
  std::optional<double> tilt_min, tilt_max;  // rad, within wheel.tilt_min .. tilt_max
};

// `points` are the vehicle's points in the vehicle frame. `viewpoint` is where the sensor stood,
// in that frame, when they are one view's: the rim is then fitted from it, by each point's depth
// below the surface its ray enters (wheel.fit_along_rays).
SteeringWheelEstimate FindSteeringWheel(
    const pcl::PointCloud<pcl::PointXYZ>& points, const VehicleExtent& vehicle,
    const WheelConfig& config, std::uint64_t seed, const WheelLimits& limits = {},
    const std::optional<Eigen::Vector3d>& viewpoint = std::nullopt);

// P of hypotheses on one slice heightmap. Keeps references to both arguments.
class WheelScorer {
 public:
  WheelScorer(const Heightmap& slice, const WheelConfig& config);
  double Score(const WheelHypothesis& h) const;
  // The ellipse's samples that vote for the wheel, as (x, y, the slice's height there): the rim's
  // evidence, each the highest point of its cell.
  std::vector<Eigen::Vector3d> RimEvidence(const WheelHypothesis& h) const;

 private:
  struct Ellipse {
    double a, b, inverse_a, inverse_b;  // semi-axes along x and y
  };
  static Ellipse EllipseOf(const WheelHypothesis& h);
  int Vote(const WheelHypothesis& h, const Ellipse& e, const Eigen::Vector2d& d, float& rim) const;
  float HeightAt(double x, double y) const;
  const Heightmap& slice_;
  const WheelConfig& config_;
  double cells_per_metre_, origin_x_, origin_y_;
  double cols_, rows_;
  std::vector<Eigen::Vector2d> directions_;  // (cos t, sin t) of the N samples
};

}  // namespace ingress::perception

#endif  // INGRESS_PERCEPTION_STEERING_WHEEL_H_
