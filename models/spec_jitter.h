// Random variations of a vehicle, for randomized scenes: every length and angle of the spec
// scaled by an independent factor in [1 - fraction, 1 + fraction]; counts (spokes, pedals) kept.
// Draws that break CheckGeometry are redrawn, so every jittered spec is a valid vehicle.
#ifndef INGRESS_MODELS_SPEC_JITTER_H_
#define INGRESS_MODELS_SPEC_JITTER_H_

#include <cstdint>

#include "core/result.h"
#include "models/vehicle_spec.h"

namespace ingress::models {

inline constexpr double kMaxJitterFraction = 0.2;

// The same spec, fraction and seed always give the same result. Fails for a fraction outside
// [0, kMaxJitterFraction] or when no valid draw is found (a spec already at its limits).
Result<VehicleSpec> JitterSpec(const VehicleSpec& spec, double fraction, std::uint64_t seed);

}  // namespace ingress::models

#endif  // INGRESS_MODELS_SPEC_JITTER_H_
