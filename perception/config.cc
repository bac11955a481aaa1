#include "perception/config.h"

#include <yaml-cpp/yaml.h>

#include <array>
#include <charconv>
#include <cmath>
#include <fstream>
#include <limits>
#include <numbers>
#include <sstream>
#include <system_error>
#include <variant>

namespace ingress::perception {
namespace {

// How a key's text maps to its field.
enum class Unit { kMetres, kSquareMetres, kDegrees, kRatio, kCount, kSeed };

constexpr std::string_view UnitName(Unit unit) {
  switch (unit) {
    case Unit::kMetres:
      return "m";
    case Unit::kSquareMetres:
      return "m^2";
    case Unit::kDegrees:
      return "deg";
    case Unit::kRatio:
      return "ratio";
    case Unit::kCount:
      return "count";
    case Unit::kSeed:
      return "seed";
  }
  return "";
}

template <auto Group, auto Field>
auto& FieldOf(Config& config) {
  return (config.*Group).*Field;
}

using RealRef = double& (*)(Config&);
using IntRef = int& (*)(Config&);
using Int64Ref = std::int64_t& (*)(Config&);
using SeedRef = std::uint64_t& (*)(Config&);

struct FieldSpec {
  std::string_view key;  // as the user writes it
  Unit unit;
  std::variant<RealRef, IntRef, Int64Ref, SeedRef> ref;
  double min;  // in the user's unit (degrees for angles), inclusive
  double max;
  std::string_view help;
};

#define INGRESS_FIELD(group, field) &FieldOf<&Config::group, &group##_config_t::field>
using ground_config_t = GroundConfig;
using heightmap_config_t = HeightmapConfig;
using vehicle_config_t = VehicleConfig;
using registration_config_t = RegistrationConfig;
using floor_config_t = FloorConfig;
using wheel_config_t = WheelConfig;
using parts_config_t = PartsConfig;

std::uint64_t& SeedOf(Config& config) { return config.seed; }

constexpr double kHuge = 1e9;

const std::array kFields = {
    FieldSpec{"ground.removal_height", Unit::kMetres, INGRESS_FIELD(ground, removal_height), 0.0,
              1.0, "points at or below this height are ground (paper III-A)"},
    FieldSpec{"ground.ransac_threshold", Unit::kMetres, INGRESS_FIELD(ground, ransac_threshold),
              1e-4, 0.5, "RANSAC plane inlier distance (paper III-B)"},
    FieldSpec{"ground.rough_band", Unit::kMetres, INGRESS_FIELD(ground, rough_band), 1e-3, 1.0,
              "rough ground band |z| after rough rectification (paper III-B)"},
    FieldSpec{"ground.view_max_range", Unit::kMetres, INGRESS_FIELD(ground, view_max_range), 0.1,
              100.0, "view points farther than this from the sensor are dropped (paper III-B)"},
    FieldSpec{"ground.max_tilt_deg", Unit::kDegrees, INGRESS_FIELD(ground, max_tilt), 0.1, 45.0,
              "largest angle between the ground normal and +z (ours)"},
    FieldSpec{"ground.ransac_max_iterations", Unit::kCount,
              INGRESS_FIELD(ground, ransac_max_iterations), 1, 1e7,
              "RANSAC iterations (ours: PCL's default)"},
    FieldSpec{"ground.min_inlier_fraction", Unit::kRatio,
              INGRESS_FIELD(ground, min_inlier_fraction), 0.0, 1.0,
              "smallest share of the points a ground plane must hold (ours)"},
    FieldSpec{"ground.max_extent", Unit::kMetres, INGRESS_FIELD(ground, max_extent), 1.0, kHuge,
              "a cloud wider than this is rejected as not in metres (ours)"},
    FieldSpec{"ground.head_tilt_sigma_deg", Unit::kDegrees, INGRESS_FIELD(ground, head_tilt_sigma),
              0.01, 45.0, "standard deviation of the head report's tilt, a view's prior (ours)"},
    FieldSpec{"ground.noise_cell", Unit::kMetres, INGRESS_FIELD(ground, noise_cell), 1e-3, 100.0,
              "a view's ground points this close count as one measurement (ours)"},
    FieldSpec{"heightmap.resolution", Unit::kMetres, INGRESS_FIELD(heightmap, resolution), 1e-3,
              1.0, "heightmap cell size (paper III-A)"},
    FieldSpec{"heightmap.max_cells", Unit::kCount, INGRESS_FIELD(heightmap, max_cells), 1, 2e9,
              "largest grid built; more means the input is not a vehicle scene (ours)"},
    FieldSpec{"heightmap.figure_max_height", Unit::kMetres,
              INGRESS_FIELD(heightmap, figure_max_height), 0.01, 100.0,
              "height at which figure intensity saturates (paper Fig. 4)"},
    FieldSpec{"vehicle.length_min", Unit::kMetres, INGRESS_FIELD(vehicle, length_min), 0.1, 20.0,
              "vehicle length lower bound: 0.9 x catalog minimum (paper III-A)"},
    FieldSpec{"vehicle.length_max", Unit::kMetres, INGRESS_FIELD(vehicle, length_max), 0.1, 20.0,
              "vehicle length upper bound: 1.1 x catalog maximum (paper III-A)"},
    FieldSpec{"vehicle.width_min", Unit::kMetres, INGRESS_FIELD(vehicle, width_min), 0.1, 10.0,
              "vehicle width lower bound (paper III-A)"},
    FieldSpec{"vehicle.width_max", Unit::kMetres, INGRESS_FIELD(vehicle, width_max), 0.1, 10.0,
              "vehicle width upper bound (paper III-A)"},
    FieldSpec{"vehicle.aspect_min", Unit::kRatio, INGRESS_FIELD(vehicle, aspect_min), 0.1, 20.0,
              "length/width lower bound (paper III-A)"},
    FieldSpec{"vehicle.aspect_max", Unit::kRatio, INGRESS_FIELD(vehicle, aspect_max), 0.1, 20.0,
              "length/width upper bound (paper III-A)"},
    FieldSpec{"vehicle.free_weight", Unit::kRatio, INGRESS_FIELD(vehicle, free_weight), 0.0, 100.0,
              "w in P = O_in - w (F_in + O_frame) (paper III-A)"},
    FieldSpec{"vehicle.frame_width", Unit::kMetres, INGRESS_FIELD(vehicle, frame_width), 0.0, 5.0,
              "width of the frame around the rectangle (paper III-A)"},
    FieldSpec{"vehicle.particles", Unit::kCount, INGRESS_FIELD(vehicle, particles), 1, 1e6,
              "particle-filter particles (paper III-A)"},
    FieldSpec{"vehicle.iterations", Unit::kCount, INGRESS_FIELD(vehicle, iterations), 1, 1e6,
              "particle-filter iterations (paper III-A)"},
    FieldSpec{"vehicle.cell_size", Unit::kMetres, INGRESS_FIELD(vehicle, cell_size), 1e-3, 1.0,
              "occupancy cell of the rectangle search, pooled from the heightmap (ours)"},
    FieldSpec{"vehicle.angle_bins", Unit::kCount, INGRESS_FIELD(vehicle, angle_bins), 1, 3600,
              "rotated summed-area tables over 180 deg (ours: 1 deg each)"},
    FieldSpec{"vehicle.refine_rounds", Unit::kCount, INGRESS_FIELD(vehicle, refine_rounds), 0, 64,
              "step halvings of the local refinement after the particle filter (ours)"},
    FieldSpec{"registration.height_tolerance", Unit::kMetres,
              INGRESS_FIELD(registration, height_tolerance), 1e-3, 10.0,
              "cells match when their heights differ by at most this (paper III-B)"},
    FieldSpec{"registration.coarse_downsample", Unit::kCount,
              INGRESS_FIELD(registration, coarse_downsample), 1, 64,
              "first search at 1/N resolution (paper III-B: 4)"},
    FieldSpec{"registration.coarse_angle_step_deg", Unit::kDegrees,
              INGRESS_FIELD(registration, coarse_angle_step), 0.01, 45.0,
              "angular step of the first search (paper III-B)"},
    FieldSpec{"registration.fine_downsample", Unit::kCount,
              INGRESS_FIELD(registration, fine_downsample), 1, 64,
              "second search at 1/N resolution (paper III-B: 2)"},
    FieldSpec{"registration.fine_angle_range_deg", Unit::kDegrees,
              INGRESS_FIELD(registration, fine_angle_range), 0.0, 180.0,
              "second search within +- this of the first result (paper III-B)"},
    FieldSpec{"registration.fine_angle_step_deg", Unit::kDegrees,
              INGRESS_FIELD(registration, fine_angle_step), 0.01, 45.0,
              "angular step of the second search (paper III-B)"},
    FieldSpec{"registration.fine_translation_range", Unit::kMetres,
              INGRESS_FIELD(registration, fine_translation_range), 0.0, 10.0,
              "second search within +- this of the first result (ours)"},
    FieldSpec{"registration.root_level", Unit::kCount, INGRESS_FIELD(registration, root_level), 0,
              12, "branch and bound starts from blocks of 2^N x 2^N cells (ours)"},
    FieldSpec{"registration.rotation_group", Unit::kCount,
              INGRESS_FIELD(registration, rotation_group), 1, 1024,
              "rotations bounded together at the root of the branch and bound (ours)"},
    FieldSpec{"registration.min_matched_area", Unit::kSquareMetres,
              INGRESS_FIELD(registration, min_matched_area), 0.0, 100.0,
              "a view matching less area than this is not registered (ours)"},
    FieldSpec{"registration.peak_separation", Unit::kMetres,
              INGRESS_FIELD(registration, peak_separation), 0.0, 100.0,
              "peaks farther apart than this are distinct (ours)"},
    FieldSpec{"registration.peak_separation_angle_deg", Unit::kDegrees,
              INGRESS_FIELD(registration, peak_separation_angle), 0.0, 180.0,
              "peaks farther apart in angle than this are distinct (ours)"},
    FieldSpec{"registration.ambiguity_ratio", Unit::kRatio,
              INGRESS_FIELD(registration, ambiguity_ratio), 0.0, 1.0,
              "second peak / best at or above this: it is refined too and ICP decides (ours)"},
    FieldSpec{"registration.second_peak_floor", Unit::kRatio,
              INGRESS_FIELD(registration, second_peak_floor), 0.0, 1.0,
              "a second peak is looked for only among those scoring at least this share of the "
              "best; 0: whatever its score (ours)"},
    FieldSpec{"registration.icp_max_distance", Unit::kMetres,
              INGRESS_FIELD(registration, icp_max_distance), 1e-4, 10.0,
              "ICP correspondence distance limit (ours)"},
    FieldSpec{"registration.icp_iterations", Unit::kCount,
              INGRESS_FIELD(registration, icp_iterations), 0, 1000, "ICP iterations (ours)"},
    FieldSpec{"registration.icp_voxel", Unit::kMetres, INGRESS_FIELD(registration, icp_voxel), 0.0,
              1.0, "the view is thinned to this voxel size for ICP; 0: not thinned (ours)"},
    FieldSpec{"registration.min_icp_fitness", Unit::kRatio,
              INGRESS_FIELD(registration, min_icp_fitness), 0.0, 1.0,
              "share of the view within the ICP distance of the model below which it is not "
              "registered (ours)"},
    FieldSpec{"registration.icp_fitness_margin", Unit::kRatio,
              INGRESS_FIELD(registration, icp_fitness_margin), 0.0, 1.0,
              "a refined second peak wins or loses by this much ICP fitness, else the view is "
              "ambiguous (ours)"},
    FieldSpec{"registration.model_margin", Unit::kMetres, INGRESS_FIELD(registration, model_margin),
              0.0, 5.0, "ICP's model points reach this far beyond the vehicle rectangle (ours)"},
    FieldSpec{"registration.tilt_icp_iterations", Unit::kCount,
              INGRESS_FIELD(registration, tilt_icp_iterations), 0, 1000,
              "iterations of the six-degree ICP that corrects the view's tilt and height; 0: not "
              "run (ours)"},
    FieldSpec{"registration.max_tilt_correction_deg", Unit::kDegrees,
              INGRESS_FIELD(registration, max_tilt_correction), 0.0, 45.0,
              "the six-degree ICP is kept only if it tilts the view by at most this (ours)"},
    FieldSpec{"registration.max_height_correction", Unit::kMetres,
              INGRESS_FIELD(registration, max_height_correction), 0.0, 10.0,
              "the six-degree ICP is kept only if it moves the view up or down by at most this "
              "(ours)"},
    FieldSpec{"registration.tilt_icp_fitness_slack", Unit::kRatio,
              INGRESS_FIELD(registration, tilt_icp_fitness_slack), 0.0, 1.0,
              "the six-degree ICP is kept only if it fits at least the planar ICP's share of the "
              "view less this (ours)"},
    FieldSpec{"registration.height_offset_spread", Unit::kMetres,
              INGRESS_FIELD(registration, height_offset_spread), 0.0, 1.0,
              "the trimmed view's height is matched to the model's on the cells where its points "
              "spread by at most this, tenth to tenth (ours)"},
    FieldSpec{"registration.min_translation_constraint", Unit::kRatio,
              INGRESS_FIELD(registration, min_translation_constraint), 0.0, 0.5,
              "a view whose matched normals fix its position less than this in some horizontal "
              "direction is ambiguous (ours)"},
    FieldSpec{"floor.z_min", Unit::kMetres, INGRESS_FIELD(floor, z_min), 0.0, 5.0,
              "bottom of the floor-height slice (paper IV-A)"},
    FieldSpec{"floor.z_max", Unit::kMetres, INGRESS_FIELD(floor, z_max), 0.0, 5.0,
              "top of the floor-height slice (paper IV-A)"},
    FieldSpec{"floor.max_tilt_deg", Unit::kDegrees, INGRESS_FIELD(floor, max_tilt), 0.1, 45.0,
              "largest angle between the floor normal and vertical (paper IV-A)"},
    FieldSpec{"floor.sample_max_tilt_deg", Unit::kDegrees, INGRESS_FIELD(floor, sample_max_tilt),
              0.1, 45.0,
              "largest tilt of the planes RANSAC samples; the refit may reach max_tilt (ours)"},
    FieldSpec{"floor.iterations", Unit::kCount, INGRESS_FIELD(floor, iterations), 1, 1e6,
              "particle-filter iterations (paper IV-A)"},
    FieldSpec{"floor.particles", Unit::kCount, INGRESS_FIELD(floor, particles), 1, 1e6,
              "particle-filter hypotheses per iteration (ours)"},
    FieldSpec{"floor.ransac_threshold", Unit::kMetres, INGRESS_FIELD(floor, ransac_threshold), 1e-4,
              0.5, "floor plane inlier distance (ours)"},
    FieldSpec{"floor.ransac_max_iterations", Unit::kCount,
              INGRESS_FIELD(floor, ransac_max_iterations), 1, 1e6, "RANSAC iterations (ours)"},
    FieldSpec{"floor.ransac_max_points", Unit::kCount, INGRESS_FIELD(floor, ransac_max_points), 0,
              1e9,
              "RANSAC samples and scores planes on at most this many slice points, 0 all (ours)"},
    FieldSpec{"floor.refit_rounds", Unit::kCount, INGRESS_FIELD(floor, refit_rounds), 0, 100,
              "least-squares refits of the floor plane to its own inliers (ours)"},
    FieldSpec{"floor.cell_size", Unit::kMetres, INGRESS_FIELD(floor, cell_size), 1e-3, 0.5,
              "cells the floor rectangle is scored on (ours)"},
    FieldSpec{"floor.clearance", Unit::kMetres, INGRESS_FIELD(floor, clearance), 0.0, 5.0,
              "points up to this far above the floor are obstacles over it (ours)"},
    FieldSpec{"floor.length_min", Unit::kMetres, INGRESS_FIELD(floor, length_min), 0.01, 10.0,
              "shortest floor rectangle (ours)"},
    FieldSpec{"floor.length_max", Unit::kMetres, INGRESS_FIELD(floor, length_max), 0.01, 10.0,
              "longest floor rectangle (ours)"},
    FieldSpec{"floor.free_weight", Unit::kRatio, INGRESS_FIELD(floor, free_weight), 0.0, 10.0,
              "weight of cells without data in the floor score (ours)"},
    FieldSpec{"floor.min_area", Unit::kSquareMetres, INGRESS_FIELD(floor, min_area), 0.0, 100.0,
              "less floor seen than this is no floor (ours)"},
    FieldSpec{"floor.edge_band", Unit::kMetres, INGRESS_FIELD(floor, edge_band), 1e-3, 1.0,
              "band beyond each floor edge that tells what bounds it (ours)"},
    FieldSpec{"floor.impingement_cluster", Unit::kMetres, INGRESS_FIELD(floor, impingement_cluster),
              1e-3, 1.0, "clustering distance of the impingements on the floor (ours)"},
    FieldSpec{"floor.impingement_min_points", Unit::kCount,
              INGRESS_FIELD(floor, impingement_min_points), 1, 1e6,
              "smallest impingement, in points (ours)"},
    FieldSpec{"wheel.tilt_min_deg", Unit::kDegrees, INGRESS_FIELD(wheel, tilt_min), 0.0, 90.0,
              "smallest wheel tilt from the ground plane (paper IV-B)"},
    FieldSpec{"wheel.tilt_max_deg", Unit::kDegrees, INGRESS_FIELD(wheel, tilt_max), 0.0, 90.0,
              "largest wheel tilt from the ground plane (paper IV-B)"},
    FieldSpec{"wheel.radius_min", Unit::kMetres, INGRESS_FIELD(wheel, radius_min), 0.01, 2.0,
              "smallest steering-wheel radius (class range x 0.9)"},
    FieldSpec{"wheel.radius_max", Unit::kMetres, INGRESS_FIELD(wheel, radius_max), 0.01, 2.0,
              "largest steering-wheel radius (class range x 1.1)"},
    FieldSpec{"wheel.height_contrast", Unit::kMetres, INGRESS_FIELD(wheel, height_contrast), 0.0,
              5.0, "height step that makes an inside/outside pair count for the wheel (IV-B)"},
    FieldSpec{"wheel.min_score", Unit::kRatio, INGRESS_FIELD(wheel, min_score), -1.0, 1.0,
              "best score below this means no wheel (paper IV-B)"},
    FieldSpec{"wheel.iterations", Unit::kCount, INGRESS_FIELD(wheel, iterations), 1, 1e6,
              "particle-filter iterations (paper IV-B)"},
    FieldSpec{"wheel.z_min", Unit::kMetres, INGRESS_FIELD(wheel, z_min), 0.0, 5.0,
              "bottom of the wheel-height slice (ours)"},
    FieldSpec{"wheel.z_max", Unit::kMetres, INGRESS_FIELD(wheel, z_max), 0.0, 5.0,
              "top of the wheel-height slice (ours)"},
    FieldSpec{"wheel.above_band", Unit::kMetres, INGRESS_FIELD(wheel, above_band), 0.0, 5.0,
              "points this far above the wheel slice mark its cells as above, not empty (ours)"},
    FieldSpec{"wheel.particles", Unit::kCount, INGRESS_FIELD(wheel, particles), 1, 1e6,
              "particle-filter hypotheses per iteration (ours)"},
    FieldSpec{"wheel.samples", Unit::kCount, INGRESS_FIELD(wheel, samples), 4, 1e5,
              "N, inside/outside pairs sampled on the ellipse (ours)"},
    FieldSpec{
        "wheel.ridge_test", Unit::kCount, INGRESS_FIELD(wheel, ridge_test), 0, 1,
        "1: the rim must stand above both its sides; 0: the paper's outside test only (ours)"},
    FieldSpec{"wheel.cell_size", Unit::kMetres, INGRESS_FIELD(wheel, cell_size), 1e-3, 0.5,
              "cells of the wheel-height slice heightmap (ours)"},
    FieldSpec{"wheel.contrast_offset", Unit::kMetres, INGRESS_FIELD(wheel, contrast_offset), 1e-3,
              0.5, "distance of each outside sample beyond the rim (ours)"},
    FieldSpec{"wheel.fit_band", Unit::kMetres, INGRESS_FIELD(wheel, fit_band), 1e-3, 0.5,
              "the rim fit uses slice points this close to the ellipse (ours)"},
    FieldSpec{"wheel.tube_radius", Unit::kMetres, INGRESS_FIELD(wheel, tube_radius), 1e-3, 0.2,
              "starting rim tube radius of the fit (ours)"},
    FieldSpec{"wheel.tube_radius_min", Unit::kMetres, INGRESS_FIELD(wheel, tube_radius_min), 1e-4,
              0.2, "smallest rim tube radius the fit may reach (ours)"},
    FieldSpec{"wheel.tube_radius_max", Unit::kMetres, INGRESS_FIELD(wheel, tube_radius_max), 1e-4,
              0.5, "largest rim tube radius the fit may reach (ours)"},
    FieldSpec{"wheel.fit_outlier", Unit::kMetres, INGRESS_FIELD(wheel, fit_outlier), 1e-4, 0.5,
              "points farther than this from the fitted rim are dropped (ours)"},
    FieldSpec{"wheel.min_fit_points", Unit::kCount, INGRESS_FIELD(wheel, min_fit_points), 7, 1e6,
              "fewest rim points for the 3-D fit (ours)"},
    FieldSpec{"wheel.fit_max_shift", Unit::kMetres, INGRESS_FIELD(wheel, fit_max_shift), 1e-4, 1.0,
              "a fitted rim whose centre moved farther than this from the footprint's is not kept "
              "(ours)"},
    FieldSpec{"wheel.fit_along_rays", Unit::kCount, INGRESS_FIELD(wheel, fit_along_rays), 0, 1,
              "1: a view's rim is fitted by the depth below the surface its rays enter; 0: by the "
              "distance to the nearest surface, as the whole model's (ours)"},
    FieldSpec{"wheel.fit_ray_outlier", Unit::kMetres, INGRESS_FIELD(wheel, fit_ray_outlier), 1e-4,
              0.5,
              "a view's rim points farther than this along their ray from the rim are dropped "
              "(ours)"},
    FieldSpec{"wheel.spoke_band", Unit::kMetres, INGRESS_FIELD(wheel, spoke_band), 1e-3, 0.2,
              "spoke points lie this close to the fitted rim's plane (ours)"},
    FieldSpec{"wheel.spoke_inner", Unit::kRatio, INGRESS_FIELD(wheel, spoke_inner), 0.0, 0.95,
              "spoke points lie this share of the radius or more from the centre (ours)"},
    FieldSpec{"wheel.spoke_rim_clearance", Unit::kMetres, INGRESS_FIELD(wheel, spoke_rim_clearance),
              0.0, 0.2, "spoke points lie this far or more inside the rim's tube (ours)"},
    FieldSpec{"wheel.spoke_bin_deg", Unit::kDegrees, INGRESS_FIELD(wheel, spoke_bin), 0.5, 45.0,
              "spoke directions are binned this finely (ours)"},
    FieldSpec{"wheel.spoke_min_points", Unit::kCount, INGRESS_FIELD(wheel, spoke_min_points), 1,
              1e6, "fewest points in a spoke's three bins (ours)"},
    FieldSpec{"wheel.spoke_min_share", Unit::kRatio, INGRESS_FIELD(wheel, spoke_min_share), 0.0,
              1.0, "a spoke holds at least this share of the fullest spoke's points (ours)"},
    FieldSpec{"wheel.spoke_min_length", Unit::kRatio, INGRESS_FIELD(wheel, spoke_min_length), 0.0,
              1.0, "a spoke's points cover this share of the hub-to-rim span (ours)"},
    FieldSpec{"wheel.spoke_separation_deg", Unit::kDegrees, INGRESS_FIELD(wheel, spoke_separation),
              1.0, 180.0, "two spokes are at least this far apart (ours)"},
    FieldSpec{"wheel.spoke_max_width", Unit::kRatio, INGRESS_FIELD(wheel, spoke_max_width), 0.0,
              1.0,
              "a spoke's points spread across its axis at most this share of their spread along it "
              "(ours)"},
    FieldSpec{"wheel.spoke_max_offset", Unit::kMetres, INGRESS_FIELD(wheel, spoke_max_offset), 1e-3,
              0.5, "a spoke's axis passes this close to the rim's centre (ours)"},
    FieldSpec{"parts.band", Unit::kMetres, INGRESS_FIELD(parts, band), 0.01, 1.0,
              "seat and dashboard are measured this deep beyond the floor's edges (ours)"},
    FieldSpec{"parts.seat_tolerance", Unit::kMetres, INGRESS_FIELD(parts, seat_tolerance), 1e-3,
              0.5, "heights this close to the cushion's are the cushion (ours)"},
    FieldSpec{"parts.back_rise", Unit::kMetres, INGRESS_FIELD(parts, back_rise), 1e-3, 1.0,
              "the back rest starts where the seat profile rises this much (ours)"},
    FieldSpec{"parts.seat_depth_max", Unit::kMetres, INGRESS_FIELD(parts, seat_depth_max), 0.05,
              3.0, "the cushion is followed at most this far back (ours)"},
    FieldSpec{"parts.pedal_zone", Unit::kMetres, INGRESS_FIELD(parts, pedal_zone), 0.0, 2.0,
              "pedals are impingements this close to the floor's front edge (ours)"},
    FieldSpec{"parts.pedal_height_max", Unit::kMetres, INGRESS_FIELD(parts, pedal_height_max), 0.0,
              2.0, "pedals rise at most this far above the floor (ours)"},
    FieldSpec{"parts.pedal_lateral_reach", Unit::kMetres, INGRESS_FIELD(parts, pedal_lateral_reach),
              0.0, 3.0, "pedals lie this close to the wheel's centre across the vehicle (ours)"},
    FieldSpec{"parts.rise_depth", Unit::kMetres, INGRESS_FIELD(parts, rise_depth), 0.0, 1.0,
              "a rise behind or in front of the floor stays raised this far to be the seat or the "
              "dashboard (ours)"},
    FieldSpec{"parts.top_quantile", Unit::kRatio, INGRESS_FIELD(parts, top_quantile), 0.0, 1.0,
              "the dashboard's top is near this quantile of the raised cells in front of its face "
              "(ours)"},
    FieldSpec{"parts.level_spread", Unit::kMetres, INGRESS_FIELD(parts, level_spread), 0.0, 1.0,
              "a cell is level when its points' 10th to 90th percentile lie this close (ours)"},
    FieldSpec{"parts.level_min_points", Unit::kCount, INGRESS_FIELD(parts, level_min_points), 1,
              1e6, "a cell is level only with at least this many points (ours)"},
    FieldSpec{"parts.seat_gap", Unit::kMetres, INGRESS_FIELD(parts, seat_gap), 0.0, 2.0,
              "the seat's front is sought this far behind the floor's rear edge (ours)"},
    FieldSpec{"parts.dashboard_gap", Unit::kMetres, INGRESS_FIELD(parts, dashboard_gap), 0.0, 2.0,
              "the dashboard's rear face is sought this far in front of the floor's front edge "
              "(ours)"},
    FieldSpec{"parts.min_lean_deg", Unit::kDegrees, INGRESS_FIELD(parts, min_lean), 0.0, 90.0,
              "a wheel leaning less than this gives no front or back (ours)"},
    FieldSpec{"parts.min_offset", Unit::kMetres, INGRESS_FIELD(parts, min_offset), 0.0, 2.0,
              "a wheel this close to the centreline gives no driver side (ours)"},
    FieldSpec{"parts.wheel_reach", Unit::kMetres, INGRESS_FIELD(parts, wheel_reach), 0.0, 5.0,
              "the wheel is searched within this of the floor's x range (ours)"},
    FieldSpec{"parts.model_reach", Unit::kMetres, INGRESS_FIELD(parts, model_reach), 0.0, 5.0,
              "a view's floor and wheel are sought this close to the model's (ours)"},
    FieldSpec{"parts.model_height_reach", Unit::kMetres, INGRESS_FIELD(parts, model_height_reach),
              0.001, 5.0,
              "a view's floor plane is sought this close to the model's floor height (ours)"},
    FieldSpec{"parts.visibility_bin_deg", Unit::kDegrees, INGRESS_FIELD(parts, visibility_bin),
              0.05, 10.0,
              "a view's sensor rays are binned this finely to say why a part is missing (ours)"},
    FieldSpec{"parts.visibility_margin", Unit::kMetres, INGRESS_FIELD(parts, visibility_margin),
              0.0, 1.0, "a view point this much nearer than a part's place occludes it (ours)"},
    FieldSpec{"seed", Unit::kSeed, &SeedOf, 0, static_cast<double>(kMaxConfigSeed),
              "seed of every random choice"},
};
#undef INGRESS_FIELD

const FieldSpec* FindField(std::string_view key) {
  for (const FieldSpec& field : kFields) {
    if (field.key == key) return &field;
  }
  return nullptr;
}

// Quotes a value for an error message, cut short so a binary blob does not flood the terminal.
std::string Quoted(std::string_view text) {
  constexpr std::size_t kMaxShown = 60;
  std::string shown(text.substr(0, kMaxShown));
  if (text.size() > kMaxShown) shown += "...";
  return "'" + shown + "'";
}

std::string FormatNumber(double value) {
  std::array<char, 64> buffer{};
  auto [end, ec] = std::to_chars(buffer.data(), buffer.data() + buffer.size(), value);
  return std::string(buffer.data(), end);
}

// Dumped values carry 12 significant digits: 20 deg dumps as "20", not as the 19.999999999999996
// of an exact round trip through radians, and a bound computed as 0.9 x 2.3241 as 2.09169. Reading
// the dump back and dumping again gives the same text.
std::string FormatDumped(double value) {
  std::ostringstream out;
  out.precision(12);
  out << value;
  return out.str();
}

// Parses the whole of `text` as a number; from_chars is strict (no "0x", no trailing junk, no
// locale), which yaml-cpp's as<double> is not.
template <typename T>
bool ParseWhole(std::string_view text, T& out) {
  const char* begin = text.data();
  const char* end = text.data() + text.size();
  if (begin != end && *begin == '+') ++begin;  // from_chars refuses a leading '+'
  auto [ptr, ec] = std::from_chars(begin, end, out);
  return ec == std::errc() && ptr == end;
}

std::string RangeText(const FieldSpec& field) {
  return "[" + FormatNumber(field.min) + ", " + FormatNumber(field.max) + "] " +
         std::string(UnitName(field.unit));
}

// Sets `field` from its textual value, checking type and range. `where` names the place for errors.
Status SetField(const FieldSpec& field, std::string_view text, const std::string& where,
                Config& config) {
  const std::string key(field.key);
  if (std::holds_alternative<RealRef>(field.ref)) {
    double value = 0;
    if (!ParseWhole(text, value) || !std::isfinite(value)) {
      return Error{where, key + " must be a finite number, got " + Quoted(text)};
    }
    if (value < field.min || value > field.max) {
      return Error{where, key + " = " + Quoted(text) + " is outside its range " + RangeText(field)};
    }
    double& target = std::get<RealRef>(field.ref)(config);
    target = field.unit == Unit::kDegrees ? value * std::numbers::pi / 180.0 : value;
    return OkStatus();
  }
  auto set_integer = [&](auto& target) -> Status {
    using T = std::remove_reference_t<decltype(target)>;
    T value{};
    if (!ParseWhole(text, value)) {
      return Error{where, key + " must be a whole number, got " + Quoted(text)};
    }
    if (static_cast<double>(value) < field.min || static_cast<double>(value) > field.max) {
      return Error{where, key + " = " + Quoted(text) + " is outside its range " + RangeText(field)};
    }
    target = value;
    return OkStatus();
  };
  if (auto* ref = std::get_if<IntRef>(&field.ref)) return set_integer((*ref)(config));
  if (auto* ref = std::get_if<Int64Ref>(&field.ref)) return set_integer((*ref)(config));
  return set_integer(std::get<SeedRef>(field.ref)(config));
}

std::string FieldText(const FieldSpec& field, Config& config) {
  if (auto* ref = std::get_if<RealRef>(&field.ref)) {
    const double value = (*ref)(config);
    return FormatDumped(field.unit == Unit::kDegrees ? value * 180.0 / std::numbers::pi : value);
  }
  if (auto* ref = std::get_if<IntRef>(&field.ref)) return std::to_string((*ref)(config));
  if (auto* ref = std::get_if<Int64Ref>(&field.ref)) return std::to_string((*ref)(config));
  return std::to_string(std::get<SeedRef>(field.ref)(config));
}

std::string GroupOf(std::string_view key) {
  const auto dot = key.find('.');
  return dot == std::string_view::npos ? std::string() : std::string(key.substr(0, dot));
}

std::string LocationOf(std::string_view source, const YAML::Mark& mark) {
  std::string where(source);
  if (!mark.is_null()) where += ":" + std::to_string(mark.line + 1);
  return where;
}

// Applies one YAML scalar to the field named `key`.
Status ApplyYamlValue(const std::string& key, const YAML::Node& value, std::string_view source,
                      Config& config) {
  const std::string where = LocationOf(source, value.Mark());
  const FieldSpec* field = FindField(key);
  if (field == nullptr) return Error{where, "unknown key '" + key + "'"};
  if (!value.IsScalar()) return Error{where, key + " must be a single value"};
  return SetField(*field, value.Scalar(), where, config);
}

// One relation between two keys that ValidateConfig checks.
struct Ordering {
  std::string_view low_key;
  std::string_view high_key;
  bool strict;  // low < high rather than low <= high
};

constexpr std::array kOrderings = {
    Ordering{"vehicle.length_min", "vehicle.length_max", false},
    Ordering{"vehicle.width_min", "vehicle.width_max", false},
    Ordering{"vehicle.aspect_min", "vehicle.aspect_max", false},
    Ordering{"floor.z_min", "floor.z_max", true},
    Ordering{"floor.length_min", "floor.length_max", false},
    Ordering{"wheel.z_min", "wheel.z_max", true},
    Ordering{"wheel.tube_radius_min", "wheel.tube_radius_max", true},
    Ordering{"wheel.tilt_min_deg", "wheel.tilt_max_deg", false},
    Ordering{"wheel.radius_min", "wheel.radius_max", false},
    Ordering{"registration.fine_downsample", "registration.coarse_downsample", false},
    Ordering{"registration.second_peak_floor", "registration.ambiguity_ratio", false},
};

double NumericValue(const FieldSpec& field, Config& config) {
  if (auto* ref = std::get_if<RealRef>(&field.ref)) return (*ref)(config);
  if (auto* ref = std::get_if<IntRef>(&field.ref)) return (*ref)(config);
  if (auto* ref = std::get_if<Int64Ref>(&field.ref)) return static_cast<double>((*ref)(config));
  return static_cast<double>(std::get<SeedRef>(field.ref)(config));
}

}  // namespace

std::vector<ConfigKey> ListConfigKeys() {
  std::vector<ConfigKey> keys;
  keys.reserve(kFields.size());
  for (const FieldSpec& field : kFields) {
    keys.push_back(
        {std::string(field.key), std::string(UnitName(field.unit)), std::string(field.help)});
  }
  return keys;
}

Status ValidateConfig(const Config& config) {
  Config copy = config;  // the field accessors take a mutable Config; nothing is written
  for (const FieldSpec& field : kFields) {
    // Re-checks each field's range through its text form, so a Config built in code is held to
    // the same rules as one read from YAML.
    if (Status status = SetField(field, FieldText(field, copy), std::string(field.key), copy);
        !status.ok()) {
      return status;
    }
  }
  for (const Ordering& ordering : kOrderings) {
    const FieldSpec& low = *FindField(ordering.low_key);
    const FieldSpec& high = *FindField(ordering.high_key);
    const double low_value = NumericValue(low, copy);
    const double high_value = NumericValue(high, copy);
    const bool ok = ordering.strict ? low_value < high_value : low_value <= high_value;
    if (!ok) {
      return Error{std::string(low.key), std::string(low.key) + " = " + FieldText(low, copy) +
                                             " must be " +
                                             (ordering.strict ? "below " : "at most ") +
                                             std::string(high.key) + " = " + FieldText(high, copy)};
    }
  }
  return OkStatus();
}

Result<Config> ParseConfigYaml(std::string_view yaml, std::string_view source, Config base) {
  YAML::Node root;
  try {
    root = YAML::Load(std::string(yaml));
  } catch (const YAML::Exception& e) {
    return Error{LocationOf(source, e.mark), "not valid YAML: " + e.msg};
  }
  if (root.IsNull()) return base;  // an empty file changes nothing
  if (!root.IsMap()) {
    return Error{LocationOf(source, root.Mark()), "the configuration must be a mapping of groups"};
  }
  for (const auto& entry : root) {
    const std::string name = entry.first.Scalar();
    const YAML::Node& value = entry.second;
    if (value.IsMap()) {
      for (const auto& member : value) {
        Status status =
            ApplyYamlValue(name + "." + member.first.Scalar(), member.second, source, base);
        if (!status.ok()) return status.error();
      }
    } else if (FindField(name) != nullptr) {
      Status status = ApplyYamlValue(name, value, source, base);
      if (!status.ok()) return status.error();
    } else {
      return Error{LocationOf(source, entry.first.Mark()),
                   "unknown key '" + name + "' (expected a group such as 'floor:' or 'seed')"};
    }
  }
  if (Status status = ValidateConfig(base); !status.ok()) {
    return Error{std::string(source), status.error().what};
  }
  return base;
}

Result<Config> LoadConfigFile(const std::string& path, Config base) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return Error{path, "cannot open the configuration file"};
  std::ostringstream text;
  text << in.rdbuf();
  if (in.bad()) return Error{path, "cannot read the configuration file"};
  // A file with no key is most likely a write that did not finish, not a wish for the defaults
  // (which need no file): refused. A YAML string may still be empty (ParseConfigYaml).
  std::istringstream lines(text.str());
  bool has_content = false;
  for (std::string line; !has_content && std::getline(lines, line);) {
    const auto first = line.find_first_not_of(" \t\r");
    has_content = first != std::string::npos && line[first] != '#';
  }
  if (!has_content) return Error{path, "the configuration file is empty (no key in it)"};
  return ParseConfigYaml(text.str(), path, std::move(base));
}

Status ApplyConfigAssignment(std::string_view assignment, Config& config) {
  const auto equals = assignment.find('=');
  if (equals == std::string_view::npos) {
    return Error{"--set", "expected group.field=value, got " + Quoted(assignment)};
  }
  const std::string key(assignment.substr(0, equals));
  const FieldSpec* field = FindField(key);
  if (field == nullptr) return Error{"--set", "unknown key '" + key + "'"};
  return SetField(*field, assignment.substr(equals + 1), "--set", config);
}

std::string DumpConfigYaml(const Config& config) {
  Config copy = config;
  std::ostringstream out;
  out << "# ingress perception configuration. Units: metres, degrees for keys ending in _deg.\n"
         "# Defaults: Rasmussen et al., TePRA 2013 (sections cited); 'ours' where it gives none.\n";
  std::string current_group;
  for (const FieldSpec& field : kFields) {
    const std::string group = GroupOf(field.key);
    const std::string leaf(group.empty() ? field.key : field.key.substr(group.size() + 1));
    if (group != current_group) {
      if (!group.empty()) out << group << ":\n";
      current_group = group;
    }
    out << (group.empty() ? "" : "  ") << leaf << ": " << FieldText(field, copy) << "  # "
        << UnitName(field.unit) << "; " << field.help << "\n";
  }
  return out.str();
}

}  // namespace ingress::perception
