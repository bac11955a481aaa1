// The figure of `ingress model --figure`: the vehicle's top view above its left side view, parts
// filled with their label colours and outlined in black, so a person can see that every part sits
// where it should.
#ifndef INGRESS_TOOLS_VEHICLE_FIGURE_H_
#define INGRESS_TOOLS_VEHICLE_FIGURE_H_

#include <string>

#include "core/result.h"
#include "models/vehicle_geometry.h"

namespace ingress::tools {

Status WriteVehicleFigure(const models::VehicleModel& model, const std::string& path,
                          double pixel_size = 0.005);

}  // namespace ingress::tools

#endif  // INGRESS_TOOLS_VEHICLE_FIGURE_H_
