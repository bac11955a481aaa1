// Correlative matching of a view heightmap against the vehicle heightmap (DESIGN.md step 4; paper
// III-B, Figs. 8-9). The score of a candidate transform is the number of view cells with data that
// land on a model cell with data whose height differs from theirs by at most height_tolerance.
//
// Candidates are discrete: a rotation theta_j about a pivot (the view's data centroid, so that
// cells move as little as possible per radian) and a translation of whole model cells (u, v), so
//   p_model = R(theta_j) (p - pivot) + pivot + resolution (u, v).
// A view cell lands on the model cell floor((R(theta_j)(p - pivot) + pivot - origin) / resolution)
// + (u, v), computed once per rotation; both solvers below score exactly this function.
//
// Two solvers over the same candidates:
//  - Exhaustive: every candidate. The paper's search, and the oracle of the tests.
//  - BranchAndBound: exact, and fast. Translations are searched per rotation in blocks of
//    2^k x 2^k cells (Olson 2009, "Real-time correlative scan matching"; the fast correlative
//    scan matcher of Cartographer does the same). The bound of a block counts the view cells whose
//    2^k window of the model holds some height within tolerance of theirs: each model cell's
//    height is a bit in a 64-bin mask, the masks are OR-pooled over every window of each level,
//    and a view cell tests its window's mask against the bins its own height can match. A block
//    whose bound does not exceed the best score found so far is never opened, and as no bound is
//    below the true score of any candidate inside it, the optimum is the exhaustive one.
//    Whole ranges of rotations are bounded the same way first: over a range of rotations each cell
//    stays within a known radius of where the middle rotation puts it, so widening its window by
//    that radius bounds every rotation of the range at once.
#ifndef INGRESS_PERCEPTION_INTERNAL_CORRELATIVE_SEARCH_H_
#define INGRESS_PERCEPTION_INTERNAL_CORRELATIVE_SEARCH_H_

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cstdint>
#include <optional>
#include <vector>

#include "perception/heightmap.h"
#include "perception/registration_types.h"

namespace ingress::perception {

// A view cell with data: its centre in the view frame and its height.
struct ViewCell {
  Eigen::Vector2d centre;
  float height = 0;
};
std::vector<ViewCell> CellsWithData(const Heightmap& view);
// The mean of the cells' centres (the origin for none): the pivot the searches rotate about.
Eigen::Vector2d Centroid(const std::vector<ViewCell>& cells);

// The model at the search resolution: its heights for the exact test and, for each level k, the
// OR of the height-bin masks of every window of 2^k x 2^k cells.
class MatchModel {
 public:
  // Height bins are height_tolerance / 2 wide from 0 m (the rectified ground); the last bin holds
  // every height above. Contract: height_tolerance > 0, levels >= 1.
  MatchModel(Heightmap heights, double height_tolerance, int levels);

  const Heightmap& heights() const { return heights_; }
  double tolerance() const { return tolerance_; }
  int levels() const { return static_cast<int>(pooled_.size()); }

  // Whether model cell (col, row) holds data within tolerance of h; false outside the grid.
  bool Matches(int col, int row, float h) const;
  // The OR of the bin masks of the cells [col, col + 2^level) x [row, row + 2^level); 0 when the
  // window misses the grid. Inline: it is the inner loop of every bound.
  std::uint64_t WindowMask(int level, int col, int row) const {
    const Level& grid = pooled_[static_cast<std::size_t>(level)];
    const unsigned c = static_cast<unsigned>(col + grid.pad);
    const unsigned r = static_cast<unsigned>(row + grid.pad);
    if (c >= static_cast<unsigned>(grid.cols) || r >= static_cast<unsigned>(grid.rows)) return 0;
    return grid.masks[static_cast<std::size_t>(r) * grid.cols + c];
  }
  // The bins a model height within tolerance of h can fall in.
  std::uint64_t MatchingBins(float h) const;
  int Bin(float h) const;

 private:
  struct Level {
    int pad = 0;  // 2^level - 1: windows start from col = -pad
    int cols = 0, rows = 0;
    std::vector<std::uint64_t> masks;
  };
  Heightmap heights_;
  double tolerance_;
  float bin_width_;
  std::vector<Level> pooled_;
};

// Translations (u, v) in whole model cells, inclusive ranges.
struct TranslationWindow {
  int u_min = 0, u_max = -1, v_min = 0, v_max = -1;
  bool empty() const { return u_min > u_max || v_min > v_max; }
  bool Contains(int u, int v) const { return u >= u_min && u <= u_max && v >= v_min && v <= v_max; }
};

// The candidates: rotations about the pivot and, per rotation, a translation window. Without
// windows every translation at which some view cell lands on the grid is a candidate.
struct SearchSpace {
  Eigen::Vector2d pivot = Eigen::Vector2d::Zero();
  std::vector<double> angles;
  std::vector<TranslationWindow> windows;  // empty, or one per angle (clipped to the overlap)
};

// `count` rotations evenly over [0, 2 pi), starting at 0.
std::vector<double> FullTurn(int count);

struct Candidate {
  int rotation = -1;  // index into SearchSpace::angles; -1: no candidate scores above 0
  int u = 0, v = 0;
  int score = 0;
  friend bool operator==(const Candidate&, const Candidate&) = default;
};

// Candidates near a peak, left out when looking for the second distinct peak: those within
// max_angle of its rotation and within max_cells (Euclidean, in cells) of its translation. The
// translation is where the pivot lands, so the distance is how far the view's data moved.
struct PeakExclusion {
  double angle = 0;
  int u = 0, v = 0;
  double max_angle = 0;
  double max_cells = 0;
};

// Where the branch and bound starts: blocks of 2^top_level x 2^top_level translations, each over
// `rotation_group` consecutive rotations (1: every rotation on its own). Contract: top_level <
// the model's levels; a rotation range whose widened windows need a level the model lacks is
// bounded more loosely (still never below the true score).
struct BranchAndBoundOptions {
  int top_level = 6;
  int rotation_group = 16;
  int min_score = 0;  // only candidates scoring above this are looked for
};

class CorrelativeMatcher;

// The blocks a branch and bound starts from, with their bounds (CorrelativeMatcher::Roots): every
// search of one matcher with the same top level and rotation group starts from the same ones, so
// a second search (the second peak's) takes them from the first rather than bounding them again.
class SearchRoots {
 private:
  friend class CorrelativeMatcher;
  struct Node {
    int first, last, u, v, level, bound;
  };
  int top_level = -1, rotation_group = 0;
  std::vector<Node> nodes;  // in the order the search makes them
};

class CorrelativeMatcher {
 public:
  // Contract: every window (if given) belongs to an angle. The matcher keeps references to
  // `model`, which must outlive it.
  CorrelativeMatcher(const MatchModel& model, const std::vector<ViewCell>& view, SearchSpace space);

  const SearchSpace& space() const { return space_; }
  int view_cells() const { return static_cast<int>(heights_.size()); }
  // The window searched at a rotation: the given one clipped to the overlap with the grid.
  const TranslationWindow& window(int rotation) const { return windows_[rotation]; }

  // The exact score of a candidate.
  int Score(int rotation, int u, int v) const;
  // An upper bound of Score over the block [u, u + 2^level) x [v, v + 2^level) at `rotation`.
  int Bound(int rotation, int u, int v, int level) const;
  // An upper bound of Score over rotations [first, last] and, at every one of them, the block of
  // translations [u, u + 2^level) x [v, v + 2^level).
  int RangeBound(int first, int last, int u, int v, int level) const;
  // The candidate as a transform from the view frame to the model frame.
  Transform2D TransformOf(const Candidate& c) const;

  // The best candidate (ties: the first in rotation, then v, then u order), leaving out those an
  // exclusion covers; none (rotation -1, score 0) when no candidate scores above min_score.
  Candidate Exhaustive(const std::optional<PeakExclusion>& exclude = std::nullopt,
                       int min_score = 0) const;
  // A candidate of the same score as Exhaustive's (ties may differ). From `roots` when given
  // (Roots with the options' top level and rotation group; contract), which gives the same
  // candidate as without them, without bounding the roots again.
  Candidate BranchAndBound(const BranchAndBoundOptions& options,
                           const std::optional<PeakExclusion>& exclude = std::nullopt,
                           SearchStats* stats = nullptr, const SearchRoots* roots = nullptr) const;
  // Every root block of a search from top_level with rotation_group rotations together that meets
  // the windows, bounded (counted in stats).
  SearchRoots Roots(int top_level, int rotation_group, SearchStats* stats = nullptr) const;

 private:
  // Rotations [first, last] and the translations [u, u + 2^level) x [v, v + 2^level) at each.
  using Node = SearchRoots::Node;
  bool Excluded(const PeakExclusion& e, int rotation, int u, int v) const;
  bool NodeExcluded(const PeakExclusion& e, const Node& node) const;
  bool NodeInWindows(const Node& node) const;
  int NodeBound(const Node& node) const;
  void Descend(std::vector<Node>& nodes, const std::optional<PeakExclusion>& exclude,
               Candidate& best, SearchStats& stats) const;

  const MatchModel& model_;
  SearchSpace space_;
  std::vector<float> heights_;          // per view cell
  std::vector<std::uint64_t> bins_;     // per view cell: MatchingBins(height)
  std::vector<double> radius_cells_;    // per view cell: distance from the pivot, in cells
  std::vector<std::vector<int>> cols_;  // per rotation, per view cell: the landing cell at (0, 0)
  std::vector<std::vector<int>> rows_;
  std::vector<TranslationWindow> windows_;
};

// The heightmap pooled by `factor`: each cell the maximum of a factor x factor block (the paper's
// 1/2 and 1/4 resolutions). Same origin. Contract: factor >= 1.
Heightmap Downsample(const Heightmap& heightmap, int factor);

}  // namespace ingress::perception

#endif  // INGRESS_PERCEPTION_INTERNAL_CORRELATIVE_SEARCH_H_
