#include "perception/pedals.h"

#include <algorithm>
#include <cmath>

#include "perception/internal/cabin_profile.h"

namespace ingress::perception {
PedalsEstimate FindPedals(const Heightmap& top, const FloorEstimate& floor,
                          std::optional<double> wheel_y, const PartsConfig& config) {
  PedalsEstimate out;
  if (floor.status != PartStatus::kFound) {
    out.reason = "needs the floor";
    return out;
  }
  const double reach = config.pedal_lateral_reach;
  for (const FloorImpingement& i : floor.impingements) {
    const double y = (i.box.min.y() + i.box.max.y()) / 2;
    if (i.box.max.x() >= floor.rectangle.x_max - config.pedal_zone &&
        i.box.max.z() - floor.height <= config.pedal_height_max &&
        (!wheel_y || std::abs(y - *wheel_y) <= reach)) {
      out.pedals.push_back(i.box);
    }
  }
  std::sort(out.pedals.begin(), out.pedals.end(),
            [](const PartBox& a, const PartBox& b) { return a.min.y() < b.min.y(); });
  out.status = out.pedals.empty() ? PartStatus::kNoEvidence : PartStatus::kFound;
  if (!out.pedals.empty()) {
    const PartRectangle& r = floor.rectangle;
    const double y0 = wheel_y ? std::max(r.y_min, *wheel_y - reach) : r.y_min;
    const double y1 = wheel_y ? std::min(r.y_max, *wheel_y + reach) : r.y_max;
    out.confidence =
        ShareOfCells(top, r.x_max - config.pedal_zone, r.x_max, y0, y1, [](float) { return true; });
  }
  if (out.pedals.empty()) {
    out.reason = wheel_y ? "no impingement at the floor's front edge under the wheel"
                         : "no impingement at the floor's front edge";
  }
  return out;
}

}  // namespace ingress::perception
