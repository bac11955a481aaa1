// The pedals, in the frame where +x is the front (ours; the paper finds no pedals): the floor's
// impingements at its front edge (parts.pedal_zone, no higher than parts.pedal_height_max), and
// when the wheel's place across the vehicle is known, under it: within parts.pedal_lateral_reach
// of the wheel's centre.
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

// `top` is the vehicle's top view (cabin_profile.h); `wheel_y` the wheel's centre across the
// vehicle, when known.
PedalsEstimate FindPedals(const Heightmap& top, const FloorEstimate& floor,
                          std::optional<double> wheel_y, const PartsConfig& config);

}  // namespace ingress::perception

#endif  // INGRESS_PERCEPTION_PEDALS_H_
