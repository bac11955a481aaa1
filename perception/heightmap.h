// The heightmap: a 2-D grid over the ground plane holding the highest z seen in each cell
// (DESIGN.md step 2; paper III-A, 0.01 m cells). Most detectors work on it, so storage is one
// contiguous row-major array of floats and the build is a single pass over the points.
//
// Cell (col, row) covers x in [origin_x + col r, origin_x + (col + 1) r) and likewise y with row;
// col grows with +x and row with +y (REP-103 seen from above). A cell no point fell in holds
// kNoData, which is -infinity so that the running maximum needs no branch.
#ifndef INGRESS_PERCEPTION_HEIGHTMAP_H_
#define INGRESS_PERCEPTION_HEIGHTMAP_H_

#include <Eigen/Core>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <optional>
#include <vector>

#include "core/check.h"
#include "core/result.h"
#include "perception/config.h"

namespace pcl {
struct PointXYZ;
template <typename PointT>
class PointCloud;
}  // namespace pcl

namespace ingress::perception {

// An axis-aligned region of the ground plane, metres, world or vehicle frame.
struct GroundBox {
  double min_x = 0, min_y = 0, max_x = 0, max_y = 0;
};

struct CellIndex {
  int col = 0;
  int row = 0;
  friend bool operator==(const CellIndex&, const CellIndex&) = default;
};

class Heightmap {
 public:
  static constexpr float kNoData = -std::numeric_limits<float>::infinity();

  // A grid of cols x rows cells of size `resolution` whose cell (0, 0) has its lower corner at
  // `origin`, every cell without data. Contract: cols, rows >= 0, resolution > 0.
  Heightmap(Eigen::Vector2d origin, double resolution, int cols, int rows);

  int cols() const { return cols_; }
  int rows() const { return rows_; }
  double resolution() const { return resolution_; }
  const Eigen::Vector2d& origin() const { return origin_; }
  std::size_t cell_count() const { return heights_.size(); }

  // The height of a cell, or kNoData. Contract: the cell is inside the grid.
  float at(int col, int row) const { return heights_[Index(col, row)]; }
  float& at(int col, int row) { return heights_[Index(col, row)]; }
  bool has_data(int col, int row) const { return at(col, row) != kNoData; }
  static bool HasData(float height) { return height != kNoData; }

  // Row-major cells, row 0 first; for code that scans the whole grid.
  const std::vector<float>& heights() const { return heights_; }

  bool Contains(int col, int row) const {
    return col >= 0 && row >= 0 && col < cols_ && row < rows_;
  }
  // The cell holding the ground point (x, y), or nothing when it is outside the grid.
  std::optional<CellIndex> CellAt(double x, double y) const;
  // ... as its row-major index into heights().
  std::optional<std::size_t> FlatCellAt(double x, double y) const {
    const std::optional<CellIndex> cell = CellAt(x, y);
    if (!cell) return std::nullopt;
    return Index(cell->col, cell->row);
  }
  // The centre of a cell in the frame of the grid.
  Eigen::Vector2d CellCenter(int col, int row) const;
  // The region the grid covers.
  GroundBox Extent() const;

  // Raises the cell under (x, y) to z if z is higher; points outside the grid are ignored.
  // Returns whether the point fell inside.
  bool Insert(double x, double y, float z);

 private:
  std::size_t Index(int col, int row) const {
    // Debug-only check: this sits in every detector's inner loop.
    INGRESS_CHECK(Contains(col, row), "a cell inside the heightmap");
    return static_cast<std::size_t>(row) * static_cast<std::size_t>(cols_) +
           static_cast<std::size_t>(col);
  }

  Eigen::Vector2d origin_;
  double resolution_;
  double cells_per_metre_;  // 1 / resolution_: a multiply in CellAt instead of two divisions
  int cols_;
  int rows_;
  std::vector<float> heights_;
};

struct HeightmapBuild {
  Heightmap heightmap;
  std::size_t points_used = 0;     // points that fell in a cell
  std::size_t points_outside = 0;  // finite points outside a given region
  std::size_t points_non_finite = 0;
};

// Builds the heightmap of a cloud's points at `config.resolution`. The grid covers `region` when
// given (points outside it are counted and skipped), else the bounding box of the finite points.
// Fails, saying why, when no point is finite or the grid would exceed `config.max_cells`.
Result<HeightmapBuild> BuildHeightmap(const pcl::PointCloud<pcl::PointXYZ>& cloud,
                                      const HeightmapConfig& config,
                                      const std::optional<GroundBox>& region = std::nullopt);

}  // namespace ingress::perception

#endif  // INGRESS_PERCEPTION_HEIGHTMAP_H_
