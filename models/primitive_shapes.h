// The primitives the parametric builder composes (models/vehicle_geometry.h): boxes, rods and
// tilted panels in the vehicle frame.
#ifndef INGRESS_MODELS_PRIMITIVE_SHAPES_H_
#define INGRESS_MODELS_PRIMITIVE_SHAPES_H_

#include <Eigen/Geometry>

#include "models/vehicle_geometry.h"

namespace ingress::models {

// The axis-aligned box.
Primitive BoxShape(const Eigen::AlignedBox3d& box);

// A capsule or cylinder along the segment a -> b.
Primitive RodShape(Shape shape, const Eigen::Vector3d& a, const Eigen::Vector3d& b, double radius);

// A panel x in [x0, x1], |y - y_centre| <= width / 2, `thickness` thick under its top, whose top
// passes through height `z_mid` at x = (x0 + x1) / 2 and rises by `rise_per_metre` toward +x.
Primitive SlopedPanel(double x0, double x1, double y_centre, double width, double z_mid,
                      double thickness, double rise_per_metre);

}  // namespace ingress::models

#endif  // INGRESS_MODELS_PRIMITIVE_SHAPES_H_
