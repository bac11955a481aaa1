// The pedals, in the frame where +x is the front (ours; the paper finds no pedals).
//
// A pedal is a pad standing over the floor's front zone (parts.pedal_zone behind its front edge,
// and parts.pedal_forward ahead of it, under a dashboard's lip) that the floor holds up or an arm
// holds from above: the points over the floor's plane by more than its band and at most
// parts.pedal_height_max, clustered on the floor's cells. Cells that also hold points up to
// parts.pedal_above higher are no pad's: something goes on upward there (a cage's pillar, a bottle
// hanging under the dashboard; a pedal's arm is a rod over a cell or two of its pad). Nothing is a
// pad at or beyond the wall ahead, the first column where most cells stand from a pad's height on
// upward (the dashboard's face, the footwell's; a lip's face hanging over the pads is none). A pad
// stands parts.pedal_stand_out out of the surface it is seen against across the vehicle (the
// floor, a kick panel, the footwell's wall, which keep their height across). A cluster wider than
// a pad is split where it thins out (parts.pedal_split_share: two pads joined by a laser's mixed
// pixels). A cluster is a pad when it is small enough along x and across (parts.pedal_max_depth,
// pedal_max_width: not a console running back along the floor, not a jacket), large enough
// (parts.pedal_min_area: not a strand of stray points in a cell), and seen whole, clear of the
// zone's sides (not a fender's arch rising in the cab's corner). When the wheel's place across
// the vehicle is known, the pads lie within parts.pedal_lateral_reach of its centre.
//
// A view that sees the floor in part (its rectangle stops short of the front or the sides) seeks
// the pedals over the vehicle model's floor instead, measured from the view's own floor plane.
#ifndef INGRESS_PERCEPTION_PEDALS_H_
#define INGRESS_PERCEPTION_PEDALS_H_

#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include <optional>
#include <string>
#include <vector>

#include "perception/config.h"
#include "perception/floor.h"
#include "perception/heightmap.h"
#include "perception/part_status.h"

namespace ingress::perception {

struct PedalsEstimate {
  PartStatus status = PartStatus::kNotSearched;
  std::string reason;
  double confidence = 0;        // in [0, 1] (part_status.h)
  std::vector<PartBox> pedals;  // ordered by y
};

// Where else the pedals are sought: the model's floor rectangle (in the frame of `points`), and
// the wheel's centre across the vehicle.
struct PedalSearch {
  std::optional<PartRectangle> model_floor;
  std::optional<double> wheel_y;
};

// `points` are the vehicle's points in the resolved frame, `top` its top view (cabin_profile.h),
// `floor` the floor found in them.
PedalsEstimate FindPedals(const pcl::PointCloud<pcl::PointXYZ>& points, const Heightmap& top,
                          const FloorEstimate& floor, const PedalSearch& search,
                          const PartsConfig& config);

}  // namespace ingress::perception

#endif  // INGRESS_PERCEPTION_PEDALS_H_
