// Ground plane and rectification (DESIGN.md step 1; paper III-A for a scene, III-B for a view).
//
// A scene cloud (the walkaround model, or any cloud of a vehicle on flat ground with +z roughly
// up): a RANSAC horizontal plane (PCL SACSegmentation), a least-squares refit on its inliers, the
// rigid transform that puts that plane at z = 0 with +z up, and the points above the removal
// height. A single view (a cloud in the sensor body frame): first a rough rectification from the
// head's reported height, pitch and roll; rough ground points |z| <= rough_band; if there are any,
// RANSAC at ransac_threshold on them finds the ground's points and their plane corrects the rough
// one, its tilt weighed against the report's (PlaneWithTiltPrior: a narrow strip of ground moves
// the tilt across it little), else the rough plane stands; then the points farther than
// view_max_range from the sensor are dropped.
//
// Nothing here throws on bad data: an empty cloud, a cloud without a horizontal plane, an
// upside-down cloud, a cloud in millimetres each give an Error that says so.
#ifndef INGRESS_PERCEPTION_GROUND_H_
#define INGRESS_PERCEPTION_GROUND_H_

#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include <Eigen/Geometry>
#include <cstddef>

#include "core/result.h"
#include "perception/config.h"
#include "perception/ground_plane.h"

namespace ingress::perception {

struct RectifiedCloud {
  // Takes input points to the rectified frame: the ground at z = 0, +z up. Its rotation is the
  // smallest that makes the plane's normal +z, so yaw is kept.
  Eigen::Isometry3d rectified_from_input = Eigen::Isometry3d::Identity();
  GroundPlane plane;               // in the input frame
  std::size_t ground_inliers = 0;  // RANSAC inliers of the plane (0: the rough plane stood)
  std::size_t input_points = 0;    // finite input points within ground.max_point_range
  // Finite points dropped for lying beyond ground.max_point_range of the sensor (a view) or of
  // the cloud's per-axis median (a scene).
  std::size_t far_points_dropped = 0;
  // A scene's above-ground points dropped for belonging to no kept cluster (ground.cluster_cell,
  // perception/internal/stray_points.h); 0 for a view.
  std::size_t stray_points_dropped = 0;
  bool ransac_used = true;         // false when a view kept its rough rectification
  pcl::PointCloud<pcl::PointXYZ> above_ground;  // rectified points with z > removal_height
};

// The rectified scene. Points beyond config.max_point_range of the cloud's per-axis median are
// dropped first (counted in far_points_dropped); of the points above the ground, those in no dense
// cluster are dropped last (counted in stray_points_dropped). Fails when there are no finite
// points, when most of them are so far (metres expected), when the rest is wider than
// config.max_extent, no plane within config.max_tilt of horizontal holds config.min_inlier_fraction
// of the points, or most points lie under the plane (upside down).
Result<RectifiedCloud> RectifyScene(const pcl::PointCloud<pcl::PointXYZ>& cloud,
                                    const GroundConfig& config);

// What the robot reports about its head (kinematics and IMU), for the rough rectification: the
// sensor body frame's height above the ground, its pitch (positive looking down: body +x has
// world z = -sin(pitch)) and roll (body +y has world z = sin(roll)); a sensor mounted upside
// down (body +z pointing down, as the G1's lidar) has cos(roll) < 0, |roll| over 90 deg.
struct HeadReport {
  double height = 0;
  double pitch = 0;
  double roll = 0;
};

// The rough rectification alone: rectified frame from sensor body frame, yaw 0.
Eigen::Isometry3d RoughRectification(const HeadReport& head);

// The rectified view: rough rectification, the ground's correction if rough ground exists, range
// crop.
Result<RectifiedCloud> RectifyView(const pcl::PointCloud<pcl::PointXYZ>& cloud,
                                   const HeadReport& head, const GroundConfig& config);

// The rigid transform that maps `plane` to z = 0 with its normal to +z, by the smallest rotation.
Eigen::Isometry3d RectifyingTransform(const GroundPlane& plane);

}  // namespace ingress::perception

#endif  // INGRESS_PERCEPTION_GROUND_H_
