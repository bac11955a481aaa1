// A ground (or floor) plane as the perception reports it.
#ifndef INGRESS_PERCEPTION_GROUND_PLANE_H_
#define INGRESS_PERCEPTION_GROUND_PLANE_H_

#include <Eigen/Core>

namespace ingress::perception {

// The plane n . p + d = 0 with the unit normal n pointing up (away from the ground's underside).
struct GroundPlane {
  Eigen::Vector3d normal = Eigen::Vector3d::UnitZ();
  double offset = 0;
  double Distance(const Eigen::Vector3d& p) const { return normal.dot(p) + offset; }
  // The plane's height above (x, y); the normal is near vertical wherever this is used.
  double HeightAt(double x, double y) const {
    return -(offset + normal.x() * x + normal.y() * y) / normal.z();
  }
};

}  // namespace ingress::perception

#endif  // INGRESS_PERCEPTION_GROUND_PLANE_H_
