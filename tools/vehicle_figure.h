// The figure of `ingress model --figure`: the vehicle's top view above its left side view, parts
// filled with their label colours and outlined in black, so a person can see that every part sits
// where it should.
#ifndef INGRESS_TOOLS_VEHICLE_FIGURE_H_
#define INGRESS_TOOLS_VEHICLE_FIGURE_H_

#include <string>

#include "core/result.h"
#include "models/vehicle_geometry.h"
#include "models/vehicle_truth.h"

namespace ingress::tools {

// With `truth`, its parts are drawn over the views in cyan (footprint, floor, seat cushion,
// dashboard face, steering wheel, pedals): what `ingress model import` writes so a user can see
// that the labels sit on the geometry they name. The default 2.5 mm a pixel draws a 2.8 m cart
// about 1100 px wide and its 8 cm pedal pads 32 px.
Status WriteVehicleFigure(const models::VehicleModel& model, const std::string& path,
                          double pixel_size = 0.0025, const models::VehicleTruth* truth = nullptr);

}  // namespace ingress::tools

#endif  // INGRESS_TOOLS_VEHICLE_FIGURE_H_
