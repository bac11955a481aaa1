// Random clutter around the vehicle: boxes, barrels, walls, people and another vehicle-sized
// block, none overlapping the vehicle (with room to stand) or each other.
#ifndef INGRESS_SIM_CLUTTER_H_
#define INGRESS_SIM_CLUTTER_H_

#include <cstdint>
#include <vector>

#include "core/result.h"
#include "models/mjcf.h"
#include "models/vehicle_truth.h"
#include "sim/sim_world.h"

namespace ingress::sim {

enum class ClutterKind { kBox, kBarrel, kWall, kPerson, kVehicleBlock };
inline constexpr ClutterKind kAllClutterKinds[] = {ClutterKind::kBox, ClutterKind::kBarrel,
                                                   ClutterKind::kWall, ClutterKind::kPerson,
                                                   ClutterKind::kVehicleBlock};

struct ClutterRequest {
  int count = 0;
  std::vector<ClutterKind> kinds = {std::begin(kAllClutterKinds), std::end(kAllClutterKinds)};
  double clearance = 1.0;     // m kept free around the vehicle's footprint (room for the robot)
  double max_distance = 8.0;  // m from the footprint's edge to the far side of an object
  double spacing = 0.3;       // m between objects
};

// The footprint of an object on the ground, as the radius of a circle around its centre.
double ClutterRadius(const ClutterObject& object);

// Places `request.count` objects by rejection sampling; fails, saying how many it placed, when the
// ring around the vehicle has no room for more.
Result<std::vector<ClutterObject>> PlaceClutter(const ClutterRequest& request,
                                                const models::VehicleTruth& truth,
                                                const models::WorldPlacement& placement,
                                                std::uint64_t seed);

}  // namespace ingress::sim

#endif  // INGRESS_SIM_CLUTTER_H_
