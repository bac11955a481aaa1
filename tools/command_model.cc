// ingress model: one vehicle's files: vehicle.urdf, world.xml (MJCF), truth.json, figure.png;
// with --as-mesh the vehicle as triangle meshes with a labels file; `ingress model import` reads
// such a mesh vehicle (a user's own URDF or MJCF with labels.yaml) and writes the same files.
#include <CLI/CLI.hpp>
#include <filesystem>
#include <iostream>
#include <memory>
#include <string>

#include "core/atomic_file.h"
#include "models/catalog.h"
#include "models/mesh_export.h"
#include "models/mjcf.h"
#include "models/spec_jitter.h"
#include "models/urdf.h"
#include "models/vehicle_geometry.h"
#include "models/vehicle_import.h"
#include "models/vehicle_labels.h"
#include "models/vehicle_truth.h"
#include "scenarios/catalog_config.h"
#include "scenarios/scenario.h"
#include "scenarios/scene_capture.h"
#include "scenarios/scene_plan.h"
#include "sim/sim_world.h"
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
  bool as_mesh = false;
  std::string scenario;  // with `scene`: the vehicle that scene of the scenario builds
  int scene = 0;
};

struct ImportArgs {
  std::string model;
  std::string labels;
  std::string out;
};

// The vehicle's files in `out`: vehicle.urdf, world.xml and the meshes they name, truth.json,
// and when `figure` figure.png with the truth drawn over the geometry.
int WriteVehicleFiles(const models::VehicleModel& model, const models::VehicleTruth& truth,
                      const std::string& out_folder, bool figure) {
  std::error_code ec;
  std::filesystem::create_directories(out_folder, ec);
  if (ec) {
    PrintError(out_folder + ": cannot create the folder: " + ec.message());
    return kExitFailure;
  }
  const std::filesystem::path out(out_folder);
  for (const Status& status :
       {models::WriteMeshFiles(model, out_folder),
        WriteTextFileAtomically((out / "vehicle.urdf").string(), models::VehicleToUrdf(model)),
        WriteTextFileAtomically((out / "world.xml").string(), models::VehicleWorldToMjcf(model)),
        models::WriteTruthFile((out / "truth.json").string(), truth)}) {
    if (!status.ok()) {
      PrintError(status.error().Message());
      return kExitFailure;
    }
  }
  if (figure) {
    if (Status status = WriteVehicleFigure(model, (out / "figure.png").string(), 0.0025, &truth);
        !status.ok()) {
      PrintError(status.error().Message());
      return kExitFailure;
    }
  }
  return kExitOk;
}

// The vehicle scene `args.scene` of `args.scenario` builds: its jitter, figures and features.
Result<models::VehicleModel> ScenarioVehicle(const ModelArgs& args) {
  auto scenario = scenarios::LoadScenario(args.scenario);
  if (!scenario.ok()) return scenario.error();
  if (args.scene < 0 || args.scene >= scenario.value().count) {
    return Error{"--scene", std::to_string(args.scene) + " is not a scene of " + args.scenario +
                                " (0 to " + std::to_string(scenario.value().count - 1) + ")"};
  }
  auto names = scenarios::CatalogVehicleNames(args.catalog);
  if (!names.ok()) return names.error();
  const scenarios::ScenePlan plan =
      scenarios::PlanScene(scenario.value(), args.scene, names.value());
  auto vehicle = scenarios::PlannedVehicle(plan, args.catalog);
  if (!vehicle.ok()) return vehicle.error();
  return std::move(vehicle).value().model;
}

int Run(const ModelArgs& args) {
  if (args.scenario.empty() == args.vehicle.empty()) {
    PrintError("name a vehicle (catalog name or .yaml file) or --scenario FILE --scene N");
    return kExitUsage;
  }
  Result<models::VehicleModel> built = [&]() -> Result<models::VehicleModel> {
    if (!args.scenario.empty()) return ScenarioVehicle(args);
    auto jittered = scenarios::ResolveVehicleSpec(args.vehicle, args.catalog, args.right_hand_drive,
                                                  args.jitter, args.seed);
    if (!jittered.ok()) return jittered.error();
    return models::BuildVehicle(jittered.value());
  }();
  if (!built.ok()) {
    PrintError(built.error().Message());
    return kExitFailure;
  }
  models::VehicleModel model = std::move(built).value();
  if (args.as_mesh) model = models::TriangulatedVehicle(model);
  const models::VehicleTruth truth = models::ComputeTruth(model.spec);
  if (const int code = WriteVehicleFiles(model, truth, args.out, args.figure); code != kExitOk) {
    return code;
  }
  const std::filesystem::path out(args.out);
  if (args.as_mesh) {
    if (Status status = WriteTextFileAtomically((out / "labels.yaml").string(),
                                                models::LabelsYaml(truth, model, "vehicle.urdf"));
        !status.ok()) {
      PrintError(status.error().Message());
      return kExitFailure;
    }
  }
  std::cout << "wrote " << (out / "vehicle.urdf").string() << ", world.xml, truth.json"
            << (args.as_mesh ? ", labels.yaml, meshes/" : "") << (args.figure ? ", figure.png" : "")
            << " (" << model.parts.size() << " parts)\n";
  return kExitOk;
}

int RunImport(const ImportArgs& args) {
  auto labels = models::LoadLabelsFile(args.labels);
  if (!labels.ok()) {
    PrintError(labels.error().Message());
    return kExitFailure;
  }
  const std::string model = args.model.empty() ? labels.value().model : args.model;
  if (model.empty()) {
    PrintError(args.labels + ": names no model: give the model file, or `model:` in the labels");
    return kExitUsage;
  }
  auto imported = models::ImportVehicle(model, labels.value());
  if (!imported.ok()) {
    PrintError(imported.error().Message());
    return kExitFailure;
  }
  const models::ImportedVehicle& vehicle = imported.value();
  // MuJoCo must compile it, and the laser's BVH must hold it, as a scene will.
  sim::SceneDescription scene;
  scene.vehicle = vehicle.model;
  auto world = sim::SimWorld::Create(scene);
  if (!world.ok()) {
    PrintError(model + ": " + world.error().Message());
    return kExitFailure;
  }
  if (const int code = WriteVehicleFiles(vehicle.model, vehicle.truth, args.out, true);
      code != kExitOk) {
    return code;
  }
  const auto& f = vehicle.truth.footprint;
  std::printf("imported %s: %zu parts, %zu triangles; footprint %.3f x %.3f m (%s)\n",
              labels.value().vehicle.c_str(), vehicle.model.parts.size(), vehicle.triangles,
              f.length, f.width,
              vehicle.footprint_from_geometry ? "the model's bounding box" : "from the labels");
  std::printf("origin moved by (%.3f, %.3f, %.3f) m to the ground under the footprint centre\n",
              vehicle.origin_shift.x(), vehicle.origin_shift.y(), vehicle.origin_shift.z());
  for (const std::string& piece : vehicle.unlabelled) {
    std::printf("note: %s has no label; imported as body\n", piece.c_str());
  }
  std::printf("wrote %s: vehicle.urdf, world.xml, meshes/, truth.json, figure.png\n",
              args.out.c_str());
  return kExitOk;
}

}  // namespace

void AddModelCommand(CLI::App& app, int& exit_code) {
  auto args = std::make_shared<ModelArgs>();
  CLI::App* command =
      app.add_subcommand("model", "write one vehicle's URDF, MuJoCo world (MJCF) and ground truth");
  command->add_option("vehicle", args->vehicle,
                      "catalog name (see `ingress vehicles`) or a vehicle .yaml file");
  command->add_option("--out", args->out, "output folder (created if missing)");
  command->add_option("--seed", args->seed, "seed of the jitter")->capture_default_str();
  command
      ->add_option("--jitter", args->jitter,
                   "scale every dimension by a random factor in [1-F, 1+F]")
      ->check(CLI::Range(0.0, models::kMaxJitterFraction))
      ->capture_default_str();
  command->add_flag("--rhd", args->right_hand_drive, "right-hand drive (steering wheel at -y)");
  command->add_flag("--figure", args->figure, "also write figure.png (top and side views)");
  command->add_flag("--as-mesh", args->as_mesh,
                    "write the vehicle as triangle meshes (meshes/*.stl) with labels.yaml: a "
                    "mesh vehicle `ingress model import` reads");
  command->add_option("--catalog", args->catalog, "catalog folder")->capture_default_str();
  command->add_option("--scenario", args->scenario,
                      "build the vehicle a scene of this scenario builds (with --scene): its "
                      "jitter, drawn figures and features");
  command->add_option("--scene", args->scene, "the scene's index (with --scenario)")
      ->capture_default_str();

  auto import_args = std::make_shared<ImportArgs>();
  CLI::App* import_command = command->add_subcommand(
      "import", "check a URDF or MJCF vehicle with its labels.yaml and write its scene files");
  import_command->add_option(
      "file", import_args->model,
      "the model: .urdf, or MJCF as .xml or .mjcf (default: the labels' model:)");
  import_command->add_option("--labels", import_args->labels, "the part-label file (labels.yaml)")
      ->required();
  import_command->add_option("--out", import_args->out, "output folder (created if missing)")
      ->required();
  import_command->callback([import_args, &exit_code] { exit_code = RunImport(*import_args); });

  command->callback([args, import_command, &exit_code] {
    if (import_command->parsed()) return;  // `ingress model import ...` ran its own callback
    if ((args->vehicle.empty() && args->scenario.empty()) || args->out.empty()) {
      PrintError(
          "model: needs a vehicle (or --scenario FILE --scene N) and --out (or `ingress model "
          "import`; see --help)");
      exit_code = kExitUsage;
      return;
    }
    exit_code = Run(*args);
  });
}

}  // namespace ingress::tools
