// Points' heights grouped by grid cell: a counting sort, two passes over the points and one over
// the cells, where a sort of (cell, height) pairs or a vector per cell cost a view's parts several
// milliseconds (the grids hold thousands of cells, the views 100,000 points and more).
#ifndef INGRESS_PERCEPTION_INTERNAL_HEIGHTS_BY_CELL_H_
#define INGRESS_PERCEPTION_INTERNAL_HEIGHTS_BY_CELL_H_

#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include <cstddef>
#include <cstdint>
#include <limits>
#include <optional>
#include <span>
#include <vector>

namespace ingress::perception {

class HeightsByCell {
 public:
  // `cell_of(point)` is the point's cell in [0, cells), or nothing for a point left out.
  template <typename CellOf>
  HeightsByCell(const pcl::PointCloud<pcl::PointXYZ>& points, std::size_t cells, CellOf cell_of)
      : start_(cells + 1, 0) {
    constexpr std::uint32_t kNone = std::numeric_limits<std::uint32_t>::max();
    std::vector<std::uint32_t> cell(points.size(), kNone);
    for (std::size_t i = 0; i < points.size(); ++i) {
      if (const std::optional<std::size_t> c = cell_of(points[i])) {
        cell[i] = static_cast<std::uint32_t>(*c);
        ++start_[*c + 1];
      }
    }
    for (std::size_t c = 0; c < cells; ++c) start_[c + 1] += start_[c];
    heights_.resize(start_[cells]);
    std::vector<std::uint32_t> next(start_.begin(), start_.end() - 1);
    for (std::size_t i = 0; i < points.size(); ++i) {
      if (cell[i] != kNone) heights_[next[cell[i]]++] = points[i].z;
    }
  }

  std::size_t cells() const { return start_.size() - 1; }
  // The heights of the points in cell c, in the points' order until sorted.
  std::span<float> Heights(std::size_t c) {
    return {heights_.data() + start_[c], heights_.data() + start_[c + 1]};
  }
  std::span<const float> Heights(std::size_t c) const {
    return {heights_.data() + start_[c], heights_.data() + start_[c + 1]};
  }

 private:
  std::vector<std::uint32_t> start_;  // cell c's heights are [start_[c], start_[c + 1])
  std::vector<float> heights_;
};

}  // namespace ingress::perception

#endif  // INGRESS_PERCEPTION_INTERNAL_HEIGHTS_BY_CELL_H_
