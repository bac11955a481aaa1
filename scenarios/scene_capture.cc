#include "scenarios/scene_capture.h"

#include <pcl/common/io.h>
#include <pcl/common/transforms.h>

#include <cmath>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <numbers>
#include <random>

#include "core/atomic_file.h"
#include "models/catalog.h"
#include "models/spec_jitter.h"
#include "models/urdf.h"
#include "models/vehicle_geometry.h"
#include "perception/cloud_io.h"
#include "scenarios/catalog_config.h"
#include "scenarios/labelled_cloud.h"
#include "scenarios/results_file.h"
#include "sensors_sim/hokuyo.h"
#include "sensors_sim/walkaround.h"
#include "sensors_sim/xtion.h"
#include "sim/clutter.h"
#include "sim/depth_renderer.h"
#include "sim/offscreen_context.h"

namespace ingress::scenarios {
namespace {

namespace fs = std::filesystem;

// Seeds of the scene's draws, one stream each, all from the scene's seed.
enum Stream : std::uint64_t { kJitter = 1, kClutter, kBumps, kWalkaround, kViews };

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

Result<SceneVehicle> PlanVehicle(const ScenePlan& plan, const std::string& catalog) {
  if (IsModelFile(plan.vehicle)) {
    return ResolveSceneVehicle(plan.vehicle, catalog, false, 0, 0);  // used as it is
  }
  auto spec = ResolveVehicleSpec(plan.vehicle, catalog, plan.right_hand_drive, plan.jitter,
                                 StreamSeed(plan, kJitter));
  if (!spec.ok()) return spec.error();
  if (plan.drive == DriveChoice::kLeft) spec.value().drive = models::DriveSide::kLeft;
  return SceneVehicle{models::BuildVehicle(spec.value()), models::ComputeTruth(spec.value())};
}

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
    if (std::abs(p.x()) < truth.footprint.length / 2 + reach &&
        std::abs(p.y()) < truth.footprint.width / 2 + reach) {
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

Result<std::optional<SceneCapture>> CaptureScene(const ScenePlan& plan, const std::string& folder,
                                                 const CaptureOptions& options) {
  const fs::path out(folder);
  std::error_code ec;
  fs::create_directories(out / "clouds", ec);
  if (ec) return Error{folder, "cannot create the scene folder: " + ec.message()};

  // The vehicle, the world and the truth.
  auto vehicle = PlanVehicle(plan, options.catalog_directory);
  if (!vehicle.ok()) return Error{plan.id, vehicle.error().Message()};
  sim::SceneDescription scene;
  scene.vehicle = std::move(vehicle.value().model);
  scene.placement = plan.placement;
  models::VehicleTruth truth = std::move(vehicle.value().truth);
  truth.world_x = plan.placement.x, truth.world_y = plan.placement.y;
  truth.world_yaw = plan.placement.yaw;
  sim::ClutterRequest request{.count = plan.clutter, .kinds = plan.clutter_kinds};
  auto clutter = sim::PlaceClutter(request, truth, plan.placement, StreamSeed(plan, kClutter));
  if (!clutter.ok()) return Error{plan.id, clutter.error().Message()};
  scene.clutter = clutter.value();
  if (plan.ground == GroundKind::kRough) {
    for (const sim::ClutterObject& bump : Bumps(plan, truth)) scene.clutter.push_back(bump);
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
  auto context = sim::OffscreenContext::Create(scene.camera_width, scene.camera_height);
  if (!context.ok()) return context.error();
  auto renderer = sim::DepthRenderer::Create(*world.value(), *context.value());
  if (!renderer.ok()) return renderer.error();
  const sensors_sim::XtionSimulator xtion{plan.simulation.xtion};
  const Eigen::Isometry3d gravity_from_world = GravityFromWorld(plan);
  SceneCapture capture;
  capture.truth = truth;
  capture.vehicle = scene.vehicle.spec.name;
  capture.gravity_from_world = gravity_from_world;
  if (options.walkaround) {
    auto model = sensors_sim::CaptureWalkaround(
        *world.value(), *renderer.value(), xtion, truth, plan.placement, plan.simulation.walkaround,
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
  std::uint64_t stream = StreamSeed(plan, kViews);
  for (const PlannedView& view : plan.views) {
    if (Stopped(options)) return std::optional<SceneCapture>();
    const Eigen::Isometry3d head =
        view.preset ? sensors_sim::PresetPose(*view.preset, truth, plan.placement)
                    : RandomViewPose(view, truth, plan.placement);
    // Pitch and roll against gravity (the IMU), height above the ground (the legs' kinematics).
    const std::uint64_t report_seed = stream++;
    sensors_sim::HeadReport report =
        sensors_sim::ReportHead(gravity_from_world * head, plan.head_error, report_seed);
    report.height = sensors_sim::ReportHead(head, plan.head_error, report_seed).height;
    INGRESS_RETURN_IF_ERROR(WriteTextFileAtomically(
        (out / "clouds" / (view.name + ".json")).string(), HeadJson(view.name, head, report)));
    for (const SensorKind sensor : plan.sensors) {
      SceneCapture::View v{view.name + "_" + std::string(SensorName(sensor)), sensor, head,
                           {report.height, report.pitch, report.roll},        {},     {}};
      const fs::path base = out / "clouds" / v.name;
      std::vector<Status> writes;
      if (sensor == SensorKind::kXtion) {
        auto frame = xtion.Capture(*world.value(), *renderer.value(), head, stream++);
        if (!frame.ok()) return Error{plan.id + " " + v.name, frame.error().Message()};
        v.cloud = std::move(frame.value().cloud);
        v.labels = std::move(frame.value().labels);
        writes.push_back(perception::WritePcd(base.string() + ".pcd", v.cloud));
        if (options.ideal_clouds) {
          writes.push_back(
              perception::WritePcd(base.string() + "_ideal.pcd", frame.value().ideal_cloud));
        }
      } else {
        const sensors_sim::HokuyoSweep sweep =
            sensors_sim::HokuyoSimulator{plan.simulation.hokuyo}.Sweep(*world.value(), head,
                                                                       stream++);
        writes.push_back(perception::WritePcd(base.string() + ".pcd", sweep.cloud));
        if (options.ideal_clouds) {
          writes.push_back(perception::WritePcd(base.string() + "_ideal.pcd", sweep.ideal_cloud));
        }
        pcl::copyPointCloud(sweep.cloud, v.cloud);
        v.labels = sweep.labels;
      }
      writes.push_back(
          perception::WritePcd(base.string() + "_labels.pcd", LabelledCloud(v.cloud, v.labels)));
      INGRESS_RETURN_IF_ERROR(Check(writes));
      capture.views.push_back(std::move(v));
    }
  }
  if (Stopped(options)) return std::optional<SceneCapture>();
  return std::optional<SceneCapture>(std::move(capture));
}

}  // namespace ingress::scenarios
