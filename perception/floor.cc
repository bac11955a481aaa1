#include "perception/floor.h"

#include <pcl/common/point_tests.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <optional>
#include <random>

#include "core/format.h"
#include "core/grid_cell.h"
#include "perception/internal/best_window.h"
#include "perception/internal/horizontal_plane.h"
#include "perception/internal/particle_filter.h"
#include "perception/internal/summed_area_table.h"

namespace ingress::perception {
namespace {

// A cell's part in the rectangle's objective (floor.h): a floor cell 1, an obstacle or other cell
// -1, an empty one -free_weight. FloorCells::Objective is its sum over a window.
double CellScore(FloorCell cell, double free_weight) {
  switch (cell) {
    case FloorCell::kFloor:
      return 1.0;
    case FloorCell::kObstacle:
    case FloorCell::kOther:
      return -1.0;
    case FloorCell::kEmpty:
      return -free_weight;
  }
  return 0.0;
}

// Cell windows over the grid, counted in O(1) by summed-area tables.
class FloorCells {
 public:
  FloorCells(int cols, int rows, const std::vector<FloorCell>& cells) : cols_(cols), rows_(rows) {
    std::vector<std::uint8_t> floor(cells.size()), blocked(cells.size()), empty(cells.size());
    for (std::size_t i = 0; i < cells.size(); ++i) {
      floor[i] = cells[i] == FloorCell::kFloor;
      blocked[i] = cells[i] == FloorCell::kObstacle || cells[i] == FloorCell::kOther;
      empty[i] = cells[i] == FloorCell::kEmpty;
    }
    floor_ = SummedAreaTable::FromMask(cols, rows, floor);
    blocked_ = SummedAreaTable::FromMask(cols, rows, blocked);
    empty_ = SummedAreaTable::FromMask(cols, rows, empty);
  }
  int cols() const { return cols_; }
  int rows() const { return rows_; }
  std::int64_t Floor(const CellWindow& w) const { return floor_.Count(w); }
  std::int64_t Blocked(const CellWindow& w) const { return blocked_.Count(w); }
  std::int64_t Empty(const CellWindow& w) const { return empty_.Count(w); }
  double Objective(const CellWindow& w, double free_weight) const {
    return static_cast<double>(Floor(w) - Blocked(w)) - free_weight * static_cast<double>(Empty(w));
  }

 private:
  int cols_, rows_;
  SummedAreaTable floor_ = SummedAreaTable::FromMask(0, 0, {});
  SummedAreaTable blocked_ = SummedAreaTable::FromMask(0, 0, {});
  SummedAreaTable empty_ = SummedAreaTable::FromMask(0, 0, {});
};

struct Grid {
  Eigen::Vector2d origin;
  double cell = 0;
  int cols = 0, rows = 0;
  int Col(double x) const { return RoundToCell((x - origin.x()) / cell); }
  int Row(double y) const { return RoundToCell((y - origin.y()) / cell); }
  double X(int col) const { return origin.x() + col * cell; }
  double Y(int row) const { return origin.y() + row * cell; }
};

// The points of one cell that impinge on the floor (step 5): higher than the plane threshold,
// up to the clearance.
struct ImpingingPoints {
  int count = 0;
  Eigen::Vector3f min = Eigen::Vector3f::Zero(), max = Eigen::Vector3f::Zero();  // once count > 0
  void Merge(const ImpingingPoints& other) {
    if (other.count == 0) return;
    min = count == 0 ? other.min : min.cwiseMin(other.min);
    max = count == 0 ? other.max : max.cwiseMax(other.max);
    count += other.count;
  }
  void Add(const Eigen::Vector3f& p) { Merge({1, p, p}); }
};

// The band about the plane that holds the floor's points: the RANSAC threshold, or, where the
// floor's own points spread wider (a sparse lidar's 2-3 cm range noise), noise_band_sigmas of
// their spread (a robust sigma, 1.4826 times the median absolute residual of the points in the
// band), widened until it holds (at most noise_band_rounds times). A band holding a truncated
// normal's centre underestimates its sigma; each round widens it, and it settles near
// noise_band_sigmas sigma. It never narrows, so a sensor whose floor lies within the threshold
// (the Xtion, a view's RealSense) is classified exactly as with none; 0 rounds (the default)
// keeps the threshold.
double FloorBand(const pcl::PointCloud<pcl::PointXYZ>& slice, const GroundPlane& plane,
                 const FloorConfig& config) {
  double band = config.ransac_threshold;
  std::vector<double> residuals;
  for (int round = 0; round < config.noise_band_rounds; ++round) {
    residuals.clear();
    for (const auto& p : slice) {
      const double d = std::abs(p.z - plane.HeightAt(p.x, p.y));
      if (d <= band) residuals.push_back(d);
    }
    if (residuals.size() < 3) break;
    const auto middle = residuals.begin() + static_cast<std::ptrdiff_t>(residuals.size() / 2);
    std::nth_element(residuals.begin(), middle, residuals.end());
    constexpr double kMadToSigma = 1.4826;  // a normal's sigma over its median absolute deviation
    const double wider = config.noise_band_sigmas * kMadToSigma * *middle;
    if (wider <= band) break;
    band = wider;
  }
  return band;
}

// The cell of the grid a point falls in, computed as ClassifyCells does (single precision);
// nothing outside the grid.
struct CellIndexer {
  explicit CellIndexer(const Grid& grid)
      : x0(static_cast<float>(grid.origin.x())),
        y0(static_cast<float>(grid.origin.y())),
        per_cell(static_cast<float>(1 / grid.cell)),
        cols(grid.cols),
        rows(grid.rows) {}
  std::optional<std::size_t> operator()(const pcl::PointXYZ& p) const {
    const float u = (p.x - x0) * per_cell, v = (p.y - y0) * per_cell;
    if (u < 0 || v < 0 || u >= static_cast<float>(cols) || v >= static_cast<float>(rows)) {
      return std::nullopt;
    }
    const int col = std::min(cols - 1, static_cast<int>(u));
    const int row = std::min(rows - 1, static_cast<int>(v));
    return static_cast<std::size_t>(row) * cols + col;
  }
  float x0, y0, per_cell;
  int cols, rows;
};

// What step 2 reads of the cloud, once for every plane tried: the points that may lie within the
// clearance or the band of one of them, and the cells holding a point higher over all of them (the
// dashboard, the cushion, the wheel overhead), which are the same to every plane. A view's points
// over its floor's clearance are half of it or more, and each plane tried would read them again.
struct CellInput {
  pcl::PointCloud<pcl::PointXYZ> low;
  std::vector<std::uint8_t> high;  // per cell, row-major
};

// `top`: no plane tried puts a point higher than this within its clearance or twice its band.
CellInput SplitForCells(const pcl::PointCloud<pcl::PointXYZ>& points, const Grid& grid,
                        double top) {
  CellInput in;
  in.high.assign(static_cast<std::size_t>(grid.cols) * grid.rows, 0);
  const CellIndexer index(grid);
  for (const auto& p : points) {
    if (!pcl::isFinite(p)) continue;
    const auto i = index(p);
    if (!i) continue;
    if (p.z > top) {
      in.high[*i] = 1;
    } else {
      in.low.push_back(p);
    }
  }
  return in;
}

// Step 2: classify every cell of the vehicle rectangle against the plane, within `band` of it
// (FloorBand); `impinging` receives each cell's impinging points, for step 5, from the same pass
// over the points.
std::vector<FloorCell> ClassifyCells(const CellInput& input, const GroundPlane& plane,
                                     const Grid& grid, double band, const FloorConfig& config,
                                     std::vector<ImpingingPoints>& impinging) {
  // Per cell: the points near the plane (within twice the band) and their mean offset, and
  // whether any point is clearly above it (up to the clearance, or higher) or below it. A cell is
  // floor by the mean, not by any one point, so that sensor noise does not make the chassis 4 cm
  // below the floor's edge into floor, nor a floor point 2.5 cm high into an obstacle.
  const std::size_t n = static_cast<std::size_t>(grid.cols) * grid.rows;
  const double near = 2 * band;
  std::vector<double> sum(n, 0);
  std::vector<int> count(n, 0);
  std::vector<std::uint8_t> above(n, 0), high = input.high, below(n, 0);
  impinging.assign(n, {});
  // The plane as z = slope_x x + slope_y y + z0, and the cell index, in single precision: this
  // pass over the view's points, once per plane tried, is most of the detector's time.
  const float slope_x = static_cast<float>(-plane.normal.x() / plane.normal.z());
  const float slope_y = static_cast<float>(-plane.normal.y() / plane.normal.z());
  const float z0 = static_cast<float>(-plane.offset / plane.normal.z());
  const CellIndexer index(grid);
  const float threshold = static_cast<float>(band);
  const float clearance = static_cast<float>(config.clearance);
  for (const auto& p : input.low) {
    const auto cell = index(p);
    if (!cell) continue;
    const float d = p.z - (slope_x * p.x + slope_y * p.y + z0);
    const std::size_t i = *cell;
    if (d > threshold && d <= clearance) impinging[i].Add(p.getVector3fMap());
    if (std::abs(d) <= near) {
      sum[i] += d, ++count[i];
    } else if (d > 0 && d <= clearance) {
      above[i] = 1;
    } else if (d > 0) {
      high[i] = 1;
    } else {
      below[i] = 1;
    }
  }
  std::vector<FloorCell> cells(n, FloorCell::kEmpty);
  for (std::size_t i = 0; i < n; ++i) {
    const bool on = count[i] > 0 && std::abs(sum[i] / count[i]) <= band / 2;
    // Something high over a cell is an obstacle only if no floor is seen under it: the dashboard
    // or the seat, not the steering wheel overhead.
    if (above[i] || (high[i] && !on)) {
      cells[i] = FloorCell::kObstacle;
    } else if (on) {
      cells[i] = FloorCell::kFloor;
    } else if (below[i] || count[i] > 0) {
      cells[i] = FloorCell::kOther;
    }
  }
  return cells;
}

struct ColumnBounds {
  int lo = 0, hi = 0;                  // the rectangle stays within columns [lo, hi)
  int min_length = 1, max_length = 1;  // in cells
};

// Step 3, the paper's part: (x_floor, l_floor) at full width by the particle filter.
CellWindow ParticleFilterSearch(const FloorCells& cells, const Grid& grid,
                                const ColumnBounds& bounds, const FloorConfig& config,
                                std::uint64_t seed, double& objective, int& evaluated) {
  struct State {
    double centre = 0, length = 0;
  };
  const double lo = grid.X(bounds.lo), hi = grid.X(bounds.hi);
  const double length_min = bounds.min_length * grid.cell;
  const double length_max = bounds.max_length * grid.cell;
  auto window = [&](const State& s) {
    const int begin = grid.Col(s.centre - s.length / 2), end = grid.Col(s.centre + s.length / 2);
    return CellWindow{std::clamp(begin, bounds.lo, bounds.hi), 0,
                      std::clamp(end, bounds.lo, bounds.hi), cells.rows()};
  };
  auto allows = [&](const State& s) {
    return s.length >= length_min && s.length <= length_max && s.centre - s.length / 2 >= lo &&
           s.centre + s.length / 2 <= hi;
  };
  auto prior = [&](std::mt19937_64& rng) {
    std::uniform_real_distribution<double> u(0.0, 1.0);
    State s;
    s.length = length_min + u(rng) * (length_max - length_min);
    s.centre = lo + s.length / 2 + u(rng) * std::max(0.0, hi - lo - s.length);
    return s;
  };
  auto score = [&](const State& s) { return cells.Objective(window(s), config.free_weight); };
  auto perturb = [&](State& s, double diffusion, std::mt19937_64& rng) {
    std::normal_distribution<double> normal(0.0, config.diffusion * diffusion);
    s.centre += normal(rng);
    s.length += normal(rng);
  };
  std::mt19937_64 rng(seed);
  const auto result =
      RunParticleFilter<State>(config.particles, config.iterations, config.final_diffusion, rng,
                               prior, allows, score, perturb);
  objective = result.score;
  evaluated = result.scores_evaluated;
  return window(result.best);
}

// Step 3, ours: each edge to its best position given the other three, until none moves.
CellWindow RefineEdges(const FloorCells& cells, CellWindow w, const ColumnBounds& bounds,
                       const FloorConfig& config, int& evaluated) {
  auto objective = [&](const CellWindow& c) {
    ++evaluated;
    return cells.Objective(c, config.free_weight);
  };
  for (int pass = 0; pass < config.refine_max_passes; ++pass) {
    const CellWindow before = w;
    double best = objective(w);
    auto try_edge = [&](int CellWindow::*edge, int from, int to) {
      for (int v = from; v <= to; ++v) {
        CellWindow c = w;
        c.*edge = v;
        const double o = objective(c);
        if (o > best) best = o, w = c;
      }
    };
    try_edge(&CellWindow::col_begin, std::max(bounds.lo, w.col_end - bounds.max_length),
             w.col_end - bounds.min_length);
    try_edge(&CellWindow::col_end, w.col_begin + bounds.min_length,
             std::min(bounds.hi, w.col_begin + bounds.max_length));
    try_edge(&CellWindow::row_begin, 0, w.row_end - 1);
    try_edge(&CellWindow::row_end, w.row_begin + 1, cells.rows());
    if (w.col_begin == before.col_begin && w.col_end == before.col_end &&
        w.row_begin == before.row_begin && w.row_end == before.row_end) {
      break;
    }
  }
  return w;
}

// The window around every floor cell within the column bounds, shortened to the longest allowed
// length about its middle; nothing without floor cells.
std::optional<CellWindow> FloorCellBox(const std::vector<FloorCell>& cells, const Grid& grid,
                                       const ColumnBounds& bounds) {
  CellWindow box{grid.cols, grid.rows, -1, -1};
  for (int row = 0; row < grid.rows; ++row) {
    for (int col = bounds.lo; col < bounds.hi; ++col) {
      if (cells[static_cast<std::size_t>(row) * grid.cols + col] != FloorCell::kFloor) continue;
      box.col_begin = std::min(box.col_begin, col), box.col_end = std::max(box.col_end, col + 1);
      box.row_begin = std::min(box.row_begin, row), box.row_end = std::max(box.row_end, row + 1);
    }
  }
  if (box.col_end < 0) return std::nullopt;
  const int length = box.col_end - box.col_begin;
  if (length > bounds.max_length) {
    box.col_begin += (length - bounds.max_length) / 2;
    box.col_end = box.col_begin + bounds.max_length;
  } else if (length < bounds.min_length) {
    box.col_end = std::min(bounds.hi, box.col_begin + bounds.min_length);
    box.col_begin = box.col_end - bounds.min_length;
  }
  return box;
}

// Step 4: what the band just beyond one edge holds.
EdgeBound Bound(const FloorCells& cells, const CellWindow& band, bool at_vehicle_edge) {
  if (at_vehicle_edge) return EdgeBound::kVehicleEdge;
  const std::int64_t floor = cells.Floor(band), blocked = cells.Blocked(band),
                     empty = cells.Empty(band);
  if (floor > blocked && floor > empty) return EdgeBound::kSearchLimit;
  return blocked >= empty ? EdgeBound::kStructure : EdgeBound::kMissingData;
}

// Step 5: the impinging points over the rectangle, clustered. The clusters are the connected
// sets of the rectangle's cells that hold impinging points, a cell joined to those within
// impingement_cluster (at least its eight neighbours). Written here rather than PCL's Euclidean
// clustering of the points: the cells are filled by the classification's pass over the points
// already, and a KD-tree over a view's impinging points took 2-2.5 ms, half the detector's
// budget (BM_Floor).
std::vector<FloorImpingement> Impingements(const std::vector<ImpingingPoints>& impinging,
                                           const Grid& grid, const CellWindow& w,
                                           const FloorConfig& config) {
  const int reach = std::max(1, static_cast<int>(config.impingement_cluster / grid.cell));
  const int cols = w.col_end - w.col_begin, rows = w.row_end - w.row_begin;
  auto cell = [&](int col, int row) -> const ImpingingPoints& {
    return impinging[static_cast<std::size_t>(row) * grid.cols + col];
  };
  std::vector<std::uint8_t> seen(static_cast<std::size_t>(cols) * rows, 0);
  auto mark = [&](int col, int row) -> std::uint8_t& {
    return seen[static_cast<std::size_t>(row - w.row_begin) * cols + (col - w.col_begin)];
  };
  std::vector<FloorImpingement> out;
  std::vector<std::pair<int, int>> stack;
  for (int row = w.row_begin; row < w.row_end; ++row) {
    for (int col = w.col_begin; col < w.col_end; ++col) {
      if (cell(col, row).count == 0 || mark(col, row)) continue;
      ImpingingPoints cluster;
      mark(col, row) = 1;
      stack.assign(1, {col, row});
      while (!stack.empty()) {
        const auto [c, r] = stack.back();
        stack.pop_back();
        cluster.Merge(cell(c, r));
        for (int rr = std::max(w.row_begin, r - reach); rr <= std::min(w.row_end - 1, r + reach);
             ++rr) {
          for (int cc = std::max(w.col_begin, c - reach); cc <= std::min(w.col_end - 1, c + reach);
               ++cc) {
            if (cell(cc, rr).count == 0 || mark(cc, rr)) continue;
            mark(cc, rr) = 1;
            stack.emplace_back(cc, rr);
          }
        }
      }
      if (cluster.count < config.impingement_min_points) continue;
      out.push_back({{cluster.min.cast<double>(), cluster.max.cast<double>()}, cluster.count});
    }
  }
  return out;
}

Grid VehicleGrid(const VehicleExtent& vehicle, double cell) {
  Grid grid;
  grid.cell = cell;
  grid.cols = std::max(1, static_cast<int>(std::ceil(vehicle.length / cell)));
  grid.rows = std::max(1, static_cast<int>(std::ceil(vehicle.width / cell)));
  grid.origin = {-grid.cols * cell / 2, -grid.rows * cell / 2};
  return grid;
}

ColumnBounds Bounds(const Grid& grid, const FloorConfig& config, const FloorLimits& limits) {
  ColumnBounds b;
  b.lo = limits.x_min ? std::clamp(grid.Col(*limits.x_min), 0, grid.cols) : 0;
  b.hi = limits.x_max ? std::clamp(grid.Col(*limits.x_max), 0, grid.cols) : grid.cols;
  b.min_length = std::max(1, static_cast<int>(std::lround(config.length_min / grid.cell)));
  b.max_length =
      std::max(b.min_length, static_cast<int>(std::lround(config.length_max / grid.cell)));
  b.max_length = std::min(b.max_length, std::max(1, b.hi - b.lo));
  return b;
}

// A layer of the slice parallel to a reference plane, and how many points it was placed on.
struct Layer {
  GroundPlane plane;
  int points = 0;
  // The cells with a slice point within twice the band of the layer: ClassifyCells' floor cells
  // hold the mean of their points within twice the band within half of it, so a rectangle on the
  // layer scores no more than this, but for floor cells the slice leaves out (the vehicle's ends
  // beyond floor.end_clearance, heights beyond a view's FloorLimits), where a floor is not. A
  // layer that cannot outscore the best rectangle so far is not searched (FindFloor): a view's
  // sills and steps, mostly. Infinite where the bound does not hold (a noise band).
  double most_floor_cells = std::numeric_limits<double>::infinity();
};

// The slice's layers parallel to `plane` within floor.layer_reach of it (ours): a sill, a step or a
// side strip a few centimetres below the floor, or the floor above them. RANSAC's plane holds the
// most slice points within its threshold, and a band 2 cm about a plane can lie between two layers
// 3-4 cm apart, or on the one a sensor sees most densely (a side strip seen from outside, rather
// than the cab's floor beyond it); docs/measurements.md. Which layer is the floor is the
// rectangle's business: its objective counts cells, not points (FindFloor). A layer is an offset
// from the plane whose window of layer_band either side holds points in the most cells, each cell
// counted once however many points it holds: at least layer_min_share of the best window's cells,
// and more than twice layer_band from a better layer, and from the plane itself when
// `plane_is_tried` (the caller tries it anyway). At most layer_candidates, best first.
std::vector<Layer> ParallelLayers(const pcl::PointCloud<pcl::PointXYZ>& slice,
                                  const GroundPlane& plane, bool plane_is_tried, const Grid& grid,
                                  const FloorConfig& config) {
  std::vector<Layer> layers;
  if (config.layer_candidates == 0) return layers;
  // The offsets' resolution, layer_reach / kLayerBinsEachSide (2.5 mm at 6 cm); a cell's offsets
  // fit a 64-bit mask.
  constexpr int kLayerBinsEachSide = 24, kLayerBins = 2 * kLayerBinsEachSide + 1;
  const double step = config.layer_reach / kLayerBinsEachSide;
  std::vector<std::uint64_t> masks(static_cast<std::size_t>(grid.cols) * grid.rows, 0);
  // Every slice point's offset from the plane within reach of it, counted in a fine histogram
  // (a tenth of a millimetre, far under any sensor's noise) that the layers' refits below read
  // rather than the points; and each cell's bins. In single precision, as the cells are classified.
  constexpr double kFineStep = 1e-4;  // m
  const double reach = config.layer_reach + config.layer_band;
  const int fine_each_side = static_cast<int>(std::ceil(reach / kFineStep));
  std::vector<int> fine(static_cast<std::size_t>(2 * fine_each_side + 1), 0);
  const float slope_x = static_cast<float>(-plane.normal.x() / plane.normal.z());
  const float slope_y = static_cast<float>(-plane.normal.y() / plane.normal.z());
  const float z0 = static_cast<float>(-plane.offset / plane.normal.z());
  // A distance along the normal is the height over the plane times the normal's z.
  const float along = static_cast<float>(plane.normal.z());
  const float per_step = static_cast<float>(1 / step), per_fine = static_cast<float>(1 / kFineStep);
  const float within = static_cast<float>(reach);
  const CellIndexer index(grid);
  for (const auto& p : slice) {
    const float d = (p.z - (slope_x * p.x + slope_y * p.y + z0)) * along;
    if (!(std::abs(d) <= within)) continue;
    ++fine[static_cast<std::size_t>(std::clamp(
        static_cast<int>(std::lround(d * per_fine)) + fine_each_side, 0, 2 * fine_each_side))];
    const int bin = static_cast<int>(std::lround(d * per_step));
    const auto cell = index(p);
    if (std::abs(bin) > kLayerBinsEachSide || !cell) continue;
    masks[*cell] |= std::uint64_t{1} << (bin + kLayerBinsEachSide);
  }
  // The median offset of the points within layer_band of `offset`, and how many they are.
  const auto median_near = [&](double offset, int& count) -> double {
    const int lo =
        std::max(0, RoundToCell((offset - config.layer_band) / kFineStep) + fine_each_side);
    const int hi = std::min(2 * fine_each_side,
                            RoundToCell((offset + config.layer_band) / kFineStep) + fine_each_side);
    count = 0;
    for (int b = lo; b <= hi; ++b) count += fine[static_cast<std::size_t>(b)];
    int seen = 0;
    for (int b = lo; b <= hi; ++b) {
      seen += fine[static_cast<std::size_t>(b)];
      if (2 * seen > count) return (b - fine_each_side) * kFineStep;
    }
    return offset;
  };
  const int half = std::min(kLayerBins, RoundToCell(config.layer_band / step));
  std::array<std::uint64_t, kLayerBins> windows{};
  for (int o = 0; o < kLayerBins; ++o) {
    for (int b = std::max(0, o - half); b <= std::min(kLayerBins - 1, o + half); ++b) {
      windows[o] |= std::uint64_t{1} << b;
    }
  }
  std::array<int, kLayerBins> support{};
  for (const std::uint64_t mask : masks) {
    if (mask == 0) continue;
    for (int o = 0; o < kLayerBins; ++o) support[o] += (mask & windows[o]) != 0;
  }
  std::array<int, kLayerBins> order{};
  for (int o = 0; o < kLayerBins; ++o) order[o] = o;
  std::stable_sort(order.begin(), order.end(),
                   [&](int a, int b) { return support[a] > support[b]; });
  const double least = config.layer_min_share * support[order[0]];
  std::vector<int> taken;
  if (plane_is_tried) taken.push_back(kLayerBinsEachSide);  // the plane's own offset
  for (const int best : order) {
    if (static_cast<int>(layers.size()) >= config.layer_candidates || support[best] == 0 ||
        support[best] < least) {
      break;
    }
    // A peak's offset is the middle of its plateau (a layer thinner than the bins holds the same
    // cells in every window over it).
    int lo = best, hi = best;
    while (lo > 0 && support[lo - 1] == support[best]) --lo;
    while (hi < kLayerBins - 1 && support[hi + 1] == support[best]) ++hi;
    const int o = (lo + hi) / 2;
    const bool peak = (lo == 0 || support[best] > support[lo - 1]) &&
                      (hi == kLayerBins - 1 || support[best] > support[hi + 1]);
    const bool apart =
        std::all_of(taken.begin(), taken.end(), [&](int t) { return std::abs(o - t) > 2 * half; });
    if (!peak || !apart) continue;
    taken.push_back(o);
    // The plane raised by the offset, then moved to the median offset of the points within
    // layer_band of it until they stay the same. Its tilt stays the reference's: a least-squares
    // tilt from a band this thin about a small, noisy patch of floor (a Hokuyo view's) leans by
    // its noise and would change the floor a well-fitted plane found.
    double offset = (o - kLayerBinsEachSide) * step;
    int near = 0;
    for (int round = 0; round <= config.refit_rounds; ++round) {
      int now = 0;
      const double moved = median_near(offset, now);
      if (now == 0 || (now == near && moved == offset)) break;
      offset = moved;
      near = now;
    }
    if (near == 0) continue;
    Layer layer;
    layer.plane = plane;
    layer.plane.offset -= offset;
    layer.points = near;
    // The bound holds where the cells are classified within the RANSAC threshold (no noise band)
    // and every bin within twice it, and a bin for the offset's rounding, is in the masks.
    const int at = RoundToCell(offset / step) + kLayerBinsEachSide;
    const int reach_bins = static_cast<int>(std::ceil(2 * config.ransac_threshold / step)) + 1;
    if (config.noise_band_rounds == 0 && at - reach_bins >= 0 && at + reach_bins < kLayerBins) {
      std::uint64_t window = 0;
      for (int b = at - reach_bins; b <= at + reach_bins; ++b) window |= std::uint64_t{1} << b;
      layer.most_floor_cells = static_cast<double>(std::count_if(
          masks.begin(), masks.end(), [&](std::uint64_t m) { return (m & window) != 0; }));
    }
    layers.push_back(layer);
  }
  return layers;
}

// The median height of the points `indices` (not empty).
double LevelHeight(const pcl::PointCloud<pcl::PointXYZ>& cloud, const std::vector<int>& indices) {
  std::vector<float> heights;
  heights.reserve(indices.size());
  for (const int i : indices) heights.push_back(cloud[i].z);
  const auto middle = heights.begin() + static_cast<std::ptrdiff_t>(heights.size() / 2);
  std::nth_element(heights.begin(), middle, heights.end());
  return *middle;
}

// Steps 2 to 5 on one plane of the slice: the cells, the rectangle, its edges and impingements.
// `objective` receives the rectangle's objective (the choice among layers, FindFloor).
FloorEstimate FloorOnPlane(const CellInput& input, const Layer& layer, double band,
                           const Grid& grid, const FloorConfig& config, std::uint64_t seed,
                           const FloorLimits& limits, double& objective) {
  FloorEstimate out;
  objective = -std::numeric_limits<double>::infinity();
  out.plane = layer.plane;
  out.plane_inliers = layer.points;

  // Step 2: the cells.
  out.grid_origin = grid.origin;
  out.grid_cell = grid.cell;
  out.grid_cols = grid.cols;
  out.grid_rows = grid.rows;
  std::vector<ImpingingPoints> impinging;
  out.band = band;
  out.cells = ClassifyCells(input, out.plane, grid, out.band, config, impinging);
  const FloorCells cells(grid.cols, grid.rows, out.cells);
  const ColumnBounds bounds = Bounds(grid, config, limits);
  if (bounds.hi - bounds.lo < bounds.min_length) {
    out.status = PartStatus::kNotSearched;
    out.reason = Format(
        "the limits from the other parts leave x in [%.2f, %.2f] m, shorter than "
        "floor.length_min = %.2f m",
        grid.X(bounds.lo), grid.X(bounds.hi), config.length_min);
    return out;
  }

  // Step 3: the paper's search, then the edges.
  const CellWindow coarse = ParticleFilterSearch(
      cells, grid, bounds, config, seed, out.particle_filter_objective, out.scores_evaluated);
  out.particle_filter = {grid.X(coarse.col_begin), grid.X(coarse.col_end), grid.Y(coarse.row_begin),
                         grid.Y(coarse.row_end)};
  // The paper's full width fails when only a strip of floor is seen (the particle filter then
  // settles on empty cells); the edges also start from the box around every floor cell, and the
  // better result stands.
  CellWindow w = RefineEdges(cells, coarse, bounds, config, out.scores_evaluated);
  if (const auto box = FloorCellBox(out.cells, grid, bounds)) {
    const CellWindow other = RefineEdges(cells, *box, bounds, config, out.scores_evaluated);
    if (cells.Objective(other, config.free_weight) > cells.Objective(w, config.free_weight)) {
      w = other;
    }
  }
  // Where those hold too little floor for one (floor.min_area), the exact optimum of the same
  // objective (internal/best_window.h): the particle filter and the edges are a local search.
  // Where a console splits the floor and floor cells lie scattered outside the cab (a fused
  // model's sides), both starts settled on empty cells, and a strip beside the cab won (issue 31:
  // a Mule model's floor 10 cm wide on the side step, 5 cm under the cab's floor, realistic_sweep
  // at seed 73). Only then, not always: on a floor seen between strips that see only a roof (each
  // such cell an obstacle), the exact optimum is one strip of floor where the local search keeps
  // the whole floor (VehiclePartsTest.CellsThatSeeOnlyTheRoofSayNothingOfTheCab).
  const auto floor_area = [&](const CellWindow& window) {
    return static_cast<double>(cells.Floor(window)) * grid.cell * grid.cell;
  };
  if (floor_area(w) < config.min_area) {
    std::vector<double> scores(out.cells.size());
    for (std::size_t i = 0; i < scores.size(); ++i) {
      scores[i] = CellScore(out.cells[i], config.free_weight);
    }
    const auto exact = BestWindow(scores, grid.cols, grid.rows,
                                  {bounds.lo, bounds.hi, bounds.min_length, bounds.max_length});
    if (exact &&
        cells.Objective(*exact, config.free_weight) > cells.Objective(w, config.free_weight)) {
      w = *exact;
    }
  }
  objective = cells.Objective(w, config.free_weight);
  out.rectangle = {grid.X(w.col_begin), grid.X(w.col_end), grid.Y(w.row_begin), grid.Y(w.row_end)};
  const std::int64_t in = cells.Floor(w), blocked = cells.Blocked(w);
  const double area_cells =
      static_cast<double>((w.col_end - w.col_begin) * (w.row_end - w.row_begin));
  out.score = static_cast<double>(in - blocked) / area_cells;
  out.inlier_fraction = static_cast<double>(in) / area_cells;
  out.height = out.plane.HeightAt(out.rectangle.CentreX(), out.rectangle.CentreY());
  if (const double area = floor_area(w); area < config.min_area) {
    out.status = PartStatus::kNoEvidence;
    out.reason = Format(
        "the best floor rectangle holds %.3f m^2 of floor, less than "
        "floor.min_area = %.3f m^2",
        area, config.min_area);
    return out;
  }

  // Step 4: the edges' bounds.
  const int edge = std::max(1, static_cast<int>(std::lround(config.edge_band / grid.cell)));
  out.edges = {
      Bound(cells, {w.col_begin - edge, w.row_begin, w.col_begin, w.row_end}, w.col_begin == 0),
      Bound(cells, {w.col_end, w.row_begin, w.col_end + edge, w.row_end}, w.col_end == grid.cols),
      Bound(cells, {w.col_begin, w.row_begin - edge, w.col_end, w.row_begin}, w.row_begin == 0),
      Bound(cells, {w.col_begin, w.row_end, w.col_end, w.row_end + edge}, w.row_end == grid.rows)};
  out.complete = EdgesAreComplete(out.edges);

  // Step 5.
  out.impingements = Impingements(impinging, grid, w, config);
  out.status = PartStatus::kFound;
  out.confidence = out.inlier_fraction;
  return out;
}

}  // namespace

FloorEstimate FindFloor(const pcl::PointCloud<pcl::PointXYZ>& points, const VehicleExtent& vehicle,
                        const FloorConfig& config, std::uint64_t seed, const FloorLimits& limits) {
  FloorEstimate out;
  // Step 1: the slice and its plane.
  pcl::PointCloud<pcl::PointXYZ>::Ptr slice(new pcl::PointCloud<pcl::PointXYZ>);
  for (const auto& p : points) {
    const bool near_expected =
        !limits.height || std::abs(p.z - *limits.height) <= limits.height_tolerance;
    // The slice reaches past its bounds by twice the plane threshold, so that a floor at a bound
    // (the paper's 0.40 m) keeps its noisy points.
    const double margin = 2 * config.ransac_threshold;
    if (pcl::isFinite(p) && p.z >= config.z_min - margin && p.z <= config.z_max + margin &&
        near_expected && std::abs(p.x) <= vehicle.length / 2 - config.end_clearance &&
        std::abs(p.y) <= vehicle.width / 2) {
      slice->push_back(p);
    }
  }
  if (slice->size() < 3) {
    out.reason = Format("no points at floor height (z in [%.2f, %.2f] m) in the vehicle",
                        config.z_min, config.z_max);
    return out;
  }
  const auto fit =
      FitHorizontalPlane(slice, {config.max_tilt, config.sample_max_tilt, config.ransac_threshold,
                                 config.ransac_max_iterations, config.ransac_max_points,
                                 config.ransac_threshold, config.refit_rounds});
  if (!fit) {
    out.status = PartStatus::kNoEvidence;
    out.reason = Format("no plane within %.1f deg of level among the floor-height points",
                        std::min(config.sample_max_tilt, config.max_tilt) * 180 / M_PI);
    return out;
  }
  // Steps 2 to 5 on the plane, and on each other layer of the slice near it (ParallelLayers),
  // sought parallel to the plane and level as well: a plane fitted across two layers tilts toward
  // both, and its parallels cross each (docs/measurements.md). The rectangle with the best
  // objective stands.
  const Grid grid = VehicleGrid(vehicle, config.cell_size);
  GroundPlane level;
  level.offset = -LevelHeight(*slice, fit->FittedPoints());
  std::vector<Layer> layers = ParallelLayers(*slice, fit->plane, true, grid, config);
  for (auto& layer : ParallelLayers(*slice, level, false, grid, config)) layers.push_back(layer);
  // A layer within half of layer_band of a plane already tried, over the whole slice (at its
  // corners), is that plane again: the level search finds a level floor's plane once more.
  const double half_length = std::max(0.0, vehicle.length / 2 - config.end_clearance);
  const auto same_layer = [&](const GroundPlane& a, const GroundPlane& b) {
    for (const double x : {-half_length, half_length}) {
      for (const double y : {-vehicle.width / 2, vehicle.width / 2}) {
        if (std::abs(a.HeightAt(x, y) - b.HeightAt(x, y)) > config.layer_band) return false;
      }
    }
    return true;
  };
  std::vector<Layer> tried{{fit->plane, static_cast<int>(fit->inliers.size())}};
  for (const Layer& layer : layers) {
    if (std::none_of(tried.begin(), tried.end(),
                     [&](const Layer& t) { return same_layer(t.plane, layer.plane); })) {
      tried.push_back(layer);
    }
  }
  // Each plane's band, and the height over the grid above which a point is high over all of them.
  std::vector<double> bands;
  double top = -std::numeric_limits<double>::infinity();
  for (const Layer& layer : tried) {
    bands.push_back(FloorBand(*slice, layer.plane, config));
    const double reach = std::max(config.clearance, 2 * bands.back());
    for (const double x : {grid.X(0), grid.X(grid.cols)}) {
      for (const double y : {grid.Y(0), grid.Y(grid.rows)}) {
        top = std::max(top, layer.plane.HeightAt(x, y) + reach);
      }
    }
  }
  // A millimetre over it: far more than the single precision the cells are classified in loses.
  constexpr double kTopMargin = 1e-3;
  const CellInput input = SplitForCells(points, grid, top + kTopMargin);
  double best_objective = 0;
  for (std::size_t k = 0; k < tried.size(); ++k) {
    if (k > 0 && tried[k].most_floor_cells <= best_objective) continue;  // it cannot win
    double objective = 0;
    FloorEstimate estimate =
        FloorOnPlane(input, tried[k], bands[k], grid, config, seed, limits, objective);
    if (k == 0 || objective > best_objective) best_objective = objective, out = std::move(estimate);
  }
  return out;
}

double ExhaustiveFloorObjective(const FloorEstimate& estimate, const FloorConfig& config,
                                PartRectangle* best) {
  const FloorCells cells(estimate.grid_cols, estimate.grid_rows, estimate.cells);
  Grid grid;
  grid.origin = estimate.grid_origin;
  grid.cell = estimate.grid_cell;
  grid.cols = estimate.grid_cols;
  grid.rows = estimate.grid_rows;
  const ColumnBounds bounds = Bounds(grid, config, {});
  double best_objective = -std::numeric_limits<double>::infinity();
  for (int begin = bounds.lo; begin < bounds.hi; ++begin) {
    for (int end = begin + bounds.min_length; end <= std::min(bounds.hi, begin + bounds.max_length);
         ++end) {
      const CellWindow w{begin, 0, end, grid.rows};
      const double o = cells.Objective(w, config.free_weight);
      if (o > best_objective) {
        best_objective = o;
        if (best) *best = {grid.X(begin), grid.X(end), grid.Y(0), grid.Y(grid.rows)};
      }
    }
  }
  return best_objective;
}

}  // namespace ingress::perception
