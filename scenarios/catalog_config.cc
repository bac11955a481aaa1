#include "scenarios/catalog_config.h"

#include <algorithm>
#include <filesystem>

#include "models/spec_jitter.h"
#include "models/vehicle_import.h"
#include "models/vehicle_labels.h"

namespace ingress::scenarios {

void ApplyCatalogBounds(const models::DimensionBounds& bounds, perception::Config& config) {
  config.vehicle.length_min = bounds.length.min;
  config.vehicle.length_max = bounds.length.max;
  config.vehicle.width_min = bounds.width.min;
  config.vehicle.width_max = bounds.width.max;
  config.vehicle.aspect_min = bounds.aspect.min;
  config.vehicle.aspect_max = bounds.aspect.max;
  config.wheel.radius_min = bounds.wheel_radius.min;
  config.wheel.radius_max = bounds.wheel_radius.max;
}

Result<models::VehicleSpec> ResolveVehicleSpec(const std::string& name_or_file,
                                               const std::string& catalog_directory,
                                               bool right_hand_drive, double jitter,
                                               std::uint64_t seed) {
  const bool is_file =
      name_or_file.find('/') != std::string::npos || name_or_file.ends_with(".yaml");
  auto entry = [&]() -> Result<models::CatalogEntry> {
    if (is_file) return models::LoadVehicleFile(name_or_file);
    auto catalog = models::LoadCatalog(catalog_directory);
    if (!catalog.ok()) return catalog.error();
    return models::FindVehicle(catalog.value(), name_or_file);
  }();
  if (!entry.ok()) return entry.error();
  models::VehicleSpec spec = entry.value().spec;
  if (right_hand_drive) spec.drive = models::DriveSide::kRight;
  return models::JitterSpec(spec, jitter, seed);
}

bool IsModelFile(const std::string& path) {
  return path.ends_with(".urdf") || path.ends_with(".xml") || path.ends_with(".mjcf");
}

std::string LabelsFileFor(const std::string& model_path) {
  const std::filesystem::path model(model_path);
  const std::filesystem::path own = model.parent_path() / (model.stem().string() + ".labels.yaml");
  std::error_code ec;
  if (std::filesystem::is_regular_file(own, ec)) return own.string();
  return (model.parent_path() / "labels.yaml").string();
}

Result<SceneVehicle> ResolveSceneVehicle(const std::string& name_or_file,
                                         const std::string& catalog_directory,
                                         bool right_hand_drive, double jitter, std::uint64_t seed) {
  if (IsModelFile(name_or_file)) {
    auto labels = models::LoadLabelsFile(LabelsFileFor(name_or_file));
    if (!labels.ok()) return labels.error();
    auto imported = models::ImportVehicle(name_or_file, labels.value());
    if (!imported.ok()) return imported.error();
    return SceneVehicle{std::move(imported.value().model), std::move(imported.value().truth)};
  }
  auto spec = ResolveVehicleSpec(name_or_file, catalog_directory, right_hand_drive, jitter, seed);
  if (!spec.ok()) return spec.error();
  return SceneVehicle{models::BuildVehicle(spec.value()), models::ComputeTruth(spec.value())};
}

Result<perception::Config> CatalogDefaultConfig() {
  Result<std::vector<models::CatalogEntry>> catalog =
      models::LoadCatalog(models::DefaultCatalogDirectory());
  if (!catalog.ok()) return catalog.error();
  perception::Config config;
  ApplyCatalogBounds(models::ComputeBounds(catalog.value()), config);
  return config;
}

Result<std::vector<std::string>> CatalogVehicleNames(const std::string& directory) {
  auto catalog = models::LoadCatalog(directory);
  if (!catalog.ok()) return catalog.error();
  std::vector<std::string> names;
  for (const models::CatalogEntry& entry : catalog.value()) names.push_back(entry.spec.name);
  std::sort(names.begin(), names.end());
  return names;
}

}  // namespace ingress::scenarios
