// Triangle meshes: what an imported vehicle is made of (STL and OBJ read with Assimp), and what a
// parametric vehicle becomes when it is exported as one (its primitives triangulated).
#ifndef INGRESS_MODELS_TRIANGLE_MESH_H_
#define INGRESS_MODELS_TRIANGLE_MESH_H_

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "core/result.h"

namespace ingress::models {

struct Primitive;

struct TriangleMesh {
  std::vector<Eigen::Vector3f> vertices;
  std::vector<std::array<std::uint32_t, 3>> triangles;  // counter-clockwise seen from outside

  std::size_t size() const { return triangles.size(); }
  bool empty() const { return triangles.empty(); }
};

// Reads an STL (binary or ASCII) or OBJ file with Assimp, every node's transform applied, as one
// mesh in the file's own units and axes. Fails, naming the file, when Assimp cannot read it, when
// it holds no triangle, or when a vertex is not finite.
Result<TriangleMesh> ReadMeshFile(const std::string& path);

// The mesh as binary STL bytes (80-byte header, facet normals from the winding), and written to a
// file atomically.
std::string BinaryStl(const TriangleMesh& mesh);
Status WriteStlFile(const std::string& path, const TriangleMesh& mesh);

// The mesh with every vertex mapped by `transform`.
TriangleMesh Transformed(const TriangleMesh& mesh, const Eigen::Affine3d& transform);
// Appends `more` to `mesh`.
void Append(TriangleMesh& mesh, const TriangleMesh& more);
Eigen::AlignedBox3d Bounds(const TriangleMesh& mesh);
// Total surface area (m^2 for a mesh in metres).
double SurfaceArea(const TriangleMesh& mesh);

// MuJoCo 2.2.2 refuses an STL file of more faces than this (its user_mesh.cc).
inline constexpr std::size_t kMujocoMaxStlTriangles = 200000;
// The mesh cut into pieces of at most `max_triangles` each (in triangle order, each piece with
// only the vertices it uses): one mesh MuJoCo would refuse becomes several it reads.
std::vector<TriangleMesh> SplitMesh(const TriangleMesh& mesh,
                                    std::size_t max_triangles = kMujocoMaxStlTriangles);

// The surface of a box, cylinder, capsule or sphere primitive as a closed mesh in the frame the
// primitive's pose maps into; round shapes with `segments` facets around (at least 8).
TriangleMesh TriangulatePrimitive(const Primitive& primitive, int segments = 32);

}  // namespace ingress::models

#endif  // INGRESS_MODELS_TRIANGLE_MESH_H_
