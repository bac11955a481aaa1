#include "tools/catalog_config.h"

namespace ingress::tools {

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

Result<perception::Config> CatalogDefaultConfig() {
  Result<std::vector<models::CatalogEntry>> catalog =
      models::LoadCatalog(models::DefaultCatalogDirectory());
  if (!catalog.ok()) return catalog.error();
  perception::Config config;
  ApplyCatalogBounds(models::ComputeBounds(catalog.value()), config);
  return config;
}

}  // namespace ingress::tools
