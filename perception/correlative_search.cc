#include "perception/internal/correlative_search.h"

#include <algorithm>
#include <bit>
#include <cmath>
#include <limits>
#include <utility>

#include "core/check.h"
#include "core/grid_cell.h"

namespace ingress::perception {
namespace {

constexpr int kBins = 64;  // one bit each in a std::uint64_t mask

Eigen::Matrix2d Rotation(double theta) { return Eigen::Rotation2Dd(theta).toRotationMatrix(); }

// The translation window at which some of the given landing cells fall inside a grid.
TranslationWindow OverlapWindow(const std::vector<int>& cols, const std::vector<int>& rows,
                                int grid_cols, int grid_rows) {
  if (cols.empty()) return {};
  const auto [col_min, col_max] = std::minmax_element(cols.begin(), cols.end());
  const auto [row_min, row_max] = std::minmax_element(rows.begin(), rows.end());
  return {-*col_max, grid_cols - 1 - *col_min, -*row_max, grid_rows - 1 - *row_min};
}

TranslationWindow Intersect(const TranslationWindow& a, const TranslationWindow& b) {
  return {std::max(a.u_min, b.u_min), std::min(a.u_max, b.u_max), std::max(a.v_min, b.v_min),
          std::min(a.v_max, b.v_max)};
}

}  // namespace

Eigen::Vector2d Transform2D::Apply(const Eigen::Vector2d& p) const {
  return Rotation(theta) * p + Eigen::Vector2d(x, y);
}

Transform2D Transform2D::Inverse() const {
  const Eigen::Vector2d t = -(Rotation(-theta) * Eigen::Vector2d(x, y));
  return {t.x(), t.y(), -theta};
}

Eigen::Isometry3d Transform2D::ToIsometry() const {
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.linear() = Eigen::AngleAxisd(theta, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  pose.translation() = Eigen::Vector3d(x, y, 0);
  return pose;
}

Transform2D Transform2D::FromIsometry(const Eigen::Isometry3d& pose) {
  const Eigen::Vector3d x_axis = pose.linear().col(0);
  return {pose.translation().x(), pose.translation().y(), std::atan2(x_axis.y(), x_axis.x())};
}

double AngleDifference(double a, double b) { return std::remainder(a - b, 2 * M_PI); }

std::vector<ViewCell> CellsWithData(const Heightmap& view) {
  std::vector<ViewCell> cells;
  for (int row = 0; row < view.rows(); ++row) {
    for (int col = 0; col < view.cols(); ++col) {
      if (view.has_data(col, row)) cells.push_back({view.CellCenter(col, row), view.at(col, row)});
    }
  }
  return cells;
}

Eigen::Vector2d Centroid(const std::vector<ViewCell>& cells) {
  Eigen::Vector2d sum = Eigen::Vector2d::Zero();
  for (const ViewCell& cell : cells) sum += cell.centre;
  return cells.empty() ? sum : Eigen::Vector2d(sum / static_cast<double>(cells.size()));
}

std::vector<double> FullTurn(int count) {
  std::vector<double> angles(static_cast<std::size_t>(std::max(count, 0)));
  for (int j = 0; j < count; ++j) angles[j] = 2 * M_PI * j / count;
  return angles;
}

Heightmap Downsample(const Heightmap& heightmap, int factor) {
  INGRESS_CHECK(factor >= 1, "a downsampling factor of at least 1");
  const int cols = (heightmap.cols() + factor - 1) / factor;
  const int rows = (heightmap.rows() + factor - 1) / factor;
  Heightmap out(heightmap.origin(), heightmap.resolution() * factor, cols, rows);
  for (int row = 0; row < heightmap.rows(); ++row) {
    for (int col = 0; col < heightmap.cols(); ++col) {
      float& cell = out.at(col / factor, row / factor);
      cell = std::max(cell, heightmap.at(col, row));
    }
  }
  return out;
}

// ---------------------------------------------------------------------------------------------
// MatchModel

MatchModel::MatchModel(Heightmap heights, double height_tolerance, int levels)
    : heights_(std::move(heights)),
      tolerance_(height_tolerance),
      bin_width_(static_cast<float>(height_tolerance / 2)) {
  INGRESS_CHECK(height_tolerance > 0 && levels >= 1,
                "a positive height tolerance and at least one level");
  pooled_.resize(static_cast<std::size_t>(levels));
  Level& base = pooled_[0];
  base.cols = heights_.cols();
  base.rows = heights_.rows();
  base.masks.assign(heights_.cell_count(), 0);
  for (std::size_t i = 0; i < heights_.cell_count(); ++i) {
    const float h = heights_.heights()[i];
    if (Heightmap::HasData(h)) base.masks[i] = std::uint64_t{1} << Bin(h);
  }
  for (int level = 1; level < levels; ++level) {
    const int half = 1 << (level - 1);
    Level& next = pooled_[level];
    next.pad = (1 << level) - 1;
    next.cols = heights_.cols() + next.pad;
    next.rows = heights_.rows() + next.pad;
    next.masks.assign(static_cast<std::size_t>(next.cols) * next.rows, 0);
    for (int r = 0; r < next.rows; ++r) {
      for (int c = 0; c < next.cols; ++c) {
        const int col = c - next.pad, row = r - next.pad;
        next.masks[static_cast<std::size_t>(r) * next.cols + c] =
            WindowMask(level - 1, col, row) | WindowMask(level - 1, col + half, row) |
            WindowMask(level - 1, col, row + half) | WindowMask(level - 1, col + half, row + half);
      }
    }
  }
}

int MatchModel::Bin(float h) const {
  const float bin = std::floor(h / bin_width_);
  // Also clamps -inf and +inf; heights are never NaN (heightmaps are built from finite points).
  return static_cast<int>(std::clamp(bin, 0.0f, static_cast<float>(kBins - 1)));
}

std::uint64_t MatchModel::MatchingBins(float h) const {
  // Bin() is monotone, so every height in [h - tol, h + tol] falls in a bin between these two.
  const float tolerance = static_cast<float>(tolerance_);
  const int low = Bin(h - tolerance), high = Bin(h + tolerance);
  const std::uint64_t up_to_high =
      high == kBins - 1 ? ~std::uint64_t{0} : (std::uint64_t{1} << (high + 1)) - 1;
  return up_to_high & ~((std::uint64_t{1} << low) - 1);
}

bool MatchModel::Matches(int col, int row, float h) const {
  if (!heights_.Contains(col, row)) return false;
  // A cell without data holds -inf, which is never within tolerance.
  return std::abs(heights_.at(col, row) - h) <= static_cast<float>(tolerance_);
}

// ---------------------------------------------------------------------------------------------
// CorrelativeMatcher

CorrelativeMatcher::CorrelativeMatcher(const MatchModel& model, const std::vector<ViewCell>& view,
                                       SearchSpace space)
    : model_(model), space_(std::move(space)) {
  INGRESS_CHECK(space_.windows.empty() || space_.windows.size() == space_.angles.size(),
                "one window per angle, or none");
  const Heightmap& grid = model_.heights();
  const double cells_per_metre = 1.0 / grid.resolution();
  heights_.reserve(view.size());
  for (const ViewCell& cell : view) {
    heights_.push_back(cell.height);
    bins_.push_back(model_.MatchingBins(cell.height));
    radius_cells_.push_back((cell.centre - space_.pivot).norm() * cells_per_metre);
  }
  const std::size_t rotations = space_.angles.size();
  cols_.resize(rotations);
  rows_.resize(rotations);
  windows_.resize(rotations);
  for (std::size_t j = 0; j < rotations; ++j) {
    const Eigen::Matrix2d rotation = Rotation(space_.angles[j]);
    cols_[j].resize(view.size());
    rows_[j].resize(view.size());
    for (std::size_t i = 0; i < view.size(); ++i) {
      const Eigen::Vector2d p =
          (rotation * (view[i].centre - space_.pivot) + space_.pivot - grid.origin()) *
          cells_per_metre;
      cols_[j][i] = FloorToCell(p.x());
      rows_[j][i] = FloorToCell(p.y());
    }
    windows_[j] = OverlapWindow(cols_[j], rows_[j], grid.cols(), grid.rows());
    if (!space_.windows.empty()) windows_[j] = Intersect(windows_[j], space_.windows[j]);
  }
}

int CorrelativeMatcher::Score(int rotation, int u, int v) const {
  const Heightmap& grid = model_.heights();
  const std::vector<float>& model = grid.heights();
  const unsigned cols = static_cast<unsigned>(grid.cols()),
                 rows = static_cast<unsigned>(grid.rows());
  const float tolerance = static_cast<float>(model_.tolerance());
  const int* cell_cols = cols_[rotation].data();
  const int* cell_rows = rows_[rotation].data();
  int count = 0;
  for (std::size_t i = 0; i < heights_.size(); ++i) {
    const unsigned c = static_cast<unsigned>(cell_cols[i] + u);
    const unsigned r = static_cast<unsigned>(cell_rows[i] + v);
    if (c < cols && r < rows) {
      // -inf (no data) is never within tolerance.
      count += std::abs(model[static_cast<std::size_t>(r) * cols + c] - heights_[i]) <= tolerance;
    }
  }
  return count;
}

int CorrelativeMatcher::Bound(int rotation, int u, int v, int level) const {
  const int* cell_cols = cols_[rotation].data();
  const int* cell_rows = rows_[rotation].data();
  int count = 0;
  for (std::size_t i = 0; i < heights_.size(); ++i) {
    count += (model_.WindowMask(level, cell_cols[i] + u, cell_rows[i] + v) & bins_[i]) != 0;
  }
  return count;
}

int CorrelativeMatcher::RangeBound(int first, int last, int u, int v, int level) const {
  const int middle = (first + last) / 2;
  const double spread =
      std::max(std::abs(AngleDifference(space_.angles[first], space_.angles[middle])),
               std::abs(AngleDifference(space_.angles[last], space_.angles[middle])));
  const int size = 1 << level;
  const int* cell_cols = cols_[middle].data();
  const int* cell_rows = rows_[middle].data();
  int count = 0;
  for (std::size_t i = 0; i < heights_.size(); ++i) {
    // Over the range the cell's exact position moves at most radius x spread (an arc is longer
    // than its chord) from where the middle rotation puts it, so its landing cell moves at most
    // floor of that plus one in each axis.
    const int pad = static_cast<int>(radius_cells_[i] * spread) + 1;
    // The window of width size + 2 pad is the union of four of the widest pooled windows that
    // fit in it, overlapping: exact, where the next power of two would be up to twice as wide.
    const int width = size + 2 * pad;
    const int window_level = std::bit_width(static_cast<unsigned>(width)) - 1;
    if (window_level >= model_.levels()) {
      ++count;  // no pooled grid that wide: assume it matches
      continue;
    }
    const int c = cell_cols[i] + u - pad, r = cell_rows[i] + v - pad;
    const int far = width - (1 << window_level);
    const std::uint64_t mask = model_.WindowMask(window_level, c, r) |
                               model_.WindowMask(window_level, c + far, r) |
                               model_.WindowMask(window_level, c, r + far) |
                               model_.WindowMask(window_level, c + far, r + far);
    count += (mask & bins_[i]) != 0;
  }
  return count;
}

Transform2D CorrelativeMatcher::TransformOf(const Candidate& c) const {
  if (c.rotation < 0) return {};
  const double theta = space_.angles[c.rotation];
  const Eigen::Vector2d t = space_.pivot - Rotation(theta) * space_.pivot +
                            model_.heights().resolution() * Eigen::Vector2d(c.u, c.v);
  return {t.x(), t.y(), theta};
}

bool CorrelativeMatcher::Excluded(const PeakExclusion& e, int rotation, int u, int v) const {
  return std::abs(AngleDifference(space_.angles[rotation], e.angle)) < e.max_angle &&
         std::hypot(u - e.u, v - e.v) < e.max_cells;
}

bool CorrelativeMatcher::NodeExcluded(const PeakExclusion& e, const Node& node) const {
  for (int j = node.first; j <= node.last; ++j) {
    if (std::abs(AngleDifference(space_.angles[j], e.angle)) >= e.max_angle) return false;
  }
  const int far = (1 << node.level) - 1;
  const int du = std::max(std::abs(node.u - e.u), std::abs(node.u + far - e.u));
  const int dv = std::max(std::abs(node.v - e.v), std::abs(node.v + far - e.v));
  return std::hypot(du, dv) < e.max_cells;  // the disk is convex: its farthest corner decides
}

bool CorrelativeMatcher::NodeInWindows(const Node& node) const {
  const int far = (1 << node.level) - 1;
  for (int j = node.first; j <= node.last; ++j) {
    const TranslationWindow& w = windows_[j];
    if (!w.empty() && node.u <= w.u_max && node.u + far >= w.u_min && node.v <= w.v_max &&
        node.v + far >= w.v_min) {
      return true;
    }
  }
  return false;
}

int CorrelativeMatcher::NodeBound(const Node& node) const {
  if (node.first != node.last) return RangeBound(node.first, node.last, node.u, node.v, node.level);
  if (node.level == 0) return Score(node.first, node.u, node.v);
  return Bound(node.first, node.u, node.v, node.level);
}

Candidate CorrelativeMatcher::Exhaustive(const std::optional<PeakExclusion>& exclude,
                                         int min_score) const {
  Candidate best;
  best.score = min_score;
  for (int j = 0; j < static_cast<int>(space_.angles.size()); ++j) {
    const TranslationWindow& w = windows_[j];
    if (w.empty()) continue;
    for (int v = w.v_min; v <= w.v_max; ++v) {
      for (int u = w.u_min; u <= w.u_max; ++u) {
        if (exclude && Excluded(*exclude, j, u, v)) continue;
        const int score = Score(j, u, v);
        if (score > best.score) best = {j, u, v, score};
      }
    }
  }
  if (best.rotation < 0) best.score = 0;
  return best;
}

SearchRoots CorrelativeMatcher::Roots(int top_level, int rotation_group, SearchStats* stats) const {
  INGRESS_CHECK(top_level >= 0 && top_level < model_.levels(),
                "the search starts at one of the model's levels");
  INGRESS_CHECK(rotation_group >= 1, "at least one rotation per group");
  SearchRoots roots;
  roots.top_level = top_level;
  roots.rotation_group = rotation_group;
  const int rotations = static_cast<int>(space_.angles.size());
  const int size = 1 << top_level;
  for (int first = 0; first < rotations; first += rotation_group) {
    const int last = std::min(first + rotation_group, rotations) - 1;
    TranslationWindow cover{std::numeric_limits<int>::max(), std::numeric_limits<int>::min(),
                            std::numeric_limits<int>::max(), std::numeric_limits<int>::min()};
    for (int j = first; j <= last; ++j) {
      if (windows_[j].empty()) continue;
      cover = {std::min(cover.u_min, windows_[j].u_min), std::max(cover.u_max, windows_[j].u_max),
               std::min(cover.v_min, windows_[j].v_min), std::max(cover.v_max, windows_[j].v_max)};
    }
    if (cover.empty()) continue;
    for (int v = cover.v_min; v <= cover.v_max; v += size) {
      for (int u = cover.u_min; u <= cover.u_max; u += size) {
        Node node{first, last, u, v, top_level, 0};
        if (!NodeInWindows(node)) continue;
        node.bound = NodeBound(node);
        if (stats) ++stats->bounds;
        roots.nodes.push_back(node);
      }
    }
  }
  return roots;
}

Candidate CorrelativeMatcher::BranchAndBound(const BranchAndBoundOptions& options,
                                             const std::optional<PeakExclusion>& exclude,
                                             SearchStats* stats, const SearchRoots* roots) const {
  SearchStats local;
  SearchStats& counts = stats ? *stats : local;
  SearchRoots made;
  if (roots == nullptr) {
    made = Roots(options.top_level, options.rotation_group, &counts);
    roots = &made;
  }
  INGRESS_CHECK(
      roots->top_level == options.top_level && roots->rotation_group == options.rotation_group,
      "the roots are of this search's top level and rotation group");
  std::vector<Node> nodes;
  nodes.reserve(roots->nodes.size());
  for (const Node& node : roots->nodes) {
    if (!exclude || !NodeExcluded(*exclude, node)) nodes.push_back(node);
  }
  // Starting from min_score, every block that cannot beat it is pruned at once.
  Candidate best;
  best.score = options.min_score;
  Descend(nodes, exclude, best, counts);
  if (best.rotation < 0) best.score = 0;
  return best;
}

void CorrelativeMatcher::Descend(std::vector<Node>& nodes,
                                 const std::optional<PeakExclusion>& exclude, Candidate& best,
                                 SearchStats& stats) const {
  std::sort(nodes.begin(), nodes.end(),
            [](const Node& a, const Node& b) { return a.bound > b.bound; });
  for (const Node& node : nodes) {
    if (node.bound <= best.score) break;  // sorted: no later node can beat the best either
    if (node.first == node.last && node.level == 0) {
      best = {node.first, node.u, node.v, node.bound};  // a leaf's bound is its exact score
      continue;
    }
    std::vector<Node> children;
    if (node.first != node.last) {
      // Split the rotations first: their shared bound is the loosest part.
      const int middle = (node.first + node.last) / 2;
      children.push_back({node.first, middle, node.u, node.v, node.level, 0});
      children.push_back({middle + 1, node.last, node.u, node.v, node.level, 0});
    } else {
      const int half = 1 << (node.level - 1);
      for (int b = 0; b < 2; ++b) {
        for (int a = 0; a < 2; ++a) {
          children.push_back(
              {node.first, node.first, node.u + a * half, node.v + b * half, node.level - 1, 0});
        }
      }
    }
    std::vector<Node> kept;
    for (Node& child : children) {
      if (!NodeInWindows(child)) continue;
      const bool leaf = child.first == child.last && child.level == 0;
      if (exclude && (leaf ? Excluded(*exclude, child.first, child.u, child.v)
                           : NodeExcluded(*exclude, child))) {
        continue;
      }
      child.bound = NodeBound(child);
      ++(leaf ? stats.leaves : stats.bounds);
      if (child.bound > best.score) kept.push_back(child);
    }
    if (!kept.empty()) Descend(kept, exclude, best, stats);
  }
}

}  // namespace ingress::perception
