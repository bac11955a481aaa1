#include "models/primitive_shapes.h"

#include <cmath>

namespace ingress::models {

using Eigen::Vector3d;

Primitive BoxShape(const Eigen::AlignedBox3d& box) {
  Primitive p;
  p.shape = Shape::kBox;
  p.pose = Eigen::Translation3d(box.center()) * Eigen::Isometry3d::Identity();
  p.half_size = box.sizes() / 2;
  return p;
}

Primitive RodShape(Shape shape, const Vector3d& a, const Vector3d& b, double radius) {
  Primitive p;
  p.shape = shape;
  const Vector3d axis = b - a;
  p.pose = Eigen::Translation3d((a + b) / 2) *
           Eigen::Quaterniond::FromTwoVectors(Vector3d::UnitZ(), axis.normalized());
  p.half_size = {radius, radius, axis.norm() / 2};
  return p;
}

Primitive SlopedPanel(double x0, double x1, double y_centre, double width, double z_mid,
                      double thickness, double rise_per_metre) {
  // Turned about y by -atan(rise): local +x then climbs toward +x. The panel's length along its
  // slope is the run over the cosine, so its ends stand over x0 and x1.
  const double angle = std::atan(rise_per_metre);
  Primitive p;
  p.shape = Shape::kBox;
  p.pose = Eigen::Translation3d((x0 + x1) / 2, y_centre, z_mid) *
           Eigen::AngleAxisd(-angle, Vector3d::UnitY()) *
           Eigen::Translation3d(0, 0, -thickness / 2);
  p.half_size = {(x1 - x0) / 2 / std::cos(angle), width / 2, thickness / 2};
  return p;
}

}  // namespace ingress::models
