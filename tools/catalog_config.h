// The configuration the tools start from: perception's defaults (the paper's values) with the
// dimension bounds learned from the vehicle catalog (paper III-A), which perception itself cannot
// know because it never includes models/.
#ifndef INGRESS_TOOLS_CATALOG_CONFIG_H_
#define INGRESS_TOOLS_CATALOG_CONFIG_H_

#include "core/result.h"
#include "models/catalog.h"
#include "perception/config.h"

namespace ingress::tools {

// Sets the vehicle rectangle bounds (length, width, length/width) and the steering-wheel radius
// bounds from `bounds`. The floor-height slice keeps the paper's [0.15, 0.40] m, which contains
// every catalog floor (tested), because most catalog floor heights are estimates.
void ApplyCatalogBounds(const models::DimensionBounds& bounds, perception::Config& config);

// perception::Config{} with the bounds of the default catalog applied.
Result<perception::Config> CatalogDefaultConfig();

}  // namespace ingress::tools

#endif  // INGRESS_TOOLS_CATALOG_CONFIG_H_
