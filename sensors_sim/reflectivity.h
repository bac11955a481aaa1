// Diffuse reflectivity (0-1) of what a laser hits, by part, for the simulated lidars' intensity
// and their range limits. Heuristic (dark rubber, mid paint and vinyl, grey ground): the meshes
// carry no material, so only the contrast between parts is meant.
#ifndef INGRESS_SENSORS_SIM_REFLECTIVITY_H_
#define INGRESS_SENSORS_SIM_REFLECTIVITY_H_

#include "models/part_label.h"

namespace ingress::sensors_sim {

inline double DiffuseReflectivity(models::PartLabel label) {
  switch (label) {
    case models::PartLabel::kWheel:
      return 0.1;
    case models::PartLabel::kGround:
      return 0.3;
    case models::PartLabel::kSeatCushion:
    case models::PartLabel::kSeatBack:
      return 0.35;
    case models::PartLabel::kSteeringRim:
    case models::PartLabel::kSteeringSpoke:
    case models::PartLabel::kSteeringHub:
      return 0.2;
    default:
      return 0.5;
  }
}

}  // namespace ingress::sensors_sim

#endif  // INGRESS_SENSORS_SIM_REFLECTIVITY_H_
