#include "scenarios/catalog_config.h"

#include "models/spec_jitter.h"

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

Result<perception::Config> CatalogDefaultConfig() {
  Result<std::vector<models::CatalogEntry>> catalog =
      models::LoadCatalog(models::DefaultCatalogDirectory());
  if (!catalog.ok()) return catalog.error();
  perception::Config config;
  ApplyCatalogBounds(models::ComputeBounds(catalog.value()), config);
  return config;
}

}  // namespace ingress::scenarios
