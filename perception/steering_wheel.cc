#include "perception/steering_wheel.h"

#include <pcl/common/point_tests.h>

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <random>

#include "core/format.h"
#include "core/stopwatch.h"
#include "perception/internal/particle_filter.h"
#include "perception/internal/pattern_search.h"
#include "perception/internal/torus_fit.h"

namespace ingress::perception {
namespace {

constexpr double kMinSemiAxis = 1e-3;  // m: keeps an upright wheel's ellipse a curve
// A slice cell with points only just above the slice: higher than any rim sample, so a pair with
// it is neither for nor against the wheel.
constexpr float kAboveSlice = std::numeric_limits<float>::infinity();

struct Range {
  double lo = 0, hi = 0;
  double Clamp(double v) const { return std::clamp(v, lo, std::max(lo, hi)); }
  bool Contains(double v) const { return v >= lo && v <= hi; }
};

struct SearchBox {
  Range x, y, radius, tilt;
  // The centre's room for a hypothesis of this size.
  Range centre_x, centre_y;  // limits on the centre from the other parts
  Range X(const WheelHypothesis& h) const {
    const double a = h.radius * std::cos(h.tilt);
    return {std::max(x.lo + a, centre_x.lo), std::min(x.hi - a, centre_x.hi)};
  }
  Range Y(const WheelHypothesis& h) const {
    return {std::max(y.lo + h.radius, centre_y.lo), std::min(y.hi - h.radius, centre_y.hi)};
  }
  bool Allows(const WheelHypothesis& h) const {
    return radius.Contains(h.radius) && tilt.Contains(h.tilt) && X(h).Contains(h.x) &&
           Y(h).Contains(h.y);
  }
};

// The ellipse's semi-axis along x, kept off zero for a wheel standing upright (tilt 90 deg).
double SemiAxisX(const WheelHypothesis& h) {
  return std::max(h.radius * std::cos(h.tilt), kMinSemiAxis);
}

WheelHypothesis Refine(const WheelScorer& scorer, const SearchBox& box, WheelHypothesis best,
                       double& best_score, const WheelConfig& config, int& evaluated) {
  auto move = [](WheelHypothesis& h, std::size_t parameter, double delta) {
    double* field[] = {&h.x, &h.y, &h.radius, &h.tilt};
    *field[parameter] += delta;
  };
  return PatternSearch(
      best, best_score,
      std::array{config.cell_size / 2, config.cell_size / 2, config.refine_radius_step,
                 config.refine_tilt_step},
      config.refine_rounds, config.refine_max_passes, move,
      [&](const WheelHypothesis& h) { return box.Allows(h); },
      [&](const WheelHypothesis& h) { return scorer.Score(h); }, evaluated);
}

// Where the rim starts from, leaning toward `side` (+1: its normal toward +x): the footprint's
// circle at the height that best explains the rim's evidence (the ellipse's samples that voted
// for the wheel, at the slice's height there: each cell's highest point, the top of the tube,
// a tube radius above its centreline), and how far the evidence lies from that height (median
// absolute deviation). Medians: a sample or two on a spoke or the hub does not move it.
struct RimStart {
  Torus torus;
  double deviation = 0;  // m
};
RimStart StartFromEvidence(const WheelHypothesis& h, const std::vector<Eigen::Vector3d>& evidence,
                           double side, double tube_radius) {
  // A circle tilted by phi toward `side` drops by tan(phi) per metre along x that way.
  const double slope = -side * std::tan(h.tilt);
  std::vector<double> level;
  for (const Eigen::Vector3d& p : evidence) level.push_back(p.z() - slope * (p.x() - h.x));
  auto median = [](std::vector<double> v) {
    std::nth_element(v.begin(), v.begin() + v.size() / 2, v.end());
    return v[v.size() / 2];
  };
  RimStart start;
  const double top = median(level);
  std::vector<double> deviation;
  for (const double z : level) deviation.push_back(std::abs(z - top));
  start.deviation = median(deviation);
  start.torus.centre = {h.x, h.y, top - tube_radius};
  start.torus.normal = {side * std::sin(h.tilt), 0, std::cos(h.tilt)};
  start.torus.radius = h.radius;
  start.torus.tube_radius = tube_radius;
  return start;
}

// The 3-D rim from the slice's points near the footprint (ours, see the header).
void FitRim(const pcl::PointCloud<pcl::PointXYZ>& slice, const WheelScorer& scorer,
            const SearchBox& box, const WheelConfig& config,
            const std::optional<Eigen::Vector3d>& viewpoint, SteeringWheelEstimate& out) {
  const WheelHypothesis& h = out.footprint;
  // The footprint cannot tell a wheel leaning toward +x from one leaning toward -x: both are
  // started from the rim's evidence (issue 31: started from the median height of every point near
  // the ellipse, a real UTV's rim fell 15-17 cm onto the dashboard's lip and the column's shroud
  // under it, and leaned the wrong way), and the one the evidence fits better stands until fitted.
  const std::vector<Eigen::Vector3d> evidence = scorer.RimEvidence(h);
  out.radius = h.radius;
  out.tilt = h.tilt;
  if (evidence.empty()) {  // wheel.min_score at 0 or below admits a footprint nothing voted for
    out.centre = {h.x, h.y, (config.z_min + config.z_max) / 2};
    out.normal = {std::sin(h.tilt), 0, std::cos(h.tilt)};
    return;
  }
  std::vector<RimStart> starts;
  for (const double side : {1.0, -1.0}) {
    starts.push_back(StartFromEvidence(h, evidence, side, config.tube_radius));
  }
  const RimStart likelier = starts[0].deviation <= starts[1].deviation ? starts[0] : starts[1];
  out.centre = likelier.torus.centre;
  out.normal = likelier.torus.normal;
  // The points within fit_band of either start: the rim's, not what lies under or beside it.
  std::vector<Eigen::Vector3d> band;
  for (const auto& p : slice) {
    const Eigen::Vector3d q(p.x, p.y, p.z);
    if (std::abs(starts[0].torus.Distance(q)) <= config.fit_band ||
        std::abs(starts[1].torus.Distance(q)) <= config.fit_band) {
      band.push_back(q);
    }
  }
  if (static_cast<int>(band.size()) < config.min_fit_points) return;

  // Each lean is also started as thin as the tube may be: seen from one side, the tube's
  // thickness trades against the radius and the fit has a minimum where the tube swells (measured
  // on an imported golf cart's view: from the configured tube alone, 3.3 cm thick and the radius
  // 1.5 cm short). Every start fitted; kept, the one that explains more of the band (truncated
  // squares).
  for (const double side : {1.0, -1.0}) {
    starts.push_back(StartFromEvidence(h, evidence, side, config.tube_radius_min));
  }
  TorusFitOptions options;
  options.outlier_distance = config.fit_outlier;
  options.min_tube_radius = config.tube_radius_min;
  options.max_tube_radius = config.tube_radius_max;
  // A dense view puts thousands of points on the rim; an even subset of them is as good for the
  // fit and bounds its time.
  std::vector<Eigen::Vector3d> subset;
  const std::size_t max_points = static_cast<std::size_t>(config.fit_max_points);
  const std::size_t stride = (band.size() + max_points - 1) / max_points;
  for (std::size_t i = 0; i < band.size(); i += stride) subset.push_back(band[i]);
  std::optional<TorusFit> best;
  double best_cost = 0;
  for (const RimStart& start : starts) {
    const TorusFit fit = FitTorus(subset, start.torus, options);
    const double cost = TruncatedCost(subset, fit.torus, options);
    if (!best || cost < best_cost) best = fit, best_cost = cost;
  }
  // Spokes and the hub meet the rim inside its tube, within the band and close enough to the
  // torus to count as rim, and pull the fit inward (ours): the points nearer the centre, in the
  // fitted plane, than the tube's inside by wheel.spoke_rim_clearance are dropped and the rim
  // fitted again from the first fit.
  {
    const Torus first = best->torus;  // a copy: `best` is assigned the refit below
    std::vector<Eigen::Vector3d> rim;
    for (const Eigen::Vector3d& p : subset) {
      const Eigen::Vector3d d = p - first.centre;
      const double rho = (d - d.dot(first.normal) * first.normal).norm();
      if (rho >= first.radius - first.tube_radius - config.spoke_rim_clearance) rim.push_back(p);
    }
    if (rim.size() < subset.size() && static_cast<int>(rim.size()) >= config.min_fit_points) {
      best = FitTorus(rim, first, options);
    } else {
      rim = std::move(subset);
    }
    // One view's points: fitted once more from its sensor (torus_fit.h), from this fit; the
    // choices above take the distance's fits, which are the cheaper.
    if (viewpoint && viewpoint->allFinite() && config.fit_along_rays) {
      TorusFitOptions from_viewpoint = options;
      from_viewpoint.viewpoint = viewpoint;
      from_viewpoint.ray_outlier = config.fit_ray_outlier;
      best = RefineFromViewpoint(rim, *best, from_viewpoint);
    }
  }
  const Torus& t = best->torus;
  const double tilt = std::acos(std::clamp(t.normal.z(), -1.0, 1.0));
  const double radius_slack = config.fit_radius_slack * (box.radius.hi - box.radius.lo + h.radius);
  const bool plausible =
      best->points >= config.min_fit_points && t.tube_radius > 0 &&
      t.radius >= box.radius.lo - radius_slack && t.radius <= box.radius.hi + radius_slack &&
      tilt >= box.tilt.lo - config.fit_tilt_slack && tilt <= box.tilt.hi + config.fit_tilt_slack &&
      (t.centre - out.centre).head<2>().norm() <= config.fit_max_shift;
  if (!plausible) return;
  out.fitted = true;
  out.centre = t.centre;
  out.normal = t.normal;
  out.radius = t.radius;
  out.tilt = tilt;
  out.tube_radius = t.tube_radius;
  out.fit_points = best->points;
  out.fit_rms = best->rms;
}

// The spokes of a fitted rim (ours, see the header): directions in the rim's plane of the
// points between the hub and the tube, in bins; a spoke is a run of three bins that is the
// fullest within the separation either way and holds enough points.
std::vector<double> FindSpokes(const pcl::PointCloud<pcl::PointXYZ>& slice,
                               const SteeringWheelEstimate& wheel, const WheelConfig& config) {
  const Eigen::Vector3d& n = wheel.normal;
  const auto [up, side] = PlaneAxes(n);
  const double inner = config.spoke_inner * wheel.radius;
  const double outer = wheel.radius - wheel.tube_radius - config.spoke_rim_clearance;
  const int bins =
      std::max(3, static_cast<int>(std::lround(2 * std::numbers::pi / config.spoke_bin)));
  const double bin = 2 * std::numbers::pi / bins;
  std::vector<std::vector<Eigen::Vector2d>> in_bin(bins);  // in-plane positions
  for (const auto& p : slice) {
    const Eigen::Vector3d d = p.getVector3fMap().cast<double>() - wheel.centre;
    const double off_plane = d.dot(n);
    if (std::abs(off_plane) > config.spoke_band) continue;
    const Eigen::Vector2d q(d.dot(up), d.dot(side));
    const double rho = q.norm();
    if (rho < inner || rho > outer) continue;
    double angle = std::atan2(q.y(), q.x());
    if (angle < 0) angle += 2 * std::numbers::pi;
    const int k = std::min(bins - 1, static_cast<int>(angle / bin));
    in_bin[k].push_back(q);
  }
  auto at = [&](int k) { return (k % bins + bins) % bins; };
  std::vector<std::size_t> runs(bins);
  for (int k = 0; k < bins; ++k) {
    runs[k] = in_bin[at(k - 1)].size() + in_bin[k].size() + in_bin[at(k + 1)].size();
  }
  const double fullest = static_cast<double>(*std::max_element(runs.begin(), runs.end()));
  const double needed = std::max<double>(config.spoke_min_points, config.spoke_min_share * fullest);
  const int reach =
      std::clamp(static_cast<int>(std::floor(config.spoke_separation / bin)), 1, (bins - 1) / 2);
  std::vector<double> angles;
  for (int k = 0; k < bins; ++k) {
    if (static_cast<double>(runs[k]) < needed) continue;
    bool peak = true;  // the fullest within reach; of equal runs the first one
    for (int j = 1; j <= reach && peak; ++j) {
      peak = runs[at(k - j)] < runs[k] && runs[at(k + j)] <= runs[k];
    }
    if (!peak) continue;
    // The spoke's direction is its points' principal axis: a sensor sees one side of the rod,
    // whose points lie a constant distance off its axis, which would turn their mean direction
    // by up to 3 deg toward the sensor (measured on the synthetic cabin); the axis is parallel.
    std::vector<Eigen::Vector2d> spoke;
    for (const int j : {at(k - 1), k, at(k + 1)}) {
      spoke.insert(spoke.end(), in_bin[j].begin(), in_bin[j].end());
    }
    // A spoke runs from the hub to the rim; a clump near either end (noise off the rim's inside,
    // mixed pixels) does not.
    double rho_min = INFINITY, rho_max = 0;
    for (const Eigen::Vector2d& q : spoke) {
      rho_min = std::min(rho_min, q.norm()), rho_max = std::max(rho_max, q.norm());
    }
    if (rho_max - rho_min < config.spoke_min_length * (outer - inner)) continue;
    Eigen::Vector2d mean = Eigen::Vector2d::Zero();
    for (const Eigen::Vector2d& q : spoke) mean += q;
    mean /= static_cast<double>(spoke.size());
    Eigen::Matrix2d scatter = Eigen::Matrix2d::Zero();
    for (const Eigen::Vector2d& q : spoke) scatter += (q - mean) * (q - mean).transpose();
    const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> eigen(scatter);
    Eigen::Vector2d axis = eigen.eigenvectors().col(1);  // the largest eigenvalue's
    if (axis.dot(mean) < 0) axis = -axis;                // outward from the hub
    // A rod, not a clump: narrow across its axis; and one to the hub: its axis through the
    // points' mean passes near the centre (the in-plane origin).
    const Eigen::Vector2d spread = eigen.eigenvalues().cwiseMax(0.0).cwiseSqrt();
    if (spread[0] > config.spoke_max_width * spread[1]) continue;
    if (std::abs(mean.x() * axis.y() - mean.y() * axis.x()) > config.spoke_max_offset) continue;
    double angle = std::atan2(axis.y(), axis.x());
    if (angle < 0) angle += 2 * std::numbers::pi;
    angles.push_back(angle);
  }
  std::sort(angles.begin(), angles.end());
  return angles;
}

}  // namespace

WheelPlaneAxes PlaneAxes(const Eigen::Vector3d& normal) {
  const Eigen::Vector3d up = (Eigen::Vector3d::UnitZ() - normal.z() * normal).normalized();
  return {up, normal.cross(up)};
}

WheelScorer::WheelScorer(const Heightmap& slice, const WheelConfig& config)
    : slice_(slice),
      config_(config),
      cells_per_metre_(1 / slice.resolution()),
      origin_x_(slice.origin().x()),
      origin_y_(slice.origin().y()),
      cols_(slice.cols()),
      rows_(slice.rows()) {
  for (int k = 0; k < config.samples; ++k) {
    const double t = 2 * std::numbers::pi * k / config.samples;
    directions_.emplace_back(std::cos(t), std::sin(t));
  }
}

inline float WheelScorer::HeightAt(double x, double y) const {
  // Truncation is the floor here: the negative side is refused first.
  const double col = (x - origin_x_) * cells_per_metre_;
  const double row = (y - origin_y_) * cells_per_metre_;
  if (!(col >= 0 && row >= 0 && col < cols_ && row < rows_)) return Heightmap::kNoData;
  return slice_.at(static_cast<int>(col), static_cast<int>(row));
}

// The ellipse's sample in direction d: +1 for the wheel, -1 against it, 0 neither; `rim` is set
// to the slice's height there.
inline int WheelScorer::Vote(const WheelHypothesis& h, const Ellipse& e, const Eigen::Vector2d& d,
                             float& rim) const {
  const double ex = h.x + e.a * d.x(), ey = h.y + e.b * d.y();
  rim = HeightAt(ex, ey);
  if (!Heightmap::HasData(rim) || rim == kAboveSlice) return 0;
  // The ellipse's outward normal at the sample.
  // (std::sqrt: std::hypot's guard against overflow costs more than the rest of the sample.)
  const double nx = d.x() * e.inverse_a, ny = d.y() * e.inverse_b;
  const double scale = config_.contrast_offset / std::sqrt(nx * nx + ny * ny);
  const float contrast = static_cast<float>(config_.height_contrast);
  const float outside = HeightAt(ex + nx * scale, ey + ny * scale);
  const bool outside_lower = !Heightmap::HasData(outside) || rim - outside >= contrast;
  if (config_.ridge_test) {
    // Ours: the rim must also stand above the point as far inside it, which a steep face (a
    // seat back, a windscreen) does not: one of its two sides is uphill. A sample whose inside
    // is as high as the rim but whose outside is lower (a spoke, or a plateau's edge) is
    // neither for nor against; as in the paper, only a level outside counts against.
    const float inside = HeightAt(ex - nx * scale, ey - ny * scale);
    const bool inside_lower = !Heightmap::HasData(inside) || rim - inside >= contrast;
    if (outside_lower && inside_lower) return 1;
    return std::abs(rim - outside) < contrast ? -1 : 0;
  }
  if (outside_lower) return 1;
  return std::abs(rim - outside) < contrast ? -1 : 0;
}

WheelScorer::Ellipse WheelScorer::EllipseOf(const WheelHypothesis& h) {
  const double a = SemiAxisX(h), b = h.radius;
  return {a, b, 1 / a, 1 / b};
}

double WheelScorer::Score(const WheelHypothesis& h) const {
  const Ellipse e = EllipseOf(h);
  int votes = 0;
  float rim = 0;
  for (const Eigen::Vector2d& d : directions_) votes += Vote(h, e, d, rim);
  return static_cast<double>(votes) / static_cast<double>(directions_.size());
}

std::vector<Eigen::Vector3d> WheelScorer::RimEvidence(const WheelHypothesis& h) const {
  const Ellipse e = EllipseOf(h);
  std::vector<Eigen::Vector3d> evidence;
  float rim = 0;
  for (const Eigen::Vector2d& d : directions_) {
    if (Vote(h, e, d, rim) > 0) evidence.emplace_back(h.x + e.a * d.x(), h.y + e.b * d.y(), rim);
  }
  return evidence;
}

SteeringWheelEstimate FindSteeringWheel(const pcl::PointCloud<pcl::PointXYZ>& points,
                                        const VehicleExtent& vehicle, const WheelConfig& config,
                                        std::uint64_t seed, const WheelLimits& limits,
                                        const std::optional<Eigen::Vector3d>& viewpoint) {
  SteeringWheelEstimate out;
  Clock::time_point start = Clock::now();
  pcl::PointCloud<pcl::PointXYZ> slice;
  for (const auto& p : points) {
    if (pcl::isFinite(p) && p.z >= config.z_min && p.z <= config.z_max &&
        std::abs(p.x) <= vehicle.length / 2 && std::abs(p.y) <= vehicle.width / 2) {
      slice.push_back(p);
    }
  }
  if (static_cast<int>(slice.size()) < config.min_fit_points) {
    out.reason = Format("%.0f points at wheel height (z in [%.2f, %.2f] m) in the vehicle",
                        static_cast<double>(slice.size()), config.z_min, config.z_max);
    return out;
  }
  const GroundBox region{-vehicle.length / 2, -vehicle.width / 2, vehicle.length / 2,
                         vehicle.width / 2};
  HeightmapConfig grid;
  grid.resolution = config.cell_size;
  auto built = BuildHeightmap(slice, grid, region);
  if (!built.ok()) {
    out.status = PartStatus::kNoEvidence;
    out.reason = built.error().Message();
    return out;
  }
  out.slice = std::move(built).value().heightmap;
  // Cells whose points all lie just above the slice are marked as such (+infinity): a surface
  // that leaves the slice upward is not an edge with nothing behind it.
  for (const auto& p : points) {
    if (!pcl::isFinite(p) || p.z <= config.z_max || p.z > config.z_max + config.above_band)
      continue;
    if (const auto cell = out.slice.CellAt(p.x, p.y);
        cell && !out.slice.has_data(cell->col, cell->row)) {
      out.slice.at(cell->col, cell->row) = kAboveSlice;
    }
  }
  out.timing.slice_ms = MillisecondsSince(start);
  start = Clock::now();

  SearchBox box;
  box.x = {-vehicle.length / 2, vehicle.length / 2};
  box.y = {-vehicle.width / 2, vehicle.width / 2};
  box.centre_x = {limits.x_min.value_or(box.x.lo), limits.x_max.value_or(box.x.hi)};
  box.centre_y = {limits.y_min.value_or(box.y.lo), limits.y_max.value_or(box.y.hi)};
  box.radius = {config.radius_min, config.radius_max};
  box.tilt = {std::max(config.tilt_min, limits.tilt_min.value_or(config.tilt_min)),
              std::min(config.tilt_max, limits.tilt_max.value_or(config.tilt_max))};
  if (box.tilt.lo > box.tilt.hi) {
    out.reason = "the tilt limits from the model leave no tilt within wheel.tilt_min .. tilt_max";
    return out;
  }
  // The prior (ours): a size and tilt uniform in their bounds, and a centre that puts the
  // ellipse through a cell of the slice that holds data, so that hypotheses are not spent on
  // empty space; uniform over the box when that centre is outside it.
  std::vector<Eigen::Vector2d> occupied;
  for (int row = 0; row < out.slice.rows(); ++row) {
    for (int col = 0; col < out.slice.cols(); ++col) {
      const float h = out.slice.at(col, row);
      if (Heightmap::HasData(h) && h != kAboveSlice)
        occupied.push_back(out.slice.CellCenter(col, row));
    }
  }
  if (occupied.empty()) {
    out.reason = "no cell of the wheel-height slice holds data";
    return out;
  }
  auto prior = [&](std::mt19937_64& rng) {
    std::uniform_real_distribution<double> u(0.0, 1.0);
    WheelHypothesis h;
    h.radius = box.radius.lo + u(rng) * (box.radius.hi - box.radius.lo);
    h.tilt = box.tilt.lo + u(rng) * (box.tilt.hi - box.tilt.lo);
    const Eigen::Vector2d& rim =
        occupied[std::min(occupied.size() - 1,
                          static_cast<std::size_t>(u(rng) * static_cast<double>(occupied.size())))];
    const double t = 2 * std::numbers::pi * u(rng);
    h.x = rim.x() - h.radius * std::cos(h.tilt) * std::cos(t);
    h.y = rim.y() - h.radius * std::sin(t);
    const Range x = box.X(h), y = box.Y(h);
    if (!x.Contains(h.x) || !y.Contains(h.y)) {
      h.x = x.Clamp(x.lo + u(rng) * (x.hi - x.lo));
      h.y = y.Clamp(y.lo + u(rng) * (y.hi - y.lo));
    }
    return h;
  };
  auto allows = [&](const WheelHypothesis& h) { return box.Allows(h); };
  const WheelScorer scorer(out.slice, config);
  auto score = [&](const WheelHypothesis& h) { return scorer.Score(h); };
  auto perturb = [&config](WheelHypothesis& h, double diffusion, std::mt19937_64& rng) {
    std::normal_distribution<double> normal(0.0, diffusion);
    h.x += config.diffusion_position * normal(rng);
    h.y += config.diffusion_position * normal(rng);
    h.radius += config.diffusion_radius * normal(rng);
    h.tilt += config.diffusion_tilt * normal(rng);
  };
  std::mt19937_64 rng(seed);
  const auto search = RunParticleFilter<WheelHypothesis>(config.particles, config.iterations,
                                                         config.final_diffusion, rng, prior, allows,
                                                         score, perturb);
  out.scores_evaluated = search.scores_evaluated;
  out.score = search.score;
  out.footprint = Refine(scorer, box, search.best, out.score, config, out.scores_evaluated);
  out.timing.search_ms = MillisecondsSince(start);
  if (out.score < config.min_score) {
    out.status = PartStatus::kNoEvidence;
    out.reason = Format(
        "the best wheel hypothesis scores P = %.2f, less than wheel.min_score = "
        "%.2f",
        out.score, config.min_score);
    return out;
  }
  start = Clock::now();
  FitRim(slice, scorer, box, config, viewpoint, out);
  if (out.fitted) out.spoke_angles = FindSpokes(slice, out, config);
  out.timing.fit_ms = MillisecondsSince(start);
  out.status = PartStatus::kFound;
  out.confidence = std::clamp(out.score, 0.0, 1.0);
  return out;
}

}  // namespace ingress::perception
