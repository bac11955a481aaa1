#include "perception/heightmap.h"

#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <utility>

#include "core/check.h"

namespace ingress::perception {
namespace {

std::string Metres(double value) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.3f m", value);
  return buffer;
}

}  // namespace

Heightmap::Heightmap(Eigen::Vector2d origin, double resolution, int cols, int rows)
    : origin_(std::move(origin)),
      resolution_(resolution),
      cells_per_metre_(1.0 / resolution),
      cols_(cols),
      rows_(rows),
      heights_(static_cast<std::size_t>(cols) * static_cast<std::size_t>(rows), kNoData) {
  INGRESS_CHECK(cols >= 0 && rows >= 0 && resolution > 0,
                "a heightmap's size is not negative and its resolution positive");
}

std::optional<CellIndex> Heightmap::CellAt(double x, double y) const {
  const double col = (x - origin_.x()) * cells_per_metre_;
  const double row = (y - origin_.y()) * cells_per_metre_;
  // The comparisons are false for NaN, so a non-finite point is never inside. Inside the grid the
  // values are non-negative, so truncation is floor without a libm call (baseline x86-64 has no
  // rounding instruction). Measured on BM_HeightmapBuildXtionFrame: 3.3 ms -> 2.6 ms.
  if (!(col >= 0 && row >= 0 && col < cols_ && row < rows_)) return std::nullopt;
  return CellIndex{static_cast<int>(col), static_cast<int>(row)};
}

Eigen::Vector2d Heightmap::CellCenter(int col, int row) const {
  return origin_ + resolution_ * Eigen::Vector2d(col + 0.5, row + 0.5);
}

GroundBox Heightmap::Extent() const {
  return {origin_.x(), origin_.y(), origin_.x() + cols_ * resolution_,
          origin_.y() + rows_ * resolution_};
}

bool Heightmap::Insert(double x, double y, float z) {
  const std::optional<CellIndex> cell = CellAt(x, y);
  if (!cell) return false;
  float& height = at(cell->col, cell->row);
  height = std::max(height, z);
  return true;
}

Result<HeightmapBuild> BuildHeightmap(const pcl::PointCloud<pcl::PointXYZ>& cloud,
                                      const HeightmapConfig& config,
                                      const std::optional<GroundBox>& region) {
  const double resolution = config.resolution;
  if (!(resolution > 0) || !std::isfinite(resolution)) {
    return Error{"heightmap.resolution", "must be a positive number of metres"};
  }
  std::size_t non_finite = 0;
  GroundBox box;
  if (region) {
    box = *region;
    if (!(box.max_x > box.min_x && box.max_y > box.min_y) || !std::isfinite(box.min_x) ||
        !std::isfinite(box.min_y) || !std::isfinite(box.max_x) || !std::isfinite(box.max_y)) {
      return Error{"heightmap region", "must have max > min in x and y and finite corners"};
    }
    for (const pcl::PointXYZ& p : cloud.points) {
      non_finite += !(std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z));
    }
  } else {
    float min_x = INFINITY, min_y = INFINITY, max_x = -INFINITY, max_y = -INFINITY;
    for (const pcl::PointXYZ& p : cloud.points) {
      if (!(std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z))) {
        ++non_finite;
        continue;
      }
      min_x = std::min(min_x, p.x);
      max_x = std::max(max_x, p.x);
      min_y = std::min(min_y, p.y);
      max_y = std::max(max_y, p.y);
    }
    if (non_finite == cloud.size()) {
      return Error{"heightmap",
                   cloud.empty() ? "the cloud is empty" : "the cloud has no finite point"};
    }
    // One extra cell so the points on the maximum edge fall inside the half-open last cell.
    box = {min_x, min_y, min_x + (std::floor((max_x - min_x) / resolution) + 1) * resolution,
           min_y + (std::floor((max_y - min_y) / resolution) + 1) * resolution};
  }

  const double cols = std::ceil((box.max_x - box.min_x) / resolution - 1e-9);
  const double rows = std::ceil((box.max_y - box.min_y) / resolution - 1e-9);
  if (cols * rows > static_cast<double>(config.max_cells)) {
    return Error{
        "heightmap",
        "the points span " + Metres(box.max_x - box.min_x) + " x " + Metres(box.max_y - box.min_y) +
            ", which at " + Metres(resolution) + " cells is more than heightmap.max_cells = " +
            std::to_string(config.max_cells) + " (wrong units, far outliers, or a missing crop?)"};
  }

  HeightmapBuild build{Heightmap(Eigen::Vector2d(box.min_x, box.min_y), resolution,
                                 static_cast<int>(cols), static_cast<int>(rows))};
  build.points_non_finite = non_finite;
  for (const pcl::PointXYZ& p : cloud.points) {
    if (!std::isfinite(p.z)) continue;  // x, y are checked by CellAt
    if (build.heightmap.Insert(p.x, p.y, p.z)) ++build.points_used;
  }
  build.points_outside = cloud.size() - non_finite - build.points_used;
  return build;
}

}  // namespace ingress::perception
