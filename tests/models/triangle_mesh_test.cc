// Triangulated primitives against their closed-form surfaces and areas, and mesh files written
// and read back through Assimp (binary STL, ASCII STL, OBJ), bad mesh files refused by name.
#include "models/triangle_mesh.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "models/vehicle_geometry.h"
#include "tests/support/primitive_distance.h"
#include "tests/support/temp_dir.h"

namespace ingress::models {
namespace {

Primitive Make(Shape shape, const Eigen::Vector3d& half) {
  Primitive p;
  p.shape = shape;
  p.half_size = half;
  p.pose = Eigen::Translation3d(0.3, -0.2, 0.5) *
           Eigen::AngleAxisd(0.4, Eigen::Vector3d(1, 2, 3).normalized());
  return p;
}

// Every vertex on the primitive's surface; the outward winding (the signed volume is positive)
// and the area within `area_tolerance` of the closed form.
void ExpectSurface(const Primitive& p, double area, double area_tolerance) {
  const TriangleMesh mesh = TriangulatePrimitive(p, 48);
  ASSERT_FALSE(mesh.empty());
  for (const Eigen::Vector3f& v : mesh.vertices) {
    EXPECT_NEAR(testing::SignedDistance(p, v.cast<double>()), 0, 1e-5);
  }
  double volume = 0;  // divergence theorem: positive when every facet faces out
  for (const auto& t : mesh.triangles) {
    const Eigen::Vector3d a = mesh.vertices[t[0]].cast<double>() - p.pose.translation();
    const Eigen::Vector3d b = mesh.vertices[t[1]].cast<double>() - p.pose.translation();
    const Eigen::Vector3d c = mesh.vertices[t[2]].cast<double>() - p.pose.translation();
    volume += a.dot(b.cross(c)) / 6;
  }
  EXPECT_GT(volume, 0);
  EXPECT_NEAR(SurfaceArea(mesh), area, area * area_tolerance);
}

TEST(TriangleMeshTest, PrimitivesTriangulateOntoTheirSurfaces) {
  const double pi = std::numbers::pi;
  ExpectSurface(Make(Shape::kBox, {0.5, 0.2, 0.1}), 8 * (0.5 * 0.2 + 0.2 * 0.1 + 0.5 * 0.1), 1e-6);
  // Facets are chords: the area of a 48-gon is 0.3 % under the circle's.
  ExpectSurface(Make(Shape::kCylinder, {0.3, 0.3, 0.1}), 2 * pi * 0.3 * 0.2 + 2 * pi * 0.09, 0.005);
  ExpectSurface(Make(Shape::kSphere, {0.2, 0.2, 0.2}), 4 * pi * 0.04, 0.01);
  ExpectSurface(Make(Shape::kCapsule, {0.05, 0.05, 0.3}), 2 * pi * 0.05 * 0.6 + 4 * pi * 0.0025,
                0.01);
}

TEST(TriangleMeshTest, BinaryStlRoundTripsThroughAssimp) {
  testing::TempDir dir;
  const TriangleMesh mesh = TriangulatePrimitive(Make(Shape::kCylinder, {0.3, 0.3, 0.1}), 16);
  ASSERT_TRUE(WriteStlFile(dir.File("wheel.stl"), mesh).ok());
  auto read = ReadMeshFile(dir.File("wheel.stl"));
  ASSERT_TRUE(read.ok()) << read.error().Message();
  EXPECT_EQ(read.value().size(), mesh.size());
  EXPECT_NEAR(SurfaceArea(read.value()), SurfaceArea(mesh), 1e-6);
  EXPECT_TRUE(Bounds(read.value()).isApprox(Bounds(mesh), 1e-6));
}

TEST(TriangleMeshTest, ReadsAsciiStlAndObj) {
  testing::TempDir dir;
  const std::string ascii =
      "solid tri\n facet normal 0 0 1\n  outer loop\n   vertex 0 0 0\n   vertex 1 0 0\n"
      "   vertex 0 2 0\n  endloop\n endfacet\nendsolid tri\n";
  auto stl = ReadMeshFile(dir.Write("tri.stl", ascii));
  ASSERT_TRUE(stl.ok()) << stl.error().Message();
  EXPECT_EQ(stl.value().size(), 1u);
  EXPECT_NEAR(SurfaceArea(stl.value()), 1.0, 1e-9);
  // A unit square as one quad: Assimp triangulates it.
  auto obj = ReadMeshFile(dir.Write("quad.obj", "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nf 1 2 3 4\n"));
  ASSERT_TRUE(obj.ok()) << obj.error().Message();
  EXPECT_EQ(obj.value().size(), 2u);
  EXPECT_NEAR(SurfaceArea(obj.value()), 1.0, 1e-9);
}

TEST(TriangleMeshTest, BadMeshFilesAreRefusedByName) {
  testing::TempDir dir;
  for (const auto& [name, contents] : std::vector<std::pair<std::string, std::string>>{
           {"empty.stl", ""},
           {"noise.stl", std::string("\x01\x02\x03 not a mesh")},
           {"points.obj", "v 0 0 0\nv 1 0 0\n"},
           {"nan.obj", "v 0 0 0\nv nan 0 0\nv 0 1 0\nf 1 2 3\n"}}) {
    const std::string path = dir.Write(name, contents);
    auto read = ReadMeshFile(path);
    ASSERT_FALSE(read.ok()) << name;
    EXPECT_NE(read.error().Message().find(path), std::string::npos) << read.error().Message();
  }
  auto missing = ReadMeshFile(dir.File("missing.stl"));
  ASSERT_FALSE(missing.ok());
  EXPECT_NE(missing.error().Message().find("no such mesh file"), std::string::npos);
}

TEST(TriangleMeshTest, SplitKeepsEveryTriangleInPiecesMujocoReads) {
  const TriangleMesh mesh = TriangulatePrimitive(Make(Shape::kSphere, {0.2, 0.2, 0.2}), 40);
  ASSERT_GT(mesh.size(), 1000u);
  const std::vector<TriangleMesh> pieces = SplitMesh(mesh, 300);
  EXPECT_EQ(pieces.size(), (mesh.size() + 299) / 300);
  std::size_t triangles = 0;
  double area = 0;
  for (const TriangleMesh& piece : pieces) {
    EXPECT_LE(piece.size(), 300u);
    EXPECT_LE(piece.vertices.size(), 3 * piece.size());
    for (const auto& t : piece.triangles) {
      for (const std::uint32_t v : t) EXPECT_LT(v, piece.vertices.size());
    }
    triangles += piece.size();
    area += SurfaceArea(piece);
  }
  EXPECT_EQ(triangles, mesh.size());
  EXPECT_NEAR(area, SurfaceArea(mesh), 1e-9);
  EXPECT_EQ(SplitMesh(mesh).size(), 1u);  // under MuJoCo's limit: as it is
}

TEST(TriangleMeshTest, MirroringKeepsTheWindingOutward) {
  const Primitive box = Make(Shape::kBox, {0.5, 0.2, 0.1});
  const TriangleMesh mesh = TriangulatePrimitive(box, 8);
  const TriangleMesh mirrored =
      Transformed(mesh, Eigen::Affine3d(Eigen::Scaling(Eigen::Vector3d(1, -1, 1))));
  double volume = 0;
  for (const auto& t : mirrored.triangles) {
    volume +=
        mirrored.vertices[t[0]].cast<double>().dot(
            mirrored.vertices[t[1]].cast<double>().cross(mirrored.vertices[t[2]].cast<double>())) /
        6;
  }
  EXPECT_NEAR(volume, 8 * 0.5 * 0.2 * 0.1, 1e-6);
}

}  // namespace
}  // namespace ingress::models
