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
#include "core/stopwatch.h"
#include "models/catalog.h"
#include "models/spec_jitter.h"
#include "models/urdf.h"
#include "models/vehicle_geometry.h"
#include "perception/cloud_io.h"
#include "perception/pipeline.h"
#include "scenarios/catalog_config.h"
#include "scenarios/labelled_cloud.h"
#include "scenarios/results_file.h"
#include "scenarios/scene_capture.h"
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

// The note results.json keeps for a source whose front and back stayed unresolved: that it is
// unresolved, why, and what was not searched because of it.
std::string UnresolvedNote(const perception::VehicleParts& parts) {
  return "front/back unresolved: " + parts.front_evidence +
         "; not searched because of it: seat, dashboard, pedals, driver side";
}

bool Stopped(const SceneRunOptions& options) {
  return options.stop != nullptr && options.stop->load();
}

// Perception on the captured clouds, as a robot runs it (the model, then each view against it),
// graded; results.json (and the figure) written into `folder`. Empty rows when stopped.
Result<SceneOutcome> PerceiveAndGrade(const ScenePlan& plan, const SceneCapture& capture,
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
    INGRESS_RETURN_IF_ERROR(
        WriteSceneResults((out / "results.json").string(), plan, outcome.rows, notes));
    return outcome;
  }
  const perception::ModelPerception& model = perceived.value();
  const perception::SceneVehicle& vehicle = model.scene;
  // The rectangle's own frame (front unknown): where registration puts a view.
  const Eigen::Isometry3d truth_from_rectangle = TruthFromRectangle(truth_from_gravity, vehicle);
  const Eigen::Isometry3d truth_from_model = TruthFromParts(truth_from_rectangle, model.parts);
  GradeRectangle(truth_from_gravity, vehicle, truth, model_row);
  GradeModelVisibility(capture.model, truth_from_gravity, truth, model_row);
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
    INGRESS_RETURN_IF_ERROR(WriteSceneFigure(
        model_figure, truth,
        (out / "figures" / SceneFigureFile(model_row.source, model_row.sensor)).string()));
  }

  for (const SceneCapture::View& v : capture.views) {
    if (Stopped(options)) return SceneOutcome{{}, true};
    MetricRow row;
    row.scene = plan.id, row.vehicle = capture.vehicle;
    row.source = v.name.substr(0, v.name.rfind('_'));
    row.sensor = std::string(SensorName(v.sensor));
    const std::vector<bool> pedals_seen =
        GradeVisibility(v.cloud, v.labels, truth_from_world * v.world_from_sensor, truth,
                        config.ground.view_max_range, row);
    const Clock::time_point view_start = Clock::now();
    auto view = perception::PerceiveView(v.cloud, v.report, model, config);
    row.Set(Metric::kTimeView, MillisecondsSince(view_start));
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
    row.Set(Metric::kTimeRectify, view.value().timing.rectify_ms);
    GradeRegistration(registration, sensor_estimate, truth_from_world * v.world_from_sensor, row);
    if (!view.value().registered()) {
      notes.notes.push_back({v.name, "not registered: " + registration.reason});
      outcome.rows.push_back(row);
      continue;
    }
    const perception::VehicleParts& parts = *view.value().parts;
    // In the view's own frame: where the model left front/back open, the view decides itself.
    const Eigen::Isometry3d truth_from_parts = TruthFromParts(truth_from_rectangle, parts);
    GradeParts(parts, truth_from_parts, truth, row, &pedals_seen);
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
      INGRESS_RETURN_IF_ERROR(WriteSceneFigure(
          figure, truth, (out / "figures" / SceneFigureFile(row.source, row.sensor)).string()));
    }
    outcome.rows.push_back(row);
  }
  INGRESS_RETURN_IF_ERROR(
      WriteSceneResults((out / "results.json").string(), plan, outcome.rows, notes));
  return outcome;
}

}  // namespace

Result<SceneOutcome> PerceiveScene(const ScenePlan& plan, const SceneCapture& capture,
                                   const std::vector<SceneVariant>& variants,
                                   const SceneRunOptions& options) {
  SceneOutcome last;
  for (const SceneVariant& variant : variants) {
    if (Stopped(options)) return SceneOutcome{{}, true};
    auto outcome = PerceiveAndGrade(plan, capture, *variant.config, variant.folder, options);
    if (!outcome.ok() || outcome.value().interrupted) return outcome;
    last = std::move(outcome).value();
  }
  return last;
}

Result<SceneOutcome> RunScene(const ScenePlan& plan, const std::vector<SceneVariant>& variants,
                              const std::string& capture_folder, const SceneRunOptions& options) {
  // A whole capture is read back; one that cannot be is taken again (the same plan gives the
  // same capture).
  auto loaded = LoadSceneCapture(plan, capture_folder, options.catalog_directory);
  if (loaded.ok() && loaded.value()) {
    auto outcome = PerceiveScene(plan, *loaded.value(), variants, options);
    if (outcome.ok()) outcome.value().capture_read = true;
    return outcome;
  }
  CaptureOptions capture_options;
  capture_options.catalog_directory = options.catalog_directory;
  capture_options.stop = options.stop;
  auto capture = CaptureScene(plan, capture_folder, capture_options);
  if (!capture.ok()) return capture.error();
  if (!capture.value()) return SceneOutcome{{}, true};
  return PerceiveScene(plan, *capture.value(), variants, options);
}

}  // namespace ingress::scenarios
