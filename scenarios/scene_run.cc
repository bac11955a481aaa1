#include "scenarios/scene_run.h"

#include <pcl/common/io.h>
#include <pcl/common/transforms.h>

#include <cmath>
#include <filesystem>
#include <memory>
#include <nlohmann/json.hpp>
#include <numbers>
#include <optional>
#include <random>

#include "core/atomic_file.h"
#include "core/format.h"
#include "models/catalog.h"
#include "models/spec_jitter.h"
#include "models/urdf.h"
#include "models/vehicle_geometry.h"
#include "perception/cloud_io.h"
#include "perception/pipeline.h"
#include "scenarios/catalog_config.h"
#include "scenarios/labelled_cloud.h"
#include "scenarios/results_file.h"
#include "scenarios/scene_figure.h"
#include "sensors_sim/hokuyo.h"
#include "sensors_sim/walkaround.h"
#include "sensors_sim/xtion.h"
#include "sim/clutter.h"
#include "sim/depth_renderer.h"
#include "sim/offscreen_context.h"

namespace ingress::scenarios {
namespace {

namespace fs = std::filesystem;

// The figures' heightmap cells. The model's points are the walkaround's 2.5 cm voxels
// (sensors_sim/walkaround.h) on a lattice turned against the vehicle frame: a cell at least the
// voxel times sqrt(2) holds one of them wherever the surface is seen, so its gaps are real ones.
// A view's points are denser: 2 cm.
constexpr double kModelFigureCell = 0.036, kViewFigureCell = 0.02;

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

// The note results.json keeps for a source whose front and back stayed unresolved: that it is
// unresolved, why, and what was not searched because of it.
std::string UnresolvedNote(const perception::VehicleParts& parts) {
  return "front/back unresolved: " + parts.front_evidence +
         "; not searched because of it: seat, dashboard, pedals, driver side";
}

bool Stopped(const SceneRunOptions& options) {
  return options.stop != nullptr && options.stop->load();
}

Status Check(const std::vector<Status>& writes) {
  for (const Status& s : writes) {
    if (!s.ok()) return s;
  }
  return OkStatus();
}

// Everything one scene captured, before perception, and what grading needs of the truth.
struct Capture {
  models::VehicleTruth truth;
  std::string vehicle;  // the spec's name
  Eigen::Isometry3d gravity_from_world = Eigen::Isometry3d::Identity();
  struct View {
    std::string name;  // "PassengerMid_xtion"
    SensorKind sensor;
    Eigen::Isometry3d world_from_head;
    perception::HeadReport report;
    pcl::PointCloud<pcl::PointXYZ> cloud;
    std::vector<models::PartLabel> labels;
  };
  pcl::PointCloud<pcl::PointXYZ> model;  // gravity frame
  std::vector<View> views;
};

// The scene built, simulated and captured into `folder`; nullopt when stopped.
Result<std::optional<Capture>> CaptureScene(const ScenePlan& plan, const std::string& folder,
                                            const SceneRunOptions& options) {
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
  if (Status s =
          Check({WriteTextFileAtomically((out / "scene.json").string(), SceneJson(plan)),
                 models::WriteTruthFile((out / "truth.json").string(), truth),
                 WriteTextFileAtomically((out / "world.xml").string(), sim::SceneToMjcf(scene)),
                 WriteTextFileAtomically((out / "vehicle.urdf").string(),
                                         models::VehicleToUrdf(scene.vehicle)),
                 models::WriteMeshFiles(scene.vehicle, out.string())});
      !s.ok()) {
    return s.error();
  }
  if (Stopped(options)) return std::optional<Capture>();

  // The captures.
  auto world = sim::SimWorld::Create(scene);
  if (!world.ok()) return Error{plan.id, world.error().Message()};
  auto context = sim::OffscreenContext::Create(scene.camera_width, scene.camera_height);
  if (!context.ok()) return context.error();
  auto renderer = sim::DepthRenderer::Create(*world.value(), *context.value());
  if (!renderer.ok()) return renderer.error();
  const sensors_sim::XtionSimulator xtion{sensors_sim::XtionConfig{}};
  const Eigen::Isometry3d gravity_from_world = GravityFromWorld(plan);
  Capture capture;
  capture.truth = truth;
  capture.vehicle = scene.vehicle.spec.name;
  capture.gravity_from_world = gravity_from_world;
  {
    sensors_sim::WalkaroundConfig walk;
    walk.frames = plan.walkaround_frames;
    auto model = sensors_sim::CaptureWalkaround(*world.value(), *renderer.value(), xtion, truth,
                                                plan.placement, walk, StreamSeed(plan, kWalkaround),
                                                [&](int, int) {});
    if (!model.ok()) return Error{plan.id, "walkaround: " + model.error().Message()};
    pcl::transformPointCloud(model.value().cloud, capture.model,
                             Eigen::Affine3f(gravity_from_world.cast<float>().matrix()));
    if (Status s =
            perception::WritePcd((out / "clouds" / "walkaround.pcd").string(), capture.model);
        !s.ok()) {
      return s.error();
    }
  }
  std::uint64_t stream = StreamSeed(plan, kViews);
  for (const PlannedView& view : plan.views) {
    if (Stopped(options)) return std::optional<Capture>();
    const Eigen::Isometry3d head =
        view.preset ? sensors_sim::PresetPose(*view.preset, truth, plan.placement)
                    : RandomViewPose(view, truth, plan.placement);
    // Pitch and roll against gravity (the IMU), height above the ground (the legs' kinematics).
    const std::uint64_t report_seed = stream++;
    sensors_sim::HeadReport report =
        sensors_sim::ReportHead(gravity_from_world * head, plan.head_error, report_seed);
    report.height = sensors_sim::ReportHead(head, plan.head_error, report_seed).height;
    if (Status s = WriteTextFileAtomically((out / "clouds" / (view.name + ".json")).string(),
                                           HeadJson(view.name, head, report));
        !s.ok()) {
      return s.error();
    }
    for (const SensorKind sensor : plan.sensors) {
      Capture::View v{view.name + "_" + std::string(SensorName(sensor)), sensor, head,
                      {report.height, report.pitch, report.roll},        {},     {}};
      const fs::path base = out / "clouds" / v.name;
      std::vector<Status> writes;
      if (sensor == SensorKind::kXtion) {
        auto frame = xtion.Capture(*world.value(), *renderer.value(), head, stream++);
        if (!frame.ok()) return Error{plan.id + " " + v.name, frame.error().Message()};
        v.cloud = std::move(frame.value().cloud);
        v.labels = std::move(frame.value().labels);
        writes.push_back(perception::WritePcd(base.string() + ".pcd", v.cloud));
      } else {
        const sensors_sim::HokuyoSweep sweep = sensors_sim::HokuyoSimulator{
            sensors_sim::HokuyoConfig{}}.Sweep(*world.value(), head, stream++);
        writes.push_back(perception::WritePcd(base.string() + ".pcd", sweep.cloud));
        pcl::copyPointCloud(sweep.cloud, v.cloud);
        v.labels = sweep.labels;
      }
      writes.push_back(
          perception::WritePcd(base.string() + "_labels.pcd", LabelledCloud(v.cloud, v.labels)));
      if (Status s = Check(writes); !s.ok()) return s.error();
      capture.views.push_back(std::move(v));
    }
  }
  if (Stopped(options)) return std::optional<Capture>();
  return std::optional<Capture>(std::move(capture));
}

// Perception on the captured clouds, as a robot runs it (the model, then each view against it),
// graded; results.json (and the figure) written into `folder`. Empty rows when stopped.
Result<SceneOutcome> PerceiveAndGrade(const ScenePlan& plan, const Capture& capture,
                                      const perception::Config& base_config,
                                      const std::string& folder, const SceneRunOptions& options) {
  SceneOutcome outcome;
  const fs::path out(folder);
  std::error_code ec;
  fs::create_directories(out, ec);
  if (!ec && options.figures) fs::create_directories(out / "figures", ec);
  if (ec) return Error{folder, "cannot create the scene folder: " + ec.message()};
  const models::VehicleTruth& truth = capture.truth;
  const Eigen::Isometry3d& gravity_from_world = capture.gravity_from_world;
  perception::Config config = base_config;
  config.seed = PerceptionSeed(plan);
  SceneNotes notes;
  const Eigen::Isometry3d truth_from_world = plan.placement.WorldFromVehicle().inverse();
  const Eigen::Isometry3d truth_from_gravity = truth_from_world * gravity_from_world.inverse();
  MetricRow model_row;
  model_row.scene = plan.id, model_row.vehicle = capture.vehicle;
  model_row.source = "model", model_row.sensor = "walkaround";
  auto perceived = perception::PerceiveModel(capture.model, config);
  if (!perceived.ok()) {
    // Nothing else can be graded: every view registers to the model's vehicle.
    model_row.Set(Metric::kVehicleFound, 0);
    notes.notes.push_back({"model", "no vehicle: " + perceived.error().Message()});
    outcome.rows.push_back(model_row);
    if (Status s = WriteSceneResults((out / "results.json").string(), plan, outcome.rows, notes);
        !s.ok()) {
      return s.error();
    }
    return outcome;
  }
  const perception::ModelPerception& model = perceived.value();
  const perception::SceneVehicle& vehicle = model.scene;
  // The rectangle's own frame (front unknown): where registration puts a view.
  const Eigen::Isometry3d truth_from_rectangle = TruthFromRectangle(truth_from_gravity, vehicle);
  const Eigen::Isometry3d truth_from_model = TruthFromParts(truth_from_rectangle, model.parts);
  GradeRectangle(truth_from_gravity, vehicle, truth, model_row);
  model_row.Set(Metric::kFloorVisible, 1), model_row.Set(Metric::kRimVisible, 1);
  GradeParts(model.parts, truth_from_model, truth, model_row);
  model_row.Set(Metric::kTimeGround, vehicle.timing.ground_ms);
  model_row.Set(Metric::kTimeHeightmap, vehicle.timing.heightmap_ms);
  model_row.Set(Metric::kTimeVehicle, vehicle.timing.vehicle_ms);
  if (!model.parts.front_resolved()) notes.notes.push_back({"model", UnresolvedNote(model.parts)});
  outcome.rows.push_back(model_row);

  // The model's figure, and what every view's figure shares with it.
  SceneFigure model_figure;
  model_figure.title = plan.id + " " + capture.vehicle + ": the walkaround model";
  model_figure.points = &model.vehicle_points;
  model_figure.truth_from_points = truth_from_rectangle;
  model_figure.rectangle_length = model.extent.length;
  model_figure.rectangle_width = model.extent.width;
  model_figure.truth_from_rectangle = truth_from_rectangle;
  model_figure.parts = &model.parts;
  model_figure.truth_from_parts = truth_from_model;
  model_figure.cell = kModelFigureCell;
  model_figure.max_height = config.heightmap.figure_max_height;
  if (options.figures) {
    if (Status s = WriteSceneFigure(
            model_figure, truth,
            (out / "figures" / SceneFigureFile(model_row.source, model_row.sensor)).string());
        !s.ok()) {
      return s.error();
    }
  }

  for (const Capture::View& v : capture.views) {
    if (Stopped(options)) return SceneOutcome{{}, true};
    MetricRow row;
    row.scene = plan.id, row.vehicle = capture.vehicle;
    row.source = v.name.substr(0, v.name.rfind('_'));
    row.sensor = std::string(SensorName(v.sensor));
    GradeVisibility(v.cloud, v.labels, truth_from_world * v.world_from_head, truth,
                    config.ground.view_max_range, row);
    auto view = perception::PerceiveView(v.cloud, v.report, model, config);
    if (!view.ok()) {
      row.Set(Metric::kRegistered, 0);
      notes.notes.push_back({v.name, view.error().Message()});
      outcome.rows.push_back(row);
      continue;
    }
    const perception::ViewRegistration& registration = view.value().registration;
    const Eigen::Isometry3d sensor_estimate = truth_from_rectangle *
                                              registration.vehicle_from_rectified *
                                              view.value().rectified.rectified_from_input;
    GradeRegistration(registration, sensor_estimate, truth_from_world * v.world_from_head, row);
    if (!view.value().registered()) {
      notes.notes.push_back({v.name, "not registered: " + registration.reason});
      outcome.rows.push_back(row);
      continue;
    }
    const perception::VehicleParts& parts = *view.value().parts;
    // In the view's own frame: where the model left front/back open, the view decides itself.
    const Eigen::Isometry3d truth_from_parts = TruthFromParts(truth_from_rectangle, parts);
    GradeParts(parts, truth_from_parts, truth, row);
    if (!parts.front_resolved()) notes.notes.push_back({v.name, UnresolvedNote(parts)});
    if (options.figures) {
      SceneFigure figure = model_figure;
      figure.title = plan.id + " " + v.name + ": registered " +
                     Format("%.1f mm, %.2f deg", 1000 * row.Get(Metric::kRegTranslationError),
                            row.Get(Metric::kRegYawError));
      figure.points = &view.value().rectified.above_ground;
      figure.truth_from_points = truth_from_rectangle * registration.vehicle_from_rectified;
      figure.parts = &parts;
      figure.truth_from_parts = truth_from_parts;
      figure.cell = kViewFigureCell;
      if (Status s = WriteSceneFigure(
              figure, truth, (out / "figures" / SceneFigureFile(row.source, row.sensor)).string());
          !s.ok()) {
        return s.error();
      }
    }
    outcome.rows.push_back(row);
  }
  if (Status s = WriteSceneResults((out / "results.json").string(), plan, outcome.rows, notes);
      !s.ok()) {
    return s.error();
  }
  return outcome;
}

}  // namespace

Result<SceneOutcome> RunScene(const ScenePlan& plan, const std::vector<SceneVariant>& variants,
                              const std::string& capture_folder, const SceneRunOptions& options) {
  auto capture = CaptureScene(plan, capture_folder, options);
  if (!capture.ok()) return capture.error();
  if (!capture.value()) return SceneOutcome{{}, true};
  SceneOutcome last;
  for (const SceneVariant& variant : variants) {
    if (Stopped(options)) return SceneOutcome{{}, true};
    auto outcome =
        PerceiveAndGrade(plan, *capture.value(), *variant.config, variant.folder, options);
    if (!outcome.ok() || outcome.value().interrupted) return outcome;
    last = std::move(outcome).value();
  }
  return last;
}

}  // namespace ingress::scenarios
