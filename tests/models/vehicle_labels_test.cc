// labels.yaml read back against the truth it was written from (the golf cart's ComputeTruth),
// the axis correction as a rotation, and every kind of bad field refused with its path.
#include "models/vehicle_labels.h"

#include <gtest/gtest.h>

#include <filesystem>

#include "models/catalog.h"
#include "models/mesh_export.h"
#include "tests/support/catalog.h"
#include "tests/support/temp_dir.h"

namespace ingress::models {
namespace {

class VehicleLabelsTest : public ::testing::Test {
 protected:
  VehicleLabelsTest()
      : model_(BuildVehicle(testing::CatalogSpec("golf_cart"))),
        truth_(ComputeTruth(model_.spec)),
        text_(LabelsYaml(truth_, model_, "vehicle.urdf")) {}

  std::string Replaced(const std::string& from, const std::string& to) const {
    std::string text = text_;
    const std::size_t at = text.find(from);
    EXPECT_NE(at, std::string::npos) << from;
    if (at != std::string::npos) text.replace(at, from.size(), to);
    return text;
  }

  testing::TempDir dir_;
  VehicleModel model_;
  VehicleTruth truth_;
  std::string text_;
};

TEST_F(VehicleLabelsTest, ReadsBackTheTruthItWasWrittenFrom) {
  auto labels = LoadLabelsFile(dir_.Write("labels.yaml", text_));
  ASSERT_TRUE(labels.ok()) << labels.error().Message();
  const VehicleLabels& l = labels.value();
  EXPECT_EQ(l.vehicle, "golf_cart");
  EXPECT_EQ(l.model, dir_.File("vehicle.urdf"));
  EXPECT_EQ(l.scale, 1);
  EXPECT_TRUE(l.vehicle_from_model_axes.isIdentity());
  ASSERT_TRUE(l.footprint.has_value());
  EXPECT_NEAR(l.footprint->length, truth_.footprint.length, 1e-5);
  const VehicleTruth& t = l.parts;
  EXPECT_NEAR(t.floor.height, truth_.floor.height, 1e-6);
  EXPECT_NEAR(t.floor.x_max, truth_.floor.x_max, 1e-5);
  EXPECT_TRUE(t.seat.cushion.max.isApprox(truth_.seat.cushion.max, 1e-5));
  EXPECT_NEAR(t.seat.front_x, truth_.seat.front_x, 1e-5);
  EXPECT_NEAR(t.seat.height, truth_.seat.height, 1e-5);
  EXPECT_NEAR(t.seat.depth, truth_.seat.depth, 1e-5);
  EXPECT_NEAR(t.seat.back_angle, truth_.seat.back_angle, 1e-5);
  EXPECT_NEAR(t.dashboard.rear_x, truth_.dashboard.rear_x, 1e-5);
  // The tilt is not in the file: it is the wheel plane's angle from the ground, from the normal.
  EXPECT_NEAR(t.steering_wheel.tilt, truth_.steering_wheel.tilt, 1e-5);
  EXPECT_NEAR(t.steering_wheel.radius, truth_.steering_wheel.radius, 1e-6);
  EXPECT_EQ(t.steering_wheel.spoke_angles.size(), truth_.steering_wheel.spoke_angles.size());
  EXPECT_EQ(t.pedals.size(), truth_.pedals.size());
  EXPECT_EQ(l.part_of.size(), model_.parts.size());
  EXPECT_EQ(l.part_of.at("steering_rim"), PartLabel::kSteeringRim);
}

TEST_F(VehicleLabelsTest, TheDocumentedExampleIsTheGolfCartsTruth) {
  const std::string example =
      (std::filesystem::path(DefaultCatalogDirectory()).parent_path() / "example_labels.yaml")
          .string();
  auto labels = LoadLabelsFile(example);
  ASSERT_TRUE(labels.ok()) << labels.error().Message();
  EXPECT_NEAR(labels.value().parts.floor.height, truth_.floor.height, 1e-6);
  EXPECT_NEAR(labels.value().parts.steering_wheel.tilt, truth_.steering_wheel.tilt, 1e-5);
  EXPECT_EQ(labels.value().part_of.size(), model_.parts.size());
}

TEST_F(VehicleLabelsTest, AxesTurnTheModelIntoRep103) {
  auto labels = LoadLabelsFile(dir_.Write(
      "labels.yaml",
      Replaced("up_axis: +z       # the model's up and forward axes (many models are +y up)\n"
               "forward_axis: +x",
               "up_axis: +y\nforward_axis: -z")));
  ASSERT_TRUE(labels.ok()) << labels.error().Message();
  const Eigen::Matrix3d& m = labels.value().vehicle_from_model_axes;
  EXPECT_TRUE((m * Eigen::Vector3d(0, 0, -1)).isApprox(Eigen::Vector3d::UnitX()));  // forward
  EXPECT_TRUE((m * Eigen::Vector3d(0, 1, 0)).isApprox(Eigen::Vector3d::UnitZ()));   // up
  EXPECT_NEAR(m.determinant(), 1, 1e-12);  // a rotation, not a mirror
}

TEST_F(VehicleLabelsTest, BadFieldsAreNamed) {
  const std::vector<std::pair<std::string, std::string>> cases = {
      {Replaced("floor: {height: 0.28, ", "floor: {"), "floor.height: is missing"},
      {Replaced("floor:", "flor:"), "flor: is not a field"},
      {Replaced("radius: 0.173", "radius: 173"), "steering_wheel.radius: must be a size"},
      {Replaced("radius: 0.173", "radius: .nan"), "steering_wheel.radius: must be finite"},
      {Replaced("radius: 0.173", "radius: nan"), "steering_wheel.radius: must be a number"},
      {Replaced("radius: 0.173", "radius: wide"), "steering_wheel.radius: must be a number"},
      {Replaced("up_axis: +z", "up_axis: +w"), "up_axis: must be one of"},
      {Replaced("forward_axis: +x", "forward_axis: +z"), "not at right angles"},
      {Replaced("drive: left", "drive: middle"), "drive: must be left or right"},
      {Replaced("format: ingress.labels", "format: ingress.truth"), "format: must be"},
      {Replaced("scale: 1 ", "scale: -1 "), "scale: must be in (0, 100]"},
      {Replaced("steering_rim: steering_rim", "steering_rim: ground"),
       "parts.steering_rim: \"ground\" is not a vehicle part label"},
      {Replaced("centre: [", "centre: [1, 2] #"), "steering_wheel.centre: must be a list of 3"},
      {Replaced("normal: [", "normal: [0, 0, -1] #"), "steering_wheel.normal: must point up"},
      {Replaced("back_angle_deg: 15", "back_angle_deg: 95"), "seat.back_angle_deg"},
      {"- not a map\n", "must be a map"},
      {"floor: [", "not YAML"},
  };
  for (const auto& [text, says] : cases) {
    const std::string path = dir_.Write("labels.yaml", text);
    auto labels = LoadLabelsFile(path);
    ASSERT_FALSE(labels.ok()) << says;
    EXPECT_NE(labels.error().Message().find(says), std::string::npos)
        << says << " / " << labels.error().Message();
    EXPECT_EQ(labels.error().where, path);
  }
  EXPECT_FALSE(LoadLabelsFile(dir_.File("missing.yaml")).ok());
}

}  // namespace
}  // namespace ingress::models
