#include "sensors_sim/offset_view.h"

#include <cmath>
#include <cstddef>
#include <limits>

namespace ingress::sensors_sim {

std::vector<bool> HiddenFromOffsetView(int width, int height, double focal, double offset,
                                       const std::vector<float>& depth) {
  std::vector<bool> hidden(depth.size(), false);
  const double fb = focal * offset;
  for (int r = 0; r < height; ++r) {
    double smallest = std::numeric_limits<double>::infinity();
    for (int c = width - 1; c >= 0; --c) {
      const std::size_t i = static_cast<std::size_t>(r) * width + c;
      const float z = depth[i];
      if (std::isnan(z)) continue;
      const double there = c + 0.5 - fb / z;
      if (there > smallest) {
        hidden[i] = true;
      } else {
        smallest = there;
      }
    }
  }
  return hidden;
}

}  // namespace ingress::sensors_sim
