// Stray points of a scene: above-ground points that belong to no dense cluster (a stray return, a
// mixed pixel, a lidar's maximum-range reading, noise in the air). A few of them scattered tens of
// metres around a vehicle would stretch the scene's heightmap and every grid after it to their
// extent: its cost grows with the square of their distance, not with their number.
//
// The clusters are connected sets of ground.cluster_cell squares (8-neighbours, the rectified
// frame's x-y) that each hold at least ground.cluster_cell_min_points points; a cluster is kept
// when it holds at least ground.min_cluster_share of the largest cluster's points, and with it the
// points of the squares around it (the sparse fringe of an object). Everything else is dropped.
//
// Written here rather than with PCL's EuclideanClusterExtraction: that visits every pair of points
// within its tolerance, which in a fused scene (thousands of points per square) is quadratic in
// the density; counting squares is one pass and a hash lookup per point.
#ifndef INGRESS_PERCEPTION_INTERNAL_STRAY_POINTS_H_
#define INGRESS_PERCEPTION_INTERNAL_STRAY_POINTS_H_

#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include <cstddef>

#include "perception/config.h"

namespace ingress::perception {

// Removes the stray points from `points` (finite, rectified) and returns how many it removed.
// The kept points keep their order.
std::size_t DropStrayPoints(pcl::PointCloud<pcl::PointXYZ>& points, const GroundConfig& config);

}  // namespace ingress::perception

#endif  // INGRESS_PERCEPTION_INTERNAL_STRAY_POINTS_H_
