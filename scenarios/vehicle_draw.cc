#include "scenarios/vehicle_draw.h"

#include <algorithm>
#include <cmath>
#include <random>

#include "models/vehicle_features.h"

namespace ingress::scenarios {
namespace {

double DrawValue(const ValueDraw& draw, std::mt19937_64& rng) {
  const double unit = std::uniform_real_distribution<double>(0, 1)(rng);
  if (!draw.whole) return draw.range.min + unit * (draw.range.max - draw.range.min);
  const double count = draw.range.max - draw.range.min + 1;
  return draw.range.min + std::min(count - 1, std::floor(unit * count));
}

}  // namespace

Result<models::VehicleSpec> DrawVehicle(const models::VehicleSpec& spec,
                                        const std::vector<ValueDraw>& figures,
                                        const std::vector<ValueDraw>& features,
                                        std::uint64_t seed) {
  if (figures.empty() && features.empty()) return spec;
  std::mt19937_64 rng(seed);
  Error last;
  for (int attempt = 0; attempt < kMaxVehicleDraws; ++attempt) {
    models::VehicleSpec drawn = spec;
    for (const ValueDraw& draw : figures) {
      models::SetFigureValue(drawn, draw.key, DrawValue(draw, rng));
    }
    for (const ValueDraw& draw : features) {
      const bool on = std::uniform_real_distribution<double>(0, 1)(rng) < draw.probability;
      const double value = DrawValue(draw, rng);
      models::SetFeatureValue(drawn.features, draw.key, on ? value : 0);
    }
    models::DropOrphanFeatures(drawn);
    const Status geometry = models::CheckGeometry(drawn);
    if (geometry.ok()) return drawn;
    last = geometry.error();
  }
  return Error{"figures/features", "no valid " + spec.name + " in " +
                                       std::to_string(kMaxVehicleDraws) +
                                       " draws; the last broke " + last.where + ": " + last.what};
}

}  // namespace ingress::scenarios
