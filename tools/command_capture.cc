// ingress capture: simulated sensor clouds of a vehicle into a scene folder (DESIGN.md, Files on
// disk): truth.json, world.xml, vehicle.urdf, and per view clouds/VIEW_SENSOR.pcd with the ideal
// cloud, per-point labels (PointXYZL) and the head pose the robot would report; with --walkaround
// also the fused walkaround model clouds/walkaround.pcd (world frame) and its trajectory.
#include <CLI/CLI.hpp>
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
#include "models/urdf.h"
#include "models/vehicle_truth.h"
#include "perception/cloud_io.h"
#include "perception/heightmap.h"
#include "perception/heightmap_png.h"
#include "perception/png_image.h"
#include "scenarios/catalog_config.h"
#include "scenarios/labelled_cloud.h"
#include "sensors_sim/hokuyo.h"
#include "sensors_sim/sensor_poses.h"
#include "sensors_sim/walkaround.h"
#include "sensors_sim/xtion.h"
#include "sim/clutter.h"
#include "sim/depth_renderer.h"
#include "tools/commands.h"
#include "tools/config_options.h"
#include "tools/exit_codes.h"
#include "tools/progress_bar.h"

namespace ingress::tools {
namespace {

struct CaptureArgs {
  std::string vehicle;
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

// A cloud seen from above: the paper's heightmap figure (Fig. 4) of its points in the world frame
// with the ground (z <= 0.05 m) removed.
template <typename PointT>
Status WriteTopViewFigure(const pcl::PointCloud<PointT>& cloud,
                          const Eigen::Isometry3d& world_from_cloud, const std::string& path) {
  const perception::Config defaults;
  const auto removal = static_cast<float>(defaults.ground.removal_height);
  pcl::PointCloud<pcl::PointXYZ> world;
  for (const auto& p : cloud) {
    const Eigen::Vector3f w = (world_from_cloud.cast<float>() * p.getVector3fMap());
    if (w.z() > removal) world.push_back({w.x(), w.y(), w.z()});
  }
  auto built = perception::BuildHeightmap(world, defaults.heightmap);
  if (!built.ok()) return Error{path, built.error().Message()};
  return perception::WriteHeightmapFigure(built.value().heightmap, path,
                                          defaults.heightmap.figure_max_height);
}

nlohmann::json TrajectoryJson(const sensors_sim::WalkaroundModel& model) {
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
  return {{"frame", "world"},
          {"points", model.cloud.size()},
          {"pose_graph_pairs", model.pose_graph_pairs},
          {"final_drift_m",
           {{"odometry", drift.odometry}, {"tracked", drift.tracked}, {"fused", drift.fused}}},
          {"frames", frames}};
}

int Fail(const Error& error) {
  PrintError(error.Message());
  return kExitFailure;
}

int Run(const CaptureArgs& args) {
  std::vector<sensors_sim::ViewPreset> views;
  for (const std::string& name : args.views) {
    if (name == "none") continue;
    if (name == "all") {
      views.assign(std::begin(sensors_sim::kAllViews), std::end(sensors_sim::kAllViews));
    } else if (auto view = sensors_sim::ParseView(name)) {
      views.push_back(*view);
    } else {
      PrintError("--view: unknown view '" + name +
                 "' (PassengerMid, PassengerRear, DriverSteering, PassengerSteering, all or none)");
      return kExitUsage;
    }
  }
  auto jittered = scenarios::ResolveVehicleSpec(args.vehicle, args.catalog, args.right_hand_drive,
                                                args.jitter, args.seed);
  if (!jittered.ok()) return Fail(jittered.error());

  sim::SceneDescription scene;
  scene.vehicle = models::BuildVehicle(jittered.value());
  models::VehicleTruth truth = models::ComputeTruth(scene.vehicle.spec);
  truth.world_x = scene.placement.x, truth.world_y = scene.placement.y;
  truth.world_yaw = scene.placement.yaw;
  auto clutter =
      sim::PlaceClutter({.count = args.clutter}, truth, scene.placement, args.seed * 1000 + 999);
  if (!clutter.ok()) return Fail(clutter.error());
  scene.clutter = clutter.value();

  namespace fs = std::filesystem;
  const fs::path out(args.out);
  std::error_code ec;
  fs::create_directories(out / "clouds", ec);
  if (args.figures) fs::create_directories(out / "figures", ec);
  if (ec) return Fail({args.out, "cannot create the folder: " + ec.message()});
  for (const Status& s :
       {models::WriteTruthFile((out / "truth.json").string(), truth),
        WriteTextFileAtomically((out / "world.xml").string(), sim::SceneToMjcf(scene)),
        WriteTextFileAtomically((out / "vehicle.urdf").string(),
                                models::VehicleToUrdf(scene.vehicle))}) {
    if (!s.ok()) return Fail(s.error());
  }

  auto world = sim::SimWorld::Create(scene);
  if (!world.ok()) return Fail(world.error());
  const bool xtion = args.sensors != "hokuyo", hokuyo = args.sensors != "xtion";
  std::unique_ptr<sim::OffscreenContext> context;
  std::unique_ptr<sim::DepthRenderer> renderer;
  if (xtion || args.walkaround) {
    auto made = sim::OffscreenContext::Create(scene.camera_width, scene.camera_height);
    if (!made.ok()) return Fail(made.error());
    context = std::move(made).value();
    auto made_renderer = sim::DepthRenderer::Create(*world.value(), *context);
    if (!made_renderer.ok()) return Fail(made_renderer.error());
    renderer = std::move(made_renderer).value();
  }
  std::uint64_t stream = 0;  // every random draw of the capture derives from --seed
  for (sensors_sim::ViewPreset view : views) {
    const std::string name(sensors_sim::ViewName(view));
    const Eigen::Isometry3d head = sensors_sim::PresetPose(view, truth, scene.placement);
    const sensors_sim::HeadReport report =
        sensors_sim::ReportHead(head, sensors_sim::HeadReportError{}, args.seed * 1000 + stream++);
    const nlohmann::json pose = {
        {"view", name},
        {"true_head_pose", PoseJson(head)},
        {"reported_head",
         {{"height", report.height}, {"pitch", report.pitch}, {"roll", report.roll}}}};
    std::vector<Status> writes = {
        WriteTextFileAtomically((out / "clouds" / (name + ".json")).string(), pose.dump(2) + "\n")};
    if (xtion) {
      const sensors_sim::XtionSimulator simulator{sensors_sim::XtionConfig{}};
      auto frame = simulator.Capture(*world.value(), *renderer, head, args.seed * 1000 + stream++);
      if (!frame.ok()) return Fail(frame.error());
      const fs::path base = out / "clouds" / (name + "_xtion");
      writes.push_back(perception::WritePcd(base.string() + ".pcd", frame.value().cloud));
      writes.push_back(
          perception::WritePcd(base.string() + "_ideal.pcd", frame.value().ideal_cloud));
      writes.push_back(perception::WritePcd(
          base.string() + "_labels.pcd",
          scenarios::LabelledCloud(frame.value().cloud, frame.value().labels)));
      if (args.figures) {
        writes.push_back(WriteDepthFigure(
            frame.value().cloud, (out / "figures" / (name + "_xtion_depth.png")).string()));
      }
    }
    if (hokuyo) {
      const sensors_sim::HokuyoSimulator simulator{sensors_sim::HokuyoConfig{}};
      const sensors_sim::HokuyoSweep sweep =
          simulator.Sweep(*world.value(), head, args.seed * 1000 + stream++);
      const fs::path base = out / "clouds" / (name + "_hokuyo");
      writes.push_back(perception::WritePcd(base.string() + ".pcd", sweep.cloud));
      writes.push_back(perception::WritePcd(base.string() + "_ideal.pcd", sweep.ideal_cloud));
      writes.push_back(perception::WritePcd(base.string() + "_labels.pcd",
                                            scenarios::LabelledCloud(sweep.cloud, sweep.labels)));
      if (args.figures) {
        writes.push_back(WriteTopViewFigure(
            sweep.cloud, head, (out / "figures" / (name + "_hokuyo_sweep.png")).string()));
      }
    }
    for (const Status& s : writes) {
      if (!s.ok()) return Fail(s.error());
    }
    std::cout << "captured " << name << "\n";
  }
  if (args.walkaround) {
    sensors_sim::WalkaroundConfig config;
    config.frames = args.walkaround_frames;
    ProgressBar bar("walkaround", "frames", config.frames);
    auto model = sensors_sim::CaptureWalkaround(
        *world.value(), *renderer, sensors_sim::XtionSimulator{sensors_sim::XtionConfig{}}, truth,
        scene.placement, config, args.seed * 1000 + stream++,
        [&bar](int done, int) { bar.Update(done); });
    bar.Finish();
    if (!model.ok()) return Fail(model.error());
    std::vector<Status> writes = {
        perception::WritePcd((out / "clouds" / "walkaround.pcd").string(), model.value().cloud),
        WriteTextFileAtomically((out / "clouds" / "walkaround.json").string(),
                                TrajectoryJson(model.value()).dump(2) + "\n")};
    if (args.figures) {
      writes.push_back(WriteTopViewFigure(model.value().cloud, Eigen::Isometry3d::Identity(),
                                          (out / "figures" / "walkaround_heightmap.png").string()));
    }
    for (const Status& s : writes) {
      if (!s.ok()) return Fail(s.error());
    }
    const sensors_sim::WalkaroundDrift drift = sensors_sim::FinalDrift(model.value().frames);
    std::cout << "captured walkaround: " << model.value().cloud.size() << " points, final drift "
              << drift.tracked * 1000 << " mm (odometry " << drift.odometry * 1000 << " mm)\n";
  }
  return kExitOk;
}

}  // namespace

void AddCaptureCommand(CLI::App& app, int& exit_code) {
  auto args = std::make_shared<CaptureArgs>();
  CLI::App* command = app.add_subcommand(
      "capture", "simulate the Xtion and the tilting Hokuyo at the paper's views of a vehicle");
  command->add_option("vehicle", args->vehicle, "catalog name or vehicle .yaml file")->required();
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
  command->add_flag("--figures", args->figures,
                    "also write figures/VIEW_xtion_depth.png and VIEW_hokuyo_sweep.png");
  command->add_flag("--walkaround", args->walkaround,
                    "also fuse a walkaround of Xtion frames into clouds/walkaround.pcd");
  command->add_option("--frames", args->walkaround_frames, "frames of the walkaround")
      ->check(CLI::Range(2, 2000))
      ->capture_default_str();
  command->add_option("--catalog", args->catalog, "catalog folder")->capture_default_str();
  command->callback([args, &exit_code] { exit_code = Run(*args); });
}

}  // namespace ingress::tools
