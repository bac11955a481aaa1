// perception::Config: every tunable of the perception pipeline in one tree.
//
// Defaults are the values of Rasmussen et al., "Towards Functional Labeling of Utility Vehicle
// Point Clouds for Humanoid Driving" (TePRA 2013), cited by section; values the paper does not give
// are marked "ours" with their reason. Units inside the program are metres and radians (REP-103);
// angles are written in degrees in YAML and on the command line (keys ending in `_deg`), converted
// at this boundary and nowhere else.
//
// The tree is read from YAML (one mapping per group), overridden by name (`floor.z_max=0.45`) and
// written back as YAML that reads back to the same values. Every key has a valid range; a bad value
// is an Error naming the key, the value and, for a file, the line. Flags are true or false. The
// keys are one table in config.cc, over these structs (core/settings_table.h).
#ifndef INGRESS_PERCEPTION_CONFIG_H_
#define INGRESS_PERCEPTION_CONFIG_H_

#include <cstdint>
#include <numbers>
#include <string>
#include <string_view>
#include <vector>

#include "core/result.h"
#include "core/settings_table.h"

namespace ingress::perception {

// Step 1 of DESIGN.md: ground plane, rectification and ground removal (paper III-A, III-B).
struct GroundConfig {
  double removal_height = 0.05;    // m; points with z <= this are ground (paper III-A)
  double ransac_threshold = 0.01;  // m; RANSAC inlier distance (paper III-B)
  double rough_band = 0.10;        // m; |z| <= this after rough rectification (paper III-B)
  double view_max_range = 2.0;     // m; view points farther from the sensor are dropped (III-B)
  double max_tilt = 0.2617993877991494;  // rad (15 deg); ground normal vs. +z (ours: a few degrees
                                         // of slope plus head-tilt error)
  int ransac_max_iterations = 1000;      // ours: PCL's SACSegmentation default
  // ours: a view's RANSAC draws and scores its planes on an even subset of at most this many of
  // the rough band's points (0: all of them), and the plane is then fitted again by least squares
  // to every point within ransac_threshold of it, up to view_refit_rounds times until they stay
  // the same; those points weigh against the head's tilt. A laser view holds 100,000 and more
  // points in the band, and scoring up to 1000 planes on all of them took 15-28 ms; the refits
  // make the points the plane is fitted to those of the ground, not of the three the draw picked
  // (docs/measurements.md, issue 35). A scene's ground is searched on every point, unrefitted.
  int view_ransac_max_points = 10000;
  int view_refit_rounds = 3;
  double min_inlier_fraction = 0.05;     // ours: a ground plane holds at least this share of points
  double max_extent = 200;               // m; a wider cloud is not a vehicle scene in metres (ours)
  // ours: points farther than this from the sensor (a view) or from the cloud's middle (a scene,
  // its per-axis median) are dropped and counted before anything else: beyond every range the
  // perception is for (the Hokuyo UTM-30LX reaches 30 m), a stray return, a corrupted point or a
  // lidar's maximum-range reading would otherwise stretch every grid. A scene that loses most of
  // its points so is refused as not in metres.
  double max_point_range = 100;  // m
  // ours: a view's ground plane weighs the head report's tilt as a prior of this standard
  // deviation (a MEMS IMU at rest: 0.5 deg, as sensors_sim::HeadReportError has it), and counts
  // its points as one measurement per noise_cell square: a view that sees ground only in a far
  // strip tips without it (docs/measurements.md, ground.head_tilt_sigma).
  double head_tilt_sigma = 0.0087266462599716474;  // rad (0.5 deg)
  double noise_cell = 0.3;                         // m
  // ours: a scene's above-ground points outside every dense cluster are stray and dropped (and
  // counted) before the heightmap, so that scattered returns do not stretch it
  // (perception/internal/stray_points.h). A cluster is a connected set of cluster_cell squares
  // holding at least cluster_cell_min_points points each; it is kept when it holds at least
  // min_cluster_share of the largest cluster's points. Half-metre squares: a vehicle's thinnest
  // part seen from above (a roll-cage tube, a mirror) still shares a square with its body, while
  // a fused scene has hundreds of points in every square of a surface.
  double cluster_cell = 0.5;        // m
  int cluster_cell_min_points = 3;  // count
  double min_cluster_share = 0.01;  // ratio
};

// Step 2: the heightmap (paper III-A).
struct HeightmapConfig {
  double resolution = 0.01;             // m per cell (paper III-A)
  std::int64_t max_cells = 50'000'000;  // ours: 200 MB of floats; a larger grid means bad input
  double figure_max_height = 1.0;       // m; figure intensity saturates here (paper Fig. 4)
};

// Step 3: the vehicle rectangle R = (x, y, theta, l, w) (paper III-A). The dimension bounds are the
// published lengths and widths of ../shared/specs/vehicles.md (Ranger EV, Big Red, R-Gator and the
// golf cart), min and max scaled by 0.9 and 1.1 as the paper does; the models layer recomputes them
// from the catalog and the tools pass them in.
struct VehicleConfig {
  double length_min = 2.088;   // m; 0.9 x 2.32 (golf cart)
  double length_max = 3.2043;  // m; 1.1 x 2.913 (Honda Big Red)
  double width_min = 1.08;     // m; 0.9 x 1.20 (golf cart)
  double width_max = 1.7886;   // m; 1.1 x 1.626 (Honda Big Red)
  double aspect_min = 1.6128;  // l/w; 0.9 x 1.792 (Honda Big Red)
  double aspect_max = 2.1267;  // l/w; 1.1 x 1.933 (golf cart)
  double free_weight = 0.5;    // w in P = O_in - w (F_in + O_frame) (paper III-A)
  double frame_width = 0.2;    // m (paper III-A)
  int particles = 200;         // (paper III-A)
  int iterations = 250;        // (paper III-A)
  // ours: the search scores occupancy on cells this size, OR-pooled from the heightmap, because
  // the walkaround model is voxelized at 0.025 m (paper II) and leaves most 0.01 m cells empty.
  double cell_size = 0.03;  // m
  int angle_bins = 180;     // rotated summed-area tables over [0, 180) deg: 1 deg each (ours)
  // ours: the particle filter's diffusion at the first iteration (a quarter of the smallest
  // vehicle's width, 5 deg, 0.1 m of length and width), shrinking linearly to final_diffusion of
  // it by the last.
  double diffusion_position = 0.25;                     // m
  double diffusion_angle = 5 * std::numbers::pi / 180;  // rad (5 deg)
  double diffusion_size = 0.1;                          // m
  double final_diffusion = 0.05;
  // ours: then a pattern search on the exact score from steps of refine_position_step cells and
  // refine_angle_step, halved refine_rounds times, each round at most refine_max_passes passes.
  int refine_rounds = 8;
  double refine_position_step = 2;                    // cells
  double refine_angle_step = std::numbers::pi / 180;  // rad (1 deg)
  int refine_max_passes = 50;
  // ours: the refinement weighs free cells 1, not 0.5, so an edge settles where half the cells
  // hold data: the middle of a face blurred by noise or tracking, not its outer quarter.
  double refine_free_weight = 1.0;
};

// Step 4: registering a view heightmap to the vehicle heightmap (paper III-B).
struct RegistrationConfig {
  double height_tolerance = 0.1;                    // m; cells match when heights differ by <= this
  int coarse_downsample = 4;                        // search at 1/4 resolution first (paper III-B)
  double coarse_angle_step = 0.017453292519943295;  // rad (1 deg) (paper III-B)
  int fine_downsample = 2;                          // then at 1/2 resolution (paper III-B)
  double fine_angle_range = 0.087266462599716474;   // rad (+-5 deg) (paper III-B)
  double fine_angle_step = 0.0087266462599716474;   // rad (0.5 deg) (paper III-B)
  double fine_translation_range = 0.06;  // m; second search within +- this (ours: not in the paper)
  // The default search's branch and bound (ours): from blocks of 2^root_level cells,
  // rotation_group rotations bounded together; the fastest pair on BM_RegistrationSearchTuning.
  int root_level = 4;
  int rotation_group = 16;
  // Deciding (ours): fewer matching cells than this area means too little vehicle in view; peaks
  // this far apart in position or angle are distinct; a second peak scoring at least
  // ambiguity_ratio of the best is refined too, and the one whose ICP fitness is higher by
  // icp_fitness_margin wins; within it the view is ambiguous (view_registration.h).
  double min_matched_area = 0.15;                     // m^2
  double peak_separation = 0.3;                       // m
  double peak_separation_angle = 0.3490658503988659;  // rad (20 deg)
  double ambiguity_ratio = 0.9;
  // The second peak is looked for only among peaks scoring at least this share of the best (the
  // search prunes the rest); 0 finds the second peak whatever its score. At most ambiguity_ratio.
  double second_peak_floor = 0.9;
  // ICP in (x, y, yaw) after the search (paper III-B; the values are ours).
  double icp_max_distance = 0.05;  // m
  int icp_iterations = 30;
  double icp_voxel = 0.04;       // m; the view is thinned to this first (2 cm: 4x the time,
                                 // no better on the paper's views)
  double min_icp_fitness = 0.3;  // share of the view's points within icp_max_distance of the model
  double icp_fitness_margin = 0.02;  // ours (docs/measurements.md)
  double model_margin = 0.15;        // m; ICP's model points reach this far beyond the rectangle
  // Ours: then a point-to-plane ICP in all six degrees of freedom from that result corrects the
  // view's rectification, which a view that sees a narrow strip of ground takes mostly from the
  // head report (tilt 0.5 deg, height 2 cm, 1 sigma): a tilt of 1 deg moves a sensor 1.3 m up by
  // 23 mm. Kept when it converges, moves the tilt and the height by at most these, and fits about
  // as much of the view; 0 iterations: not run (docs/measurements.md).
  int tilt_icp_iterations = 30;
  double max_tilt_correction = 0.034906585039886591;  // rad (2 deg: 4 sigma of the report's)
  double max_height_correction = 0.1;                 // m (5 sigma of the report's)
  // ... and when it fits at least the planar ICP's share of the view less this: a fit a hair
  // worse than the planar one can still carry a wrong tilt (docs/measurements.md).
  double tilt_icp_fitness_slack = 0.005;
  // Ours: the trimmed view's remaining height error is measured on the cells where its points lie
  // level (HeightOffset): from the lowest tenth to the highest tenth within this, 2.5 standard
  // deviations of the Hokuyo's range noise (1 cm, datasheet) and a little more; a side face seen
  // in a cell spans the whole height tolerance.
  double height_offset_spread = 0.03;  // m
  // Ours: a registered view whose matched surfaces fix its position this poorly in some horizontal
  // direction (TranslationConstraint::weakest, planar_icp.h) is ambiguous: it may have slid along
  // it (a close-up of a side panel; docs/measurements.md). It looks at the faces' normals only: a
  // view held by height steps alone (flat decks, no upright face) counts as loose.
  double min_translation_constraint = 0.007;
  // Ours: the height offset needs this many cells where view and model agree (0.05 m^2 at 1 cm,
  // well under min_matched_area), each with at least this many view points (for their spread to
  // mean something).
  int height_offset_min_cells = 500;
  int height_offset_min_points = 5;
};

// Step 5: the floor (paper IV-A).
struct FloorConfig {
  double z_min = 0.15;                     // m; floor-height slice (paper IV-A)
  // The paper's 0.40 m missed the class's higher floors: real UTVs' reach 0.45 m, and a floor
  // sloping 5 deg rises 3 cm more at its rear (issue 31, realistic_sweep.yaml). Ours.
  double z_max = 0.50;                     // m (paper IV-A: 0.40)
  double max_tilt = 0.087266462599716474;  // rad (5 deg); plane normal vs. vertical (paper IV-A)
  // ours: RANSAC's sampled planes tilt no more than this; the refit may tilt up to max_tilt. At
  // 5 deg a plane tilted across the vehicle, through part of the floor and part of the sill below
  // it, can hold more slice points than the level floor (docs/measurements.md).
  double sample_max_tilt = 0.034906585039886591;  // rad (2 deg)
  int iterations = 10;                            // particle-filter iterations (paper IV-A)
  // ours: the paper gives no particle count; 10 x 50 hypotheses over (x_floor, l_floor), diffused
  // by 0.1 m on the centre and the length at first, shrinking to final_diffusion of that by the
  // last iteration; then each edge is moved to its best place, at most refine_max_passes times.
  int particles = 50;
  double diffusion = 0.1;  // m
  double final_diffusion = 0.1;
  int refine_max_passes = 20;
  // ours: plane inliers within this of the RANSAC plane; the Xtion's depth noise at 2 m is about
  // 7 mm (../shared/specs/sensors.md), and the chassis under a floor's edge is 4 cm lower.
  double ransac_threshold = 0.02;  // m
  int ransac_max_iterations = 500;
  // ours: RANSAC draws and scores its planes on an even subset of at most this many slice points
  // (the inliers are then every slice point near the plane); 0 uses them all. A registered Xtion
  // view puts about 10^5 points in the slice.
  int ransac_max_points = 5000;
  // ours: the plane is fitted again to the slice points within the RANSAC threshold of it, up to
  // this many times, until they stay the same (internal/horizontal_plane.h; docs/measurements.md).
  int refit_rounds = 3;
  // ours: the rectangle is scored on cells this size; each holds floor, something else, or nothing.
  double cell_size = 0.02;  // m
  // ours: a point up to this far above the floor makes its cell an obstacle even where the floor
  // is seen under it (a pedal: the catalog's stand 0.12 m); higher points only where it is not
  // (the dashboard, the cushion), so that the steering wheel overhead does not cut the floor.
  double clearance = 0.2;  // m
  // ours: bounds of l_floor; the catalog's floors are 0.45 m long, a partly seen one is shorter.
  double length_min = 0.1;  // m
  double length_max = 1.0;  // m
  // ours: the score is N_in - N_out - free_weight x F_in (cells) over A_max, see floor.h.
  double free_weight = 0.1;
  double min_area = 0.02;   // m^2; less floor than this is no floor (ours)
  // The floor lies this far inside the vehicle's ends at least (a hood and a dashboard ahead of
  // it, a seat behind): the slice its plane is fitted to leaves out the ends, where a brush
  // guard's or a bumper's bars stand at floor height (issue 31). Ours.
  double end_clearance = 0.3;  // m
  // ours: where the floor's points spread wider than ransac_threshold (a sparse lidar: the
  // Mid-360's range noise is 2-3 cm), the cells may be classified in a band of this many of their
  // robust sigmas about the plane, widened at most noise_band_rounds times (floor.cc, FloorBand).
  // 2.5 sigma holds 99 % of a normal's points. Off by default (0 rounds): on the Hokuyo's views
  // (1 cm range noise) it let the floor reach 16 mm past its edge, against 4.5 mm without
  // (scenarios/gates.yaml); scenarios/catalog_sweep_g1.yaml turns it on for the Mid-360 (4).
  double noise_band_sigmas = 2.5;
  int noise_band_rounds = 0;
  // ours: the slice's other layers within layer_reach of its plane (a sill, a step, a side strip
  // under the floor's level, or the floor over theirs) are tried as well, at most layer_candidates
  // parallel to the plane and as many level, and the rectangle with the best objective stands
  // (floor.cc, ParallelLayers). A layer holds points within layer_band of it in at least
  // layer_min_share as many cells as the best layer does. A real cab's sills and side strips lie
  // 3-5 cm from its floor (docs/measurements.md).
  double layer_reach = 0.06;  // m
  double layer_band = 0.01;   // m
  double layer_min_share = 0.25;
  int layer_candidates = 2;
  double edge_band = 0.06;  // m; what lies this far beyond an edge says what bounds it (ours)
  // ours: outlier points inside the rectangle cluster at this distance into impingements.
  double impingement_cluster = 0.03;  // m
  int impingement_min_points = 5;
};

// Step 6: the steering wheel (paper IV-B). The radius bounds are the class range of steering
// wheel diameters in ../shared/specs/vehicles.md (0.32 to 0.43 m) scaled by 0.9 and 1.1.
struct WheelConfig {
  double tilt_min = 0.3490658503988659;  // rad (20 deg) from the ground plane (paper IV-B)
  double tilt_max = 1.2217304763960306;  // rad (70 deg) (paper IV-B)
  double radius_min = 0.144;             // m; 0.9 x 0.32 / 2
  double radius_max = 0.2365;            // m; 1.1 x 0.43 / 2
  double height_contrast = 0.05;         // m; inside/outside pair counts for the wheel (IV-B)
  double min_score = 0.5;                // below this best P there is no wheel (paper IV-B)
  int iterations = 200;                  // particle-filter iterations (paper IV-B)
  // ours: the wheel-height slice; the catalog's wheel centres are 0.78 to 1.11 m up, their rims
  // reach 0.2 m either way.
  double z_min = 0.55;  // m
  double z_max = 1.5;   // m
  // ours: points up to this far above the slice mark their cells as "above" rather than empty,
  // so a steep face that leaves the slice does not look like a rim's edge; a roof higher up does
  // not hide the wheel.
  double above_band = 0.3;  // m
  // ours: the paper gives no particle count; the prior is data-driven (steering_wheel.h). The
  // diffusion at the first iteration (5 cm, 1 cm of radius, 5 deg of tilt) shrinks to
  // final_diffusion of it by the last.
  int particles = 40;
  double diffusion_position = 0.05;                      // m
  double diffusion_radius = 0.01;                        // m
  double diffusion_tilt = 5 * (std::numbers::pi / 180);  // rad (5 deg)
  double final_diffusion = 0.1;
  // ours: then a pattern search from steps of half a cell, refine_radius_step and
  // refine_tilt_step, halved refine_rounds times, each round at most refine_max_passes passes.
  double refine_radius_step = 0.005;                       // m
  double refine_tilt_step = 2 * (std::numbers::pi / 180);  // rad (2 deg)
  int refine_rounds = 5;
  int refine_max_passes = 20;
  int samples = 64;        // N, points on the ellipse (ours)
  bool ridge_test = true;  // ours: the rim must stand above both sides (steering_wheel.h)
  // ours: the slice heightmap's cells, and how far outside the rim the outside sample sits
  // (a rim tube is about 3 cm thick).
  double cell_size = 0.02;        // m
  double contrast_offset = 0.05;  // m
  // ours: the 3-D rim fit starts a torus of this tube radius on the rim's evidence, uses the
  // slice's points within fit_band of that start, and drops points farther than fit_outlier from
  // the torus.
  double fit_band = 0.05;          // m
  double tube_radius = 0.015;      // m
  double tube_radius_min = 0.005;  // m; the fit keeps the tube radius within these
  double tube_radius_max = 0.04;   // m
  double fit_outlier = 0.015;      // m
  int min_fit_points = 30;
  // ... on an even subset of at most fit_max_points of them (as good for the fit, and bounded in
  // time), and keeps the fitted rim only if its radius stays within fit_radius_slack of the
  // footprint's radius range (as a share of that range plus the radius) and its tilt within
  // fit_tilt_slack of the tilt bounds.
  int fit_max_points = 800;
  double fit_radius_slack = 0.2;
  double fit_tilt_slack = 10 * (std::numbers::pi / 180);  // rad (10 deg)
  // ours: a fitted rim whose centre lies farther than this (horizontally) from the footprint's is
  // not kept; the footprint stands (a rim seen in part can be fitted astray; docs/measurements.md).
  double fit_max_shift = 0.05;  // m
  // ours: a view's rim is fitted by the depth of its points below the surface their rays enter
  // (internal/torus_fit.h) when fit_along_rays is true, dropping the points farther along their ray
  // than fit_ray_outlier from where it enters (3 sigma of the Hokuyo's range noise, datasheet) or
  // whose ray passes farther than fit_outlier beside the tube.
  bool fit_along_rays = true;
  double fit_ray_outlier = 0.03;  // m
  // ours: spokes are the points within spoke_band of the fitted rim's plane,
  // from spoke_inner x the radius (clear of the hub: 4 cm on the catalog's wheels, 0.28 of the
  // smallest) to spoke_rim_clearance inside the tube. Their directions in the plane are binned
  // every spoke_bin; a run of three bins holding at least spoke_min_points, and spoke_min_share
  // of the fullest run, that is the fullest within spoke_separation either way and whose points
  // cover spoke_min_length of the span is a spoke, if they lie as a rod to the hub: their spread
  // across their principal axis at most spoke_max_width of their spread along it (standard
  // deviations), and the axis within spoke_max_offset of the rim's centre (the rod's radius, 1 cm
  // on the catalog's wheels, and the centre's error): a few points where a spoke seen end-on meets
  // the rim are not a spoke (docs/measurements.md).
  double spoke_band = 0.02;                // m
  double spoke_inner = 0.35;               // of the radius
  double spoke_rim_clearance = 0.01;       // m
  double spoke_bin = 0.08726646259971647;  // rad (5 deg)
  int spoke_min_points = 4;
  double spoke_min_share = 0.2;
  double spoke_min_length = 0.5;  // of the span from spoke_inner to the tube the points must cover
  double spoke_separation = 0.5235987755982988;  // rad (30 deg)
  double spoke_max_width = 0.33;
  double spoke_max_offset = 0.02;  // m
};

// Beyond the paper: seat, dashboard, pedals, front and back, all ours.
struct PartsConfig {
  // The seat's cushion and the dashboard are measured in a band this deep beyond the floor's
  // rear and front edges; heights within seat_tolerance of the cushion's are the cushion, and
  // the back rest starts where the profile rises more than back_rise above it.
  double band = 0.12;            // m
  double seat_tolerance = 0.04;  // m
  // The seat's front and the dashboard's face are where the profile rises seat_tolerance above
  // the floor and stays raised, or unseen, for rise_depth beyond (the catalog's pedals are 3 cm
  // thick) ...
  double rise_depth = 0.06;  // m
  // ... a column beyond holding the rise too when at least rise_hold_share of its cells with data
  // stand higher than a pedal (pedal_height_max over the floor) (issue 31: a lip over a footwell,
  // seen from the side, shows its top in some cells and the footwell's floor under it in others;
  // a UTV model's face came out 7 cm deep, at the footwell's wall). Ours: a third.
  double rise_hold_share = 1.0 / 3.0;
  // The dashboard's top is the band's raised cells within seat_tolerance of their top_quantile,
  // measured on the points of those of its cells that are level: at least level_min_points
  // points, their 10th to 90th percentile within level_spread.
  double top_quantile = 0.9;
  double level_spread = 0.03;  // m
  int level_min_points = 5;
  // ... a top level of upright cells alone (dashboard.cc: their points over post_min_height apart),
  // across at most post_max_width of the vehicle, is posts and pillars standing above the dashboard
  // (a roll cage's A-pillars are 4-8 cm tubes, one each side; a D435i's noise at 3 m spreads a
  // surface's points over 9 cm, 2.6 sigma of 34 mm; ours).
  double post_max_width = 0.3;    // m
  double post_min_height = 0.15;  // m
  // ... and a top level no deeper than rail_max_depth along x in any of its rows and no wider than
  // rail_max_width, over a wider surface of more cells rail_min_height below it, is a rail (a grab
  // bar, a windscreen frame's foot) standing over the dashboard: set aside too (tubes are 25-50 mm,
  // and a tube between cells touches three 2 cm cells; ours).
  double rail_max_depth = 0.07;   // m
  double rail_max_width = 0.5;    // m (grab bars are 0.3-0.4 m)
  double rail_min_height = 0.06;  // m
  // ... and a top level across at most hump_max_width, over a surface at least twice as wide and
  // rail_min_height below it, is a raised part on the dashboard (a column's shroud, an instrument
  // hump or binnacle): set aside too. Ours: the generator's humps are up to 0.44 m across, and a
  // dashboard is 1-1.5 m wide.
  double hump_max_width = 0.45;  // m
  // A roof over the cab: a cell's points above a gap of ceiling_gap whose upper side is over
  // ceiling_min_height, and cells whose every point is over ceiling_min_height, are left out of
  // the seat's and the dashboard's top view (cabin_profile.cc).
  // Every catalog wheel's and dashboard's top is under 1.35 m; roofs and canopies stand 1.7 to
  // 2.1 m up (specs/; issue 31). Ours.
  double ceiling_gap = 0.3;          // m
  double ceiling_min_height = 1.45;  // m
  // The found steering wheel is left out of the seat's, the dashboard's and the pedals' top view:
  // the points within wheel_clearance of its disc (rim, spokes, hub; the fitted tube's radius
  // added). A rim leaning over the dashboard is no dashboard top (issue 31: a golf cart model's
  // top came out on its rim, 89 mm high). Ours: about twice a tube's radius.
  double wheel_clearance = 0.03;  // m
  double back_rise = 0.1;       // m
  double seat_depth_max = 0.8;  // m; the cushion profile is followed at most this far back
  // Pedals (pedals.h) are pads over the floor's front pedal_zone and up to pedal_forward ahead of
  // its edge (issue 31: real pads stand 6-12 cm ahead of it, under the dashboard's lip), at most
  // pedal_height_max above the floor, clustered at pedal_cluster from pedal_min_points points, at
  // most pedal_max_depth along x and pedal_max_width across (pads are 3-10 cm deep and 5-15 cm
  // wide; a console is 22 cm wide and runs back along the floor), on cells with no point up to
  // pedal_above higher (a pillar, a bottle, the dashboard's face: things going on up). Ours.
  double pedal_zone = 0.2;         // m
  double pedal_forward = 0.15;     // m
  double pedal_height_max = 0.25;  // m
  double pedal_cluster = 0.03;     // m
  int pedal_min_points = 5;
  double pedal_max_depth = 0.12;  // m
  double pedal_max_width = 0.2;   // m
  double pedal_above = 0.1;       // m
  // ... and behind the wall ahead: the first column, from the floor's front edge forward, in which
  // at least this share of the cells holding points stand from a pad's height on upward (a lip's
  // face hanging over the pads holds points only above; pedals.cc). Ours.
  double pedal_wall_share = 0.5;
  // ... and, when there is a wheel, within this of its centre across the vehicle (the catalog's
  // pedals are 0.16 m apart, centred under the wheel; real ones lie up to 0.45 m off its centre
  // line, issue 31).
  double pedal_lateral_reach = 0.5;  // m
  // ... and within this of the wheel's centre across whether or not the floor's rectangle reaches
  // there (a console splits the floor; the rectangle holds one side). Ours.
  double pedal_under_wheel = 0.15;  // m
  // A pad's top stands at least this high over its column's median top across the vehicle (the
  // floor, a kick panel, a footwell's wall: surfaces that keep their height across; pedals.cc).
  // Ours: the catalog's pads stand 12 cm; four times the Hokuyo's repeatability (sigma < 10 mm
  // below 10 m, datasheet), past a 2 cm cell's rise on a 45 deg kick panel.
  double pedal_stand_out = 0.04;  // m
  // A pad covers at least this much of the grid (pads are 5-15 cm wide and 3-10 cm deep; a
  // cluster in one 2 cm cell is a few stray points: a laser's mixed pixels, noise over a kick
  // panel). Ours.
  double pedal_min_area = 0.0008;  // m^2
  // A cluster wider than pedal_max_width is split across the vehicle at its rows holding less than
  // this share of its fullest row's points: two pads side by side joined by what stands between
  // them (an arm, a laser's mixed pixels). Ours.
  double pedal_split_share = 0.25;
  // The seat's front edge is sought up to this far behind the floor's rear edge.
  double seat_gap = 0.3;  // m
  // The dashboard's rear face is sought up to this far in front of the floor's front edge.
  double dashboard_gap = 0.3;  // m
  // A wheel whose normal leans less than this from vertical does not say where the driver sits.
  double min_lean = 0.17453292519943295;  // rad (10 deg)
  double min_offset = 0.05;  // m; a wheel this close to the centreline gives no driver side
  // The front/back vote's weights (vehicle_parts.h): the wheel's lean toward the driver counts
  // most (it alone decides when the wheel stands on the centre line), where the floor and the
  // wheel lie along the vehicle less, and any two cues that agree outvote the third: one wrong cue
  // (a lean pulled the wrong way by a shroud under the rim, issue 31) cannot cancel the others.
  int front_votes_wheel_lean = 3;
  int front_votes_floor = 2;
  int front_votes_wheel_position = 2;
  // The wheel's centre is searched within this of the floor's x range (the catalog's wheels sit
  // over their floors; a floor seen in part may end short of the wheel).
  double wheel_reach = 0.2;  // m
  // A view's floor and wheel are sought within this of where the whole vehicle model has them
  // (in height and x for the floor, x and y for the wheel's centre).
  double model_reach = 0.1;  // m
  // ... and its floor plane among the points this close to the model's floor height (the chassis
  // beside a floor is 4 cm lower).
  double model_height_reach = 0.03;  // m
  // ... and its wheel's tilt this close to the model's: a rim seen in part fits planes that lean
  // the wrong way (18 deg on a golf cart's view seeing 42 % of its rim).
  double model_tilt_reach = 0.087266462599716474;  // rad (5 deg)
  // Why a view misses a part the model has (part_visibility.h): the sensor's rays in bins of
  // visibility_bin, and a point this much nearer than the part's place hides it.
  double visibility_bin = 0.017453292519943295;  // rad (1 deg)
  double visibility_margin = 0.05;               // m
};

// The largest seed the configuration accepts (a value a person can type and read back).
inline constexpr std::uint64_t kMaxConfigSeed = 1'000'000'000;

struct Config {
  GroundConfig ground;
  HeightmapConfig heightmap;
  VehicleConfig vehicle;
  RegistrationConfig registration;
  FloorConfig floor;
  WheelConfig wheel;
  PartsConfig parts;
  std::uint64_t seed = 1;  // every random choice derives from this (DESIGN.md, Conventions)
};

// One key of the tree as the user sees it: "group.field" (e.g. "floor.z_max" or
// "wheel.tilt_min_deg"), its unit, and one line of help with the default's source.
using ConfigKey = SettingKey;

// The table every function below reads (core/settings_table.h); for commands that route a
// `--set` to the tree that has its key, and for tests.
const SettingsTable<Config>& ConfigTable();

// All keys in the order they are dumped.
std::vector<ConfigKey> ListConfigKeys();

// Checks every field against its range and the relations between fields (z_min < z_max, ...).
Status ValidateConfig(const Config& config);

// Applies the YAML text `yaml` on top of `base`; `source` names it in errors (a path, or
// "<string>"). Keys absent from the text keep their value in `base`. The result is validated.
Result<Config> ParseConfigYaml(std::string_view yaml, std::string_view source, Config base = {});

// Reads a YAML file and applies it on top of `base`, as ParseConfigYaml.
Result<Config> LoadConfigFile(const std::string& path, Config base = {});

// Applies one "group.field=value" assignment, as given to `--set`. Does not run the cross-field
// checks of ValidateConfig, so that several assignments can be applied before validating.
Status ApplyConfigAssignment(std::string_view assignment, Config& config);

// The whole tree as YAML, with each key's unit and source as a comment; ParseConfigYaml reads it
// back to the same values.
std::string DumpConfigYaml(const Config& config);

}  // namespace ingress::perception

#endif  // INGRESS_PERCEPTION_CONFIG_H_
