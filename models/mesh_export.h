// A parametric vehicle written as a mesh vehicle: every part's primitives triangulated into one
// mesh, and its truth as a labels file. What `ingress model VEHICLE --as-mesh` writes, the
// example a user's own labels file can start from, and the tests' mesh vehicle with known truth.
#ifndef INGRESS_MODELS_MESH_EXPORT_H_
#define INGRESS_MODELS_MESH_EXPORT_H_

#include <string>

#include "models/vehicle_geometry.h"
#include "models/vehicle_truth.h"

namespace ingress::models {

// One mesh primitive per part (several where MuJoCo's STL limit needs it), round shapes with
// `segments` facets around.
VehicleModel TriangulatedVehicle(const VehicleModel& model, int segments = 48);

// labels.yaml (models/vehicle_labels.h) for `truth`, naming `model_file` and mapping each part
// of `model` (its URDF link) to its label.
std::string LabelsYaml(const VehicleTruth& truth, const VehicleModel& model,
                       const std::string& model_file);

}  // namespace ingress::models

#endif  // INGRESS_MODELS_MESH_EXPORT_H_
