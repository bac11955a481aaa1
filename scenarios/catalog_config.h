// The configuration the tools start from: perception's defaults (the paper's values) with the
// dimension bounds learned from the vehicle catalog (paper III-A), which perception itself cannot
// know because it never includes models/.
#ifndef INGRESS_SCENARIOS_CATALOG_CONFIG_H_
#define INGRESS_SCENARIOS_CATALOG_CONFIG_H_

#include <cstdint>
#include <string>
#include <vector>

#include "core/result.h"
#include "models/catalog.h"
#include "models/vehicle_geometry.h"
#include "models/vehicle_truth.h"
#include "perception/config.h"

namespace ingress::scenarios {

// Sets the vehicle rectangle bounds (length, width, length/width) and the steering-wheel radius
// bounds from `bounds`. The floor-height slice keeps its defaults ([0.15, 0.50] m), which contain
// every catalog floor (tested), because most catalog floor heights are estimates.
void ApplyCatalogBounds(const models::DimensionBounds& bounds, perception::Config& config);

// The vehicle a command names: a catalog name, or a path to a vehicle .yaml file (anything with a
// '/' or ending in .yaml), with right-hand drive forced when asked and jittered by `jitter` with
// `seed` (models::JitterSpec).
Result<models::VehicleSpec> ResolveVehicleSpec(const std::string& name_or_file,
                                               const std::string& catalog_directory,
                                               bool right_hand_drive, double jitter,
                                               std::uint64_t seed);

// A scene's vehicle and its truth: a catalog vehicle or vehicle .yaml file made parametric (as
// ResolveVehicleSpec), or a URDF or MJCF model file (.urdf, .xml, .mjcf) imported with its labels
// (models/vehicle_import.h): STEM.labels.yaml beside it when there is one, else labels.yaml in
// its folder. An imported vehicle is used as it is: jitter and forced drive do not apply.
struct SceneVehicle {
  models::VehicleModel model;
  models::VehicleTruth truth;
};
Result<SceneVehicle> ResolveSceneVehicle(const std::string& name_or_file,
                                         const std::string& catalog_directory,
                                         bool right_hand_drive, double jitter, std::uint64_t seed);
// Whether a vehicles: entry names a model file to import, and the labels file it is read with.
bool IsModelFile(const std::string& path);
std::string LabelsFileFor(const std::string& model_path);

// perception::Config{} with the bounds of the default catalog applied.
Result<perception::Config> CatalogDefaultConfig();

// The catalog's vehicle names in `directory`, sorted: what a scenario's "random" draws from.
Result<std::vector<std::string>> CatalogVehicleNames(const std::string& directory);

}  // namespace ingress::scenarios

#endif  // INGRESS_SCENARIOS_CATALOG_CONFIG_H_
