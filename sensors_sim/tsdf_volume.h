// A truncated signed distance volume on the CPU, as KinectFusion keeps it (Newcombe et al. 2011,
// Section 3.3; Curless and Levoy 1996): a dense grid of voxels, each holding the running weighted
// mean of the projective signed distance to the surface seen by each depth frame, truncated to
// +-truncation. The surface is the zero crossing of that field.
//
// Debian's PCL has no KinFu (it needs CUDA), and no other well-kept CPU TSDF library is packaged,
// so the grid is written here; it is the textbook algorithm and nothing more.
#ifndef INGRESS_SENSORS_SIM_TSDF_VOLUME_H_
#define INGRESS_SENSORS_SIM_TSDF_VOLUME_H_

#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include <Eigen/Geometry>
#include <cstdint>
#include <vector>

#include "core/result.h"
#include "sim/depth_renderer.h"

namespace ingress::sensors_sim {

struct TsdfConfig {
  double voxel_size = 0.02;  // m; a fifth of the Xtion's 0.1 m smallest feature (ours)
  double truncation = 0.06;  // m; three voxels, above the noise at 3 m (Nguyen et al. 2012: ~2 cm)
  float max_weight = 64;     // frames; caps the mean so the volume keeps adapting (KinFu: 128)
};

// An axis-aligned box of the world frame.
struct VolumeBounds {
  Eigen::Vector3d min = Eigen::Vector3d::Zero();
  Eigen::Vector3d max = Eigen::Vector3d::Zero();
};

class TsdfVolume {
 public:
  // Fails when the bounds are empty or the grid would exceed max_voxels.
  static Result<TsdfVolume> Create(const VolumeBounds& bounds, const TsdfConfig& config,
                                   std::int64_t max_voxels = 200'000'000);

  // Fuses one depth image (optical depth in metres, row-major, NaN where there is no data) taken
  // by `camera` at `world_from_sensor` (sensor body frame, REP-103). Deterministic for any
  // thread count: each voxel is updated by one thread.
  void Integrate(const std::vector<float>& depth, const sim::PinholeCamera& camera,
                 const Eigen::Isometry3d& world_from_sensor);

  // The zero crossings between neighbouring voxels along x, y and z that both hold at least
  // `min_weight` frames, linearly interpolated, with the field's normalized gradient as normal,
  // in the world frame.
  pcl::PointCloud<pcl::PointNormal> ExtractSurface(float min_weight) const;

  int nx() const { return nx_; }
  int ny() const { return ny_; }
  int nz() const { return nz_; }
  // The field at voxel (i, j, k) in units of the truncation, and its weight (0 = never seen).
  float Tsdf(int i, int j, int k) const { return tsdf_[Index(i, j, k)]; }
  float Weight(int i, int j, int k) const { return weight_[Index(i, j, k)]; }
  Eigen::Vector3d VoxelCentre(int i, int j, int k) const;
  const TsdfConfig& config() const { return config_; }

 private:
  TsdfVolume(const VolumeBounds& bounds, const TsdfConfig& config, int nx, int ny, int nz);
  std::size_t Index(int i, int j, int k) const {
    return (static_cast<std::size_t>(k) * ny_ + j) * nx_ + i;
  }

  std::size_t Row(int j, int k) const { return static_cast<std::size_t>(k) * ny_ + j; }

  TsdfConfig config_;
  Eigen::Vector3d origin_;  // centre of voxel (0, 0, 0)
  int nx_, ny_, nz_;
  std::vector<float> tsdf_;
  std::vector<float> weight_;
  // Per voxel row (j, k): the first and last i whose field has ever been below truncation (none:
  // nx and -1). Only those voxels can be part of the surface, so ExtractSurface reads no other:
  // most of each row is free space or unseen.
  std::vector<int> near_first_, near_last_;
};

// The optical depth image (row-major, NaN where there is no data) of an organized cloud in the
// sensor body frame, such as an Xtion frame: the depth of a pixel is its body +x.
std::vector<float> DepthFromOrganizedCloud(const pcl::PointCloud<pcl::PointXYZ>& cloud);

}  // namespace ingress::sensors_sim

#endif  // INGRESS_SENSORS_SIM_TSDF_VOLUME_H_
