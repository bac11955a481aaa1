#include "models/triangle_mesh.h"

#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <algorithm>
#include <assimp/Importer.hpp>
#include <bit>
#include <climits>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <numbers>

#include "core/atomic_file.h"
#include "models/vehicle_geometry.h"

namespace ingress::models {
namespace {

// A surface of revolution about local z: the profile's (radius, z) points from the bottom to the
// top, each turned into a ring of `segments` vertices, or into one vertex where the radius is 0
// (a pole). Cylinders, capsules and spheres are all such surfaces.
TriangleMesh Lathe(const std::vector<Eigen::Vector2d>& profile, int segments) {
  TriangleMesh mesh;
  std::vector<std::vector<std::uint32_t>> rings;
  for (const Eigen::Vector2d& point : profile) {
    std::vector<std::uint32_t> ring;
    const int count = point.x() <= 0 ? 1 : segments;
    for (int k = 0; k < count; ++k) {
      const double angle = 2 * std::numbers::pi * k / segments;
      ring.push_back(static_cast<std::uint32_t>(mesh.vertices.size()));
      mesh.vertices.emplace_back(static_cast<float>(point.x() * std::cos(angle)),
                                 static_cast<float>(point.x() * std::sin(angle)),
                                 static_cast<float>(point.y()));
    }
    rings.push_back(std::move(ring));
  }
  for (std::size_t i = 0; i + 1 < rings.size(); ++i) {
    const auto& low = rings[i];
    const auto& high = rings[i + 1];
    for (int k = 0; k < segments; ++k) {
      const int next = (k + 1) % segments;
      if (low.size() == 1) {
        mesh.triangles.push_back({low[0], high[next], high[k]});
      } else if (high.size() == 1) {
        mesh.triangles.push_back({low[k], low[next], high[0]});
      } else {
        mesh.triangles.push_back({low[k], low[next], high[next]});
        mesh.triangles.push_back({low[k], high[next], high[k]});
      }
    }
  }
  return mesh;
}

// A quarter circle of the profile: centre (0, z), radius r, from angle `from` to `to` (radians
// from the +radius axis toward +z).
void AddArc(std::vector<Eigen::Vector2d>& profile, double z, double r, double from, double to,
            int steps) {
  for (int k = 0; k <= steps; ++k) {
    const double angle = from + (to - from) * k / steps;
    profile.emplace_back(std::max(0.0, r * std::cos(angle)), z + r * std::sin(angle));
  }
}

TriangleMesh BoxMesh(const Eigen::Vector3d& half) {
  TriangleMesh mesh;
  for (int k = 0; k < 8; ++k) {
    mesh.vertices.emplace_back(static_cast<float>((k & 1 ? 1 : -1) * half.x()),
                               static_cast<float>((k & 2 ? 1 : -1) * half.y()),
                               static_cast<float>((k & 4 ? 1 : -1) * half.z()));
  }
  // Two triangles per face, counter-clockwise seen from outside (vertex k has bit 0 = +x,
  // bit 1 = +y, bit 2 = +z).
  mesh.triangles = {{0, 2, 3}, {0, 3, 1}, {4, 5, 7}, {4, 7, 6}, {0, 1, 5}, {0, 5, 4},
                    {2, 6, 7}, {2, 7, 3}, {0, 4, 6}, {0, 6, 2}, {1, 3, 7}, {1, 7, 5}};
  return mesh;
}

}  // namespace

Result<TriangleMesh> ReadMeshFile(const std::string& path) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) return Error{path, "no such mesh file"};
  Assimp::Importer importer;
  const aiScene* scene =
      importer.ReadFile(path, aiProcess_Triangulate | aiProcess_JoinIdenticalVertices |
                                  aiProcess_PreTransformVertices | aiProcess_SortByPType);
  if (scene == nullptr) {
    return Error{path, std::string("cannot read the mesh: ") + importer.GetErrorString()};
  }
  TriangleMesh mesh;
  for (unsigned m = 0; m < scene->mNumMeshes; ++m) {
    const aiMesh* part = scene->mMeshes[m];
    const auto base = static_cast<std::uint32_t>(mesh.vertices.size());
    for (unsigned v = 0; v < part->mNumVertices; ++v) {
      const aiVector3D& p = part->mVertices[v];
      const Eigen::Vector3f vertex(p.x, p.y, p.z);
      if (!vertex.allFinite()) {
        return Error{path, "vertex " + std::to_string(v) + " of mesh " + std::to_string(m) +
                               " is not finite"};
      }
      mesh.vertices.push_back(vertex);
    }
    for (unsigned f = 0; f < part->mNumFaces; ++f) {
      const aiFace& face = part->mFaces[f];
      if (face.mNumIndices != 3) continue;  // points and lines left by the importer
      mesh.triangles.push_back(
          {base + face.mIndices[0], base + face.mIndices[1], base + face.mIndices[2]});
    }
  }
  if (mesh.empty()) return Error{path, "the mesh holds no triangle"};
  return mesh;
}

std::string BinaryStl(const TriangleMesh& mesh) {
  static_assert(std::endian::native == std::endian::little, "binary STL is little-endian");
  std::string bytes(80, ' ');
  bytes.replace(0, 24, "ingress binary STL mesh.");
  const auto count = static_cast<std::uint32_t>(mesh.triangles.size());
  bytes.append(reinterpret_cast<const char*>(&count), sizeof count);
  for (const auto& t : mesh.triangles) {
    const Eigen::Vector3f& a = mesh.vertices[t[0]];
    const Eigen::Vector3f& b = mesh.vertices[t[1]];
    const Eigen::Vector3f& c = mesh.vertices[t[2]];
    const Eigen::Vector3f normal = (b - a).cross(c - a).normalized();
    float record[12];
    std::memcpy(record, normal.data(), 3 * sizeof(float));
    std::memcpy(record + 3, a.data(), 3 * sizeof(float));
    std::memcpy(record + 6, b.data(), 3 * sizeof(float));
    std::memcpy(record + 9, c.data(), 3 * sizeof(float));
    bytes.append(reinterpret_cast<const char*>(record), sizeof record);
    bytes.append(2, '\0');  // the attribute byte count
  }
  return bytes;
}

Status WriteStlFile(const std::string& path, const TriangleMesh& mesh) {
  return WriteTextFileAtomically(path, BinaryStl(mesh));
}

TriangleMesh Transformed(const TriangleMesh& mesh, const Eigen::Affine3d& transform) {
  TriangleMesh out = mesh;
  const Eigen::Affine3f f = transform.cast<float>();
  for (Eigen::Vector3f& v : out.vertices) v = f * v;
  // A mirroring transform turns the winding inside out; keep it counter-clockwise from outside.
  if (transform.linear().determinant() < 0) {
    for (auto& t : out.triangles) std::swap(t[1], t[2]);
  }
  return out;
}

void Append(TriangleMesh& mesh, const TriangleMesh& more) {
  const auto base = static_cast<std::uint32_t>(mesh.vertices.size());
  mesh.vertices.insert(mesh.vertices.end(), more.vertices.begin(), more.vertices.end());
  for (const auto& t : more.triangles) {
    mesh.triangles.push_back({base + t[0], base + t[1], base + t[2]});
  }
}

Eigen::AlignedBox3d Bounds(const TriangleMesh& mesh) {
  Eigen::AlignedBox3d box;
  for (const Eigen::Vector3f& v : mesh.vertices) box.extend(v.cast<double>());
  return box;
}

double SurfaceArea(const TriangleMesh& mesh) {
  double area = 0;
  for (const auto& t : mesh.triangles) {
    const Eigen::Vector3d a = mesh.vertices[t[0]].cast<double>();
    area += 0.5 * (mesh.vertices[t[1]].cast<double>() - a)
                      .cross(mesh.vertices[t[2]].cast<double>() - a)
                      .norm();
  }
  return area;
}

std::vector<TriangleMesh> SplitMesh(const TriangleMesh& mesh, std::size_t max_triangles) {
  if (mesh.size() <= max_triangles) return {mesh};
  std::vector<TriangleMesh> pieces;
  for (std::size_t first = 0; first < mesh.size(); first += max_triangles) {
    TriangleMesh piece;
    std::vector<std::uint32_t> index(mesh.vertices.size(), UINT32_MAX);
    const std::size_t last = std::min(mesh.size(), first + max_triangles);
    for (std::size_t t = first; t < last; ++t) {
      std::array<std::uint32_t, 3> triangle;
      for (int k = 0; k < 3; ++k) {
        std::uint32_t& mapped = index[mesh.triangles[t][k]];
        if (mapped == UINT32_MAX) {
          mapped = static_cast<std::uint32_t>(piece.vertices.size());
          piece.vertices.push_back(mesh.vertices[mesh.triangles[t][k]]);
        }
        triangle[k] = mapped;
      }
      piece.triangles.push_back(triangle);
    }
    pieces.push_back(std::move(piece));
  }
  return pieces;
}

TriangleMesh TriangulatePrimitive(const Primitive& primitive, int segments) {
  segments = std::max(segments, 8);
  const Eigen::Vector3d& half = primitive.half_size;
  const int quarter = std::max(2, segments / 4);
  TriangleMesh local;
  switch (primitive.shape) {
    case Shape::kBox:
      local = BoxMesh(half);
      break;
    case Shape::kCylinder:
      local = Lathe({{0, -half.z()}, {half.x(), -half.z()}, {half.x(), half.z()}, {0, half.z()}},
                    segments);
      break;
    case Shape::kCapsule: {
      std::vector<Eigen::Vector2d> profile;
      AddArc(profile, -half.z(), half.x(), -std::numbers::pi / 2, 0, quarter);
      AddArc(profile, half.z(), half.x(), 0, std::numbers::pi / 2, quarter);
      local = Lathe(profile, segments);
      break;
    }
    case Shape::kSphere: {
      std::vector<Eigen::Vector2d> profile;
      AddArc(profile, 0, half.x(), -std::numbers::pi / 2, std::numbers::pi / 2, 2 * quarter);
      local = Lathe(profile, segments);
      break;
    }
    case Shape::kMesh:
      local = *primitive.mesh;
      break;
  }
  return Transformed(local, Eigen::Affine3d(primitive.pose.matrix()));
}

}  // namespace ingress::models
