// The RealSense D435i model against closed forms: depth RMS from disparity noise, the left invalid
// band, min-Z, stereo occlusion beside a box, edge artefacts, z16 millimetres, the D455; and a
// rendered frame of the golf cart.
#include "sensors_sim/realsense.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "sim/offscreen_context.h"
#include "tests/support/catalog.h"
#include "tests/support/same_on_every_core_count.h"

namespace ingress::sensors_sim {
namespace {

using models::PartLabel;

// A fronto-parallel plane at optical depth z filling the image.
sim::DepthImage Plane(const RealSenseConfig& config, double z) {
  sim::DepthImage image;
  image.camera = {config.width, config.height, RealSenseCamera(config).fovy};
  image.depth.assign(static_cast<std::size_t>(config.width) * config.height, static_cast<float>(z));
  image.labels.assign(image.depth.size(), PartLabel::kBody);
  return image;
}

// The plane at `back` with a box face at `front` over columns [left, right).
sim::DepthImage BoxBeforeWall(const RealSenseConfig& config, double front, double back, int left,
                              int right) {
  sim::DepthImage image = Plane(config, back);
  for (int r = 0; r < config.height; ++r) {
    for (int c = left; c < right; ++c) {
      image.depth[static_cast<std::size_t>(r) * config.width + c] = static_cast<float>(front);
      image.labels[static_cast<std::size_t>(r) * config.width + c] = PartLabel::kClutter;
    }
  }
  return image;
}

RealSenseConfig Only(bool RealSenseConfig::*effect) {
  RealSenseConfig config;
  for (bool RealSenseConfig::*flag :
       {&RealSenseConfig::disparity_noise, &RealSenseConfig::quantization,
        &RealSenseConfig::range_limits, &RealSenseConfig::invalid_band,
        &RealSenseConfig::stereo_occlusion, &RealSenseConfig::projector_shadow,
        &RealSenseConfig::edge_artifacts}) {
    config.*flag = false;
  }
  if (effect != nullptr) config.*effect = true;
  return config;
}

// The optical depth of a cloud point: body +x is the optical axis.
double Depth(const pcl::PointXYZ& p) { return p.x; }

// The leading invalid columns of row `r`.
int LeadingInvalid(const RealSenseFrame& frame, int width, int r) {
  int c = 0;
  while (c < width && std::isnan(frame.cloud.at(c, r).x)) ++c;
  return c;
}

TEST(RealSenseTest, TheCameraIsTheSheets) {
  const RealSenseConfig config;
  const sim::CameraSpec camera = RealSenseCamera(config);
  EXPECT_EQ(camera.width, 848);
  EXPECT_EQ(camera.height, 480);
  EXPECT_NEAR(sim::PinholeCamera({848, 480, camera.fovy}).focal(), 427, 1e-9);
  // 87 x 58 deg by the sheet; f = 427 px gives 89.6 x 58.7 (Intel's ~90 deg HFOV).
  EXPECT_NEAR(camera.fovy * 180 / M_PI, 58.7, 0.1);
  EXPECT_NEAR(2 * std::atan(424.0 / 427) * 180 / M_PI, 89.6, 0.1);
  EXPECT_NEAR(RealSenseMinDepth(config), 0.169, 0.001);  // f B / 126
}

TEST(RealSenseTest, DepthRmsOnAPlaneIsIntelsClosedFormAt1And2And3Metres) {
  // Noise, quantization and millimetres together, as the unit outputs them.
  RealSenseConfig config = Only(&RealSenseConfig::disparity_noise);
  config.quantization = true;
  for (const double z : {1.0, 2.0, 3.0}) {
    const RealSenseFrame frame =
        RealSenseSimulator(config).Apply(Plane(config, z), Eigen::Isometry3d::Identity(), 5);
    double sum = 0, sum_sq = 0;
    int n = 0;
    for (const pcl::PointXYZ& p : frame.cloud) {
      if (std::isnan(p.x)) continue;
      const double e = Depth(p) - z;
      sum += e, sum_sq += e * e, ++n;
    }
    ASSERT_EQ(n, 848 * 480);
    const double mean = sum / n, rms = std::sqrt(sum_sq / n - mean * mean);
    const double expected = RealSenseDepthRms(z, config);  // 3.7, 15, 34 mm
    EXPECT_NEAR(rms, expected, 0.1 * expected) << z << " m";
    EXPECT_NEAR(mean, 0, 0.05 * expected) << z << " m";
  }
}

TEST(RealSenseTest, TheLeftInvalidBandIsFBOverZPixelsWide) {
  const RealSenseConfig config = Only(&RealSenseConfig::invalid_band);
  for (const double z : {1.0, 2.0}) {
    const RealSenseFrame frame =
        RealSenseSimulator(config).Apply(Plane(config, z), Eigen::Isometry3d::Identity(), 5);
    const double band = RealSenseInvalidBand(z, config);  // 21.4 px at 1 m, 10.7 at 2 m
    for (const int r : {0, 240, 479}) {
      const int invalid = LeadingInvalid(frame, config.width, r);
      EXPECT_NEAR(invalid, band, 1.0) << z << " m, row " << r;
      // Nothing else is missing.
      for (int c = invalid; c < config.width; ++c) ASSERT_FALSE(std::isnan(frame.cloud.at(c, r).x));
    }
  }
}

TEST(RealSenseTest, NothingNearerThanMinZOrFartherThanTheRange) {
  const RealSenseConfig config = Only(&RealSenseConfig::range_limits);
  const RealSenseSimulator camera(config);
  for (const double z : {0.12, 0.16, 10.5}) {
    const RealSenseFrame frame = camera.Apply(Plane(config, z), Eigen::Isometry3d::Identity(), 1);
    for (const std::uint16_t mm : frame.depth_mm) ASSERT_EQ(mm, 0) << z;
  }
  for (const double z : {0.18, 9.5}) {
    const RealSenseFrame frame = camera.Apply(Plane(config, z), Eigen::Isometry3d::Identity(), 1);
    for (const std::uint16_t mm : frame.depth_mm) ASSERT_EQ(mm, std::lround(z * 1000)) << z;
  }
}

TEST(RealSenseTest, TheRightImagerCannotSeeTheWallJustLeftOfABox) {
  // Right of the left imager, the right one sees the box shifted left by more than the wall: the
  // wall's strip left of the box, d_box - d_wall = f B (1/1 - 1/2) = 10.7 px wide, is hidden.
  const RealSenseConfig config = Only(&RealSenseConfig::stereo_occlusion);
  const RealSenseFrame frame = RealSenseSimulator(config).Apply(
      BoxBeforeWall(config, 1.0, 2.0, 400, 500), Eigen::Isometry3d::Identity(), 1);
  const double strip = config.focal * config.baseline * (1 / 1.0 - 1 / 2.0);
  for (const int r : {10, 240, 470}) {
    int hidden = 0;
    for (int c = 0; c < config.width; ++c) {
      if (std::isnan(frame.cloud.at(c, r).x)) {
        EXPECT_LT(c, 400) << "only wall left of the box is hidden";
        EXPECT_GE(c, 400 - strip - 1);
        ++hidden;
      }
    }
    EXPECT_NEAR(hidden, strip, 1.0) << "row " << r;
  }
  // The projector half-way along the baseline shadows half as much, where the scene has no
  // texture of its own.
  RealSenseConfig shadowed = Only(&RealSenseConfig::projector_shadow);
  const RealSenseFrame dark = RealSenseSimulator(shadowed).Apply(
      BoxBeforeWall(config, 1.0, 2.0, 400, 500), Eigen::Isometry3d::Identity(), 1);
  int shadow = 0;
  for (int c = 0; c < config.width; ++c) shadow += std::isnan(dark.cloud.at(c, 240).x);
  EXPECT_NEAR(shadow, strip / 2, 1.0);
}

TEST(RealSenseTest, EdgesFattenAndFlyOnTheFarSideOnly) {
  RealSenseConfig config = Only(&RealSenseConfig::edge_artifacts);
  const RealSenseFrame frame = RealSenseSimulator(config).Apply(
      BoxBeforeWall(config, 1.0, 2.0, 400, 500), Eigen::Isometry3d::Identity(), 3);
  int fattened = 0, flying = 0;
  for (int r = 0; r < config.height; ++r) {
    for (int c = 0; c < config.width; ++c) {
      const double z = Depth(frame.cloud.at(c, r));
      const bool near_edge = (c >= 398 && c < 400) || (c >= 500 && c < 502);
      if (c >= 400 && c < 500) {
        ASSERT_DOUBLE_EQ(z, 1.0);  // the near side keeps its depth
      } else if (!near_edge) {
        ASSERT_NEAR(z, 2.0, 1e-6) << c;  // beyond edge_width: untouched
      } else if (std::abs(z - 1.0) < 1e-6) {
        ++fattened;
      } else if (z > 1.0 && z <= 2.0) {
        ++flying;  // one drawn next to the far depth may round to it
      }
    }
  }
  // Four far-side pixels a row, half of them flying (flying_share 0.5).
  EXPECT_EQ(fattened + flying, 4 * config.height);
  EXPECT_NEAR(flying, 2 * config.height, 0.1 * 2 * config.height);
  config.edge_artifacts = false;
  const RealSenseFrame clean = RealSenseSimulator(config).Apply(
      BoxBeforeWall(config, 1.0, 2.0, 400, 500), Eigen::Isometry3d::Identity(), 3);
  EXPECT_NEAR(Depth(clean.cloud.at(399, 100)), 2.0, 1e-6);
}

TEST(RealSenseTest, Z16IsWholeMillimetresAndTheCloudIsTheBodyFrame) {
  const RealSenseConfig config;  // every effect on
  const RealSenseFrame frame =
      RealSenseSimulator(config).Apply(Plane(config, 1.5), Eigen::Isometry3d::Identity(), 9);
  int valid = 0;
  for (std::size_t i = 0; i < frame.depth_mm.size(); ++i) {
    const pcl::PointXYZ& p = frame.cloud[i];
    if (frame.depth_mm[i] == 0) {
      ASSERT_TRUE(std::isnan(p.x));
      ASSERT_EQ(frame.labels[i], PartLabel::kNone);
      continue;
    }
    ++valid;
    ASSERT_NEAR(p.x * 1000, frame.depth_mm[i], 1e-3);  // body +x = optical z, in mm
  }
  EXPECT_GT(valid, 0.9 * 848 * 480);
  // The image centre looks along body +x; column 0 is to the left (+y), row 0 up (+z).
  EXPECT_NEAR(frame.cloud.at(424, 240).y, 0, 0.01);
  EXPECT_GT(frame.cloud.at(800, 240).x, 1.4);
  EXPECT_LT(frame.cloud.at(800, 240).y, 0);
  EXPECT_GT(frame.cloud.at(424, 0).z, 0);
  // Each point is its pixel's ray at its depth (sim::BackProject), in the body frame.
  for (const auto& [c, r] : {std::pair{0, 0}, std::pair{800, 300}, std::pair{847, 479}}) {
    const pcl::PointXYZ& p = frame.cloud.at(c, r);
    if (std::isnan(p.x)) continue;
    const sim::PinholeCamera camera{848, 480, RealSenseCamera(config).fovy};
    const Eigen::Vector3d expected = sim::BodyFromOptical() * sim::BackProject(camera, c, r, p.x);
    EXPECT_LT((p.getVector3fMap().cast<double>() - expected).norm(), 1e-5) << c << ", " << r;
  }
  // The same seed gives the same frame; another one another.
  const RealSenseFrame again =
      RealSenseSimulator(config).Apply(Plane(config, 1.5), Eigen::Isometry3d::Identity(), 9);
  EXPECT_EQ(again.depth_mm, frame.depth_mm);
  const RealSenseFrame other =
      RealSenseSimulator(config).Apply(Plane(config, 1.5), Eigen::Isometry3d::Identity(), 10);
  EXPECT_NE(other.depth_mm, frame.depth_mm);
}

// The frame is the same however many cores there are (sensors_sim/noise_slices.h); some pixels
// saw nothing, so rows draw odd numbers of values.
TEST(RealSenseTest, AFrameIsTheSameOnOneTwoOrThreeCores) {
  const RealSenseConfig config;
  sim::DepthImage image = Plane(config, 1.5);
  for (std::size_t i = 0; i < image.depth.size(); i += 7) {
    image.depth[i] = std::numeric_limits<float>::quiet_NaN();
  }
  const RealSenseSimulator realsense{config};
  const int measured = testing::MeasuredAndSameOnEveryCoreCount(
      {1, 2, 3}, [&] { return realsense.Apply(image, {}, 4).cloud; });
  EXPECT_GT(measured, static_cast<int>(image.depth.size()) / 2);
}

TEST(RealSenseTest, TheD455HasTheLongerBaselineAndLessNoise) {
  const RealSenseConfig d455 = D455Config();
  EXPECT_DOUBLE_EQ(d455.baseline, 0.095);
  EXPECT_NEAR(RealSenseMinDepth(d455), 0.325, 0.001);
  EXPECT_NEAR(RealSenseDepthRms(4.0, d455), 0.031, 0.001);  // the sheet: 31 mm at 4 m, s 0.08
  EXPECT_LT(RealSenseDepthRms(2.0, d455), RealSenseDepthRms(2.0, RealSenseConfig{}) * 0.55);
}

TEST(RealSenseTest, ARenderedFrameOfTheGolfCartHasItsParts) {
  sim::SceneDescription scene;
  scene.vehicle = models::BuildVehicle(testing::CatalogSpec("golf_cart"));
  const RealSenseConfig config;
  scene.cameras.push_back(RealSenseCamera(config));
  auto world = sim::SimWorld::Create(scene);
  ASSERT_TRUE(world.ok()) << world.error().Message();
  auto context = sim::OffscreenContext::Create(config.width, config.height);
  ASSERT_TRUE(context.ok()) << context.error().Message();
  auto renderer = sim::DepthRenderer::Create(*world.value(), *context.value(), 1);
  ASSERT_TRUE(renderer.ok()) << renderer.error().Message();
  // Beside the driver's door, 1.2 m up, looking at the cab 47.6 deg down (the G1's mount).
  const Eigen::Isometry3d head = Eigen::Translation3d(0.2, 1.3, 1.2) *
                                 Eigen::AngleAxisd(-M_PI / 2, Eigen::Vector3d::UnitZ()) *
                                 Eigen::AngleAxisd(0.8308, Eigen::Vector3d::UnitY());
  auto frame = RealSenseSimulator(config).Capture(*world.value(), *renderer.value(), head, 4);
  ASSERT_TRUE(frame.ok()) << frame.error().Message();
  EXPECT_EQ(frame.value().cloud.width, 848u);
  EXPECT_EQ(frame.value().cloud.height, 480u);
  int floor = 0, valid = 0;
  for (std::size_t i = 0; i < frame.value().labels.size(); ++i) {
    valid += frame.value().depth_mm[i] > 0;
    floor += frame.value().labels[i] == PartLabel::kFloor;
  }
  EXPECT_GT(valid, 0.5 * 848 * 480);
  EXPECT_GT(floor, 1000);
  // A renderer of another size is refused.
  RealSenseConfig wide = config;
  wide.width = 1280, wide.height = 720, wide.focal = 640;
  EXPECT_FALSE(RealSenseSimulator(wide).Capture(*world.value(), *renderer.value(), head, 4).ok());
}

}  // namespace
}  // namespace ingress::sensors_sim
