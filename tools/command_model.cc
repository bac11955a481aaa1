// ingress model: one vehicle's files: vehicle.urdf, world.xml (MJCF), truth.json, figure.png.
#include <CLI/CLI.hpp>
#include <filesystem>
#include <iostream>
#include <memory>
#include <string>

#include "core/atomic_file.h"
#include "models/catalog.h"
#include "models/mjcf.h"
#include "models/spec_jitter.h"
#include "models/urdf.h"
#include "models/vehicle_geometry.h"
#include "models/vehicle_truth.h"
#include "scenarios/catalog_config.h"
#include "tools/commands.h"
#include "tools/config_options.h"
#include "tools/exit_codes.h"
#include "tools/vehicle_figure.h"

namespace ingress::tools {
namespace {

struct ModelArgs {
  std::string vehicle;
  std::string out;
  std::string catalog = models::DefaultCatalogDirectory();
  std::uint64_t seed = 1;
  double jitter = 0;
  bool right_hand_drive = false;
  bool figure = false;
};

int Run(const ModelArgs& args) {
  auto jittered =
      scenarios::ResolveVehicleSpec(args.vehicle, args.catalog, args.right_hand_drive, args.jitter, args.seed);
  if (!jittered.ok()) {
    PrintError(jittered.error().Message());
    return kExitFailure;
  }
  const models::VehicleModel model = models::BuildVehicle(jittered.value());

  std::error_code ec;
  std::filesystem::create_directories(args.out, ec);
  if (ec) {
    PrintError(args.out + ": cannot create the folder: " + ec.message());
    return kExitFailure;
  }
  const std::filesystem::path out(args.out);
  for (const Status& status :
       {WriteTextFileAtomically((out / "vehicle.urdf").string(), models::VehicleToUrdf(model)),
        WriteTextFileAtomically((out / "world.xml").string(), models::VehicleWorldToMjcf(model)),
        models::WriteTruthFile((out / "truth.json").string(), models::ComputeTruth(model.spec))}) {
    if (!status.ok()) {
      PrintError(status.error().Message());
      return kExitFailure;
    }
  }
  if (args.figure) {
    if (Status status = WriteVehicleFigure(model, (out / "figure.png").string()); !status.ok()) {
      PrintError(status.error().Message());
      return kExitFailure;
    }
  }
  std::cout << "wrote " << (out / "vehicle.urdf").string() << ", world.xml, truth.json"
            << (args.figure ? ", figure.png" : "") << " (" << model.parts.size() << " parts)\n";
  return kExitOk;
}

}  // namespace

void AddModelCommand(CLI::App& app, int& exit_code) {
  auto args = std::make_shared<ModelArgs>();
  CLI::App* command =
      app.add_subcommand("model", "write one vehicle's URDF, MuJoCo world (MJCF) and ground truth");
  command
      ->add_option("vehicle", args->vehicle,
                   "catalog name (see `ingress vehicles`) or a "
                   "vehicle .yaml file")
      ->required();
  command->add_option("--out", args->out, "output folder (created if missing)")->required();
  command->add_option("--seed", args->seed, "seed of the jitter")->capture_default_str();
  command
      ->add_option("--jitter", args->jitter,
                   "scale every dimension by a random factor in [1-F, 1+F]")
      ->check(CLI::Range(0.0, models::kMaxJitterFraction))
      ->capture_default_str();
  command->add_flag("--rhd", args->right_hand_drive, "right-hand drive (steering wheel at -y)");
  command->add_flag("--figure", args->figure, "also write figure.png (top and side views)");
  command->add_option("--catalog", args->catalog, "catalog folder")->capture_default_str();
  command->callback([args, &exit_code] { exit_code = Run(*args); });
}

}  // namespace ingress::tools
