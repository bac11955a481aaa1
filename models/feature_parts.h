// The parts real vehicles add to the parametric template (models/vehicle_features.h): the cage
// and its roof, a grab bar, a column shroud, an instrument hump, gauges, a console, headrests,
// pedal arms, a kick panel, a floor mat, fenders, doors, side nets, a brush guard and things left
// in the cab; and the curved hood's and the fenders' shells.
#ifndef INGRESS_MODELS_FEATURE_PARTS_H_
#define INGRESS_MODELS_FEATURE_PARTS_H_

#include <vector>

#include "models/triangle_mesh.h"
#include "models/vehicle_geometry.h"
#include "models/vehicle_layout.h"

namespace ingress::models {

// Appends the parts of spec.features that stand on the template's parts, which `parts` already
// holds (the pedals' arms hang from the pedals built there).
void AddFeatureParts(const VehicleSpec& spec, const VehicleLayout& layout,
                     std::vector<Part>& parts);

// A smooth hood over x in [x0, x1], |y| <= width / 2 from z0 up to z1: its top falls off toward
// the front and the sides as a stamped panel does, as a closed mesh (top, sides and bottom).
TriangleMesh CurvedHoodMesh(double x0, double x1, double width, double z0, double z1);

// A fender's arch: the half ring of radii inner_radius .. inner_radius + thickness about the axis
// (x_centre, z_centre) parallel to y, over its top half, from y0 to y1, as a closed mesh.
TriangleMesh ArchMesh(double x_centre, double z_centre, double inner_radius, double thickness,
                      double y0, double y1);

}  // namespace ingress::models

#endif  // INGRESS_MODELS_FEATURE_PARTS_H_
