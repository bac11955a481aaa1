// ingress perceive: the first perception stage on any scene PCD (paper III-A): ground,
// rectification, the scene heightmap and the vehicle rectangle, printed and written as JSON.
#include <CLI/CLI.hpp>
#include <cmath>
#include <filesystem>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <numbers>
#include <string>

#include "core/atomic_file.h"
#include "perception/cloud_io.h"
#include "perception/heightmap_png.h"
#include "perception/png_image.h"
#include "perception/scene_vehicle.h"
#include "tools/commands.h"
#include "tools/config_options.h"
#include "tools/exit_codes.h"

namespace ingress::tools {
namespace {

constexpr double kDegrees = 180 / std::numbers::pi;

struct PerceiveArgs {
  std::string cloud;
  std::string out;
  std::string figures;
  std::string trimmed;
  ConfigOptions config;
};

nlohmann::json RectangleJson(const perception::VehicleRectangle& r, double score) {
  return {{"x", r.x},           {"y", r.y},         {"theta_deg", r.theta * kDegrees},
          {"length", r.length}, {"width", r.width}, {"score_m2", score}};
}

nlohmann::json ResultJson(const std::string& input, const perception::SceneVehicle& s) {
  nlohmann::json matrix = nlohmann::json::array();
  for (int r = 0; r < 4; ++r) {
    matrix.push_back({s.ground.rectified_from_input.matrix()(r, 0),
                      s.ground.rectified_from_input.matrix()(r, 1),
                      s.ground.rectified_from_input.matrix()(r, 2),
                      s.ground.rectified_from_input.matrix()(r, 3)});
  }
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
            {"points_above_ground", s.ground.above_ground.size()},
            {"rectified_from_input", matrix}}},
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

int Run(const PerceiveArgs& args) {
  perception::Config config;
  int exit_code = kExitOk;
  if (!ResolveConfig(args.config, config, exit_code)) return exit_code;
  auto loaded = perception::ReadPcdXyz(args.cloud);
  if (!loaded.ok()) {
    PrintError(loaded.error().Message());
    return kExitFailure;
  }
  auto found = perception::FindSceneVehicle(loaded.value().cloud, config);
  if (!found.ok()) {
    // The result file says what failed too, so a batch sees why a scene has no vehicle.
    const nlohmann::json failed = {{"format", "ingress.perceive"},
                                   {"version", 1},
                                   {"input", args.cloud},
                                   {"ok", false},
                                   {"error", found.error().Message()}};
    if (!args.out.empty()) (void)WriteTextFileAtomically(args.out, failed.dump(2) + "\n");
    PrintError(args.cloud + ": " + found.error().Message());
    return kExitFailure;
  }
  const perception::SceneVehicle& scene = found.value();
  const std::string text = ResultJson(args.cloud, scene).dump(2) + "\n";
  std::cout << text;
  std::vector<Status> writes;
  if (!args.out.empty()) writes.push_back(WriteTextFileAtomically(args.out, text));
  if (!args.trimmed.empty()) {
    writes.push_back(perception::WritePcd(args.trimmed, scene.vehicle_points));
  }
  if (!args.figures.empty()) {
    std::error_code ec;
    std::filesystem::create_directories(args.figures, ec);
    if (ec) writes.push_back(Error{args.figures, "cannot create the folder: " + ec.message()});
    const double max_height = config.heightmap.figure_max_height;
    writes.push_back(WriteSceneFigure(scene.scene_heightmap, scene.vehicle.rectangle, max_height,
                                      args.figures + "/scene_heightmap.png"));
    writes.push_back(perception::WriteHeightmapFigure(
        scene.vehicle_heightmap, args.figures + "/vehicle_heightmap.png", max_height));
  }
  for (const Status& s : writes) {
    if (!s.ok()) {
      PrintError(s.error().Message());
      return kExitFailure;
    }
  }
  return kExitOk;
}

}  // namespace

void AddPerceiveCommand(CLI::App& app, int& exit_code) {
  auto args = std::make_shared<PerceiveArgs>();
  CLI::App* command = app.add_subcommand(
      "perceive",
      "find the ground, rectify, and find the vehicle rectangle in a scene cloud (paper III-A)");
  command->add_option("cloud", args->cloud, "the scene PCD (metres, +z roughly up)")->required();
  command->add_option("--out", args->out, "also write the JSON result to this file");
  command->add_option("--figures", args->figures,
                      "write scene_heightmap.png (rectangle in green) and vehicle_heightmap.png "
                      "(H_veh) into this folder");
  command->add_option("--trimmed", args->trimmed,
                      "write the rectified points inside the rectangle to this PCD");
  AddConfigOptions(*command, args->config);
  command->callback([args, &exit_code] { exit_code = Run(*args); });
}

}  // namespace ingress::tools
