// Reading and writing point clouds as PCD files (PCL's format), keeping the sensor pose.
//
// Clouds on disk are in the sensor body frame with the sensor pose in the PCD VIEWPOINT field
// (DESIGN.md, Frames); PCL keeps it in PointCloud::sensor_origin_ and sensor_orientation_, and so
// do these functions. A file that is missing, truncated, not a PCD or lacks the x, y, z fields is
// an Error naming the path and the reason; nothing here crashes or throws on a bad file.
#ifndef INGRESS_PERCEPTION_CLOUD_IO_H_
#define INGRESS_PERCEPTION_CLOUD_IO_H_

#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include <cstddef>
#include <string>

#include "core/result.h"

namespace ingress::perception {

// How a PCD file stores its points.
enum class PcdEncoding { kAscii, kBinary, kBinaryCompressed };

struct CloudReadOptions {
  // Drop points with a NaN or infinite coordinate. An organized cloud (an image of points) then
  // becomes a plain list (height 1); keep them to preserve the image layout.
  bool drop_non_finite = true;
};

template <typename PointT>
struct LoadedCloud {
  pcl::PointCloud<PointT> cloud;
  std::size_t dropped_non_finite = 0;  // points dropped because a coordinate was NaN or Inf
  PcdEncoding encoding = PcdEncoding::kBinary;
};

// PointXYZ: needs float fields x, y, z; other fields are ignored.
Result<LoadedCloud<pcl::PointXYZ>> ReadPcdXyz(const std::string& path,
                                              const CloudReadOptions& options = {});
// PointXYZI: needs float fields x, y, z and intensity (as the laser writes).
Result<LoadedCloud<pcl::PointXYZI>> ReadPcdXyzi(const std::string& path,
                                                const CloudReadOptions& options = {});
// PointXYZL: float x, y, z and an unsigned 32-bit label (the simulator's per-point part labels).
Result<LoadedCloud<pcl::PointXYZL>> ReadPcdXyzl(const std::string& path,
                                                const CloudReadOptions& options = {});

// Writes atomically (DESIGN.md, Files on disk). Binary by default, as DESIGN.md asks; ASCII and
// compressed binary for interchange.
Status WritePcd(const std::string& path, const pcl::PointCloud<pcl::PointXYZ>& cloud,
                PcdEncoding encoding = PcdEncoding::kBinary);
Status WritePcd(const std::string& path, const pcl::PointCloud<pcl::PointXYZI>& cloud,
                PcdEncoding encoding = PcdEncoding::kBinary);
Status WritePcd(const std::string& path, const pcl::PointCloud<pcl::PointXYZL>& cloud,
                PcdEncoding encoding = PcdEncoding::kBinary);

// Removes points with a NaN or infinite coordinate in place; returns how many were removed.
template <typename PointT>
std::size_t DropNonFinitePoints(pcl::PointCloud<PointT>& cloud);

}  // namespace ingress::perception

#endif  // INGRESS_PERCEPTION_CLOUD_IO_H_
