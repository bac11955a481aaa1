// What a second viewpoint beside a depth camera cannot see: a stereo pair's other imager, or a
// structured-light projector. Both sit `offset` along the camera's optical +x (its image rows), so
// a point at column u and depth z appears there at u' = u + 0.5 - f offset / z, and a point is
// hidden from the second viewpoint exactly when a point to its right in the camera's image lands
// left of it there (the ordering constraint): sweeping each row from the right with the smallest
// u' seen so far finds every such point in one pass.
#ifndef INGRESS_SENSORS_SIM_OFFSET_VIEW_H_
#define INGRESS_SENSORS_SIM_OFFSET_VIEW_H_

#include <vector>

namespace ingress::sensors_sim {

// Per pixel of a row-major width x height depth image (NaN: nothing), whether a viewpoint at
// `offset` metres along the optical +x cannot see it. `focal` in pixels.
std::vector<bool> HiddenFromOffsetView(int width, int height, double focal, double offset,
                                       const std::vector<float>& depth);

}  // namespace ingress::sensors_sim

#endif  // INGRESS_SENSORS_SIM_OFFSET_VIEW_H_
