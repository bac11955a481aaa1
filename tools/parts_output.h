// The parts half of `ingress perceive`: perception::VehicleParts as JSON, and the
// paper's Fig. 10 (floor cells: floor green, everything else red, no data white, the floor
// rectangle blue) and Fig. 11 (the wheel-height slice in grey, no data red, the wheel's ellipse
// and its rectangle blue) as PNG.
#ifndef INGRESS_TOOLS_PARTS_OUTPUT_H_
#define INGRESS_TOOLS_PARTS_OUTPUT_H_

#include <nlohmann/json.hpp>
#include <string>

#include "core/result.h"
#include "perception/vehicle_parts.h"

namespace ingress::tools {

nlohmann::json PartsJson(const perception::VehicleParts& parts);

// Writes floor.png and steering_wheel.png into `folder` (which must exist); a part without its
// raster (not searched) gets no figure.
Status WritePartsFigures(const perception::VehicleParts& parts, double max_height,
                         const std::string& folder);

}  // namespace ingress::tools

#endif  // INGRESS_TOOLS_PARTS_OUTPUT_H_
