// The vehicle catalog: every models/catalog/*.yaml file, and the dimension bounds the paper
// learned from it (III-A: min and max over the set, scaled by 0.9 and 1.1).
#ifndef INGRESS_MODELS_CATALOG_H_
#define INGRESS_MODELS_CATALOG_H_

#include <string>
#include <vector>

#include "core/result.h"
#include "models/vehicle_spec.h"

namespace ingress::models {

// The catalog folder of this source tree (set at build time); INGRESS_CATALOG overrides it.
std::string DefaultCatalogDirectory();

// Reads every *.yaml file in `directory`, sorted by name. The first bad file is the error.
Result<std::vector<CatalogEntry>> LoadCatalog(const std::string& directory);

// One entry by name (the file stem), e.g. "golf_cart".
Result<CatalogEntry> FindVehicle(const std::vector<CatalogEntry>& catalog, const std::string& name);

struct Range {
  double min = 0;
  double max = 0;
};

// Paper III-A: bounds on the vehicle rectangle and the parts, from the catalog's extremes scaled
// down by `low_scale` and up by `high_scale` (0.9 and 1.1 in the paper). The length, width and
// aspect extremes include what the features at their largest add to each vehicle
// (MaxFeatureReach: a brush guard, an open tailgate, a bed wider than the body).
struct DimensionBounds {
  Range length;
  Range width;
  Range aspect;  // length / width
  Range floor_height;
  Range wheel_radius;  // steering wheel
  Range wheel_tilt;    // rad
};

DimensionBounds ComputeBounds(const std::vector<CatalogEntry>& catalog, double low_scale = 0.9,
                              double high_scale = 1.1);

}  // namespace ingress::models

#endif  // INGRESS_MODELS_CATALOG_H_
