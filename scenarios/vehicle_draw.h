// A scene's vehicle drawn from the scenario (issue 31): the catalog figures it draws anew
// (`figures:`) and the real-vehicle features (`features:`, models/vehicle_features.h) applied to
// the jittered spec.
#ifndef INGRESS_SCENARIOS_VEHICLE_DRAW_H_
#define INGRESS_SCENARIOS_VEHICLE_DRAW_H_

#include <cstdint>
#include <vector>

#include "core/result.h"
#include "models/vehicle_spec.h"
#include "scenarios/scenario.h"

namespace ingress::scenarios {

inline constexpr int kMaxVehicleDraws = 200;

// Every draw is made in a fixed order whether it is used or not, so one option's probability does
// not move the others' values. Options whose parent is off are cleared (DropOrphanFeatures); a
// draw that breaks models::CheckGeometry is drawn again, up to kMaxVehicleDraws times, and then is
// an error naming the last reason. The same inputs always give the same vehicle.
Result<models::VehicleSpec> DrawVehicle(const models::VehicleSpec& spec,
                                        const std::vector<ValueDraw>& figures,
                                        const std::vector<ValueDraw>& features, std::uint64_t seed);

}  // namespace ingress::scenarios

#endif  // INGRESS_SCENARIOS_VEHICLE_DRAW_H_
