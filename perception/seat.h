// The seat, in the frame where +x is the front (ours; the paper finds no seat): its front edge is
// where the profile behind the floor first rises (sought across a gap in the data, parts.seat_gap;
// the seat bounds the floor, so a floor reaching past it is cut back to it), then the cushion's
// height, its depth and the back rest where the profile rises parts.back_rise above it.
#ifndef INGRESS_PERCEPTION_SEAT_H_
#define INGRESS_PERCEPTION_SEAT_H_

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

struct SeatEstimate {
  PartStatus status = PartStatus::kNotSearched;
  std::string reason;
  double confidence = 0;  // in [0, 1] (part_status.h)
  double front_x = 0;     // the cushion's front edge
  double height = 0;      // the cushion's top
  double depth = 0;       // front edge to the back rest (or as far as the cushion was seen)
  bool back_found = false;
  double back_x = 0;  // where the back rest starts
};

// `points` are the vehicle's points and `top` their top view (cabin_profile.h); the cushion is
// followed back at most to `vehicle_rear`.
SeatEstimate FindSeat(const pcl::PointCloud<pcl::PointXYZ>& points, const Heightmap& top,
                      FloorEstimate& floor, double vehicle_rear, const PartsConfig& config);

}  // namespace ingress::perception

#endif  // INGRESS_PERCEPTION_SEAT_H_
