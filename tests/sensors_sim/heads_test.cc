// The head presets against the sheet's derived figures (specs/modern_sensors.md, section 3): the
// G1's D435i 47.6 deg down and its Mid-360 upside down and 2.9 deg pitched; the H1's D435i 50.8
// deg down (from an optical-frame joint) and its Mid-360 13.9 deg down; the paper's sensors at
// the head's origin.
#include "sensors_sim/heads.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace ingress::sensors_sim {
namespace {

constexpr double kDegree = std::numbers::pi / 180;

// How far the sensor's forward axis (body +x) points below the head's horizon, in degrees.
double DownDegrees(const SensorMount& mount) {
  return -std::asin(mount.head_from_sensor.rotation().col(0).z()) / kDegree;
}

TEST(HeadsTest, ThePresetsCarryTheirSensorsAsTheUrdfsSay) {
  const Head* paper = FindHead("paper");
  ASSERT_NE(paper, nullptr);
  for (const char* sensor : {"xtion", "hokuyo"}) {
    ASSERT_NE(paper->Find(sensor), nullptr) << sensor;
    EXPECT_TRUE(paper->Find(sensor)->head_from_sensor.isApprox(Eigen::Isometry3d::Identity()));
  }
  EXPECT_EQ(paper->Find("d435i"), nullptr);

  const Head* g1 = FindHead("g1");
  ASSERT_NE(g1, nullptr);
  EXPECT_NEAR(DownDegrees(*g1->Find("d435i")), 47.6, 0.05);
  const SensorMount& g1_lidar = *g1->Find("mid360");
  EXPECT_LT(g1_lidar.head_from_sensor.rotation().col(2).z(), -0.99);  // upside down
  EXPECT_NEAR(std::abs(DownDegrees(g1_lidar)), 2.9, 0.05);
  // The camera 5.8 cm ahead of the lidar and at the same height (the URDF's 1.5 mm apart).
  const Eigen::Vector3d camera = g1->Find("d435i")->head_from_sensor.translation();
  EXPECT_NEAR(camera.x() - g1_lidar.head_from_sensor.translation().x(), 0.0573, 1e-4);
  EXPECT_NEAR(camera.z() - g1_lidar.head_from_sensor.translation().z(), 0.0014, 1e-4);

  const Head* h1 = FindHead("h1");
  ASSERT_NE(h1, nullptr);
  // The optical joint turned into the body frame: forward is optical z, 50.8 deg down, and the
  // image's right (optical x) is the body's -y.
  const SensorMount& h1_camera = *h1->Find("d435i");
  EXPECT_NEAR(DownDegrees(h1_camera), 50.8, 0.05);
  EXPECT_NEAR(h1_camera.head_from_sensor.rotation().col(1).y(), 1, 1e-3);
  EXPECT_NEAR(DownDegrees(*h1->Find("mid360")), 13.9, 0.05);
  EXPECT_EQ(FindHead("nao"), nullptr);
}

}  // namespace
}  // namespace ingress::sensors_sim
