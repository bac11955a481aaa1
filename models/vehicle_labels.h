// labels.yaml: the ground truth of an imported vehicle (a URDF or MJCF model the catalog does not
// make), and how its model file maps onto ingress's vehicle frame. The format is documented with
// an example in models/example_labels.yaml.
//
// Every coordinate in the file is in metres, in REP-103 axes (+x forward, +y left, +z up), with
// the model file's origin: that is, after `scale` and the axis correction, before the import moves
// the origin onto the ground under the footprint's centre. Angles are in degrees.
#ifndef INGRESS_MODELS_VEHICLE_LABELS_H_
#define INGRESS_MODELS_VEHICLE_LABELS_H_

#include <Eigen/Core>
#include <map>
#include <optional>
#include <string>

#include "core/result.h"
#include "models/part_label.h"
#include "models/vehicle_truth.h"

namespace ingress::models {

struct VehicleLabels {
  std::string source;   // the labels file
  std::string vehicle;  // the name scenes and reports use
  std::string model;    // the model file, resolved against the labels file's folder; "" if none
  // Model units to metres, and the rotation taking the model's axes to REP-103 (from up_axis and
  // forward_axis, each one of +x -x +y -y +z -z).
  double scale = 1;
  Eigen::Matrix3d vehicle_from_model_axes = Eigen::Matrix3d::Identity();
  DriveSide drive = DriveSide::kLeft;
  std::optional<GroundRectangle> footprint;  // computed from the geometry when not given
  // The functional parts (footprint, vehicle name and world pose are not used from here).
  VehicleTruth parts;
  // Which link, geom or mesh of the model is which part (names as in the model file).
  std::map<std::string, PartLabel> part_of;
};

// Reads and checks a labels file: every field named with its path when it is missing, of the
// wrong type, not finite or out of range (sizes in (0, 20] m, angles as documented).
Result<VehicleLabels> LoadLabelsFile(const std::string& path);

}  // namespace ingress::models

#endif  // INGRESS_MODELS_VEHICLE_LABELS_H_
