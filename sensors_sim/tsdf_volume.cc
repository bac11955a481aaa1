#include "sensors_sim/tsdf_volume.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

#include "core/parallel.h"

namespace ingress::sensors_sim {
namespace {

// A voxel whose field is truncated (|tsdf| == 1) was only seen far from the surface: a sign change
// against it is the edge of what was observed, not a surface.
constexpr float kTruncated = 0.999f;

}  // namespace

Result<TsdfVolume> TsdfVolume::Create(const VolumeBounds& bounds, const TsdfConfig& config,
                                      std::int64_t max_voxels) {
  if (!(config.voxel_size > 0) || !(config.truncation >= config.voxel_size)) {
    std::ostringstream what;
    what << "voxel_size " << config.voxel_size << " must be > 0 and truncation "
         << config.truncation << " at least one voxel";
    return Error{"tsdf", what.str()};
  }
  const Eigen::Vector3d extent = bounds.max - bounds.min;
  if (!extent.allFinite() || (extent.array() <= 0).any()) {
    return Error{"tsdf", "the volume's bounds are empty or not finite"};
  }
  const Eigen::Vector3d cells = (extent / config.voxel_size).array().ceil();
  if (cells.prod() > static_cast<double>(max_voxels)) {
    std::ostringstream what;
    what << "the volume would hold " << cells.prod() << " voxels, more than " << max_voxels;
    return Error{"tsdf", what.str()};
  }
  TsdfVolume volume(bounds, config, static_cast<int>(cells.x()), static_cast<int>(cells.y()),
                    static_cast<int>(cells.z()));
  return volume;
}

TsdfVolume::TsdfVolume(const VolumeBounds& bounds, const TsdfConfig& config, int nx, int ny, int nz)
    : config_(config),
      origin_(bounds.min + Eigen::Vector3d::Constant(config.voxel_size / 2)),
      nx_(nx),
      ny_(ny),
      nz_(nz),
      tsdf_(static_cast<std::size_t>(nx) * ny * nz, 1.0f),
      weight_(tsdf_.size(), 0.0f),
      near_first_(static_cast<std::size_t>(ny) * nz, nx),
      near_last_(near_first_.size(), -1) {}

Eigen::Vector3d TsdfVolume::VoxelCentre(int i, int j, int k) const {
  return origin_ + config_.voxel_size * Eigen::Vector3d(i, j, k);
}

void TsdfVolume::Integrate(const std::vector<float>& depth, const sim::PinholeCamera& camera,
                           const Eigen::Isometry3d& world_from_sensor) {
  Eigen::Isometry3d world_from_optical = world_from_sensor;
  world_from_optical.linear() = world_from_sensor.linear() * sim::BodyFromOptical();
  const Eigen::Isometry3d optical_from_world = world_from_optical.inverse();
  const Eigen::Matrix3d& rotation = optical_from_world.linear();
  const Eigen::Vector3d step_i = rotation.col(0) * config_.voxel_size;
  const double focal = camera.focal(), cx = camera.cx(), cy = camera.cy();
  const double truncation = config_.truncation;
  const float max_weight = config_.max_weight;

  const double width = camera.width, height = camera.height;
  ParallelForRanges(nz_, [&](int k_begin, int k_end) {
    for (int k = k_begin; k < k_end; ++k) {
      for (int j = 0; j < ny_; ++j) {
        const Eigen::Vector3d start = optical_from_world * VoxelCentre(0, j, k);
        // Along the row the voxel moves linearly, so the voxels in front of the camera and
        // inside its image form one run: where z > 0, f x + cx z >= 0, (width - cx) z - f x > 0
        // and the same in y, each of the form a + b i >= 0. The run, widened by a voxel each way
        // against rounding, is all that is tested voxel by voxel below; the rest of the row
        // cannot project into the image.
        int first = 0, last = nx_ - 1;
        auto keep = [&](double a, double b) {
          if (std::abs(b) < 1e-12) {  // parallel to the bound: all the row or none of it
            if (a < -1e-6) last = -1;
            return;
          }
          const double root = std::clamp(-a / b, -2.0, nx_ + 1.0);
          if (b > 0) {
            first = std::max(first, static_cast<int>(std::floor(root)) - 1);
          } else {
            last = std::min(last, static_cast<int>(std::ceil(root)) + 1);
          }
        };
        keep(start.z(), step_i.z());
        keep(focal * start.x() + cx * start.z(), focal * step_i.x() + cx * step_i.z());
        keep((width - cx) * start.z() - focal * start.x(),
             (width - cx) * step_i.z() - focal * step_i.x());
        keep(focal * start.y() + cy * start.z(), focal * step_i.y() + cy * step_i.z());
        keep((height - cy) * start.z() - focal * start.y(),
             (height - cy) * step_i.z() - focal * step_i.y());
        if (first > last) continue;
        // The voxel's position accumulated step by step from the row's start, as over the whole
        // row: computed as start + first * step it differs in the last bits, and the model by a
        // few voxels (catalog_sweep.yaml scene 5).
        Eigen::Vector3d p = start;
        for (int i = 0; i < first; ++i) p += step_i;
        std::size_t index = Index(first, j, k);
        int& near_first = near_first_[Row(j, k)];
        int& near_last = near_last_[Row(j, k)];
        for (int i = first; i <= last; ++i, ++index, p += step_i) {
          if (p.z() <= 0) continue;
          // Pixel c spans [c, c + 1) in image coordinates; its centre is c + 0.5.
          const double u = focal * p.x() / p.z() + cx, v = focal * p.y() / p.z() + cy;
          if (!(u >= 0 && u < camera.width && v >= 0 && v < camera.height)) continue;
          const float measured =
              depth[static_cast<std::size_t>(v) * camera.width + static_cast<std::size_t>(u)];
          if (std::isnan(measured)) continue;
          const double sdf = measured - p.z();
          if (sdf < -truncation) continue;  // behind the surface: not observed
          const float value = static_cast<float>(std::min(1.0, sdf / truncation));
          float& tsdf = tsdf_[index];
          float& weight = weight_[index];
          // Free space seen again (both 1) stays exactly 1, (w + 1) / (w + 1), and far.
          if (value != 1.0f || tsdf != 1.0f) {
            tsdf = (tsdf * weight + value) / (weight + 1);
            if (std::abs(tsdf) < kTruncated) {
              near_first = std::min(near_first, i);
              near_last = std::max(near_last, i);
            }
          }
          weight = std::min(weight + 1, max_weight);
        }
      }
    }
  });
}

pcl::PointCloud<pcl::PointNormal> TsdfVolume::ExtractSurface(float min_weight) const {
  // Most voxels are free space or unseen (|tsdf| = 1): each row is read only between the first and
  // last voxel ever below truncation (near_first_, near_last_), and there the field before the
  // weight.
  auto usable = [&](std::size_t index) {
    return std::abs(tsdf_[index]) < kTruncated && weight_[index] >= min_weight;
  };
  const std::size_t strides[3] = {1, static_cast<std::size_t>(nx_),
                                  static_cast<std::size_t>(nx_) * ny_};
  // Central differences where both neighbours are usable, one-sided otherwise.
  auto gradient = [&](int i, int j, int k) {
    Eigen::Vector3d g = Eigen::Vector3d::Zero();
    const int at[3] = {i, j, k};
    const int size[3] = {nx_, ny_, nz_};
    const std::size_t index = Index(i, j, k);
    for (int axis = 0; axis < 3; ++axis) {
      std::size_t lo = index, hi = index;
      int lo_at = at[axis], hi_at = at[axis];
      if (at[axis] > 0 && usable(index - strides[axis])) lo = index - strides[axis], --lo_at;
      if (at[axis] + 1 < size[axis] && usable(index + strides[axis])) {
        hi = index + strides[axis], ++hi_at;
      }
      if (lo_at == hi_at) continue;
      g[axis] = (tsdf_[hi] - tsdf_[lo]) / static_cast<double>(hi_at - lo_at);
    }
    return g;
  };

  std::vector<pcl::PointCloud<pcl::PointNormal>> slices(nz_);
  ParallelForRanges(nz_, [&](int k_begin, int k_end) {
    for (int k = k_begin; k < k_end; ++k) {
      for (int j = 0; j < ny_; ++j) {
        const int first = near_first_[Row(j, k)], last = near_last_[Row(j, k)];
        std::size_t index = Index(first, j, k);
        for (int i = first; i <= last; ++i, ++index) {
          if (!usable(index)) continue;
          const float t0 = tsdf_[index];
          const int next[3][3] = {{i + 1, j, k}, {i, j + 1, k}, {i, j, k + 1}};
          for (int axis = 0; axis < 3; ++axis) {
            const int* n = next[axis];
            if (n[0] >= nx_ || n[1] >= ny_ || n[2] >= nz_) continue;
            const std::size_t neighbour = index + strides[axis];
            if (!usable(neighbour)) continue;
            const float t1 = tsdf_[neighbour];
            if ((t0 > 0) == (t1 > 0)) continue;
            const double s = t0 / (t0 - t1);
            const Eigen::Vector3d a = VoxelCentre(i, j, k), b = VoxelCentre(n[0], n[1], n[2]);
            const Eigen::Vector3d position = a + s * (b - a);
            const Eigen::Vector3d g = (1 - s) * gradient(i, j, k) + s * gradient(n[0], n[1], n[2]);
            pcl::PointNormal point;
            point.getVector3fMap() = position.cast<float>();
            const double norm = g.norm();
            point.getNormalVector3fMap() = Eigen::Vector3f::Zero();
            if (norm > 0) point.getNormalVector3fMap() = (g / norm).cast<float>();
            point.curvature = 0;
            slices[k].push_back(point);
          }
        }
      }
    }
  });
  pcl::PointCloud<pcl::PointNormal> surface;
  for (const auto& slice : slices) surface += slice;
  surface.width = static_cast<std::uint32_t>(surface.size());
  surface.height = 1;
  surface.is_dense = true;
  return surface;
}

std::vector<float> DepthFromOrganizedCloud(const pcl::PointCloud<pcl::PointXYZ>& cloud) {
  std::vector<float> depth(cloud.size());
  for (std::size_t i = 0; i < cloud.size(); ++i) {
    depth[i] = std::isfinite(cloud[i].x) ? cloud[i].x : std::numeric_limits<float>::quiet_NaN();
  }
  return depth;
}

}  // namespace ingress::sensors_sim
