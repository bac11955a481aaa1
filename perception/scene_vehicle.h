// The first stage of the pipeline on a scene cloud (paper III-A, Fig. 4): ground and
// rectification, the scene heightmap over the non-ground points, the vehicle rectangle, and from
// it the vehicle heightmap H_veh and the rectified cloud trimmed to the rectangle. This is the
// entry point a robot calls on its walkaround model (or any scene PCD).
#ifndef INGRESS_PERCEPTION_SCENE_VEHICLE_H_
#define INGRESS_PERCEPTION_SCENE_VEHICLE_H_

#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include "core/result.h"
#include "perception/config.h"
#include "perception/ground.h"
#include "perception/heightmap.h"
#include "perception/vehicle_rectangle.h"

namespace ingress::perception {

struct SceneVehicle {
  RectifiedCloud ground;        // rectification and the non-ground points
  Heightmap scene_heightmap;    // H_scene (paper Fig. 4(a))
  VehicleSearch vehicle;        // the rectangle in the rectified frame and its score
  Heightmap vehicle_heightmap;  // H_veh (paper Fig. 4(b)), vehicle frame
  pcl::PointCloud<pcl::PointXYZ> vehicle_points;  // rectified non-ground points in the rectangle
  struct Timing {
    double ground_ms = 0, heightmap_ms = 0, vehicle_ms = 0;
  } timing;
};

// Fails, saying which step and why, on a cloud the ground step refuses, when no point is left
// above the ground, or when the rectangle search fails.
Result<SceneVehicle> FindSceneVehicle(const pcl::PointCloud<pcl::PointXYZ>& cloud,
                                      const Config& config);

// The rectified points inside the rectangle, in the vehicle frame: what the part detectors take.
pcl::PointCloud<pcl::PointXYZ> VehicleFramePoints(const SceneVehicle& scene);

}  // namespace ingress::perception

#endif  // INGRESS_PERCEPTION_SCENE_VEHICLE_H_
