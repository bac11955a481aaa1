#include "models/spec_jitter.h"

#include <cmath>
#include <random>
#include <string>

namespace ingress::models {
namespace {

// Enough that a spec with room to vary finds a valid draw; bounded so a spec at its limits fails
// quickly instead of looping.
constexpr int kMaxDraws = 200;

}  // namespace

Result<VehicleSpec> JitterSpec(const VehicleSpec& spec, double fraction, std::uint64_t seed) {
  if (!(fraction >= 0 && fraction <= kMaxJitterFraction)) {
    return Error{"jitter", "fraction " + std::to_string(fraction) + " is outside [0, " +
                               std::to_string(kMaxJitterFraction) + "]"};
  }
  if (fraction == 0) return spec;
  // std::mt19937_64 and uniform_real_distribution's use of it are fixed by the standard library's
  // implementation; libstdc++ gives the same sequence on every machine this runs on.
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> factor(1 - fraction, 1 + fraction);
  for (int draw = 0; draw < kMaxDraws; ++draw) {
    VehicleSpec jittered = spec;
    for (const FigureInfo& figure : ListFigures()) {
      const double scale = factor(rng);  // drawn for counts too, so each draw uses the same count
      if (figure.kind == "count") continue;
      SetFigureValue(jittered, figure.key, FigureValue(spec, figure.key) * scale);
    }
    if (CheckGeometry(jittered).ok()) return jittered;
  }
  return Error{"jitter", "no valid vehicle within +-" + std::to_string(fraction) + " of " +
                             spec.name + " after " + std::to_string(kMaxDraws) + " draws"};
}

}  // namespace ingress::models
