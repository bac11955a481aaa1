// The parametric golf cart exported as a mesh vehicle (URDF or MJCF, STL meshes, labels.yaml)
// and imported back: the oracle is the parametric vehicle itself, whose truth (ComputeTruth) and
// geometry the import must reproduce, also from a Y-up model in millimetres with its origin
// elsewhere. Bad models and labels are refused naming what is wrong.
#include "models/vehicle_import.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <map>

#include "models/mesh_export.h"
#include "models/mjcf.h"
#include "models/urdf.h"
#include "models/vehicle_labels.h"
#include "tests/support/catalog.h"
#include "tests/support/temp_dir.h"

namespace ingress::models {
namespace {

void ExpectTruthNear(const VehicleTruth& a, const VehicleTruth& b, double tolerance) {
  EXPECT_EQ(a.drive, b.drive);
  EXPECT_NEAR(a.footprint.x, b.footprint.x, tolerance);
  EXPECT_NEAR(a.footprint.y, b.footprint.y, tolerance);
  EXPECT_NEAR(a.footprint.length, b.footprint.length, tolerance);
  EXPECT_NEAR(a.footprint.width, b.footprint.width, tolerance);
  EXPECT_NEAR(a.floor.height, b.floor.height, tolerance);
  EXPECT_NEAR(a.floor.x_min, b.floor.x_min, tolerance);
  EXPECT_NEAR(a.floor.x_max, b.floor.x_max, tolerance);
  EXPECT_NEAR(a.floor.y_min, b.floor.y_min, tolerance);
  EXPECT_NEAR(a.floor.y_max, b.floor.y_max, tolerance);
  EXPECT_TRUE(a.seat.cushion.min.isApprox(b.seat.cushion.min, tolerance));
  EXPECT_TRUE(a.seat.cushion.max.isApprox(b.seat.cushion.max, tolerance));
  EXPECT_NEAR(a.seat.front_x, b.seat.front_x, tolerance);
  EXPECT_NEAR(a.seat.height, b.seat.height, tolerance);
  EXPECT_NEAR(a.seat.depth, b.seat.depth, tolerance);
  EXPECT_NEAR(a.seat.back_angle, b.seat.back_angle, 1e-5);
  EXPECT_NEAR(a.dashboard.rear_x, b.dashboard.rear_x, tolerance);
  EXPECT_NEAR(a.dashboard.top_z, b.dashboard.top_z, tolerance);
  EXPECT_NEAR((a.steering_wheel.centre - b.steering_wheel.centre).norm(), 0, tolerance);
  EXPECT_NEAR((a.steering_wheel.normal - b.steering_wheel.normal).norm(), 0, 1e-5);
  EXPECT_NEAR(a.steering_wheel.radius, b.steering_wheel.radius, tolerance);
  EXPECT_NEAR(a.steering_wheel.tilt, b.steering_wheel.tilt, 1e-5);
  EXPECT_NEAR(a.steering_wheel.tube_radius, b.steering_wheel.tube_radius, tolerance);
  ASSERT_EQ(a.steering_wheel.spoke_angles.size(), b.steering_wheel.spoke_angles.size());
  for (std::size_t i = 0; i < a.steering_wheel.spoke_angles.size(); ++i) {
    EXPECT_NEAR(a.steering_wheel.spoke_angles[i], b.steering_wheel.spoke_angles[i], 1e-5);
  }
  ASSERT_EQ(a.pedals.size(), b.pedals.size());
  for (std::size_t i = 0; i < a.pedals.size(); ++i) {
    EXPECT_TRUE(a.pedals[i].min.isApprox(b.pedals[i].min, tolerance));
    EXPECT_TRUE(a.pedals[i].max.isApprox(b.pedals[i].max, tolerance));
  }
}

class VehicleImportTest : public ::testing::Test {
 protected:
  VehicleImportTest()
      : parametric_(BuildVehicle(testing::CatalogSpec("golf_cart"))),
        truth_(ComputeTruth(parametric_.spec)),
        mesh_(TriangulatedVehicle(parametric_)) {}

  // The mesh vehicle as URDF (or MJCF) with labels.yaml in dir_; `edit` changes the labels.
  std::string WriteUrdf(const VehicleModel& model) const {
    EXPECT_TRUE(WriteMeshFiles(model, dir_.path().string()).ok());
    return dir_.Write("vehicle.urdf", VehicleToUrdf(model));
  }
  std::string WriteLabels(const std::string& text) const { return dir_.Write("labels.yaml", text); }
  VehicleLabels Labels(const std::string& text) const {
    auto labels = LoadLabelsFile(WriteLabels(text));
    EXPECT_TRUE(labels.ok()) << labels.error().Message();
    return labels.ok() ? labels.value() : VehicleLabels{};
  }

  // The parametric parts again, by name (plus `suffix`) and label, in any order.
  void ExpectSameParts(const VehicleModel& imported, const std::string& suffix = "") const {
    std::map<std::string, PartLabel> expected, actual;
    for (const Part& part : parametric_.parts) expected[part.name + suffix] = part.label;
    for (const Part& part : imported.parts) actual[part.name] = part.label;
    EXPECT_EQ(actual, expected);
  }

  testing::TempDir dir_;
  VehicleModel parametric_;
  VehicleTruth truth_;
  VehicleModel mesh_;
};

TEST_F(VehicleImportTest, UrdfMeshGolfCartImportsToItsOwnTruthAndGeometry) {
  const std::string urdf = WriteUrdf(mesh_);
  const VehicleLabels labels = Labels(LabelsYaml(truth_, mesh_, "vehicle.urdf"));
  EXPECT_EQ(labels.model, dir_.File("vehicle.urdf"));
  auto imported = ImportVehicle(urdf, labels);
  ASSERT_TRUE(imported.ok()) << imported.error().Message();
  ExpectTruthNear(imported.value().truth, truth_, 1e-5);
  EXPECT_TRUE(imported.value().unlabelled.empty());
  EXPECT_FALSE(imported.value().footprint_from_geometry);
  EXPECT_TRUE(BoundingBox(imported.value().model).isApprox(BoundingBox(mesh_), 1e-5));
  ExpectSameParts(imported.value().model);
  std::size_t triangles = 0;
  for (const Part& part : mesh_.parts) triangles += part.primitives[0].mesh->size();
  EXPECT_EQ(imported.value().triangles, triangles);
}

TEST_F(VehicleImportTest, YUpMillimetreModelWithAnotherOriginImportsToTheSameTruth) {
  // The model file: millimetres, +y up, facing -z (forward), origin 0.4 m behind, 0.1 m right of
  // and 0.3 m below the vehicle frame's. Its labels are in metres with its origin (the format's
  // rule), so they are the truth shifted by that offset.
  const Eigen::Vector3d offset(0.4, -0.1, -0.3);  // the vehicle frame's origin in corrected axes
  Eigen::Matrix3d vehicle_from_model_axes;
  vehicle_from_model_axes << 0, 0, -1,  // forward = -z
      -1, 0, 0,                         // left = up x forward = y x -z = -x
      0, 1, 0;                          // up = +y
  const Eigen::Affine3d model_from_vehicle = Eigen::Scaling(1000.0) *
                                             Eigen::Affine3d(vehicle_from_model_axes.transpose()) *
                                             Eigen::Translation3d(offset);
  VehicleModel model_file = mesh_;
  for (Part& part : model_file.parts) {
    part.primitives[0].mesh = std::make_shared<const TriangleMesh>(
        Transformed(*part.primitives[0].mesh, model_from_vehicle));
  }
  const std::string urdf = WriteUrdf(model_file);
  VehicleTruth shifted = truth_;
  shifted.footprint.x += offset.x(), shifted.footprint.y += offset.y();
  shifted.floor.height += offset.z();
  shifted.floor.x_min += offset.x(), shifted.floor.x_max += offset.x();
  shifted.floor.y_min += offset.y(), shifted.floor.y_max += offset.y();
  shifted.seat.cushion.min += offset, shifted.seat.cushion.max += offset;
  shifted.dashboard.rear_x += offset.x(), shifted.dashboard.top_z += offset.z();
  shifted.dashboard.y_min += offset.y(), shifted.dashboard.y_max += offset.y();
  shifted.steering_wheel.centre += offset;
  for (AxisBox& pedal : shifted.pedals) pedal.min += offset, pedal.max += offset;
  std::string text = LabelsYaml(shifted, model_file, "vehicle.urdf");
  for (const auto& [from, to] : {std::pair<std::string, std::string>{"scale: 1 ", "scale: 0.001 "},
                                 {"up_axis: +z", "up_axis: +y"},
                                 {"forward_axis: +x", "forward_axis: -z"}}) {
    ASSERT_NE(text.find(from), std::string::npos);
    text.replace(text.find(from), from.size(), to);
  }
  const VehicleLabels labels = Labels(text);
  EXPECT_TRUE(labels.vehicle_from_model_axes.isApprox(vehicle_from_model_axes));
  auto imported = ImportVehicle(urdf, labels);
  ASSERT_TRUE(imported.ok()) << imported.error().Message();
  ExpectTruthNear(imported.value().truth, truth_, 1e-5);
  EXPECT_TRUE(imported.value().origin_shift.isApprox(-offset, 1e-5))
      << imported.value().origin_shift.transpose();
  EXPECT_TRUE(BoundingBox(imported.value().model).isApprox(BoundingBox(mesh_), 1e-5));
}

TEST_F(VehicleImportTest, MjcfMeshGolfCartImportsToItsOwnTruth) {
  ASSERT_TRUE(WriteMeshFiles(mesh_, dir_.path().string()).ok());
  // MJCF geoms are named PART/INDEX: their label comes from the name, no parts map needed.
  std::string text = LabelsYaml(truth_, mesh_, "world.xml");
  text.erase(text.find("parts:"));
  const std::string straight = dir_.Write("straight.xml", VehicleWorldToMjcf(mesh_));
  auto same = ImportVehicle(straight, Labels(text));
  ASSERT_TRUE(same.ok()) << same.error().Message();
  ExpectTruthNear(same.value().truth, truth_, 1e-5);
  ExpectSameParts(same.value().model, "_0");  // MJCF geom "floor/0" is part "floor_0"
  EXPECT_TRUE(same.value().unlabelled.empty());
}

TEST_F(VehicleImportTest, FootprintComesFromTheGeometryWhenNotLabelled) {
  const std::string urdf = WriteUrdf(mesh_);
  std::string text = LabelsYaml(truth_, mesh_, "vehicle.urdf");
  const std::size_t line = text.find("footprint:");
  text.erase(line, text.find('\n', line) - line + 1);
  auto imported = ImportVehicle(urdf, Labels(text));
  ASSERT_TRUE(imported.ok()) << imported.error().Message();
  EXPECT_TRUE(imported.value().footprint_from_geometry);
  const Eigen::AlignedBox3d box = BoundingBox(parametric_);
  EXPECT_NEAR(imported.value().truth.footprint.length, box.sizes().x(), 1e-5);
  EXPECT_NEAR(imported.value().truth.footprint.width, box.sizes().y(), 1e-5);
}

TEST_F(VehicleImportTest, BadModelsAndLabelsAreRefusedNamingTheCulprit) {
  const std::string urdf = WriteUrdf(mesh_);
  const std::string good = LabelsYaml(truth_, mesh_, "vehicle.urdf");
  auto refused = [&](const std::string& labels_text, const std::string& model,
                     const std::string& says) {
    auto labels = LoadLabelsFile(WriteLabels(labels_text));
    ASSERT_TRUE(labels.ok()) << labels.error().Message();
    auto imported = ImportVehicle(model, labels.value());
    ASSERT_FALSE(imported.ok()) << says;
    EXPECT_NE(imported.error().Message().find(says), std::string::npos)
        << imported.error().Message();
  };
  auto replaced = [&](const std::string& from, const std::string& to) {
    std::string text = good;
    text.replace(text.find(from), from.size(), to);
    return text;
  };
  refused(replaced("centre: [", "centre: [5, 0, 1] #"), urdf, "steering_wheel.centre");
  refused(replaced("scale: 1 ", "scale: 10 "), urdf, "wrong units?");
  refused(good + "  chassis_frame: body\n", urdf, "parts.chassis_frame names no link");
  refused(good, dir_.File("vehicle.obj"), "not a model ingress imports");
  std::filesystem::remove(dir_.File("meshes/floor_0.stl"));
  refused(good, urdf, "link floor");
  const std::string package = dir_.Write(
      "package.urdf",
      "<robot name=\"r\"><link name=\"base_link\"><visual><geometry><mesh "
      "filename=\"package://cart/meshes/missing.stl\"/></geometry></visual></link></robot>");
  refused(good, package, "package://cart/meshes/missing.stl");
  const std::string fromto =
      dir_.Write("fromto.xml",
                 "<mujoco><worldbody><geom type=\"capsule\" fromto=\"0 0 0 1 0 0\" size=\"0.1\"/>"
                 "</worldbody></mujoco>");
  refused(good, fromto, "fromto");
}

}  // namespace
}  // namespace ingress::models
