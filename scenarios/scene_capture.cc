#include "scenarios/scene_capture.h"

#include <pcl/common/io.h>
#include <pcl/common/transforms.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <numbers>
#include <random>
#include <sstream>

#include "core/atomic_file.h"
#include "core/check.h"
#include "models/catalog.h"
#include "models/spec_jitter.h"
#include "models/urdf.h"
#include "models/vehicle_geometry.h"
#include "perception/cloud_io.h"
#include "perception/internal/png_image.h"
#include "scenarios/catalog_config.h"
#include "scenarios/labelled_cloud.h"
#include "scenarios/number_text.h"
#include "scenarios/results_file.h"
#include "scenarios/vehicle_draw.h"
#include "sensors_sim/depth_camera.h"
#include "sensors_sim/heads.h"
#include "sensors_sim/hokuyo.h"
#include "sensors_sim/mid360.h"
#include "sensors_sim/realsense.h"
#include "sensors_sim/walkaround.h"
#include "sensors_sim/xtion.h"
#include "sim/clutter.h"
#include "sim/depth_renderer.h"
#include "sim/offscreen_context.h"

namespace ingress::scenarios {
namespace {

namespace fs = std::filesystem;

// Seeds of the scene's draws, one stream each, all from the scene's seed.
enum Stream : std::uint64_t { kJitter = 1, kClutter, kBumps, kWalkaround, kViews, kVehicleDraw };

std::uint64_t StreamSeed(const ScenePlan& plan, std::uint64_t stream) {
  return plan.seed ^ (stream * 0x9e3779b97f4a7c15ULL);
}

// The rotation from the world MuJoCo simulates (flat) to the frame the robot knows (gravity):
// the ground falls by `tilt` toward `direction`.
Eigen::Isometry3d GravityFromWorld(const ScenePlan& plan) {
  const Eigen::Vector3d axis(-std::sin(plan.tilt_direction), std::cos(plan.tilt_direction), 0);
  return Eigen::Isometry3d(Eigen::AngleAxisd(plan.tilt, axis));
}

std::string HeadJson(const std::string& view, const Eigen::Isometry3d& head,
                     const sensors_sim::HeadReport& report) {
  const Eigen::Quaterniond q(head.rotation());
  const Eigen::Vector3d t = head.translation();
  const nlohmann::json doc = {
      {"view", view},
      {"true_head_pose",
       {{"position", {t.x(), t.y(), t.z()}}, {"orientation_wxyz", {q.w(), q.x(), q.y(), q.z()}}}},
      {"reported_head",
       {{"height", report.height}, {"pitch", report.pitch}, {"roll", report.roll}}}};
  return doc.dump(2) + "\n";
}

// The vehicle's truth where the plan places it.
models::VehicleTruth PlacedTruth(models::VehicleTruth truth, const ScenePlan& plan) {
  truth.world_x = plan.placement.x, truth.world_y = plan.placement.y;
  truth.world_yaw = plan.placement.yaw;
  return truth;
}

// A planned view's head: its true pose, what the robot reports of it, and for each sensor (in
// plan.sensors' order) its pose on the head's mount, its own report and the seed of its capture.
// All of it follows from the plan, so a capture read back (LoadSceneCapture) has the same heads
// as the one taken.
struct PlannedHead {
  Eigen::Isometry3d world_from_head;
  sensors_sim::HeadReport report;
  std::vector<Eigen::Isometry3d> world_from_sensor;
  std::vector<sensors_sim::HeadReport> sensor_reports;
  std::vector<std::uint64_t> sensor_seeds;
};

// Height above the ground (the legs' kinematics), pitch and roll against gravity (the IMU).
sensors_sim::HeadReport Report(const Eigen::Isometry3d& world_from_body,
                               const Eigen::Isometry3d& gravity_from_world,
                               const sensors_sim::HeadReportError& error, std::uint64_t seed) {
  sensors_sim::HeadReport report =
      sensors_sim::ReportHead(gravity_from_world * world_from_body, error, seed);
  report.height = sensors_sim::ReportHead(world_from_body, error, seed).height;
  return report;
}

// The same position facing the same way, upright and level.
Eigen::Isometry3d Level(const Eigen::Isometry3d& pose) {
  const Eigen::Vector3d forward = pose.rotation().col(0);
  Eigen::Isometry3d level(Eigen::Translation3d(pose.translation()));
  level.rotate(Eigen::AngleAxisd(std::atan2(forward.y(), forward.x()), Eigen::Vector3d::UnitZ()));
  return level;
}

std::vector<PlannedHead> PlanHeads(const ScenePlan& plan, const models::VehicleTruth& truth,
                                   const Eigen::Isometry3d& gravity_from_world) {
  const sensors_sim::Head* head = sensors_sim::FindHead(plan.head);
  INGRESS_CHECK(head != nullptr, "the scenario reader checked the head");
  std::vector<PlannedHead> heads;
  std::uint64_t stream = StreamSeed(plan, kViews);
  for (const PlannedView& view : plan.views) {
    PlannedHead h;
    h.world_from_head = view.preset ? sensors_sim::PresetPose(*view.preset, truth, plan.placement)
                                    : RandomViewPose(view, truth, plan.placement);
    // The views aim the paper's head, its Xtion looking down at the cab; a humanoid's head is
    // level and its sensors' mounts look down.
    if (plan.head != "paper") h.world_from_head = Level(h.world_from_head);
    // One IMU and one leg chain: every sensor's report draws the same errors.
    const std::uint64_t report_seed = stream++;
    h.report = Report(h.world_from_head, gravity_from_world, plan.head_error, report_seed);
    for (const SensorKind sensor : plan.sensors) {
      const sensors_sim::SensorMount* mount = head->Find(SensorName(sensor));
      INGRESS_CHECK(mount != nullptr, "the scenario reader checked the sensors are on the head");
      h.world_from_sensor.push_back(h.world_from_head * mount->head_from_sensor);
      h.sensor_reports.push_back(
          Report(h.world_from_sensor.back(), gravity_from_world, plan.head_error, report_seed));
      h.sensor_seeds.push_back(stream++);
    }
    heads.push_back(std::move(h));
  }
  return heads;
}

// The RealSense configuration of `sensor`, or nullptr when it is no RealSense.
const sensors_sim::RealSenseConfig* RealSenseOf(const ScenePlan& plan, SensorKind sensor) {
  if (sensor == SensorKind::kD435i) return &plan.simulation.d435i;
  if (sensor == SensorKind::kD455) return &plan.simulation.d455;
  return nullptr;
}

// The RealSenses of the plan in the order the world has their cameras: the views' sensors, then
// the walkaround's camera when it is a RealSense no view uses.
std::vector<SensorKind> RealSensesOf(const ScenePlan& plan) {
  std::vector<SensorKind> realsenses;
  std::vector<SensorKind> used = plan.sensors;
  used.push_back(plan.walkaround_camera);
  for (const SensorKind sensor : used) {
    if (RealSenseOf(plan, sensor) != nullptr &&
        std::find(realsenses.begin(), realsenses.end(), sensor) == realsenses.end()) {
      realsenses.push_back(sensor);
    }
  }
  return realsenses;
}

std::size_t CameraIndex(const sim::SceneDescription& scene, std::string_view name) {
  for (std::size_t i = 0; i < scene.cameras.size(); ++i) {
    if (scene.cameras[i].name == name) return i;
  }
  INGRESS_CHECK(false, "every RealSense of the plan has its camera");
  return 0;
}

// The mark a whole capture ends with (CaptureScene writes it last).
constexpr const char* kCaptureMark = "capture.json";
constexpr const char* kCaptureFormat = "ingress.capture";
constexpr int kCaptureVersion = 1;

// Low boxes on the ground around the vehicle, kept off its footprint so its wheels stand on z = 0.
std::vector<sim::ClutterObject> Bumps(const ScenePlan& plan, const models::VehicleTruth& truth) {
  std::vector<sim::ClutterObject> bumps;
  std::mt19937_64 rng(StreamSeed(plan, kBumps));
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  const Scenario::Ground& g = plan.ground_spec;
  const Eigen::Isometry3d world_from_vehicle = plan.placement.WorldFromVehicle();
  while (static_cast<int>(bumps.size()) < g.bumps) {
    const double r = g.bump_radius * std::sqrt(unit(rng)), a = 2 * std::numbers::pi * unit(rng);
    const Eigen::Vector3d p(r * std::cos(a), r * std::sin(a), 0);
    const double half = g.bump_size / 2 * (0.3 + 0.7 * unit(rng));
    const double height = g.bump_height * (0.2 + 0.8 * unit(rng));
    const double yaw = std::numbers::pi * unit(rng);
    const double reach = half * std::numbers::sqrt2 + 0.1;
    const auto& f = truth.footprint;
    const Eigen::Vector2d local =
        Eigen::Rotation2Dd(-f.theta) * (p.head<2>() - Eigen::Vector2d(f.x, f.y));
    if (std::abs(local.x()) < f.length / 2 + reach && std::abs(local.y()) < f.width / 2 + reach) {
      continue;
    }
    const Eigen::Vector3d w = world_from_vehicle * p;
    sim::ClutterObject bump;
    bump.shape = models::Shape::kBox;
    bump.x = w.x(), bump.y = w.y(), bump.yaw = plan.placement.yaw + yaw;
    bump.half_size = {half, half * (0.5 + 0.5 * unit(rng)), height / 2};
    bumps.push_back(bump);
  }
  return bumps;
}

bool Stopped(const CaptureOptions& options) {
  return options.stop != nullptr && options.stop->load();
}

Status Check(const std::vector<Status>& writes) {
  for (const Status& s : writes) {
    if (!s.ok()) return s;
  }
  return OkStatus();
}

}  // namespace

Result<SceneVehicle> PlannedVehicle(const ScenePlan& plan, const std::string& catalog) {
  if (IsModelFile(plan.vehicle)) {
    return ResolveSceneVehicle(plan.vehicle, catalog, false, 0, 0);  // used as it is
  }
  auto spec = ResolveVehicleSpec(plan.vehicle, catalog, plan.right_hand_drive, plan.jitter,
                                 StreamSeed(plan, kJitter));
  if (!spec.ok()) return spec.error();
  if (plan.drive == DriveChoice::kLeft) spec.value().drive = models::DriveSide::kLeft;
  auto drawn =
      DrawVehicle(spec.value(), plan.figures, plan.features, StreamSeed(plan, kVehicleDraw));
  if (!drawn.ok()) return Error{plan.id, drawn.error().Message()};
  return SceneVehicle{models::BuildVehicle(drawn.value()), models::ComputeTruth(drawn.value())};
}

Result<std::optional<SceneCapture>> CaptureScene(const ScenePlan& plan, const std::string& folder,
                                                 const CaptureOptions& options) {
  const fs::path out(folder);
  std::error_code ec;
  fs::create_directories(out / "clouds", ec);
  if (ec) return Error{folder, "cannot create the scene folder: " + ec.message()};
  // A capture taken again is not whole until it ends.
  fs::remove(out / kCaptureMark, ec);

  // The vehicle, the world and the truth.
  auto vehicle = PlannedVehicle(plan, options.catalog_directory);
  if (!vehicle.ok()) return Error{plan.id, vehicle.error().Message()};
  sim::SceneDescription scene;
  scene.vehicle = std::move(vehicle.value().model);
  scene.placement = plan.placement;
  models::VehicleTruth truth = PlacedTruth(std::move(vehicle.value().truth), plan);
  sim::ClutterRequest request{.count = plan.clutter, .kinds = plan.clutter_kinds};
  auto clutter = sim::PlaceClutter(request, truth, plan.placement, StreamSeed(plan, kClutter));
  if (!clutter.ok()) return Error{plan.id, clutter.error().Message()};
  scene.clutter = clutter.value();
  if (plan.ground == GroundKind::kRough) {
    for (const sim::ClutterObject& bump : Bumps(plan, truth)) scene.clutter.push_back(bump);
  }
  // Each RealSense of the plan (its views' and the walkaround's) is a camera of the world beside
  // the Xtion's (world.xml has them).
  const std::vector<SensorKind> realsenses = RealSensesOf(plan);
  for (const SensorKind sensor : realsenses) {
    scene.cameras.push_back(sensors_sim::RealSenseCamera(*RealSenseOf(plan, sensor),
                                                         std::string(SensorName(sensor)).c_str()));
  }
  INGRESS_RETURN_IF_ERROR(
      Check({WriteTextFileAtomically((out / "scene.json").string(), SceneJson(plan)),
             models::WriteTruthFile((out / "truth.json").string(), truth),
             WriteTextFileAtomically((out / "world.xml").string(), sim::SceneToMjcf(scene)),
             WriteTextFileAtomically((out / "vehicle.urdf").string(),
                                     models::VehicleToUrdf(scene.vehicle)),
             models::WriteMeshFiles(scene.vehicle, out.string())}));
  if (Stopped(options)) return std::optional<SceneCapture>();

  // The captures.
  auto world = sim::SimWorld::Create(scene);
  if (!world.ok()) return Error{plan.id, world.error().Message()};
  auto context = sim::OffscreenContext::Create(scene.cameras[0].width, scene.cameras[0].height);
  if (!context.ok()) return context.error();
  auto renderer = sim::DepthRenderer::Create(*world.value(), *context.value());
  if (!renderer.ok()) return renderer.error();
  const sensors_sim::XtionSimulator xtion{plan.simulation.xtion};
  // A renderer for each RealSense (the world's cameras after the Xtion's), in `realsenses`' order.
  std::vector<std::unique_ptr<sim::OffscreenContext>> realsense_contexts;
  std::vector<std::unique_ptr<sim::DepthRenderer>> realsense_renderers;
  std::vector<sensors_sim::RealSenseSimulator> realsense_simulators;
  for (const SensorKind sensor : realsenses) {
    const sensors_sim::RealSenseConfig& config = *RealSenseOf(plan, sensor);
    auto made = sim::OffscreenContext::Create(config.width, config.height);
    if (!made.ok()) return made.error();
    realsense_contexts.push_back(std::move(made).value());
    auto made_renderer = sim::DepthRenderer::Create(*world.value(), *realsense_contexts.back(),
                                                    CameraIndex(scene, SensorName(sensor)));
    if (!made_renderer.ok()) return made_renderer.error();
    realsense_renderers.push_back(std::move(made_renderer).value());
    realsense_simulators.emplace_back(config);
  }
  auto realsense_index = [&](SensorKind sensor) {
    return static_cast<std::size_t>(std::find(realsenses.begin(), realsenses.end(), sensor) -
                                    realsenses.begin());
  };
  const Eigen::Isometry3d gravity_from_world = GravityFromWorld(plan);
  SceneCapture capture;
  capture.truth = truth;
  capture.vehicle = scene.vehicle.spec.name;
  capture.gravity_from_world = gravity_from_world;
  if (options.walkaround) {
    const SensorKind walker = plan.walkaround_camera;
    const sensors_sim::DepthCamera camera =
        walker == SensorKind::kXtion
            ? sensors_sim::XtionDepthCamera(xtion, *world.value(), *renderer.value())
            : sensors_sim::RealSenseDepthCamera(realsense_simulators[realsense_index(walker)],
                                                *world.value(),
                                                *realsense_renderers[realsense_index(walker)]);
    auto model = sensors_sim::CaptureWalkaround(
        *world.value(), camera, truth, plan.placement, plan.simulation.walkaround,
        StreamSeed(plan, kWalkaround),
        options.walkaround_progress ? options.walkaround_progress : [](int, int) {});
    if (!model.ok()) return Error{plan.id, "walkaround: " + model.error().Message()};
    pcl::transformPointCloud(model.value().cloud, capture.model,
                             Eigen::Affine3f(gravity_from_world.cast<float>().matrix()));
    capture.walkaround = std::move(model).value();
    capture.walkaround->cloud.clear();  // kept once, in the gravity frame: capture.model
    INGRESS_RETURN_IF_ERROR(
        perception::WritePcd((out / "clouds" / "walkaround.pcd").string(), capture.model));
  }
  const std::vector<PlannedHead> heads = PlanHeads(plan, truth, gravity_from_world);
  for (std::size_t k = 0; k < plan.views.size(); ++k) {
    if (Stopped(options)) return std::optional<SceneCapture>();
    const PlannedView& view = plan.views[k];
    INGRESS_RETURN_IF_ERROR(
        WriteTextFileAtomically((out / "clouds" / (view.name + ".json")).string(),
                                HeadJson(view.name, heads[k].world_from_head, heads[k].report)));
    for (std::size_t s = 0; s < plan.sensors.size(); ++s) {
      const SensorKind sensor = plan.sensors[s];
      const std::uint64_t seed = heads[k].sensor_seeds[s];
      const Eigen::Isometry3d& pose = heads[k].world_from_sensor[s];
      const sensors_sim::HeadReport& report = heads[k].sensor_reports[s];
      SceneCapture::View v{view.name + "_" + std::string(SensorName(sensor)), sensor, pose,
                           {report.height, report.pitch, report.roll},        {},     {}};
      const fs::path base = out / "clouds" / v.name;
      std::vector<Status> writes;
      // A sensor off the head's origin has its own pose and report, as `ingress perceive
      // --head-report` reads them.
      if (!pose.isApprox(heads[k].world_from_head, 0)) {
        writes.push_back(
            WriteTextFileAtomically(base.string() + ".json", HeadJson(v.name, pose, report)));
      }
      // A depth camera's frame (the Xtion's, a RealSense's): its cloud and labels kept and written.
      auto keep_frame = [&](auto& frame) {
        v.cloud = std::move(frame.cloud);
        v.labels = std::move(frame.labels);
        writes.push_back(perception::WritePcd(base.string() + ".pcd", v.cloud));
        if (options.ideal_clouds) {
          writes.push_back(perception::WritePcd(base.string() + "_ideal.pcd", frame.ideal_cloud));
        }
      };
      if (sensor == SensorKind::kXtion) {
        auto frame = xtion.Capture(*world.value(), *renderer.value(), pose, seed);
        if (!frame.ok()) return Error{plan.id + " " + v.name, frame.error().Message()};
        keep_frame(frame.value());
      } else if (sensor == SensorKind::kHokuyo) {
        const sensors_sim::HokuyoSweep sweep =
            sensors_sim::HokuyoSimulator{plan.simulation.hokuyo}.Sweep(*world.value(), pose, seed);
        writes.push_back(perception::WritePcd(base.string() + ".pcd", sweep.cloud));
        if (options.ideal_clouds) {
          writes.push_back(perception::WritePcd(base.string() + "_ideal.pcd", sweep.ideal_cloud));
        }
        pcl::copyPointCloud(sweep.cloud, v.cloud);
        v.labels = sweep.labels;
      } else if (sensor == SensorKind::kMid360) {
        // The head walks forward and turns about its own z; the lidar sees that in its frame.
        const Eigen::Matrix3d sensor_from_head =
            pose.rotation().transpose() * heads[k].world_from_head.rotation();
        const sensors_sim::MovingPose lidar{
            pose, sensor_from_head * Eigen::Vector3d(plan.simulation.mid360.walk_speed, 0, 0),
            sensor_from_head * Eigen::Vector3d(0, 0, plan.simulation.mid360.turn_rate)};
        const sensors_sim::Mid360Scan scan =
            sensors_sim::Mid360Simulator{plan.simulation.mid360}.Scan(*world.value(), lidar, seed);
        writes.push_back(sensors_sim::WriteLivoxPcd(base.string() + ".pcd", scan.cloud));
        if (options.ideal_clouds) {
          writes.push_back(
              sensors_sim::WriteLivoxPcd(base.string() + "_ideal.pcd", scan.ideal_cloud));
        }
        pcl::copyPointCloud(scan.cloud, v.cloud);
        v.labels = scan.labels;
      } else {
        const std::size_t r = realsense_index(sensor);
        auto frame =
            realsense_simulators[r].Capture(*world.value(), *realsense_renderers[r], pose, seed);
        if (!frame.ok()) return Error{plan.id + " " + v.name, frame.error().Message()};
        // librealsense's z16 image beside the cloud, as a robot's driver records it.
        const sensors_sim::RealSenseConfig& config = realsense_simulators[r].config();
        writes.push_back(perception::WriteGray16Png(
            base.string() + "_depth.png", config.width, config.height, frame.value().depth_mm,
            {{"ingress.format", "z16"},
             {"ingress.depth_unit_m", "0.001"},
             {"ingress.no_data", "0"},
             {"ingress.sensor", std::string(SensorName(sensor))},
             {"ingress.focal_px", FormatNumber(config.focal)},
             {"ingress.frame", "optical (x right, y down, z forward), left imager"}}));
        keep_frame(frame.value());
      }
      writes.push_back(
          perception::WritePcd(base.string() + "_labels.pcd", LabelledCloud(v.cloud, v.labels)));
      INGRESS_RETURN_IF_ERROR(Check(writes));
      capture.views.push_back(std::move(v));
    }
  }
  if (Stopped(options)) return std::optional<SceneCapture>();
  // Last: the mark that the capture is whole and can be read back (LoadSceneCapture).
  if (options.walkaround) {
    nlohmann::json views = nlohmann::json::array();
    for (const SceneCapture::View& v : capture.views) views.push_back(v.name);
    const nlohmann::json mark = {
        {"format", kCaptureFormat}, {"version", kCaptureVersion}, {"views", views}};
    INGRESS_RETURN_IF_ERROR(
        WriteTextFileAtomically((out / kCaptureMark).string(), mark.dump(2) + "\n"));
  }
  if (Stopped(options)) return std::optional<SceneCapture>();
  return std::optional<SceneCapture>(std::move(capture));
}

bool CaptureComplete(const ScenePlan& plan, const std::string& folder) {
  const fs::path in(folder);
  std::ifstream mark_file(in / kCaptureMark, std::ios::binary), scene_file(in / "scene.json");
  if (!mark_file || !scene_file) return false;
  std::stringstream mark_text, scene_text;
  mark_text << mark_file.rdbuf();
  scene_text << scene_file.rdbuf();
  const auto mark = nlohmann::json::parse(mark_text.str(), nullptr, /*allow_exceptions=*/false);
  return mark.is_object() && mark.value("format", "") == kCaptureFormat &&
         mark.value("version", 0) == kCaptureVersion && scene_text.str() == SceneJson(plan);
}

Result<std::optional<SceneCapture>> LoadSceneCapture(const ScenePlan& plan,
                                                     const std::string& folder,
                                                     const std::string& catalog_directory) {
  if (!CaptureComplete(plan, folder)) return std::optional<SceneCapture>();
  const fs::path clouds = fs::path(folder) / "clouds";
  auto vehicle = PlannedVehicle(plan, catalog_directory);
  if (!vehicle.ok()) return Error{plan.id, vehicle.error().Message()};
  SceneCapture capture;
  capture.truth = PlacedTruth(std::move(vehicle.value().truth), plan);
  capture.vehicle = vehicle.value().model.spec.name;
  capture.gravity_from_world = GravityFromWorld(plan);
  // Every point as it was written, NaNs and the Xtion's image layout included.
  const perception::CloudReadOptions exact{.drop_non_finite = false};
  auto model = perception::ReadPcdXyz((clouds / "walkaround.pcd").string(), exact);
  if (!model.ok()) return model.error();
  capture.model = std::move(model.value().cloud);
  const std::vector<PlannedHead> heads = PlanHeads(plan, capture.truth, capture.gravity_from_world);
  for (std::size_t k = 0; k < plan.views.size(); ++k) {
    for (std::size_t s = 0; s < plan.sensors.size(); ++s) {
      const SensorKind sensor = plan.sensors[s];
      const sensors_sim::HeadReport& report = heads[k].sensor_reports[s];
      SceneCapture::View v{plan.views[k].name + "_" + std::string(SensorName(sensor)),
                           sensor,
                           heads[k].world_from_sensor[s],
                           {report.height, report.pitch, report.roll},
                           {},
                           {}};
      const std::string base = (clouds / v.name).string();
      auto cloud = perception::ReadPcdXyz(base + ".pcd", exact);
      if (!cloud.ok()) return cloud.error();
      auto labelled = perception::ReadPcdXyzl(base + "_labels.pcd", exact);
      if (!labelled.ok()) return labelled.error();
      v.cloud = std::move(cloud.value().cloud);
      if (labelled.value().cloud.size() != v.cloud.size()) {
        return Error{base + "_labels.pcd", "has " + std::to_string(labelled.value().cloud.size()) +
                                               " points, its cloud " +
                                               std::to_string(v.cloud.size())};
      }
      for (const pcl::PointXYZL& p : labelled.value().cloud) {
        const auto label = static_cast<models::PartLabel>(p.label);
        if (p.label > 255 || models::PartLabelName(label) == "unknown") {
          return Error{base + "_labels.pcd", "label " + std::to_string(p.label) + " is no part"};
        }
        v.labels.push_back(label);
      }
      capture.views.push_back(std::move(v));
    }
  }
  return std::optional<SceneCapture>(std::move(capture));
}

}  // namespace ingress::scenarios
