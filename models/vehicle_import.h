// Bring your own vehicle: a URDF or MJCF model with mesh (STL, OBJ) or primitive geometry and a
// labels file (models/vehicle_labels.h) become a VehicleModel of triangle meshes in the vehicle
// frame and its VehicleTruth, which the simulator and the grading use as they use a catalog
// vehicle's.
//
// The model's geometry is scaled and its axes turned to REP-103 as the labels say, then the
// origin is moved onto the ground under the footprint's centre (the lowest vertex at z = 0); the
// labels move with it. MJCF is read for what vehicle models use: <compiler meshdir angle
// eulerseq>, <asset><mesh name file scale>, nested <body> and <geom> (mesh, box, cylinder,
// capsule, sphere; pos with quat, euler or axisangle); anything else that would place geometry
// (classes, fromto, include, xyaxes, zaxis, ellipsoids, inline vertices) is refused by name.
#ifndef INGRESS_MODELS_VEHICLE_IMPORT_H_
#define INGRESS_MODELS_VEHICLE_IMPORT_H_

#include <Eigen/Core>
#include <string>
#include <vector>

#include "core/result.h"
#include "models/vehicle_geometry.h"
#include "models/vehicle_labels.h"
#include "models/vehicle_truth.h"

namespace ingress::models {

struct ImportedVehicle {
  VehicleModel model;  // one mesh part per link (URDF) or geom (MJCF), labelled
  VehicleTruth truth;  // in the vehicle frame; the footprint from the labels or the geometry
  // What was added to the labels' coordinates to put the origin under the footprint's centre.
  Eigen::Vector3d origin_shift = Eigen::Vector3d::Zero();
  std::size_t triangles = 0;
  bool footprint_from_geometry = false;
  std::vector<std::string> unlabelled;  // pieces no label named: imported as body
};

// Imports `model_path` (.urdf, or .xml / .mjcf for MJCF) with `labels`. Errors name the file, the
// link, geom or mesh, or the label that is wrong: a mesh that cannot be read, a model too large
// for its scale (millimetres read as metres), a label outside the model or naming no part of it.
Result<ImportedVehicle> ImportVehicle(const std::string& model_path, const VehicleLabels& labels);

}  // namespace ingress::models

#endif  // INGRESS_MODELS_VEHICLE_IMPORT_H_
