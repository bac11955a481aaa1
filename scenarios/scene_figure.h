// The scene's figure: the model's vehicle points seen from above as a heightmap (the paper's Fig.
// 4(b), on a grid as coarse as the walkaround's voxels so it has no holes, enlarged) with the
// truth drawn in blue over it (footprint, floor, steering wheel) and the estimates from the model
// in green (floor rectangle, wheel), so a reader sees at once where an estimate is off.
#ifndef INGRESS_SCENARIOS_SCENE_FIGURE_H_
#define INGRESS_SCENARIOS_SCENE_FIGURE_H_

#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include <Eigen/Geometry>
#include <string>

#include "core/result.h"
#include "models/vehicle_truth.h"
#include "perception/heightmap.h"
#include "perception/vehicle_parts.h"

namespace ingress::scenarios {

// `points` are in the rectangle's frame (perception::VehicleFramePoints); `truth_from_rectangle`
// and `truth_from_parts` take that frame and the parts' resolved frame into the truth's.
Status WriteSceneFigure(const pcl::PointCloud<pcl::PointXYZ>& points,
                        const Eigen::Isometry3d& truth_from_rectangle,
                        const perception::VehicleParts& parts,
                        const Eigen::Isometry3d& truth_from_parts,
                        const models::VehicleTruth& truth, double max_height,
                        const std::string& path);

}  // namespace ingress::scenarios

#endif  // INGRESS_SCENARIOS_SCENE_FIGURE_H_
