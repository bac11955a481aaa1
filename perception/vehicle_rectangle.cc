#include "perception/vehicle_rectangle.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <random>
#include <sstream>
#include <utility>

#include "core/grid_cell.h"
#include "core/parallel.h"
#include "perception/internal/particle_filter.h"
#include "perception/internal/pattern_search.h"
#include "perception/internal/rectangle_scorer.h"

namespace ingress::perception {
namespace {

constexpr const char* kWhere = "vehicle";
constexpr double kPi = std::numbers::pi;
// Prior draws that fail the aspect bounds are redrawn up to this many times; the bounds were
// checked to be satisfiable, so this only bounds the loop.
constexpr int kMaxPriorDraws = 10'000;

double NormalizeAngle(double theta) {
  theta = std::fmod(theta, kPi);
  return theta < 0 ? theta + kPi : theta;
}

Eigen::Vector2d Rotate(double angle, const Eigen::Vector2d& v) {
  const double c = std::cos(angle), s = std::sin(angle);
  return {c * v.x() - s * v.y(), s * v.x() + c * v.y()};
}

Status CheckBounds(const VehicleConfig& c) {
  // Some l in [length_min, length_max] and w in [width_min, width_max] must have l / w within
  // [aspect_min, aspect_max].
  if (c.length_max / c.width_min < c.aspect_min || c.length_min / c.width_max > c.aspect_max) {
    std::ostringstream what;
    what << "no rectangle satisfies the bounds: length [" << c.length_min << ", " << c.length_max
         << "], width [" << c.width_min << ", " << c.width_max << "], length/width ["
         << c.aspect_min << ", " << c.aspect_max << "]";
    return Error{kWhere, what.str()};
  }
  return OkStatus();
}

bool CentreInside(const VehicleRectangle& r, const GroundBox& box) {
  return r.x >= box.min_x && r.x <= box.max_x && r.y >= box.min_y && r.y <= box.max_y;
}

class Prior {
 public:
  Prior(const GroundBox& box, const VehicleConfig& config) : box_(box), config_(config) {}
  VehicleRectangle Draw(std::mt19937_64& rng) const {
    std::uniform_real_distribution<double> u(0.0, 1.0);
    VehicleRectangle r;
    r.x = box_.min_x + u(rng) * (box_.max_x - box_.min_x);
    r.y = box_.min_y + u(rng) * (box_.max_y - box_.min_y);
    r.theta = u(rng) * kPi;
    for (int i = 0; i < kMaxPriorDraws; ++i) {
      r.length = config_.length_min + u(rng) * (config_.length_max - config_.length_min);
      r.width = config_.width_min + u(rng) * (config_.width_max - config_.width_min);
      if (WithinBounds(r, config_)) break;
    }
    return r;
  }
  bool Allows(const VehicleRectangle& r) const {
    return WithinBounds(r, config_) && CentreInside(r, box_);
  }

 private:
  GroundBox box_;
  VehicleConfig config_;
};

}  // namespace

bool WithinBounds(const VehicleRectangle& r, const VehicleConfig& c) {
  return r.length >= c.length_min && r.length <= c.length_max && r.width >= c.width_min &&
         r.width <= c.width_max && r.length >= c.aspect_min * r.width &&
         r.length <= c.aspect_max * r.width;
}

Eigen::Isometry3d RectifiedFromVehicle(const VehicleRectangle& r) {
  return Eigen::Translation3d(r.x, r.y, 0) * Eigen::AngleAxisd(r.theta, Eigen::Vector3d::UnitZ());
}

Result<RectangleScorer> RectangleScorer::Build(const Heightmap& scene,
                                               const VehicleConfig& config) {
  const int pool =
      std::max(1, static_cast<int>(std::lround(config.cell_size / scene.resolution())));
  const int cols = (scene.cols() + pool - 1) / pool, rows = (scene.rows() + pool - 1) / pool;
  // Per pooled cell: how many heightmap cells hold data, and the sum of their centres.
  std::vector<int> counts(static_cast<std::size_t>(cols) * rows, 0);
  std::vector<Eigen::Vector2d> sums(counts.size(), Eigen::Vector2d::Zero());
  for (int r = 0; r < scene.rows(); ++r) {
    for (int c = 0; c < scene.cols(); ++c) {
      if (!scene.has_data(c, r)) continue;
      const std::size_t pooled = static_cast<std::size_t>(r / pool) * cols + c / pool;
      ++counts[pooled];
      sums[pooled] += scene.CellCenter(c, r);
    }
  }
  RectangleScorer scorer;
  scorer.config_ = config;
  scorer.cell_ = pool * scene.resolution();
  const Eigen::Vector2d origin = scene.origin();
  GroundBox extent{std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity(),
                   -std::numeric_limits<double>::infinity(),
                   -std::numeric_limits<double>::infinity()};
  // The occupied pooled cells' grid positions, for the rotated grids below.
  std::vector<std::pair<int, int>> occupied_cells;
  for (std::size_t i = 0; i < counts.size(); ++i) {
    if (counts[i] == 0) continue;
    occupied_cells.emplace_back(static_cast<int>(i % static_cast<std::size_t>(cols)),
                                static_cast<int>(i / static_cast<std::size_t>(cols)));
    // The exact score places a pooled cell at the mean of its data, not at its centre: an edge
    // cell that data only grazes would otherwise move the edge out by up to half a cell.
    const Eigen::Vector2d centre = sums[i] / counts[i];
    scorer.occupied_.push_back(centre);
    extent.min_x = std::min(extent.min_x, centre.x());
    extent.min_y = std::min(extent.min_y, centre.y());
    extent.max_x = std::max(extent.max_x, centre.x());
    extent.max_y = std::max(extent.max_y, centre.y());
  }
  if (scorer.occupied_.empty()) return Error{kWhere, "the scene heightmap holds no data"};
  scorer.occupied_extent_ = extent;

  // Rotated grids: square, around the pooled grid's centre, wide enough for any rectangle whose
  // centre lies in the grid and whose frame reaches the largest vehicle's half diagonal beyond.
  const Eigen::Vector2d size = scorer.cell_ * Eigen::Vector2d(cols, rows);
  scorer.centre_ = origin + size / 2;
  scorer.half_extent_ =
      size.norm() / 2 + std::hypot(config.length_max, config.width_max) / 2 + config.frame_width;
  const int bins = std::max(1, config.angle_bins / 2);
  scorer.tables_.resize(bins, SummedAreaTable::FromMask(0, 0, {}));
  for (int b = 0; b < bins; ++b) {
    scorer.bin_directions_.push_back({std::cos(scorer.BinAngle(b)), std::sin(scorer.BinAngle(b))});
  }
  const int n = static_cast<int>(std::ceil(2 * scorer.half_extent_ / scorer.cell_));  // per side
  ParallelForRanges(bins, [&](int begin, int end) {
    for (int b = begin; b < end; ++b) {
      const double angle = scorer.BinAngle(b);
      std::vector<std::uint8_t> rotated(static_cast<std::size_t>(n) * n, 0);
      // Cell (i, j) of the rotated grid samples the pooled grid at corner + i du + j dv (pooled-
      // cell units) and is set when the pooled cell there is occupied. Rather than sample all
      // n^2 cells, each occupied pooled cell [c, c+1) x [r, r+1) visits the few (i, j) whose
      // sample can fall in it (its square mapped back through the rotation) and keeps those whose
      // sample, computed exactly as a full scan would, does: the same mask, sampled at a cost
      // that follows the data (the summed-area table over it is still the grid's size).
      const Eigen::Vector2d du = Rotate(angle, {1, 0}), dv = Rotate(angle, {0, 1});
      const double first = -scorer.half_extent_ + scorer.cell_ / 2;
      const Eigen::Vector2d corner =
          (scorer.centre_ + Rotate(angle, {first, first}) - origin) / scorer.cell_;
      // Over a unit square, the rotated coordinates (du and dv components) span |cos| + |sin|.
      const double span_i = std::abs(du.x()) + std::abs(du.y());
      const double span_j = std::abs(dv.x()) + std::abs(dv.y());
      const double low_i = std::min(0.0, du.x()) + std::min(0.0, du.y());
      const double low_j = std::min(0.0, dv.x()) + std::min(0.0, dv.y());
      constexpr double kSlack = 1e-6;  // a candidate too many is harmless; one too few is not
      for (const auto& [c, r] : occupied_cells) {
        const Eigen::Vector2d from_corner = Eigen::Vector2d(c, r) - corner;
        const double i0 = du.dot(from_corner) + low_i, j0 = dv.dot(from_corner) + low_j;
        const int i_begin = std::max(0, FloorToCell(i0 - kSlack));
        const int i_end = std::min(n - 1, FloorToCell(i0 + span_i + kSlack));
        const int j_begin = std::max(0, FloorToCell(j0 - kSlack));
        const int j_end = std::min(n - 1, FloorToCell(j0 + span_j + kSlack));
        for (int j = j_begin; j <= j_end; ++j) {
          for (int i = i_begin; i <= i_end; ++i) {
            const Eigen::Vector2d p = corner + i * du + j * dv;
            if (FloorToCell(p.x()) == c && FloorToCell(p.y()) == r) {
              rotated[static_cast<std::size_t>(j) * n + i] = 1;
            }
          }
        }
      }
      scorer.tables_[b] = SummedAreaTable::FromMask(n, n, rotated);
    }
  });
  return scorer;
}

double RectangleScorer::BinAngle(int bin) const {
  return bin * (kPi / 2) / static_cast<double>(tables_.size());
}

double RectangleScorer::FromCounts(double area_in, double occupied_in, double occupied_outer,
                                   double free_weight) const {
  const double free_in = area_in - occupied_in;
  const double occupied_frame = occupied_outer - occupied_in;
  return (occupied_in - free_weight * (free_in + occupied_frame)) * cell_ * cell_;
}

double RectangleScorer::Score(const VehicleRectangle& r) const {
  double theta = NormalizeAngle(r.theta);
  double length = r.length, width = r.width;
  if (theta >= kPi / 2) theta -= kPi / 2, std::swap(length, width);
  const int bins = static_cast<int>(tables_.size());
  int bin = static_cast<int>(std::lround(theta / (kPi / 2) * bins));
  if (bin >= bins) bin -= bins, std::swap(length, width);  // pi/2 is bin 0 turned
  const Eigen::Vector2d d = Eigen::Vector2d(r.x, r.y) - centre_;
  const Eigen::Vector2d& cs = bin_directions_[bin];
  const Eigen::Vector2d uv(cs.x() * d.x() + cs.y() * d.y(), -cs.y() * d.x() + cs.x() * d.y());
  const double cu = (uv.x() + half_extent_) / cell_, cv = (uv.y() + half_extent_) / cell_;
  const double hl = length / 2 / cell_, hw = width / 2 / cell_;
  const double frame = config_.frame_width / cell_;
  auto window = [&](double grow) {
    return CellWindow{RoundToCell(cu - hl - grow), RoundToCell(cv - hw - grow),
                      RoundToCell(cu + hl + grow), RoundToCell(cv + hw + grow)};
  };
  const CellWindow inner = window(0), outer = window(frame);
  const double area = static_cast<double>(inner.col_end - inner.col_begin) *
                      static_cast<double>(inner.row_end - inner.row_begin);
  const SummedAreaTable& table = tables_[bin];
  return FromCounts(area, static_cast<double>(table.Count(inner)),
                    static_cast<double>(table.Count(outer)), config_.free_weight);
}

double RectangleScorer::ExactScore(const VehicleRectangle& r) const {
  return ExactScore(r, config_.free_weight);
}

double RectangleScorer::ExactScore(const VehicleRectangle& r, double free_weight) const {
  const double c = std::cos(r.theta), s = std::sin(r.theta);
  const double hl = r.length / 2, hw = r.width / 2, f = config_.frame_width;
  std::int64_t in = 0, outer = 0;
  for (const Eigen::Vector2d& p : occupied_) {
    const double dx = p.x() - r.x, dy = p.y() - r.y;
    const double u = std::abs(c * dx + s * dy), v = std::abs(-s * dx + c * dy);
    if (u <= hl + f && v <= hw + f) {
      ++outer;
      if (u <= hl && v <= hw) ++in;
    }
  }
  return FromCounts(r.length * r.width / (cell_ * cell_), static_cast<double>(in),
                    static_cast<double>(outer), free_weight);
}

Result<VehicleSearch> FindVehicleRectangle(const Heightmap& scene, const VehicleConfig& config,
                                           std::uint64_t seed) {
  INGRESS_RETURN_IF_ERROR(CheckBounds(config));
  auto built = RectangleScorer::Build(scene, config);
  if (!built.ok()) return built.error();
  const RectangleScorer& scorer = built.value();
  const Prior prior(scorer.OccupiedExtent(), config);
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> normal(0.0, 1.0);
  auto perturb = [&](VehicleRectangle& p, double diffusion, std::mt19937_64& g) {
    p.x += config.diffusion_position * diffusion * normal(g);
    p.y += config.diffusion_position * diffusion * normal(g);
    p.theta = NormalizeAngle(p.theta + config.diffusion_angle * diffusion * normal(g));
    p.length += config.diffusion_size * diffusion * normal(g);
    p.width += config.diffusion_size * diffusion * normal(g);
  };
  // Paper III-A: out-of-bounds hypotheses are resampled from the prior.
  const auto filtered = RunParticleFilter<VehicleRectangle>(
      config.particles, config.iterations, config.final_diffusion, rng,
      [&](std::mt19937_64& g) { return prior.Draw(g); },
      [&](const VehicleRectangle& r) { return prior.Allows(r); },
      [&](const VehicleRectangle& r) { return scorer.Score(r); }, perturb);
  VehicleSearch search;
  search.particle_filter = filtered.best;
  search.particle_filter_score = filtered.score;
  search.scores_evaluated = filtered.scores_evaluated;

  // Local refinement: a pattern search on the exact score, halving its steps each round.
  VehicleRectangle best = search.particle_filter;
  double best_score = scorer.ExactScore(best, config.refine_free_weight);
  const double position_step = config.refine_position_step * scorer.cell_size();
  auto move = [](VehicleRectangle& r, std::size_t parameter, double delta) {
    switch (parameter) {
      case 0:
        r.x += delta;
        break;
      case 1:
        r.y += delta;
        break;
      case 2:
        r.theta = NormalizeAngle(r.theta + delta);
        break;
      case 3:
        r.length += delta;
        break;
      default:
        r.width += delta;
        break;
    }
  };
  best = PatternSearch(
      best, best_score,
      std::array{position_step, position_step, config.refine_angle_step, position_step,
                 position_step},
      config.refine_rounds, config.refine_max_passes, move,
      [&](const VehicleRectangle& r) { return WithinBounds(r, config); },
      [&](const VehicleRectangle& r) { return scorer.ExactScore(r, config.refine_free_weight); },
      search.scores_evaluated);
  search.rectangle = best;
  search.score = scorer.ExactScore(best);  // reported with the paper's w
  return search;
}

Result<VehicleSearch> ExhaustiveVehicleSearch(const Heightmap& scene, const VehicleConfig& config,
                                              const ExhaustiveSteps& steps) {
  INGRESS_RETURN_IF_ERROR(CheckBounds(config));
  auto built = RectangleScorer::Build(scene, config);
  if (!built.ok()) return built.error();
  const RectangleScorer& scorer = built.value();
  const GroundBox box = scorer.OccupiedExtent();
  const int bins = scorer.angle_bins();
  VehicleSearch search;
  search.score = -std::numeric_limits<double>::infinity();
  VehicleRectangle r;
  for (r.x = box.min_x; r.x <= box.max_x; r.x += steps.position_step) {
    for (r.y = box.min_y; r.y <= box.max_y; r.y += steps.position_step) {
      for (int bin = 0; bin < 2 * bins; bin += steps.bin_stride) {
        r.theta = bin * (kPi / 2) / bins;
        for (r.length = config.length_min; r.length <= config.length_max;
             r.length += steps.size_step) {
          for (r.width = config.width_min; r.width <= config.width_max;
               r.width += steps.size_step) {
            if (!WithinBounds(r, config)) continue;
            const double score = scorer.Score(r);
            ++search.scores_evaluated;
            if (score > search.score) search.score = score, search.rectangle = r;
          }
        }
      }
    }
  }
  search.particle_filter = search.rectangle;
  search.particle_filter_score = search.score;
  return search;
}

Heightmap VehicleHeightmap(const Heightmap& scene, const VehicleRectangle& r) {
  const double res = scene.resolution();
  const int cols = std::max(1, static_cast<int>(std::ceil(r.length / res)));
  const int rows = std::max(1, static_cast<int>(std::ceil(r.width / res)));
  Heightmap out({-r.length / 2, -r.width / 2}, res, cols, rows);
  for (int j = 0; j < rows; ++j) {
    for (int i = 0; i < cols; ++i) {
      const Eigen::Vector2d p = Eigen::Vector2d(r.x, r.y) + Rotate(r.theta, out.CellCenter(i, j));
      if (const auto cell = scene.CellAt(p.x(), p.y()))
        out.at(i, j) = scene.at(cell->col, cell->row);
    }
  }
  return out;
}

pcl::PointCloud<pcl::PointXYZ> TrimToRectangle(const pcl::PointCloud<pcl::PointXYZ>& rectified,
                                               const VehicleRectangle& r) {
  const double c = std::cos(r.theta), s = std::sin(r.theta);
  pcl::PointCloud<pcl::PointXYZ> out;
  for (const auto& p : rectified) {
    const double dx = p.x - r.x, dy = p.y - r.y;
    if (std::abs(c * dx + s * dy) <= r.length / 2 && std::abs(-s * dx + c * dy) <= r.width / 2) {
      out.push_back(p);
    }
  }
  out.width = static_cast<std::uint32_t>(out.size());
  out.height = 1;
  out.is_dense = true;
  return out;
}

}  // namespace ingress::perception
