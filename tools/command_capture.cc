// ingress capture: simulated sensor clouds of one scene into a scene folder (DESIGN.md, Files on
// disk), through the same capture `ingress run` makes (scenarios/scene_capture.h): the vehicle and
// options given here make a one-scene scenario, or --scenario FILE --scene K takes scene K of a
// scenario file; either way the same scene and seed give byte-identical clouds from both
// commands. Written: scene.json, truth.json, world.xml, vehicle.urdf, and per view
// clouds/VIEW_SENSOR.pcd, its noise-free twin VIEW_SENSOR_ideal.pcd, per-point labels
// (PointXYZL) and the head pose the robot would report; with --walkaround also the fused model
// clouds/walkaround.pcd (gravity frame) and its trajectory clouds/walkaround.json.
#include <CLI/CLI.hpp>
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "core/atomic_file.h"
#include "models/catalog.h"
#include "models/spec_jitter.h"
#include "perception/cloud_io.h"
#include "perception/heightmap.h"
#include "perception/heightmap_png.h"
#include "perception/internal/png_image.h"
#include "scenarios/catalog_config.h"
#include "scenarios/scenario.h"
#include "scenarios/scene_capture.h"
#include "scenarios/scene_plan.h"
#include "sensors_sim/sensor_poses.h"
#include "sensors_sim/walkaround.h"
#include "tools/commands.h"
#include "tools/config_options.h"
#include "tools/exit_codes.h"
#include "tools/progress_bar.h"

namespace ingress::tools {
namespace {

struct CaptureArgs {
  std::string vehicle;
  std::string scenario;  // --scenario: take scene `scene` of this file instead
  int scene = 0;
  std::string out;
  std::string catalog = models::DefaultCatalogDirectory();
  std::vector<std::string> views = {"all"};
  std::string sensors = "both";
  std::uint64_t seed = 1;
  double jitter = 0;
  int clutter = 0;
  bool right_hand_drive = false;
  bool figures = false;
  bool walkaround = false;
  int walkaround_frames = sensors_sim::WalkaroundConfig{}.frames;
  ConfigOptions settings;  // --set, for the simulated sensors' keys
};

nlohmann::json PoseJson(const Eigen::Isometry3d& pose) {
  const Eigen::Quaterniond q(pose.rotation());
  const Eigen::Vector3d t = pose.translation();
  return {{"position", {t.x(), t.y(), t.z()}}, {"orientation_wxyz", {q.w(), q.x(), q.y(), q.z()}}};
}

// The depth frame as a picture: grey by depth up to 4 m, red where the sensor gave no data.
Status WriteDepthFigure(const pcl::PointCloud<pcl::PointXYZ>& cloud, const std::string& path) {
  std::vector<std::uint8_t> rgb(cloud.size() * 3);
  for (std::size_t i = 0; i < cloud.size(); ++i) {
    const float depth = cloud[i].x;  // body +x is the optical axis
    if (std::isnan(depth)) {
      rgb[3 * i] = 255, rgb[3 * i + 1] = 0, rgb[3 * i + 2] = 0;
      continue;
    }
    const auto grey = static_cast<std::uint8_t>(std::clamp(255.0 - depth / 4.0 * 255, 0.0, 255.0));
    rgb[3 * i] = rgb[3 * i + 1] = rgb[3 * i + 2] = grey;
  }
  return perception::WriteRgbPng(path, static_cast<int>(cloud.width),
                                 static_cast<int>(cloud.height), rgb);
}

// A lidar's figure shows what lies within this of the sensor, seen from above (the vehicle and
// its surroundings; a Mid-360's 360 deg to 40 m would make the vehicle a speck).
constexpr double kLidarFigureRadius = 3;  // m

// A cloud seen from above: the paper's heightmap figure (Fig. 4) of its points in the world frame
// with the ground (z <= 0.05 m) removed, those within `radius` of the cloud's origin (0: all).
template <typename PointT>
Status WriteTopViewFigure(const pcl::PointCloud<PointT>& cloud,
                          const Eigen::Isometry3d& world_from_cloud, const std::string& path,
                          double radius = 0) {
  const perception::Config defaults;
  const auto removal = static_cast<float>(defaults.ground.removal_height);
  const Eigen::Vector2f origin = world_from_cloud.translation().head<2>().cast<float>();
  pcl::PointCloud<pcl::PointXYZ> world;
  for (const auto& p : cloud) {
    const Eigen::Vector3f w = (world_from_cloud.cast<float>() * p.getVector3fMap());
    if (radius > 0 && (w.head<2>() - origin).norm() > radius) continue;
    if (w.z() > removal) world.push_back({w.x(), w.y(), w.z()});
  }
  auto built = perception::BuildHeightmap(world, defaults.heightmap);
  if (!built.ok()) return Error{path, built.error().Message()};
  return perception::WriteHeightmapFigure(built.value().heightmap, path,
                                          defaults.heightmap.figure_max_height);
}

// The walkaround's frames and pose graph; `points` is the fused model's size (the capture keeps
// the model's cloud apart from its frames).
nlohmann::json TrajectoryJson(const sensors_sim::WalkaroundModel& model, std::size_t points) {
  nlohmann::json frames = nlohmann::json::array();
  for (const sensors_sim::WalkaroundFrame& f : model.frames) {
    frames.push_back({{"true_pose", PoseJson(f.true_pose)},
                      {"odometry_pose", PoseJson(f.odometry_pose)},
                      {"tracked_pose", PoseJson(f.tracked_pose)},
                      {"fused_pose", PoseJson(f.fused_pose)},
                      {"tracked", f.tracked},
                      {"widened", f.widened},
                      {"inlier_fraction", f.inlier_fraction},
                      {"rms_error", f.rms_error}});
  }
  const sensors_sim::WalkaroundDrift drift = sensors_sim::FinalDrift(model.frames);
  const sensors_sim::WalkaroundTiming& t = model.timing;
  return {{"frame", "world"},
          {"points", points},
          {"pose_graph_pairs", model.pose_graph_pairs},
          {"time_ms",
           {{"frames", t.frames_ms},
            {"surface", t.surface_ms},
            {"tracking", t.tracking_ms},
            {"fusion", t.fusion_ms},
            {"pose_graph", t.pose_graph_ms},
            {"output", t.output_ms}}},
          {"final_drift_m",
           {{"odometry", drift.odometry}, {"tracked", drift.tracked}, {"fused", drift.fused}}},
          {"frames", frames}};
}

int Fail(const Error& error) {
  PrintError(error.Message());
  return kExitFailure;
}

// The one-scene scenario the command line describes: the vehicle at the origin on flat ground,
// the given views and sensors, `count` 1.
Result<scenarios::Scenario> ScenarioFromArgs(const CaptureArgs& args) {
  scenarios::Scenario scenario;
  scenario.source = "<command line>";
  scenario.name = "capture";
  scenario.seed = args.seed;
  scenario.count = 1;
  scenario.vehicles = {args.vehicle};
  scenario.drive =
      args.right_hand_drive ? scenarios::DriveChoice::kRight : scenarios::DriveChoice::kCatalog;
  scenario.jitter = args.jitter;
  scenario.clutter.min = scenario.clutter.max = args.clutter;
  scenario.simulation.walkaround.frames = args.walkaround_frames;
  scenario.views.presets.clear();
  for (const std::string& name : args.views) {
    if (name == "none") continue;
    if (name == "all") {
      scenario.views.presets.assign(std::begin(sensors_sim::kAllViews),
                                    std::end(sensors_sim::kAllViews));
    } else if (auto view = sensors_sim::ParseView(name)) {
      scenario.views.presets.push_back(*view);
    } else {
      return Error{"--view", "unknown view '" + name +
                                 "' (PassengerMid, PassengerRear, DriverSteering, "
                                 "PassengerSteering, all or none)"};
    }
  }
  scenario.sensors.clear();
  if (args.sensors != "hokuyo") scenario.sensors.push_back(scenarios::SensorKind::kXtion);
  if (args.sensors != "xtion") scenario.sensors.push_back(scenarios::SensorKind::kHokuyo);
  return scenario;
}

int Run(CaptureArgs args) {
  scenarios::Scenario scenario;
  if (!args.scenario.empty()) {
    auto loaded = scenarios::LoadScenario(args.scenario);
    if (!loaded.ok()) return Fail(loaded.error());
    scenario = std::move(loaded).value();
    if (args.scene < 0 || args.scene >= scenario.count) {
      PrintError("--scene: " + std::to_string(args.scene) + " is not a scene of " + args.scenario +
                 " (0 to " + std::to_string(scenario.count - 1) + ")");
      return kExitUsage;
    }
  } else {
    if (args.vehicle.empty()) {
      PrintError("a vehicle (catalog name or .yaml file) or --scenario FILE is needed");
      return kExitUsage;
    }
    auto made = ScenarioFromArgs(args);
    if (!made.ok()) {
      PrintError(made.error().Message());
      return kExitUsage;
    }
    scenario = std::move(made).value();
  }
  int exit_code = kExitOk;
  if (!TakeSimulationAssignments(args.settings, scenario.simulation, exit_code)) return exit_code;
  if (!args.settings.assignments.empty()) {
    PrintError("--set: " + args.settings.assignments.front() +
               " is not a setting of the simulated sensors (ingress config keys lists them)");
    return kExitUsage;
  }
  auto names = scenarios::CatalogVehicleNames(args.catalog);
  if (!names.ok()) return Fail(names.error());
  const scenarios::ScenePlan plan = scenarios::PlanScene(scenario, args.scene, names.value());

  scenarios::CaptureOptions options;
  options.catalog_directory = args.catalog;
  options.walkaround = args.walkaround;
  options.ideal_clouds = true;
  std::unique_ptr<ProgressBar> bar;
  if (args.walkaround) {
    bar = std::make_unique<ProgressBar>("walkaround", "frames", plan.simulation.walkaround.frames);
    options.walkaround_progress = [&bar](int done, int) { bar->Update(done); };
  }
  auto captured = scenarios::CaptureScene(plan, args.out, options);
  if (bar) bar->Finish();
  if (!captured.ok()) return Fail(captured.error());
  const scenarios::SceneCapture& capture = *captured.value();

  namespace fs = std::filesystem;
  const fs::path out(args.out);
  std::error_code ec;
  if (args.figures) fs::create_directories(out / "figures", ec);
  if (ec) return Fail({args.out, "cannot create the figures folder: " + ec.message()});
  std::vector<Status> writes;
  for (const scenarios::SceneCapture::View& view : capture.views) {
    if (args.figures) {
      const std::string figure = (out / "figures" / view.name).string();
      writes.push_back(scenarios::IsDepthCamera(view.sensor)
                           ? WriteDepthFigure(view.cloud, figure + "_depth.png")
                           : WriteTopViewFigure(view.cloud, view.world_from_sensor,
                                                figure + "_sweep.png", kLidarFigureRadius));
    }
    std::cout << "captured " << view.name << "\n";
  }
  if (capture.walkaround) {
    const sensors_sim::WalkaroundModel& trajectory = *capture.walkaround;
    writes.push_back(
        WriteTextFileAtomically((out / "clouds" / "walkaround.json").string(),
                                TrajectoryJson(trajectory, capture.model.size()).dump(2) + "\n"));
    if (args.figures) {
      writes.push_back(WriteTopViewFigure(capture.model, Eigen::Isometry3d::Identity(),
                                          (out / "figures" / "walkaround_heightmap.png").string()));
    }
    const sensors_sim::WalkaroundDrift drift = sensors_sim::FinalDrift(trajectory.frames);
    std::cout << "captured walkaround: " << capture.model.size() << " points, final drift "
              << drift.tracked * 1000 << " mm (odometry " << drift.odometry * 1000 << " mm)\n";
  }
  for (const Status& s : writes) {
    if (!s.ok()) return Fail(s.error());
  }
  return kExitOk;
}

}  // namespace

void AddCaptureCommand(CLI::App& app, int& exit_code) {
  auto args = std::make_shared<CaptureArgs>();
  CLI::App* command = app.add_subcommand(
      "capture",
      "simulate the Xtion and the tilting Hokuyo at the paper's views of a vehicle, or a "
      "scenario's head and sensors (the same capture as ingress run's)");
  command->add_option("vehicle", args->vehicle, "catalog name or vehicle .yaml file");
  command
      ->add_option("--scenario", args->scenario,
                   "capture a scene of this scenario file instead (its views, sensors, clutter)")
      ->check(CLI::ExistingFile);
  command->add_option("--scene", args->scene, "which scene of --scenario (0-based)")
      ->capture_default_str();
  command->add_option("--out", args->out, "scene folder (created if missing)")->required();
  command
      ->add_option("--view", args->views,
                   "PassengerMid (PM), PassengerRear (PR), DriverSteering (DS), "
                   "PassengerSteering (PS), all or none (repeatable)")
      ->capture_default_str();
  command->add_option("--sensor", args->sensors, "xtion, hokuyo or both")
      ->check(CLI::IsMember({"xtion", "hokuyo", "both"}))
      ->capture_default_str();
  command->add_option("--seed", args->seed, "seed of every random draw")->capture_default_str();
  command->add_option("--jitter", args->jitter, "vehicle dimension jitter fraction")
      ->check(CLI::Range(0.0, models::kMaxJitterFraction))
      ->capture_default_str();
  command
      ->add_option("--clutter", args->clutter,
                   "random boxes, barrels, walls, people and vehicle-sized blocks around it")
      ->check(CLI::Range(0, 100))
      ->capture_default_str();
  command->add_flag("--rhd", args->right_hand_drive, "right-hand drive");
  command->add_flag(
      "--figures", args->figures,
      "also write figures/VIEW_SENSOR_depth.png for a depth camera (the Xtion, a RealSense) and "
      "VIEW_SENSOR_sweep.png, 3 m around it from above, for a lidar (the Hokuyo, the Mid-360)");
  command->add_flag("--walkaround", args->walkaround,
                    "also fuse a walkaround into clouds/walkaround.pcd (the Xtion's frames; with "
                    "--scenario, its walkaround camera's)");
  command->add_option("--frames", args->walkaround_frames, "frames of the walkaround")
      ->check(CLI::Range(2, 2000))
      ->capture_default_str();
  command->add_option("--catalog", args->catalog, "catalog folder")->capture_default_str();
  command
      ->add_option("--set", args->settings.assignments,
                   "override one simulated sensor's or the walkaround's key, e.g. --set "
                   "xtion.sunlight=true (repeatable; ingress config keys)")
      ->type_name("KEY=VALUE")
      ->allow_extra_args(false)
      ->multi_option_policy(CLI::MultiOptionPolicy::TakeAll);
  // --scenario takes the scene from the file: the options that describe one would be ignored.
  for (const char* option :
       {"vehicle", "--view", "--sensor", "--seed", "--jitter", "--clutter", "--frames"}) {
    command->get_option(option)->excludes("--scenario");
  }
  command->get_option("--rhd")->excludes("--scenario");
  command->callback([args, &exit_code] { exit_code = Run(*args); });
}

}  // namespace ingress::tools
