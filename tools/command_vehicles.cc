// ingress vehicles: the catalog, its key dimensions and where each figure came from.
#include <CLI/CLI.hpp>
#include <cstdio>
#include <iostream>
#include <memory>
#include <string>

#include "models/catalog.h"
#include "tools/commands.h"
#include "tools/config_options.h"
#include "tools/exit_codes.h"

namespace ingress::tools {
namespace {

struct VehiclesArgs {
  std::string catalog = models::DefaultCatalogDirectory();
  bool bounds = false;
};

// "2.743" for a published figure, "2.743*" for an estimated one.
std::string Figure(const models::CatalogEntry& entry, const std::string& key, double scale = 1) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.3f%s", models::FigureValue(entry.spec, key) * scale,
                entry.provenance.at(key).estimated ? "*" : "");
  return buffer;
}

int Run(const VehiclesArgs& args) {
  auto catalog = models::LoadCatalog(args.catalog);
  if (!catalog.ok()) {
    PrintError(catalog.error().Message());
    return kExitFailure;
  }
  std::printf("%-20s %-9s %-9s %-9s %-9s %-9s %-9s %s\n", "name", "length", "width", "wheelbase",
              "floor_z", "wheel_d", "published", "display name");
  for (const models::CatalogEntry& entry : catalog.value()) {
    int published = 0;
    for (const auto& [key, provenance] : entry.provenance) published += !provenance.estimated;
    const std::string count =
        std::to_string(published) + "/" + std::to_string(entry.provenance.size());
    std::printf("%-20s %-9s %-9s %-9s %-9s %-9s %-9s %s\n", entry.spec.name.c_str(),
                Figure(entry, "length").c_str(), Figure(entry, "width").c_str(),
                Figure(entry, "wheelbase").c_str(), Figure(entry, "floor_height").c_str(),
                Figure(entry, "steering_wheel_diameter").c_str(), count.c_str(),
                entry.spec.display_name.c_str());
  }
  std::printf(
      "metres; * = estimated (see the catalog file for the basis); published = figures "
      "with a source\n");
  if (args.bounds) {
    const models::DimensionBounds b = models::ComputeBounds(catalog.value());
    std::printf(
        "\nbounds (catalog min x 0.9, max x 1.1; paper III-A):\n"
        "  length:       [%.4f, %.4f] m\n  width:        [%.4f, %.4f] m\n"
        "  length/width: [%.4f, %.4f]\n  floor height: [%.4f, %.4f] m\n"
        "  wheel radius: [%.4f, %.4f] m\n",
        b.length.min, b.length.max, b.width.min, b.width.max, b.aspect.min, b.aspect.max,
        b.floor_height.min, b.floor_height.max, b.wheel_radius.min, b.wheel_radius.max);
  }
  return kExitOk;
}

}  // namespace

void AddVehiclesCommand(CLI::App& app, int& exit_code) {
  auto args = std::make_shared<VehiclesArgs>();
  CLI::App* command = app.add_subcommand(
      "vehicles", "list the vehicle catalog with key dimensions (* marks estimated figures)");
  command->add_option("--catalog", args->catalog, "catalog folder")->capture_default_str();
  command->add_flag("--bounds", args->bounds,
                    "also print the dimension bounds learned from the catalog");
  command->callback([args, &exit_code] { exit_code = Run(*args); });
}

}  // namespace ingress::tools
