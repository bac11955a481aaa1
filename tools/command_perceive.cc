// ingress perceive: the first perception stage on any scene PCD (paper III-A): ground,
// rectification, the scene heightmap and the vehicle rectangle, printed and written as JSON.
// With --model, the cloud is a sensor view instead: the vehicle is found in the model cloud and
// the view is rectified from the reported head pose and registered to it (paper III-B).
#include <CLI/CLI.hpp>
#include <cmath>
#include <filesystem>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>

#include "core/atomic_file.h"
#include "perception/cloud_io.h"
#include "perception/heightmap_png.h"
#include "perception/internal/png_image.h"
#include "perception/pipeline.h"
#include "tools/commands.h"
#include "tools/config_options.h"
#include "tools/exit_codes.h"
#include "tools/parts_output.h"
#include "tools/perceive_view.h"

namespace ingress::tools {
namespace {

struct PerceiveArgs {
  std::string cloud;
  std::string out;
  std::string figures;
  std::string trimmed;
  ConfigOptions config;
  // The view mode.
  std::string model;
  double head_height = 0;
  double head_tilt_deg = 0;
  double head_roll_deg = 0;
  std::string head_report;
  bool paper_search = false;
};

nlohmann::json RectangleJson(const perception::VehicleRectangle& r, double score) {
  return {{"x", r.x},           {"y", r.y},         {"theta_deg", r.theta * kDegreesPerRadian},
          {"length", r.length}, {"width", r.width}, {"score_m2", score}};
}

nlohmann::json ResultJson(const std::string& input, const perception::SceneVehicle& s) {
  const Eigen::Vector3d& n = s.ground.plane.normal;
  return {{"format", "ingress.perceive"},
          {"version", 1},
          {"input", input},
          {"ok", true},
          {"ground",
           {{"normal", {n.x(), n.y(), n.z()}},
            {"offset", s.ground.plane.offset},
            {"inliers", s.ground.ground_inliers},
            {"input_points", s.ground.input_points},
            {"far_points_dropped", s.ground.far_points_dropped},
            {"stray_points_dropped", s.ground.stray_points_dropped},
            {"points_above_ground", s.ground.above_ground.size()},
            {"rectified_from_input", MatrixJson(s.ground.rectified_from_input)}}},
          {"scene_heightmap",
           {{"origin", {s.scene_heightmap.origin().x(), s.scene_heightmap.origin().y()}},
            {"resolution", s.scene_heightmap.resolution()},
            {"cols", s.scene_heightmap.cols()},
            {"rows", s.scene_heightmap.rows()}}},
          {"vehicle",
           {{"rectangle", RectangleJson(s.vehicle.rectangle, s.vehicle.score)},
            {"particle_filter",
             RectangleJson(s.vehicle.particle_filter, s.vehicle.particle_filter_score)},
            {"scores_evaluated", s.vehicle.scores_evaluated},
            {"points_in_rectangle", s.vehicle_points.size()}}},
          {"timing_ms",
           {{"ground", s.timing.ground_ms},
            {"heightmap", s.timing.heightmap_ms},
            {"vehicle", s.timing.vehicle_ms}}}};
}

// The heightmap figure with the rectangle drawn in green (the paper's Fig. 4 style).
Status WriteSceneFigure(const perception::Heightmap& map, const perception::VehicleRectangle& r,
                        double max_height, const std::string& path) {
  std::vector<std::uint8_t> pixels = perception::HeightmapFigurePixels(map, max_height);
  const double c = std::cos(r.theta), s = std::sin(r.theta);
  const Eigen::Vector2d centre(r.x, r.y);
  const Eigen::Vector2d axis(c, s), side(-s, c);
  const Eigen::Vector2d corners[4] = {centre + axis * r.length / 2 + side * r.width / 2,
                                      centre - axis * r.length / 2 + side * r.width / 2,
                                      centre - axis * r.length / 2 - side * r.width / 2,
                                      centre + axis * r.length / 2 - side * r.width / 2};
  const double step = map.resolution() / 2;
  for (int k = 0; k < 4; ++k) {
    const Eigen::Vector2d a = corners[k], b = corners[(k + 1) % 4];
    const int samples = static_cast<int>((b - a).norm() / step) + 1;
    for (int i = 0; i <= samples; ++i) {
      const Eigen::Vector2d p = a + (b - a) * (static_cast<double>(i) / samples);
      const auto cell = map.CellAt(p.x(), p.y());
      if (!cell) continue;
      const std::size_t pixel =
          (static_cast<std::size_t>(map.rows() - 1 - cell->row) * map.cols() + cell->col) * 3;
      pixels[pixel] = 0, pixels[pixel + 1] = 255, pixels[pixel + 2] = 0;
    }
  }
  return perception::WriteRgbPng(path, map.cols(), map.rows(), pixels);
}

// Writes {format, version, input, ok: false, error} to `out` (if given) and prints the error, so
// that a batch sees why a cloud gave no result.
int Fail(std::string_view format, const std::string& input, const std::string& out,
         const std::string& message) {
  const nlohmann::json failed = {
      {"format", format}, {"version", 1}, {"input", input}, {"ok", false}, {"error", message}};
  if (!out.empty()) (void)WriteTextFileAtomically(out, failed.dump(2) + "\n");
  PrintError(message);
  return kExitFailure;
}

Status CreateFolder(const std::string& folder) {
  std::error_code ec;
  std::filesystem::create_directories(folder, ec);
  if (ec) return Error{folder, "cannot create the folder: " + ec.message()};
  return OkStatus();
}

int FirstFailure(const std::vector<Status>& writes) {
  for (const Status& s : writes) {
    if (!s.ok()) {
      PrintError(s.error().Message());
      return kExitFailure;
    }
  }
  return kExitOk;
}

int RunView(const PerceiveArgs& args, const perception::Config& config,
            const perception::HeadReport& head) {
  constexpr std::string_view kFormat = "ingress.perceive.view";
  auto model = PerceiveModelFile(args.model, config);
  if (!model.ok()) return Fail(kFormat, args.cloud, args.out, model.error().Message());
  if (!model.value().target) {
    return Fail(kFormat, args.cloud, args.out, args.model + ": " + model.value().target_error);
  }
  auto view_cloud = perception::ReadPcdXyz(args.cloud);
  if (!view_cloud.ok()) return Fail(kFormat, args.cloud, args.out, view_cloud.error().Message());
  auto view =
      perception::PerceiveView(view_cloud.value().cloud, head, model.value(), config,
                               args.paper_search ? perception::SearchMethod::kPaperExhaustive
                                                 : perception::SearchMethod::kBranchAndBound);
  if (!view.ok()) {
    return Fail(kFormat, args.cloud, args.out, args.cloud + ": " + view.error().Message());
  }
  const perception::RegistrationTarget& target = *model.value().target;
  const perception::ViewRegistration& registration = view.value().registration;
  const bool registered = view.value().registered();
  nlohmann::json result = {
      {"format", kFormat},
      {"version", 1},
      {"input", args.cloud},
      {"model", args.model},
      {"ok", registered},
      {"head_report",
       {{"height", head.height},
        {"pitch_deg", head.pitch * kDegreesPerRadian},
        {"roll_deg", head.roll * kDegreesPerRadian}}},
      {"vehicle",
       RectangleJson(model.value().scene.vehicle.rectangle, model.value().scene.vehicle.score)},
      {"registration", RegistrationJson(view.value().rectified, registration)}};
  // The view's parts, in the model's vehicle frame, informed by the whole model's parts: its
  // front and back (a view seldom holds every cue), floor height and wheel position.
  const std::optional<perception::VehicleParts>& parts = view.value().parts;
  if (parts) result["parts"] = PartsJson(*parts);
  if (!registered) result["error"] = args.cloud + ": not registered: " + registration.reason;
  const std::string text = result.dump(2) + "\n";
  std::cout << text;
  std::vector<Status> writes;
  if (!args.out.empty()) writes.push_back(WriteTextFileAtomically(args.out, text));
  if (!args.trimmed.empty())
    writes.push_back(perception::WritePcd(args.trimmed, registration.trimmed));
  if (!args.figures.empty()) {
    writes.push_back(CreateFolder(args.figures));
    const double max_height = config.heightmap.figure_max_height;
    writes.push_back(perception::WriteHeightmapFigure(
        target.heightmap(), args.figures + "/vehicle_heightmap.png", max_height));
    writes.push_back(WriteRegistrationFigures(
        target, registration, config.registration.height_tolerance, max_height, args.figures));
    if (parts) writes.push_back(WritePartsFigures(*parts, max_height, args.figures));
  }
  if (const int code = FirstFailure(writes); code != kExitOk) return code;
  if (!registered) {
    PrintError(result["error"].get<std::string>());
    return kExitFailure;
  }
  return kExitOk;
}

int Run(const PerceiveArgs& args, bool head_given) {
  perception::Config config;
  int exit_code = kExitOk;
  if (!ResolveConfig(args.config, config, exit_code)) return exit_code;
  if (!args.model.empty()) {
    perception::HeadReport head{args.head_height, args.head_tilt_deg / kDegreesPerRadian,
                                args.head_roll_deg / kDegreesPerRadian};
    if (!args.head_report.empty()) {
      auto report = ReadHeadReport(args.head_report);
      if (!report.ok()) {
        PrintError(report.error().Message());
        return kExitFailure;
      }
      head = report.value();
    } else if (!head_given) {
      PrintError(
          "a view needs the head pose it was taken from: --head-height and --head-tilt, "
          "or --head-report");
      return kExitUsage;
    }
    return RunView(args, config, head);
  }
  constexpr std::string_view kFormat = "ingress.perceive";
  auto model = PerceiveModelFile(args.cloud, config);
  if (!model.ok()) return Fail(kFormat, args.cloud, args.out, model.error().Message());
  const perception::SceneVehicle& scene = model.value().scene;
  const perception::VehicleParts& parts = model.value().parts;
  nlohmann::json result = ResultJson(args.cloud, scene);
  result["parts"] = PartsJson(parts);
  const std::string text = result.dump(2) + "\n";
  std::cout << text;
  std::vector<Status> writes;
  if (!args.out.empty()) writes.push_back(WriteTextFileAtomically(args.out, text));
  if (!args.trimmed.empty()) {
    writes.push_back(perception::WritePcd(args.trimmed, scene.vehicle_points));
  }
  if (!args.figures.empty()) {
    writes.push_back(CreateFolder(args.figures));
    const double max_height = config.heightmap.figure_max_height;
    writes.push_back(WriteSceneFigure(scene.scene_heightmap, scene.vehicle.rectangle, max_height,
                                      args.figures + "/scene_heightmap.png"));
    writes.push_back(perception::WriteHeightmapFigure(
        scene.vehicle_heightmap, args.figures + "/vehicle_heightmap.png", max_height));
    writes.push_back(WritePartsFigures(parts, max_height, args.figures));
  }
  return FirstFailure(writes);
}

}  // namespace

void AddPerceiveCommand(CLI::App& app, int& exit_code) {
  auto args = std::make_shared<PerceiveArgs>();
  CLI::App* command = app.add_subcommand(
      "perceive",
      "find the ground, rectify, and find the vehicle rectangle in a scene cloud (paper III-A)");
  command
      ->add_option("cloud", args->cloud,
                   "the scene PCD (metres, +z roughly up), or with --model a sensor view (its "
                   "body frame, REP-103)")
      ->required();
  command->add_option("--out", args->out, "also write the JSON result to this file");
  command->add_option("--figures", args->figures,
                      "write scene_heightmap.png (rectangle in green) and vehicle_heightmap.png "
                      "(H_veh) into this folder");
  command->add_option("--trimmed", args->trimmed,
                      "write the rectified points inside the rectangle to this PCD");
  command->add_option("--model", args->model,
                      "the vehicle model (the fused walkaround, any scene PCD): register the view "
                      "to the vehicle found in it (paper III-B)");
  CLI::Option* height =
      command
          ->add_option("--head-height", args->head_height,
                       "m; the sensor's height above the ground, as the robot reports it")
          ->needs("--model");
  CLI::Option* tilt = command
                          ->add_option("--head-tilt", args->head_tilt_deg,
                                       "deg; the sensor's pitch, positive looking down")
                          ->needs("--model");
  command->add_option("--head-roll", args->head_roll_deg, "deg; the sensor's roll (default 0)")
      ->needs("--model");
  height->needs(tilt);
  tilt->needs(height);
  command
      ->add_option("--head-report", args->head_report,
                   "read height, pitch and roll from the JSON a capture writes beside each view "
                   "(clouds/VIEW.json)")
      ->needs("--model")
      ->excludes(height)
      ->excludes(tilt);
  command
      ->add_flag("--paper-search", args->paper_search,
                 "use the paper's exhaustive two-stage search instead of the branch and bound")
      ->needs("--model");
  AddConfigOptions(*command, args->config);
  command->callback([args, height, &exit_code] { exit_code = Run(*args, height->count() > 0); });
}

}  // namespace ingress::tools
