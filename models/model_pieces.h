// The geometry of a URDF or MJCF model file as triangle meshes in the file's root frame and
// units, one piece per URDF visual or MJCF geom: the first step of an import
// (models/vehicle_import.h).
#ifndef INGRESS_MODELS_MODEL_PIECES_H_
#define INGRESS_MODELS_MODEL_PIECES_H_

#include <string>
#include <vector>

#include "core/result.h"
#include "models/triangle_mesh.h"

namespace ingress::models {

struct ModelPiece {
  std::string name;  // the link (URDF) or geom (MJCF; its body's name when it has none)
  // The names a labels file may give it, most specific first: the visual's or geom's name, the
  // link's or body's, the mesh asset's, the mesh file's stem.
  std::vector<std::string> keys;
  TriangleMesh mesh;  // in the model's root frame and units
};

// URDF through urdfdom; meshes by path relative to the URDF's folder, file:// or package://
// (searched for in the URDF's folder and the folders above it).
Result<std::vector<ModelPiece>> ReadUrdfPieces(const std::string& path);
// MJCF through tinyxml2, the subset models/vehicle_import.h lists.
Result<std::vector<ModelPiece>> ReadMjcfPieces(const std::string& path);

}  // namespace ingress::models

#endif  // INGRESS_MODELS_MODEL_PIECES_H_
