// A simulated cloud with its per-point part labels as one PCL cloud (PointXYZL), the form a
// dataset user reads with any PCL tool: label = the number of models/part_label.h.
#ifndef INGRESS_SCENARIOS_LABELLED_CLOUD_H_
#define INGRESS_SCENARIOS_LABELLED_CLOUD_H_

#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include <cstdint>
#include <vector>

#include "core/check.h"
#include "models/part_label.h"

namespace ingress::scenarios {

template <typename PointT>
pcl::PointCloud<pcl::PointXYZL> LabelledCloud(const pcl::PointCloud<PointT>& cloud,
                                              const std::vector<models::PartLabel>& labels) {
  INGRESS_CHECK(labels.size() == cloud.size(), "one label per point");
  pcl::PointCloud<pcl::PointXYZL> out(cloud.width, cloud.height);
  for (std::size_t i = 0; i < cloud.size(); ++i) {
    out[i].getVector3fMap() = cloud[i].getVector3fMap();
    out[i].label = static_cast<std::uint32_t>(labels[i]);
  }
  out.sensor_origin_ = cloud.sensor_origin_;
  out.sensor_orientation_ = cloud.sensor_orientation_;
  out.is_dense = cloud.is_dense;
  return out;
}

}  // namespace ingress::scenarios

#endif  // INGRESS_SCENARIOS_LABELLED_CLOUD_H_
