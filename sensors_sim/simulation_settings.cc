#include "sensors_sim/simulation_settings.h"

#include <array>

namespace ingress::sensors_sim {
namespace {

using S = SimulationSettings;
using U = SettingUnit;

// The keys of one RealSense (`member` of the tree, `prefix` its keys' group).
#define INGRESS_REALSENSE_SPECS(member, prefix)                                                   \
  SettingSpec{prefix ".width",                                                                    \
              U::kCount,                                                                          \
              FieldAt<&S::member, &RealSenseConfig::width>(),                                     \
              16,                                                                                 \
              4096,                                                                               \
              "depth columns (848 x 480 is Intel's best mode; 1280 x 720 the largest)"},          \
      SettingSpec{                                                                                \
          prefix ".height", U::kCount, FieldAt<&S::member, &RealSenseConfig::height>(), 16, 4096, \
          "depth rows"},                                                                          \
      SettingSpec{prefix ".focal",                                                                \
                  U::kCount,                                                                      \
                  FieldAt<&S::member, &RealSenseConfig::focal>(),                                 \
                  10,                                                                             \
                  10000,                                                                          \
                  "focal length, px at this width (427 at 848; 640 at 1280)"},                    \
      SettingSpec{prefix ".baseline",                                                             \
                  U::kMetres,                                                                     \
                  FieldAt<&S::member, &RealSenseConfig::baseline>(),                              \
                  0.001,                                                                          \
                  1.0,                                                                            \
                  "left to right imager (D435i 0.050 m, D455 0.095 m)"},                          \
      SettingSpec{prefix ".disparity_noise",                                                      \
                  U::kFlag,                                                                       \
                  FieldAt<&S::member, &RealSenseConfig::disparity_noise>(),                       \
                  0,                                                                              \
                  1,                                                                              \
                  "Gaussian disparity noise: depth RMS Z^2 s / (f B)"},                           \
      SettingSpec{prefix ".subpixel_rms",                                                         \
                  U::kRatio,                                                                      \
                  FieldAt<&S::member, &RealSenseConfig::subpixel_rms>(),                          \
                  0.0,                                                                            \
                  5.0,                                                                            \
                  "disparity noise s, px RMS (Intel: about 0.08)"},                               \
      SettingSpec{prefix ".quantization",                                                         \
                  U::kFlag,                                                                       \
                  FieldAt<&S::member, &RealSenseConfig::quantization>(),                          \
                  0,                                                                              \
                  1,                                                                              \
                  "disparity in 1/subpixel_steps px"},                                            \
      SettingSpec{prefix ".subpixel_steps",                                                       \
                  U::kCount,                                                                      \
                  FieldAt<&S::member, &RealSenseConfig::subpixel_steps>(),                        \
                  1,                                                                              \
                  1024,                                                                           \
                  "disparity steps per px (Intel: 32)"},                                          \
      SettingSpec{prefix ".range_limits",                                                         \
                  U::kFlag,                                                                       \
                  FieldAt<&S::member, &RealSenseConfig::range_limits>(),                          \
                  0,                                                                              \
                  1,                                                                              \
                  "no depth nearer than f B / disparity_search or past max_range"},               \
      SettingSpec{prefix ".disparity_search",                                                     \
                  U::kCount,                                                                      \
                  FieldAt<&S::member, &RealSenseConfig::disparity_search>(),                      \
                  1,                                                                              \
                  1024,                                                                           \
                  "disparity search range, px (126: min-Z 170 mm on the D435i)"},                 \
      SettingSpec{prefix ".max_range",                                                            \
                  U::kMetres,                                                                     \
                  FieldAt<&S::member, &RealSenseConfig::max_range>(),                             \
                  0.0,                                                                            \
                  100.0,                                                                          \
                  "farthest depth returned (Intel's Gazebo model: 10 m)"},                        \
      SettingSpec{prefix ".invalid_band",                                                         \
                  U::kFlag,                                                                       \
                  FieldAt<&S::member, &RealSenseConfig::invalid_band>(),                          \
                  0,                                                                              \
                  1,                                                                              \
                  "no depth left of f B / Z px (the right imager does not see it)"},              \
      SettingSpec{prefix ".stereo_occlusion",                                                     \
                  U::kFlag,                                                                       \
                  FieldAt<&S::member, &RealSenseConfig::stereo_occlusion>(),                      \
                  0,                                                                              \
                  1,                                                                              \
                  "no depth where the right imager's view is blocked"},                           \
      SettingSpec{prefix ".projector_shadow",                                                     \
                  U::kFlag,                                                                       \
                  FieldAt<&S::member, &RealSenseConfig::projector_shadow>(),                      \
                  0,                                                                              \
                  1,                                                                              \
                  "no depth in the projector's shadow (a scene without texture)"},                \
      SettingSpec{prefix ".projector_offset",                                                     \
                  U::kMetres,                                                                     \
                  FieldAt<&S::member, &RealSenseConfig::projector_offset>(),                      \
                  0.0,                                                                            \
                  1.0,                                                                            \
                  "projector along the baseline from the left imager (ours: 0.025 m)"},           \
      SettingSpec{prefix ".edge_artifacts",                                                       \
                  U::kFlag,                                                                       \
                  FieldAt<&S::member, &RealSenseConfig::edge_artifacts>(),                        \
                  0,                                                                              \
                  1,                                                                              \
                  "edge fattening and flying pixels beside depth jumps"},                         \
      SettingSpec{prefix ".edge_width",                                                           \
                  U::kCount,                                                                      \
                  FieldAt<&S::member, &RealSenseConfig::edge_width>(),                            \
                  1,                                                                              \
                  20,                                                                             \
                  "far-side pixels a jump reaches (the sheet's guess: 2)"},                       \
      SettingSpec{prefix ".edge_jump",                                                            \
                  U::kRatio,                                                                      \
                  FieldAt<&S::member, &RealSenseConfig::edge_jump>(),                             \
                  0.001,                                                                          \
                  1.0,                                                                            \
                  "relative depth step that is an edge (ours: 0.05)"},                            \
      SettingSpec{prefix ".flying_share",                                                         \
                  U::kRatio,                                                                      \
                  FieldAt<&S::member, &RealSenseConfig::flying_share>(),                          \
                  0.0,                                                                            \
                  1.0,                                                                            \
                  "share of edge pixels floating between the surfaces (ours: 0.5)"},              \
      SettingSpec {                                                                               \
    prefix ".bias_scale", U::kRatio, FieldAt<&S::member, &RealSenseConfig::bias_scale>(), -0.5,   \
        0.5, "per-unit depth scale error (the spec: within 0.02)"                                 \
  }

const std::array kSpecs = {
    // The Xtion (xtion.h, ../shared/specs/sensors.md).
    SettingSpec{"xtion.range_limits", U::kFlag, FieldAt<&S::xtion, &XtionConfig::range_limits>(), 0,
                1, "drop depth outside [min_range, max_range] (paper II)"},
    SettingSpec{"xtion.min_range", U::kMetres, FieldAt<&S::xtion, &XtionConfig::min_range>(), 0.0,
                100.0, "nearest depth the unit returns (paper II: about 0.75 m)"},
    SettingSpec{"xtion.max_range", U::kMetres, FieldAt<&S::xtion, &XtionConfig::max_range>(), 0.0,
                100.0, "farthest depth the unit returns (paper II: about 4 m)"},
    SettingSpec{"xtion.quantization", U::kFlag, FieldAt<&S::xtion, &XtionConfig::quantization>(), 0,
                1, "round depth to the disparity lattice (Konolige and Mihelich)"},
    SettingSpec{"xtion.baseline", U::kMetres, FieldAt<&S::xtion, &XtionConfig::baseline>(), 1e-3,
                1.0, "projector-camera baseline (about 0.075 m)"},
    SettingSpec{"xtion.subpixel_steps", U::kCount,
                FieldAt<&S::xtion, &XtionConfig::subpixel_steps>(), 1, 1024,
                "disparity refined to 1/N px (Konolige and Mihelich: 8)"},
    SettingSpec{"xtion.axial_noise", U::kFlag, FieldAt<&S::xtion, &XtionConfig::axial_noise>(), 0,
                1, "axial noise growing with depth (Nguyen et al. 2012)"},
    SettingSpec{"xtion.lateral_noise", U::kFlag, FieldAt<&S::xtion, &XtionConfig::lateral_noise>(),
                0, 1, "lateral noise in pixels (Nguyen et al. 2012)"},
    SettingSpec{"xtion.grazing_dropout", U::kFlag,
                FieldAt<&S::xtion, &XtionConfig::grazing_dropout>(), 0, 1,
                "no depth at grazing incidence (heuristic)"},
    SettingSpec{"xtion.max_incidence_deg", U::kDegrees,
                FieldAt<&S::xtion, &XtionConfig::max_incidence>(), 0.0, 90.0,
                "incidence beyond which depth drops out (heuristic: about 75 deg)"},
    SettingSpec{"xtion.window_holes", U::kFlag, FieldAt<&S::xtion, &XtionConfig::window_holes>(), 0,
                1, "holes where the correlation window is not valid enough (ICL-NUIM)"},
    SettingSpec{"xtion.window_size", U::kCount, FieldAt<&S::xtion, &XtionConfig::window_size>(), 1,
                99, "correlation window, pixels a side (ICL-NUIM: 9)"},
    SettingSpec{"xtion.window_min_valid", U::kRatio,
                FieldAt<&S::xtion, &XtionConfig::window_min_valid>(), 0.0, 1.0,
                "share of the window that must hold data (heuristic)"},
    SettingSpec{"xtion.projector_shadow", U::kFlag,
                FieldAt<&S::xtion, &XtionConfig::projector_shadow>(), 0, 1,
                "no depth where the projector's pattern is shadowed"},
    SettingSpec{"xtion.bias_scale", U::kRatio, FieldAt<&S::xtion, &XtionConfig::bias_scale>(), -0.5,
                0.5, "per-unit depth bias: z (1 + scale) + offset (Boehm: a few cm)"},
    SettingSpec{"xtion.bias_offset", U::kMetres, FieldAt<&S::xtion, &XtionConfig::bias_offset>(),
                -1.0, 1.0, "per-unit depth offset"},
    SettingSpec{"xtion.sunlight", U::kFlag, FieldAt<&S::xtion, &XtionConfig::sunlight>(), 0, 1,
                "full sunlight blinds the pattern: no depth at all (paper II)"},
    // The Hokuyo UTM-30LX on its tilting servo (hokuyo.h, datasheet).
    SettingSpec{"hokuyo.steps", U::kCount, FieldAt<&S::hokuyo, &HokuyoConfig::steps>(), 2, 100000,
                "beams per scan (datasheet: 1081)"},
    SettingSpec{"hokuyo.step_angle_deg", U::kDegrees,
                FieldAt<&S::hokuyo, &HokuyoConfig::step_angle>(), 0.001, 10.0,
                "angle between beams (datasheet: 0.25 deg)"},
    SettingSpec{"hokuyo.scan_period", U::kSeconds,
                FieldAt<&S::hokuyo, &HokuyoConfig::scan_period>(), 1e-4, 10.0,
                "time of one scan (datasheet: 25 ms)"},
    SettingSpec{"hokuyo.scan_active_time", U::kSeconds,
                FieldAt<&S::hokuyo, &HokuyoConfig::scan_active_time>(), 1e-4, 10.0,
                "time the beams of one scan take within it"},
    SettingSpec{"hokuyo.min_range", U::kMetres, FieldAt<&S::hokuyo, &HokuyoConfig::min_range>(),
                0.0, 1000.0, "nearest range returned (datasheet: 0.1 m)"},
    SettingSpec{"hokuyo.max_range", U::kMetres, FieldAt<&S::hokuyo, &HokuyoConfig::max_range>(),
                0.0, 1000.0, "farthest range returned (datasheet: 30 m)"},
    SettingSpec{"hokuyo.range_noise", U::kFlag, FieldAt<&S::hokuyo, &HokuyoConfig::range_noise>(),
                0, 1, "Gaussian range noise"},
    SettingSpec{"hokuyo.range_sigma", U::kMetres, FieldAt<&S::hokuyo, &HokuyoConfig::range_sigma>(),
                0.0, 1.0, "range noise sigma (datasheet: below 10 mm at < 10 m)"},
    SettingSpec{"hokuyo.range_bound", U::kMetres, FieldAt<&S::hokuyo, &HokuyoConfig::range_bound>(),
                0.0, 1.0, "range noise clipped to +- this (datasheet: accuracy 30 mm)"},
    SettingSpec{"hokuyo.mixed_pixels", U::kFlag, FieldAt<&S::hokuyo, &HokuyoConfig::mixed_pixels>(),
                0, 1, "beams across a depth edge return a range in between (Tuley et al. 2005)"},
    SettingSpec{"hokuyo.beam_width_deg", U::kDegrees,
                FieldAt<&S::hokuyo, &HokuyoConfig::beam_width>(), 0.0, 10.0,
                "beam width the mixed pixels are drawn across (one step)"},
    SettingSpec{"hokuyo.mixed_pixel_jump", U::kMetres,
                FieldAt<&S::hokuyo, &HokuyoConfig::mixed_pixel_jump>(), 0.0, 100.0,
                "a neighbour this much nearer or farther makes a beam a mixed pixel"},
    SettingSpec{"hokuyo.tilt_min_deg", U::kDegrees, FieldAt<&S::hokuyo, &HokuyoConfig::tilt_min>(),
                -90.0, 90.0, "lowest servo tilt (paper II: -45 deg)"},
    SettingSpec{"hokuyo.tilt_max_deg", U::kDegrees, FieldAt<&S::hokuyo, &HokuyoConfig::tilt_max>(),
                -90.0, 90.0, "highest servo tilt (paper II: +45 deg)"},
    SettingSpec{"hokuyo.tilt_max_speed_deg_per_s", U::kDegreesPerSecond,
                FieldAt<&S::hokuyo, &HokuyoConfig::tilt_max_speed>(), 0.01, 3600.0,
                "the servo's peak speed (paper II: 10 deg/s)"},
    SettingSpec{"hokuyo.keep_field_of_view_deg", U::kDegrees,
                FieldAt<&S::hokuyo, &HokuyoConfig::keep_field_of_view>(), 0.0, 360.0,
                "points kept within this of straight ahead (paper II: the front 180 deg)"},
    SettingSpec{"hokuyo.keep_range", U::kMetres, FieldAt<&S::hokuyo, &HokuyoConfig::keep_range>(),
                0.0, 1000.0, "points kept within this of the head (paper II: 4 m)"},
    SettingSpec{"hokuyo.intensity_scale", U::kRatio,
                FieldAt<&S::hokuyo, &HokuyoConfig::intensity_scale>(), 0.0, 1e6,
                "reflectivity x |cos incidence| scaled to the UTM's counts"},
    // The RealSense D435i and D455 (realsense.h, specs/modern_sensors.md section 1).
    INGRESS_REALSENSE_SPECS(d435i, "d435i"),
    INGRESS_REALSENSE_SPECS(d455, "d455"),
    // The Livox Mid-360 (mid360.h, specs/modern_sensors.md section 2).
    SettingSpec{"mid360.point_rate", U::kCount, FieldAt<&S::mid360, &Mid360Config::point_rate>(), 1,
                2e7, "points a second (sheet: 200,000)"},
    SettingSpec{"mid360.integration_time", U::kSeconds,
                FieldAt<&S::mid360, &Mid360Config::integration_time>(), 0.001, 10.0,
                "time one scan accumulates (a 10 Hz frame: 0.1 s; up to 1 s)"},
    SettingSpec{"mid360.start_time", U::kSeconds, FieldAt<&S::mid360, &Mid360Config::start_time>(),
                0.0, 3600.0, "where in the pattern the scan begins"},
    SettingSpec{"mid360.blind_zone", U::kMetres, FieldAt<&S::mid360, &Mid360Config::blind_zone>(),
                0.0, 10.0, "nearest range returned (sheet: 0.1 m)"},
    SettingSpec{"mid360.max_range_dark", U::kMetres,
                FieldAt<&S::mid360, &Mid360Config::max_range_dark>(), 0.0, 1000.0,
                "farthest range at 10 % reflectivity (sheet: 40 m)"},
    SettingSpec{"mid360.max_range_bright", U::kMetres,
                FieldAt<&S::mid360, &Mid360Config::max_range_bright>(), 0.0, 1000.0,
                "farthest range at 80 % reflectivity (sheet: 70 m)"},
    SettingSpec{"mid360.range_noise", U::kFlag, FieldAt<&S::mid360, &Mid360Config::range_noise>(),
                0, 1, "Gaussian range noise"},
    SettingSpec{"mid360.near_sigma", U::kMetres, FieldAt<&S::mid360, &Mid360Config::near_sigma>(),
                0.0, 1.0, "range sigma at near_range (sheet: 3 cm at 0.2 m)"},
    SettingSpec{"mid360.far_sigma", U::kMetres, FieldAt<&S::mid360, &Mid360Config::far_sigma>(),
                0.0, 1.0,
                "range sigma at far_range, growing with range beyond (sheet: 2 cm at 10 m)"},
    SettingSpec{"mid360.angular_noise", U::kFlag,
                FieldAt<&S::mid360, &Mid360Config::angular_noise>(), 0, 1,
                "Gaussian noise on each direction's two angles"},
    SettingSpec{"mid360.angular_sigma_deg", U::kDegrees,
                FieldAt<&S::mid360, &Mid360Config::angular_sigma>(), 0.0, 10.0,
                "angular sigma (sheet: < 0.15 deg)"},
    SettingSpec{"mid360.lasers", U::kCount, FieldAt<&S::mid360, &Mid360Config::lasers>(), 1, 64,
                "lasers in the fan (sheet: 4)"},
    SettingSpec{"mid360.min_elevation_deg", U::kDegrees,
                FieldAt<&S::mid360, &Mid360Config::min_elevation>(), -90.0, 90.0,
                "lowest elevation of the field (sheet: -7 deg)"},
    SettingSpec{"mid360.max_elevation_deg", U::kDegrees,
                FieldAt<&S::mid360, &Mid360Config::max_elevation>(), -90.0, 90.0,
                "highest elevation of the field (sheet: +52 deg)"},
    SettingSpec{"mid360.laser_spacing_deg", U::kDegrees,
                FieldAt<&S::mid360, &Mid360Config::laser_spacing>(), 0.0, 30.0,
                "elevation between neighbouring lasers (the table: 2.8 deg)"},
    SettingSpec{"mid360.turn_period", U::kSeconds,
                FieldAt<&S::mid360, &Mid360Config::turn_period>(), 1e-5, 10.0,
                "time of one turn of the fan (the table: about 5.5 ms)"},
    SettingSpec{"mid360.drift_period_a", U::kSeconds,
                FieldAt<&S::mid360, &Mid360Config::drift_period_a>(), 1e-4, 100.0,
                "the fan's slow elevation drift (ours: 0.37 s)"},
    SettingSpec{"mid360.drift_period_b", U::kSeconds,
                FieldAt<&S::mid360, &Mid360Config::drift_period_b>(), 1e-4, 100.0,
                "the fan's faster drift (ours: 0.113 s)"},
    SettingSpec{"mid360.near_range", U::kMetres, FieldAt<&S::mid360, &Mid360Config::near_range>(),
                0.0, 100.0, "range of near_sigma (sheet: 0.2 m)"},
    SettingSpec{"mid360.far_range", U::kMetres, FieldAt<&S::mid360, &Mid360Config::far_range>(),
                0.01, 1000.0, "range of far_sigma (sheet: 10 m)"},
    SettingSpec{"mid360.reflectivity_scale", U::kCount,
                FieldAt<&S::mid360, &Mid360Config::reflectivity_scale>(), 0, 255,
                "reflectivity of a white diffuse surface (Livox: 150)"},
    SettingSpec{"mid360.walk_speed", U::kMetres, FieldAt<&S::mid360, &Mid360Config::walk_speed>(),
                -5.0, 5.0, "the head's forward speed during a scan, m/s (motion distortion)"},
    SettingSpec{"mid360.turn_rate_deg", U::kDegreesPerSecond,
                FieldAt<&S::mid360, &Mid360Config::turn_rate>(), -360.0, 360.0,
                "the head's yaw rate during a scan"},
    // The walkaround that builds the vehicle model (walkaround.h).
    SettingSpec{"walkaround.frames", U::kCount,
                FieldAt<&S::walkaround, &WalkaroundConfig::frames>(), 2, 100000,
                "Xtion frames around the vehicle"},
    SettingSpec{"walkaround.clearance", U::kMetres,
                FieldAt<&S::walkaround, &WalkaroundConfig::clearance>(), 0.0, 100.0,
                "the path's distance from the footprint's sides (ours)"},
    SettingSpec{"walkaround.height", U::kMetres,
                FieldAt<&S::walkaround, &WalkaroundConfig::height>(), 0.0, 100.0,
                "the camera's height above the ground (eye level)"},
    SettingSpec{"walkaround.height_wobble", U::kMetres,
                FieldAt<&S::walkaround, &WalkaroundConfig::height_wobble>(), 0.0, 10.0,
                "the camera bobs by this, twice per loop"},
    SettingSpec{"walkaround.target_height", U::kMetres,
                FieldAt<&S::walkaround, &WalkaroundConfig::target_height>(), 0.0, 100.0,
                "height of the point on the centreline the camera looks at"},
    SettingSpec{"walkaround.odometry_scale_bias", U::kRatio,
                FieldAt<&S::walkaround, &WalkaroundConfig::odometry_scale_bias>(), -0.5, 0.5,
                "each step's motion scaled by 1 + this (ours: typical of leg odometry)"},
    SettingSpec{"walkaround.odometry_translation_sigma", U::kRatio,
                FieldAt<&S::walkaround, &WalkaroundConfig::odometry_translation_sigma>(), 0.0, 10.0,
                "odometry noise as a share of the step's length"},
    SettingSpec{"walkaround.odometry_rotation_sigma_deg", U::kDegrees,
                FieldAt<&S::walkaround, &WalkaroundConfig::odometry_rotation_sigma>(), 0.0, 90.0,
                "odometry noise per step, on each axis"},
    SettingSpec{"walkaround.fusion_max_depth", U::kMetres,
                FieldAt<&S::walkaround, &WalkaroundConfig::fusion_max_depth>(), 0.0, 100.0,
                "depths past this are neither tracked nor fused (0: all; ours)"},
    SettingSpec{"walkaround.edge_erosion", U::kCount,
                FieldAt<&S::walkaround, &WalkaroundConfig::edge_erosion>(), 0, 50,
                "pixels this near a depth jump are not used (0: none; ours)"},
    SettingSpec{"walkaround.edge_erosion_jump", U::kRatio,
                FieldAt<&S::walkaround, &WalkaroundConfig::edge_erosion_jump>(), 1e-3, 10.0,
                "relative depth step that is a jump for edge_erosion (ours)"},
    SettingSpec{"walkaround.stereo.icp_max_depth", U::kMetres,
                FieldAt<&S::walkaround, &WalkaroundConfig::stereo,
                        &WalkaroundConfig::FrameUse::icp_max_depth>(),
                0.1, 100.0, "icp_max_depth for a stereo camera's frames (a RealSense; ours)"},
    SettingSpec{"walkaround.stereo.fusion_max_depth", U::kMetres,
                FieldAt<&S::walkaround, &WalkaroundConfig::stereo,
                        &WalkaroundConfig::FrameUse::fusion_max_depth>(),
                0.0, 100.0, "fusion_max_depth for a stereo camera's frames (ours)"},
    SettingSpec{"walkaround.stereo.edge_erosion", U::kCount,
                FieldAt<&S::walkaround, &WalkaroundConfig::stereo,
                        &WalkaroundConfig::FrameUse::edge_erosion>(),
                0, 50, "edge_erosion for a stereo camera's frames (ours)"},
    SettingSpec{"walkaround.stereo.edge_erosion_jump", U::kRatio,
                FieldAt<&S::walkaround, &WalkaroundConfig::stereo,
                        &WalkaroundConfig::FrameUse::edge_erosion_jump>(),
                1e-3, 10.0, "edge_erosion_jump for a stereo camera's frames (ours)"},
    SettingSpec{"walkaround.stereo.pose_graph_max_disagreement", U::kMetres,
                FieldAt<&S::walkaround, &WalkaroundConfig::stereo,
                        &WalkaroundConfig::FrameUse::pose_graph_max_disagreement>(),
                1e-5, 10.0, "pose_graph_max_disagreement for a stereo camera's frames (ours)"},
    SettingSpec{"walkaround.stereo.pose_graph_max_misfit", U::kMetres,
                FieldAt<&S::walkaround, &WalkaroundConfig::stereo,
                        &WalkaroundConfig::FrameUse::pose_graph_max_misfit>(),
                0.0, 10.0, "pose_graph_max_misfit for a stereo camera's frames; 0: none (ours)"},
    SettingSpec{"walkaround.stereo.pose_graph_pull_in", U::kFlag,
                FieldAt<&S::walkaround, &WalkaroundConfig::stereo,
                        &WalkaroundConfig::FrameUse::pose_graph_pull_in>(),
                0, 1, "pose_graph_pull_in for a stereo camera's frames (ours)"},
    SettingSpec{"walkaround.icp_max_depth", U::kMetres,
                FieldAt<&S::walkaround, &WalkaroundConfig::icp_max_depth>(), 0.1, 100.0,
                "frames are cut at this depth for tracking (ours)"},
    SettingSpec{"walkaround.icp_source_voxel", U::kMetres,
                FieldAt<&S::walkaround, &WalkaroundConfig::icp_source_voxel>(), 1e-3, 1.0,
                "frames are thinned to one point per cube this size for tracking"},
    SettingSpec{"walkaround.icp_max_correspondence", U::kMetres,
                FieldAt<&S::walkaround, &WalkaroundConfig::icp_max_correspondence>(), 1e-4, 10.0,
                "tracking's pair distance (ours)"},
    SettingSpec{"walkaround.icp_fallback_correspondences", U::kMetres,
                FieldAt<&S::walkaround, &WalkaroundConfig::icp_fallback_correspondences>(), 1e-4,
                10.0, "wider gates a lost frame is retried at, ascending (ours)"},
    SettingSpec{"walkaround.icp_max_iterations", U::kCount,
                FieldAt<&S::walkaround, &WalkaroundConfig::icp_max_iterations>(), 1, 10000,
                "tracking ICP iterations"},
    SettingSpec{"walkaround.icp_transformation_epsilon", U::kRatio,
                FieldAt<&S::walkaround, &WalkaroundConfig::icp_transformation_epsilon>(), 0.0, 1.0,
                "PCL's stop test on the squared change"},
    SettingSpec{"walkaround.icp_min_inlier_fraction", U::kRatio,
                FieldAt<&S::walkaround, &WalkaroundConfig::icp_min_inlier_fraction>(), 0.0, 1.0,
                "below this share of inliers a frame is lost and its guess stands"},
    SettingSpec{"walkaround.pose_graph_reach", U::kCount,
                FieldAt<&S::walkaround, &WalkaroundConfig::pose_graph_reach>(), 0, 1000,
                "frames ahead each frame is aligned with; 0: no pose graph (ours)"},
    SettingSpec{"walkaround.pose_graph_target_voxel", U::kMetres,
                FieldAt<&S::walkaround, &WalkaroundConfig::pose_graph_target_voxel>(), 1e-3, 1.0,
                "the pose graph's target frames are thinned to this"},
    SettingSpec{"walkaround.pose_graph_max_disagreement", U::kMetres,
                FieldAt<&S::walkaround, &WalkaroundConfig::pose_graph_max_disagreement>(), 1e-5,
                10.0, "a pair whose two ways disagree more is not used (ours)"},
    SettingSpec{"walkaround.pose_graph_max_misfit", U::kMetres,
                FieldAt<&S::walkaround, &WalkaroundConfig::pose_graph_max_misfit>(), 0.0, 10.0,
                "the pair the pose graph's optimum misfits most, by more than this, is dropped "
                "and the graph solved again; 0: none (ours)"},
    SettingSpec{"walkaround.pose_graph_pull_in", U::kFlag,
                FieldAt<&S::walkaround, &WalkaroundConfig::pose_graph_pull_in>(), 0, 1,
                "pairs pulled in by the widening gates and measured again when their ways "
                "disagree (ours)"},
    SettingSpec{"walkaround.pose_graph_noise_floor", U::kMetres,
                FieldAt<&S::walkaround, &WalkaroundConfig::pose_graph_noise_floor>(), 1e-6, 1.0,
                "a pair's residuals count as at least this noise (ours)"},
    SettingSpec{"walkaround.pose_graph_prior_translation", U::kMetres,
                FieldAt<&S::walkaround, &WalkaroundConfig::pose_graph_prior_translation>(), 1e-6,
                100.0, "each pose is held to its tracked pose this loosely (ours)"},
    SettingSpec{"walkaround.pose_graph_prior_rotation_deg", U::kDegrees,
                FieldAt<&S::walkaround, &WalkaroundConfig::pose_graph_prior_rotation>(), 1e-4,
                180.0, "... and in rotation this loosely (ours)"},
    SettingSpec{"walkaround.pose_graph_iterations", U::kCount,
                FieldAt<&S::walkaround, &WalkaroundConfig::pose_graph_iterations>(), 1, 10000,
                "Gauss-Newton steps at most (ours)"},
    SettingSpec{"walkaround.tsdf.voxel_size", U::kMetres,
                FieldAt<&S::walkaround, &WalkaroundConfig::tsdf, &TsdfConfig::voxel_size>(), 1e-3,
                1.0, "the tracking volume's voxel (ours)"},
    SettingSpec{"walkaround.tsdf.truncation", U::kMetres,
                FieldAt<&S::walkaround, &WalkaroundConfig::tsdf, &TsdfConfig::truncation>(), 1e-3,
                10.0, "the tracking volume's truncation (ours: above the noise at 3 m)"},
    SettingSpec{"walkaround.tsdf.max_weight", U::kCount,
                FieldAt<&S::walkaround, &WalkaroundConfig::tsdf, &TsdfConfig::max_weight>(), 1, 1e6,
                "frames the running mean is capped at (KinFu: 128)"},
    SettingSpec{"walkaround.output_truncation", U::kMetres,
                FieldAt<&S::walkaround, &WalkaroundConfig::output_truncation>(), 1e-3, 10.0,
                "the output volume's truncation, at least tsdf.voxel_size (ours)"},
    SettingSpec{"walkaround.volume_margin", U::kMetres,
                FieldAt<&S::walkaround, &WalkaroundConfig::volume_margin>(), 0.0, 100.0,
                "ground kept around the footprint (the paper's model has it)"},
    SettingSpec{"walkaround.volume_headroom", U::kMetres,
                FieldAt<&S::walkaround, &WalkaroundConfig::volume_headroom>(), 0.0, 100.0,
                "room above the vehicle's highest part"},
    SettingSpec{"walkaround.output_min_weight", U::kCount,
                FieldAt<&S::walkaround, &WalkaroundConfig::output_min_weight>(), 0, 1e6,
                "frames that must agree before a voxel is output (ours)"},
    SettingSpec{"walkaround.output_voxel", U::kMetres,
                FieldAt<&S::walkaround, &WalkaroundConfig::output_voxel>(), 1e-3, 1.0,
                "the model's points are thinned to this (paper II: 0.025 m)"},
};

constexpr std::array kOrderings = {
    SettingOrdering{"xtion.min_range", "xtion.max_range", true},
    SettingOrdering{"hokuyo.min_range", "hokuyo.max_range", true},
    SettingOrdering{"hokuyo.tilt_min_deg", "hokuyo.tilt_max_deg", true},
    SettingOrdering{"hokuyo.scan_active_time", "hokuyo.scan_period", false},
    SettingOrdering{"mid360.min_elevation_deg", "mid360.max_elevation_deg", true},
    SettingOrdering{"mid360.blind_zone", "mid360.max_range_dark", true},
    SettingOrdering{"mid360.near_range", "mid360.far_range", true},
    SettingOrdering{"walkaround.tsdf.voxel_size", "walkaround.tsdf.truncation", false},
    SettingOrdering{"walkaround.tsdf.voxel_size", "walkaround.output_truncation", false},
};

constexpr std::string_view kHeader =
    "# ingress simulated sensors and walkaround. Units: metres, seconds, degrees for keys ending "
    "in _deg.\n"
    "# Defaults: the datasheets and papers cited in sensors_sim/; 'ours' where they give none.\n";

#undef INGRESS_REALSENSE_SPECS

}  // namespace

const SettingsTable<SimulationSettings>& SimulationSettingsTable() {
  static const SettingsTable<SimulationSettings> table(kSpecs, kOrderings, kHeader);
  return table;
}

Status ValidateSimulationSettings(const SimulationSettings& settings) {
  INGRESS_RETURN_IF_ERROR(SimulationSettingsTable().Validate(settings));
  // The fan must fit the field it drifts in (mid360.h).
  const Mid360Config& m = settings.mid360;
  if ((m.lasers - 1) * m.laser_spacing > m.max_elevation - m.min_elevation) {
    return Error{"mid360.laser_spacing_deg",
                 "the fan of " + std::to_string(m.lasers) + " lasers is wider than the field " +
                     "from mid360.min_elevation_deg to mid360.max_elevation_deg"};
  }
  return ValidateWalkaroundConfig(settings.walkaround);
}

}  // namespace ingress::sensors_sim
