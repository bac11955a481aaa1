// ingress heightmap: the paper's heightmap of a cloud (DESIGN.md step 2), written as PNG.
#include <CLI/CLI.hpp>
#include <iostream>
#include <memory>
#include <string>

#include "perception/cloud_io.h"
#include "perception/heightmap.h"
#include "perception/heightmap_png.h"
#include "perception/internal/summed_area_table.h"
#include "tools/commands.h"
#include "tools/config_options.h"
#include "tools/exit_codes.h"

namespace ingress::tools {
namespace {

struct HeightmapArgs {
  std::string cloud;
  std::string data_png;
  std::string figure_png;
  ConfigOptions config;
};

int Run(const HeightmapArgs& args) {
  perception::Config config;
  int exit_code = kExitOk;
  if (!ResolveConfig(args.config, config, exit_code)) return exit_code;

  auto loaded = perception::ReadPcdXyz(args.cloud);
  if (!loaded.ok()) {
    PrintError(loaded.error().Message());
    return kExitFailure;
  }
  auto built = perception::BuildHeightmap(loaded.value().cloud, config.heightmap);
  if (!built.ok()) {
    PrintError(args.cloud + ": " + built.error().Message());
    return kExitFailure;
  }
  const perception::Heightmap& heightmap = built.value().heightmap;
  if (!args.data_png.empty()) {
    if (Status s = perception::WriteHeightmapPng16(heightmap, args.data_png); !s.ok()) {
      PrintError(s.error().Message());
      return kExitFailure;
    }
  }
  if (!args.figure_png.empty()) {
    if (Status s = perception::WriteHeightmapFigure(heightmap, args.figure_png,
                                                    config.heightmap.figure_max_height);
        !s.ok()) {
      PrintError(s.error().Message());
      return kExitFailure;
    }
  }
  const auto occupied = perception::SummedAreaTable::OccupiedCells(heightmap);
  const auto counts =
      perception::CountOccupancy(occupied, {0, 0, heightmap.cols(), heightmap.rows()});
  std::cout << "cols: " << heightmap.cols() << "\n"
            << "rows: " << heightmap.rows() << "\n"
            << "resolution_m: " << heightmap.resolution() << "\n"
            << "origin_m: [" << heightmap.origin().x() << ", " << heightmap.origin().y() << "]\n"
            << "occupied_cells: " << counts.occupied << "\n"
            << "free_cells: " << counts.free << "\n"
            << "points_used: " << built.value().points_used << "\n"
            << "points_dropped_non_finite: " << loaded.value().dropped_non_finite << "\n";
  return kExitOk;
}

}  // namespace

void AddHeightmapCommand(CLI::App& app, int& exit_code) {
  auto args = std::make_shared<HeightmapArgs>();
  CLI::App* command = app.add_subcommand(
      "heightmap", "build the max-height grid of a cloud (paper III-A) and write it as PNG");
  command->add_option("cloud", args->cloud, "the PCD file (z up, ground at z = 0)")->required();
  command->add_option("--data", args->data_png,
                      "16-bit PNG: height in mm, 0 = no data, geometry in text chunks");
  command->add_option("--figure", args->figure_png,
                      "colour PNG: grey = height (saturating at heightmap.figure_max_height), "
                      "red = no data");
  AddConfigOptions(*command, args->config);
  command->callback([args, &exit_code] { exit_code = Run(*args); });
}

}  // namespace ingress::tools
