#include "perception/view_registration.h"

#include <pcl/common/point_tests.h>
#include <pcl/common/transforms.h>

#include <algorithm>
#include <cassert>
#include <chrono>
#include <cmath>
#include <span>
#include <string>
#include <utility>
#include <vector>

#include "core/format.h"
#include "core/grid_cell.h"
#include "core/stopwatch.h"
#include "perception/internal/correlative_search.h"
#include "perception/internal/heights_by_cell.h"
#include "perception/internal/planar_icp.h"
#include "perception/vehicle_rectangle.h"

namespace ingress::perception {
namespace {

using Clock = std::chrono::steady_clock;

// The pyramid must hold the root blocks and, above them, the windows a rotation range widens them
// to (a group of 16 rotations whose farthest cell moves one cell per step widens by 18 cells).
int PyramidLevels(const RegistrationConfig& config) { return config.root_level + 3; }

double Extent(const std::vector<ViewCell>& cells, const Eigen::Vector2d& pivot) {
  double extent = 0;
  for (const ViewCell& cell : cells) extent = std::max(extent, (cell.centre - pivot).norm());
  return extent;
}

// The farthest any of the cells lands apart under the two transforms.
double LargestMove(const std::vector<ViewCell>& cells, const Transform2D& a, const Transform2D& b) {
  double largest = 0;
  for (const ViewCell& cell : cells) {
    largest = std::max(largest, (a.Apply(cell.centre) - b.Apply(cell.centre)).norm());
  }
  return largest;
}

// The angular step at which the farthest cell moves at most one cell.
double StepForExtent(double extent, double resolution) {
  return extent > resolution ? resolution / extent : 1.0;
}

struct SearchOutcome {
  RegistrationPeak best, coarse, second;
  int view_cells = 0;  // at the fine resolution
  std::vector<ViewCell> fine_cells;
  int rotations = 0;
  SearchStats stats;
  double second_peak_ms = 0;
};

Candidate Solve(const CorrelativeMatcher& matcher, SearchMethod method,
                const RegistrationConfig& config, const std::optional<PeakExclusion>& exclude,
                SearchStats& stats, int min_score = 0, const SearchRoots* roots = nullptr) {
  if (method != SearchMethod::kBranchAndBound) return matcher.Exhaustive(exclude, min_score);
  return matcher.BranchAndBound({config.root_level, config.rotation_group, min_score}, exclude,
                                &stats, roots);
}

// Stage 2 near a stage-1 peak: rotations within fine_angle_range of its angle, translations within
// fine_translation_range of where it put the pivot (with rotations about the pivot, (u, v) is
// where it lands), at 1/fine_downsample resolution. Adds its rotations to `rotations`.
RegistrationPeak FineSearch(const RegistrationTarget& target,
                            const std::vector<ViewCell>& fine_cells, const Transform2D& start,
                            const RegistrationConfig& config, SearchMethod method,
                            SearchStats& stats, int& rotations) {
  const bool paper = method == SearchMethod::kPaperExhaustive;
  const MatchModel& fine_model = target.fine_model();
  const double fine_res = fine_model.heights().resolution();
  SearchSpace fine_space;
  fine_space.pivot = Centroid(fine_cells);
  const double fine_step = paper ? config.fine_angle_step
                                 : StepForExtent(Extent(fine_cells, fine_space.pivot), fine_res);
  const int half_steps = static_cast<int>(std::ceil(config.fine_angle_range / fine_step - 1e-9));
  for (int k = -half_steps; k <= half_steps; ++k) {
    fine_space.angles.push_back(start.theta + k * fine_step);
  }
  const Eigen::Vector2d moved = (start.Apply(fine_space.pivot) - fine_space.pivot) / fine_res;
  const int reach = static_cast<int>(std::ceil(config.fine_translation_range / fine_res));
  const int u = RoundToCell(moved.x());
  const int v = RoundToCell(moved.y());
  fine_space.windows.assign(fine_space.angles.size(),
                            TranslationWindow{u - reach, u + reach, v - reach, v + reach});
  const CorrelativeMatcher fine(fine_model, fine_cells, fine_space);
  const Candidate best = Solve(fine, method, config, std::nullopt, stats);
  rotations += static_cast<int>(fine_space.angles.size());
  return best.rotation >= 0 ? RegistrationPeak{fine.TransformOf(best), best.score, fine_res}
                            : RegistrationPeak{start, 0, fine_res};
}

// Stage 1 over the whole turn at 1/coarse_downsample resolution, with the second distinct peak
// (not for the paper's search), then stage 2 near its optimum at 1/fine_downsample resolution.
SearchOutcome Search(const RegistrationTarget& target, const Heightmap& view,
                     const RegistrationConfig& config, SearchMethod method) {
  SearchOutcome out;
  const bool paper = method == SearchMethod::kPaperExhaustive;

  const std::vector<ViewCell> coarse_cells =
      CellsWithData(Downsample(view, config.coarse_downsample));
  const std::vector<ViewCell> fine_cells = CellsWithData(Downsample(view, config.fine_downsample));
  out.view_cells = static_cast<int>(fine_cells.size());
  const MatchModel& coarse_model = target.coarse_model();
  const double coarse_res = coarse_model.heights().resolution();
  const double fine_res = target.fine_model().heights().resolution();
  out.best.resolution = fine_res;
  out.coarse.resolution = out.second.resolution = coarse_res;
  if (coarse_cells.empty()) return out;
  SearchSpace coarse_space;
  coarse_space.pivot = Centroid(coarse_cells);
  const double coarse_step =
      paper ? config.coarse_angle_step
            : StepForExtent(Extent(coarse_cells, coarse_space.pivot), coarse_res);
  coarse_space.angles = FullTurn(static_cast<int>(std::ceil(2 * M_PI / coarse_step - 1e-9)));
  out.rotations = static_cast<int>(coarse_space.angles.size());
  const CorrelativeMatcher coarse(coarse_model, coarse_cells, coarse_space);
  // The whole turn's root blocks, bounded once for the best peak and the second.
  SearchRoots roots;
  if (method == SearchMethod::kBranchAndBound) {
    roots = coarse.Roots(config.root_level, config.rotation_group, &out.stats);
  }
  const Candidate first = Solve(coarse, method, config, std::nullopt, out.stats, 0, &roots);
  if (first.rotation < 0) return out;
  const Transform2D first_transform = coarse.TransformOf(first);
  out.coarse = {first_transform, first.score, coarse_res};
  if (!paper) {
    const Clock::time_point start = Clock::now();
    const PeakExclusion exclusion{coarse.space().angles[first.rotation], first.u, first.v,
                                  config.peak_separation_angle,
                                  config.peak_separation / coarse_res};
    // Only a second peak scoring at least second_peak_floor of the best is looked for (the search
    // keeps candidates above min_score): the branch and bound prunes the rest at once. A floor
    // of 0.9 cut this search 3-5 fold on the golf cart's preset views.
    const int floor = static_cast<int>(std::ceil(config.second_peak_floor * first.score)) - 1;
    const Candidate second = Solve(coarse, method, config, exclusion, out.stats, floor, &roots);
    out.second = {coarse.TransformOf(second), second.score, coarse_res};
    out.second_peak_ms = MillisecondsSince(start);
  }

  out.best =
      FineSearch(target, fine_cells, first_transform, config, method, out.stats, out.rotations);
  out.fine_cells = fine_cells;
  return out;
}

}  // namespace

std::string_view RegistrationStatusName(RegistrationStatus status) {
  switch (status) {
    case RegistrationStatus::kRegistered:
      return "registered";
    case RegistrationStatus::kAmbiguous:
      return "ambiguous";
    case RegistrationStatus::kNotRegistered:
      return "not registered";
  }
  return "";
}

Result<RegistrationTarget> RegistrationTarget::Build(
    const pcl::PointCloud<pcl::PointXYZ>& vehicle_points, double length, double width,
    const Config& config) {
  if (!(length > 0 && width > 0)) {
    return Error{"registration target", "the vehicle rectangle has no area"};
  }
  // ICP's points reach registration.model_margin beyond the rectangle: the rectangle's edges sit
  // in the middle of the side faces, and those faces are what fixes x, y and yaw.
  const double margin = config.registration.model_margin;
  pcl::PointCloud<pcl::PointXYZ>::Ptr near(new pcl::PointCloud<pcl::PointXYZ>);
  for (const auto& p : vehicle_points) {
    if (pcl::isFinite(p) && std::abs(p.x) <= length / 2 + margin &&
        std::abs(p.y) <= width / 2 + margin && p.z > config.ground.removal_height) {
      near->push_back(p);
    }
  }
  near->width = static_cast<std::uint32_t>(near->size());
  near->height = 1;
  // The grid's cells are whole: it covers the rectangle from its corner, a part cell at the far
  // edges included.
  const double res = config.heightmap.resolution;
  Heightmap heightmap({-length / 2, -width / 2}, res, static_cast<int>(std::ceil(length / res)),
                      static_cast<int>(std::ceil(width / res)));
  std::size_t inside = 0;
  for (const auto& p : *near) {
    if (std::abs(p.x) <= length / 2 && std::abs(p.y) <= width / 2) {
      heightmap.Insert(p.x, p.y, p.z);
      ++inside;
    }
  }
  if (inside == 0) {
    return Error{"registration target", "no vehicle point lies in the rectangle above the ground"};
  }

  RegistrationTarget target(std::move(heightmap), length, width);
  const RegistrationConfig& settings = config.registration;
  target.coarse_model_ =
      std::make_shared<const MatchModel>(Downsample(target.heightmap_, settings.coarse_downsample),
                                         settings.height_tolerance, PyramidLevels(settings));
  target.fine_model_ =
      std::make_shared<const MatchModel>(Downsample(target.heightmap_, settings.fine_downsample),
                                         settings.height_tolerance, PyramidLevels(settings));
  target.points_ = near;
  target.icp_ = std::make_shared<const PlanarIcp>(*near);
  return target;
}

Result<RegistrationTarget> RegistrationTarget::FromScene(const SceneVehicle& scene,
                                                         const Config& config) {
  const VehicleRectangle& r = scene.vehicle.rectangle;
  // All the points above the ground: Build keeps those in the rectangle and its margin.
  pcl::PointCloud<pcl::PointXYZ> points;
  pcl::transformPointCloud(scene.ground.above_ground, points,
                           RectifiedFromVehicle(r).inverse().cast<float>());
  return Build(points, r.length, r.width, config);
}

double HeightOffset(const Heightmap& model, const pcl::PointCloud<pcl::PointXYZ>& view,
                    double tolerance, double max_spread, int min_cells, int min_cell_points) {
  // The view's points within tolerance of the model's height in their cell, grouped by cell.
  const std::vector<float>& heights = model.heights();
  HeightsByCell by_cell(view, model.cell_count(), [&](const pcl::PointXYZ& p) {
    std::optional<std::size_t> index;
    if (pcl::isFinite(p)) index = model.FlatCellAt(p.x, p.y);
    if (index &&
        (!Heightmap::HasData(heights[*index]) || std::abs(heights[*index] - p.z) > tolerance)) {
      index.reset();
    }
    return index;
  });
  // Each level cell's difference: the model's height less the median of the view's points.
  std::vector<float> differences;
  for (std::size_t c = 0; c < by_cell.cells(); ++c) {
    const std::span<float> cell = by_cell.Heights(c);
    const auto first = cell.begin(), last = cell.end();
    const auto n = last - first;
    if (n < min_cell_points) continue;
    auto at_share = [&](double share) {
      const auto k = first + static_cast<std::ptrdiff_t>(share * static_cast<double>(n - 1));
      std::nth_element(first, k, last);
      return *k;
    };
    const float low = at_share(0.1), high = at_share(0.9), median = at_share(0.5);
    if (high - low > max_spread) continue;
    differences.push_back(heights[c] - median);
  }
  if (static_cast<int>(differences.size()) < min_cells) return 0;
  std::nth_element(differences.begin(), differences.begin() + differences.size() / 2,
                   differences.end());
  return differences[differences.size() / 2];
}

void TrimToVehicle(const RegistrationTarget& target, const pcl::PointCloud<pcl::PointXYZ>& view,
                   const Eigen::Isometry3d& vehicle_from_view,
                   pcl::PointCloud<pcl::PointXYZ>& trimmed, Heightmap& trimmed_heightmap) {
  const Heightmap& grid = target.heightmap();
  trimmed_heightmap = Heightmap(grid.origin(), grid.resolution(), grid.cols(), grid.rows());
  trimmed.clear();
  const Eigen::Isometry3f pose = vehicle_from_view.cast<float>();
  for (const auto& p : view) {
    if (!pcl::isFinite(p)) continue;
    pcl::PointXYZ q;
    q.getVector3fMap() = pose * p.getVector3fMap();
    if (std::abs(q.x) > target.length() / 2 || std::abs(q.y) > target.width() / 2) continue;
    trimmed.push_back(q);
    trimmed_heightmap.Insert(q.x, q.y, q.z);
  }
  trimmed.width = static_cast<std::uint32_t>(trimmed.size());
  trimmed.height = 1;
  trimmed.is_dense = true;
}

// The six-degree ICP from the planar result (RegistrationConfig::tilt_icp_iterations), kept when
// it converges within the tilt and height limits and fits about as much of the view.
void CorrectTilt(const RegistrationTarget& target, const PlanarIcpSource& source,
                 const RegistrationConfig& settings, ViewRegistration& out) {
  const PlanarIcpSettings rigid_settings{settings.icp_max_distance, settings.tilt_icp_iterations,
                                         settings.icp_voxel};
  out.rigid_icp = target.icp().AlignRigid(source, out.vehicle_from_rectified, rigid_settings);
  const Eigen::Isometry3d correction =
      out.vehicle_from_rectified.inverse() * out.rigid_icp.target_from_source;
  out.tilt_correction = std::acos(std::clamp(correction.linear()(2, 2), -1.0, 1.0));
  out.height_correction = out.rigid_icp.target_from_source.translation().z();
  out.tilt_corrected = out.rigid_icp.converged &&
                       out.tilt_correction <= settings.max_tilt_correction &&
                       std::abs(out.height_correction) <= settings.max_height_correction &&
                       out.rigid_icp.fitness >= out.icp.fitness - settings.tilt_icp_fitness_slack;
  if (!out.tilt_corrected) return;
  out.vehicle_from_rectified = out.rigid_icp.target_from_source;
  out.vehicle_from_view = Transform2D::FromIsometry(out.vehicle_from_rectified);
}

ViewRegistration RegisterView(const RegistrationTarget& target,
                              const pcl::PointCloud<pcl::PointXYZ>& view, const Config& config,
                              SearchMethod method) {
  const RegistrationConfig& settings = config.registration;
  ViewRegistration out;
  Clock::time_point start = Clock::now();
  Result<HeightmapBuild> built = BuildHeightmap(view, config.heightmap);
  out.timing.heightmap_ms = MillisecondsSince(start);
  if (!built) {
    out.reason = "no view heightmap: " + built.error().Message();
    return out;
  }

  start = Clock::now();
  const SearchOutcome search = Search(target, built.value().heightmap, settings, method);
  out.timing.search_ms = MillisecondsSince(start) - search.second_peak_ms;
  out.timing.second_peak_ms = search.second_peak_ms;
  out.best = search.best;
  out.coarse = search.coarse;
  out.second = search.second;
  out.peak_ratio = search.coarse.score > 0
                       ? static_cast<double>(search.second.score) / search.coarse.score
                       : 0.0;
  out.view_cells = search.view_cells;
  out.rotations = search.rotations;
  out.search_stats = search.stats;
  out.vehicle_from_view = search.best.vehicle_from_view;
  out.vehicle_from_rectified = out.vehicle_from_view.ToIsometry();

  const double cell_area = search.best.resolution * search.best.resolution;
  const double min_cells = settings.min_matched_area / std::max(cell_area, 1e-12);
  if (search.view_cells < min_cells) {
    out.reason = Format(
        "the view has %.3f m^2 of cells with data above the ground, less than "
        "registration.min_matched_area = %.3f m^2",
        search.view_cells * cell_area, settings.min_matched_area);
    return out;
  }
  if (search.best.score < min_cells) {
    out.reason = Format(
        "at best %.3f m^2 of the view matches the vehicle model, less than "
        "registration.min_matched_area = %.3f m^2: too little of the vehicle in "
        "view",
        search.best.score * cell_area, settings.min_matched_area);
    return out;
  }

  start = Clock::now();
  const PlanarIcpSettings icp_settings{settings.icp_max_distance, settings.icp_iterations,
                                       settings.icp_voxel};
  const PlanarIcpSource icp_source = ThinForIcp(view, settings.icp_voxel);
  out.icp = target.icp().Align(icp_source, search.best.vehicle_from_view, icp_settings);
  out.vehicle_from_view = out.icp.target_from_source;
  out.timing.icp_ms = MillisecondsSince(start);

  // Ours: a second peak that scores nearly as well is refined as the best was, and ICP's fitness
  // decides between them. On the accuracy suite's seed 1 (23 such views) the right peak held a
  // share of the view within icp_max_distance larger by 0.033 to 0.57 than the wrong one's.
  bool tie = false;
  if (out.second.score > 0 && out.peak_ratio >= settings.ambiguity_ratio) {
    start = Clock::now();
    const RegistrationPeak second_fine =
        FineSearch(target, search.fine_cells, out.second.vehicle_from_view, settings, method,
                   out.search_stats, out.rotations);
    out.second_icp = target.icp().Align(icp_source, second_fine.vehicle_from_view, icp_settings);
    // A peak on the best one's flank slides into it: the same pose, not a second one.
    out.second_distinct =
        LargestMove(search.fine_cells, out.icp.target_from_source,
                    out.second_icp.target_from_source) > settings.icp_max_distance;
    if (out.second_distinct) {
      const double lead = out.icp.fitness - out.second_icp.fitness;
      if (lead <= -settings.icp_fitness_margin) {
        std::swap(out.icp, out.second_icp);
        std::swap(out.coarse, out.second);
        out.best = second_fine;
        out.peak_ratio = static_cast<double>(out.second.score) / out.coarse.score;
        out.vehicle_from_view = out.icp.target_from_source;
      } else {
        tie = lead < settings.icp_fitness_margin;
      }
    }
    out.timing.second_peak_ms += MillisecondsSince(start);
  }

  out.vehicle_from_rectified = out.vehicle_from_view.ToIsometry();
  if (settings.tilt_icp_iterations > 0) {
    start = Clock::now();
    CorrectTilt(target, icp_source, settings, out);
    out.timing.tilt_icp_ms = MillisecondsSince(start);
  }

  // Measured by the fit that gave the final estimate.
  out.constraint = out.tilt_corrected ? out.rigid_icp.constraint : out.icp.constraint;

  start = Clock::now();
  TrimToVehicle(target, view, out.vehicle_from_rectified, out.trimmed, out.trimmed_heightmap);
  out.height_offset = HeightOffset(target.heightmap(), out.trimmed, settings.height_tolerance,
                                   settings.height_offset_spread, settings.height_offset_min_cells,
                                   settings.height_offset_min_points);
  if (out.height_offset != 0) {
    const float dz = static_cast<float>(out.height_offset);
    for (auto& p : out.trimmed) p.z += dz;
    for (int row = 0; row < out.trimmed_heightmap.rows(); ++row) {
      for (int col = 0; col < out.trimmed_heightmap.cols(); ++col) {
        if (out.trimmed_heightmap.has_data(col, row)) out.trimmed_heightmap.at(col, row) += dz;
      }
    }
  }
  out.timing.trim_ms = MillisecondsSince(start);

  if (out.icp.fitness < settings.min_icp_fitness) {
    out.reason = Format(
        "after ICP %.0f%% of the view lies within %.3f m of the model, less than "
        "registration.min_icp_fitness = %.0f%%",
        100 * out.icp.fitness, settings.icp_max_distance, 100 * settings.min_icp_fitness);
    return out;
  }
  if (tie) {
    const Transform2D& s = out.second_icp.target_from_source;
    out.status = RegistrationStatus::kAmbiguous;
    out.reason =
        Format("a distinct second peak at (%.2f m, %.2f m, ", s.x, s.y) +
        Format("%.1f deg) scores %.0f%% of the best, ", s.theta * 180 / M_PI,
               100 * out.peak_ratio) +
        Format("and ICP fits %.1f%% of the view there against %.1f%% ",
               100 * out.second_icp.fitness, 100 * out.icp.fitness) +
        Format("(registration.icp_fitness_margin = %.1f%%)", 100 * settings.icp_fitness_margin);
    return out;
  }
  if (out.constraint.weakest < settings.min_translation_constraint) {
    const Eigen::Vector2d& d = out.constraint.weakest_direction;
    out.status = RegistrationStatus::kAmbiguous;
    out.reason =
        Format("the view's surfaces hold it poorly along (%.2f, %.2f) in the vehicle frame: ",
               d.x(), d.y()) +
        Format(
            "%.4f of the matched normals' weight lies that way, less than "
            "registration.min_translation_constraint = %.4f",
            out.constraint.weakest, settings.min_translation_constraint);
    return out;
  }
  out.status = RegistrationStatus::kRegistered;
  return out;
}

}  // namespace ingress::perception
