// The dashboard, in the frame where +x is the front (ours; the paper finds no dashboard): its rear
// face is the first rise in front of the floor, sought from parts.band inside the floor's front
// edge (at most from its middle, so that a short floor's scan does not start on the seat) to
// parts.dashboard_gap beyond it; a floor reaching past it is cut back to it. Its top is the
// highest level of the band in front of the face, measured on its points where they lie level,
// below the posts, rails and raised parts (a shroud, a hump) that stand on it.
#ifndef INGRESS_PERCEPTION_DASHBOARD_H_
#define INGRESS_PERCEPTION_DASHBOARD_H_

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

struct DashboardEstimate {
  PartStatus status = PartStatus::kNotSearched;
  std::string reason;
  double confidence = 0;  // in [0, 1] (part_status.h)
  double rear_x = 0;      // the face toward the driver: the floor's front limit
  double top_z = 0;
  double y_min = 0, y_max = 0;
};

// `points` are the vehicle's points and `top` their top view (cabin_profile.h); `floor` is cut
// back to the face when it reaches past it.
DashboardEstimate FindDashboard(const pcl::PointCloud<pcl::PointXYZ>& points, const Heightmap& top,
                                FloorEstimate& floor, const PartsConfig& config);

}  // namespace ingress::perception

#endif  // INGRESS_PERCEPTION_DASHBOARD_H_
