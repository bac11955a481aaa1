#include "models/urdf.h"

#include <gtest/gtest.h>

#include <cstdlib>
#include <map>

#include "models/catalog.h"
#include "tests/support/temp_dir.h"

namespace ingress::models {
namespace {

using testing::TempDir;

// The shapes the URDF must hold for one part: a capsule becomes a cylinder and two spheres.
std::vector<UrdfShape> ExpectedShapes(const Part& part) {
  std::vector<UrdfShape> shapes;
  for (const Primitive& p : part.primitives) {
    const Eigen::Vector3d centre = p.pose.translation();
    const double r = p.half_size.x();
    switch (p.shape) {
      case Shape::kBox:
        shapes.push_back({Shape::kBox, centre, 2 * p.half_size, {}});
        break;
      case Shape::kCylinder:
        shapes.push_back({Shape::kCylinder, centre, {r, r, 2 * p.half_size.z()}, {}});
        break;
      case Shape::kCapsule: {
        const Eigen::Vector3d end = p.pose.rotation() * Eigen::Vector3d(0, 0, p.half_size.z());
        shapes.push_back({Shape::kCylinder, centre, {r, r, 2 * p.half_size.z()}, {}});
        shapes.push_back({Shape::kSphere, centre + end, {r, r, r}, {}});
        shapes.push_back({Shape::kSphere, centre - end, {r, r, r}, {}});
        break;
      }
      case Shape::kSphere:
        shapes.push_back({Shape::kSphere, centre, {r, r, r}, {}});
        break;
      case Shape::kMesh:  // the catalog vehicles have none
        ADD_FAILURE() << part.name << " has a mesh";
        break;
    }
  }
  return shapes;
}

class UrdfTest : public ::testing::TestWithParam<bool> {};  // right-hand drive or not

TEST_P(UrdfTest, EveryVehicleRoundTripsThroughUrdfdomAndPassesCheckUrdf) {
  auto catalog = LoadCatalog(DefaultCatalogDirectory());
  ASSERT_TRUE(catalog.ok()) << catalog.error().Message();
  for (const CatalogEntry& entry : catalog.value()) {
    VehicleSpec spec = entry.spec;
    if (GetParam()) spec.drive = DriveSide::kRight;
    const VehicleModel model = BuildVehicle(spec);
    TempDir dir;
    const std::string path = dir.Write("vehicle.urdf", VehicleToUrdf(model));

    // Debian's liburdfdom-tools: check_urdf exits 0 only for a valid tree.
    const std::string command = "check_urdf " + path + " >" + dir.File("log") + " 2>&1";
    EXPECT_EQ(std::system(command.c_str()), 0) << testing::ReadFile(dir.File("log"));

    auto links = ReadUrdfLinks(path);
    ASSERT_TRUE(links.ok()) << links.error().Message();
    ASSERT_EQ(links.value().size(), model.parts.size()) << spec.name;
    std::map<std::string, const UrdfLink*> by_name;
    for (const UrdfLink& link : links.value()) by_name[link.name] = &link;
    for (const Part& part : model.parts) {
      ASSERT_EQ(by_name.count(part.name), 1u) << part.name;
      const UrdfLink& link = *by_name[part.name];
      EXPECT_EQ(PartLabelFromPartName(link.name), part.label) << part.name;
      const std::vector<UrdfShape> expected = ExpectedShapes(part);
      ASSERT_EQ(link.visuals.size(), expected.size()) << part.name;
      EXPECT_EQ(link.collisions, expected.size()) << part.name;
      for (std::size_t i = 0; i < expected.size(); ++i) {
        EXPECT_EQ(link.visuals[i].shape, expected[i].shape) << part.name << " " << i;
        EXPECT_LT((link.visuals[i].position - expected[i].position).norm(), 1e-7) << part.name;
        EXPECT_LT((link.visuals[i].size - expected[i].size).norm(), 1e-7) << part.name;
      }
    }
  }
}

INSTANTIATE_TEST_SUITE_P(Drive, UrdfTest, ::testing::Values(false, true));

TEST(UrdfReadTest, BadFilesAreErrors) {
  TempDir dir;
  EXPECT_FALSE(ReadUrdfLinks(dir.File("missing.urdf")).ok());
  auto bad = ReadUrdfLinks(dir.Write("bad.urdf", "<robot name='x'><link name='a'>"));
  ASSERT_FALSE(bad.ok());
  EXPECT_NE(bad.error().what.find("could not parse"), std::string::npos);
}

}  // namespace
}  // namespace ingress::models
