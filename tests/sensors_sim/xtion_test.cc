// The Xtion model against closed forms: noise, quantization, range, shadow, dropout.
#include "sensors_sim/xtion.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>
#include <set>
#include <vector>

#include "models/vehicle_geometry.h"
#include "tests/support/catalog.h"
#include "tests/support/same_on_every_core_count.h"

namespace ingress::sensors_sim {
namespace {

using models::PartLabel;

constexpr double kFovy = std::numbers::pi / 4;

sim::DepthImage Flat(double z, PartLabel label = PartLabel::kClutter) {
  sim::DepthImage image;
  image.camera = {640, 480, kFovy};
  image.depth.assign(640 * 480, static_cast<float>(z));
  image.labels.assign(640 * 480, label);
  return image;
}

XtionConfig Only(bool XtionConfig::*effect) {
  XtionConfig config;
  for (bool XtionConfig::*flag :
       {&XtionConfig::range_limits, &XtionConfig::quantization, &XtionConfig::axial_noise,
        &XtionConfig::lateral_noise, &XtionConfig::grazing_dropout, &XtionConfig::window_holes,
        &XtionConfig::projector_shadow, &XtionConfig::sunlight}) {
    config.*flag = false;
  }
  if (effect != nullptr) config.*effect = true;
  return config;
}

// The optical depth of a cloud point: body +x is the optical axis.
double Depth(const pcl::PointXYZ& p) { return p.x; }

TEST(XtionTest, FocalLengthIsTheDatasheets) {
  EXPECT_NEAR(sim::PinholeCamera({640, 480, kFovy}).focal(), 579.4, 0.05);  // specs/sensors.md
}

TEST(XtionTest, AxialNoiseSigmaMatchesNguyenAt1And2And35Metres) {
  for (double z : {1.0, 2.0, 3.5}) {
    const XtionSimulator xtion(Only(&XtionConfig::axial_noise));
    const XtionFrame frame = xtion.Apply(Flat(z), Eigen::Isometry3d::Identity(), 17);
    double sum = 0, sum_sq = 0;
    int n = 0;
    for (int r = 140; r < 340; ++r) {  // near the centre: incidence under 10 deg
      for (int c = 220; c < 420; ++c) {
        const double e = Depth(frame.cloud.at(c, r)) - z;
        sum += e, sum_sq += e * e, ++n;
      }
    }
    const double mean = sum / n;
    const double sigma = std::sqrt(sum_sq / n - mean * mean);
    const double expected = 0.0012 + 0.0019 * (z - 0.4) * (z - 0.4);  // Nguyen et al. 2012
    EXPECT_NEAR(sigma, expected, 0.1 * expected) << "at " << z << " m";
    EXPECT_NEAR(AxialNoiseSigma(z, 0.1), expected, 1e-12);
  }
}

TEST(XtionTest, QuantizationStepsHaveThePredictedSize) {
  const XtionSimulator xtion(Only(&XtionConfig::quantization));
  for (double z0 : {1.0, 2.0, 3.5}) {
    sim::DepthImage ramp = Flat(z0);
    // Depth rising by a twentieth of a quantum per pixel along each row: 32 quanta wide.
    const double slope = QuantizationStep(z0, 579.4, xtion.config()) / 20;
    for (int r = 0; r < 480; ++r) {
      for (int c = 0; c < 640; ++c) ramp.depth[r * 640 + c] = static_cast<float>(z0 + slope * c);
    }
    const XtionFrame frame = xtion.Apply(ramp, Eigen::Isometry3d::Identity(), 1);
    std::set<float> levels;
    for (int c = 0; c < 640; ++c) levels.insert(static_cast<float>(Depth(frame.cloud.at(c, 240))));
    std::vector<float> sorted(levels.begin(), levels.end());
    ASSERT_GE(sorted.size(), 3u);
    const double mid = sorted[sorted.size() / 2];
    const double step = sorted[sorted.size() / 2 + 1] - sorted[sorted.size() / 2];
    const double predicted = QuantizationStep(mid, 579.4, xtion.config());
    EXPECT_NEAR(step, predicted, 0.05 * predicted) << "at " << z0 << " m";
  }
  // specs/sensors.md: about 2.9 mm at 1 m, 26 mm at 3 m.
  EXPECT_NEAR(QuantizationStep(1.0, 579.4, XtionConfig{}), 0.0029, 0.0001);
  EXPECT_NEAR(QuantizationStep(3.0, 579.4, XtionConfig{}), 0.026, 0.0005);
}

TEST(XtionTest, RangeLimits) {
  const XtionSimulator xtion(Only(&XtionConfig::range_limits));
  EXPECT_TRUE(std::isnan(xtion.Apply(Flat(0.6), {}, 1).cloud.at(320, 240).x));
  EXPECT_TRUE(std::isnan(xtion.Apply(Flat(4.5), {}, 1).cloud.at(320, 240).x));
  const XtionFrame inside = xtion.Apply(Flat(2.0), {}, 1);
  EXPECT_FLOAT_EQ(inside.cloud.at(320, 240).x, 2.0f);
  EXPECT_EQ(inside.labels[240 * 640 + 320], PartLabel::kClutter);
  EXPECT_EQ(xtion.Apply(Flat(4.5), {}, 1).labels[0], PartLabel::kNone);
}

// A box at 1 m in front of a wall at 3 m: the projector (to the camera's right) leaves a band of
// about f b (1/1 - 1/3) = 29 px without pattern just left of the box, none on its right.
TEST(XtionTest, ProjectorShadowFallsLeftOfAForegroundEdge) {
  sim::DepthImage image = Flat(3.0);
  for (int r = 0; r < 480; ++r) {
    for (int c = 300; c < 400; ++c) image.depth[r * 640 + c] = 1.0f;
  }
  const XtionSimulator xtion(Only(&XtionConfig::projector_shadow));
  const XtionFrame frame = xtion.Apply(image, {}, 1);
  int band = 0;
  for (int c = 0; c < 640; ++c) band += std::isnan(frame.cloud.at(c, 240).x);
  const double predicted = 579.4 * 0.075 * (1.0 / 1.0 - 1.0 / 3.0);
  EXPECT_NEAR(band, predicted, 1.0);
  EXPECT_TRUE(std::isnan(frame.cloud.at(299, 240).x));
  EXPECT_TRUE(std::isnan(frame.cloud.at(272, 240).x));
  EXPECT_FALSE(std::isnan(frame.cloud.at(268, 240).x));
  EXPECT_FALSE(std::isnan(frame.cloud.at(400, 240).x)) << "no shadow right of the box";
  EXPECT_FALSE(std::isnan(frame.cloud.at(350, 240).x)) << "the box itself is lit";
}

// Flat ground seen from 1.3 m, looking straight ahead: incidence rises toward the horizon; what
// is dropped is past 75 deg, what is kept is under it (one pixel of slack for the normal).
TEST(XtionTest, GrazingDropout) {
  sim::DepthImage ground = Flat(1.0, PartLabel::kGround);
  const sim::PinholeCamera camera = ground.camera;
  std::vector<double> cos_incidence(640 * 480, 0);
  for (int r = 0; r < 480; ++r) {
    const double yn = (r + 0.5 - camera.cy()) / camera.focal();
    for (int c = 0; c < 640; ++c) {
      const double xn = (c + 0.5 - camera.cx()) / camera.focal();
      const std::size_t i = r * 640 + c;
      ground.depth[i] = yn > 0 ? static_cast<float>(1.3 / yn) : NAN;
      cos_incidence[i] = yn / std::sqrt(xn * xn + yn * yn + 1);
    }
  }
  const XtionSimulator xtion(Only(&XtionConfig::grazing_dropout));
  const XtionFrame frame = xtion.Apply(ground, {}, 1);
  int dropped = 0;
  for (int r = 242; r < 479; ++r) {
    for (int c = 1; c < 639; c += 3) {
      const double theta = std::acos(cos_incidence[r * 640 + c]) * 180 / std::numbers::pi;
      const bool gone = std::isnan(frame.cloud.at(c, r).x);
      dropped += gone;
      if (theta > 75.5) {
        EXPECT_TRUE(gone) << c << ", " << r << " at " << theta << " deg";
      } else if (theta < 74.5) {
        EXPECT_FALSE(gone) << c << ", " << r << " at " << theta << " deg";
      }
    }
  }
  EXPECT_GT(dropped, 0);
}

TEST(XtionTest, WindowHolesErodeAroundMissingData) {
  sim::DepthImage image = Flat(2.0);
  for (int r = 0; r < 480; ++r) {
    for (int c = 0; c < 320; ++c) image.depth[r * 640 + c] = NAN;
  }
  const XtionSimulator xtion(Only(&XtionConfig::window_holes));
  const XtionFrame frame = xtion.Apply(image, {}, 1);
  EXPECT_TRUE(std::isnan(frame.cloud.at(320, 240).x)) << "half of its window is empty";
  EXPECT_FALSE(std::isnan(frame.cloud.at(330, 240).x)) << "its window is full";
}

TEST(XtionTest, SunlightBlanksAndSeedsRepeat) {
  EXPECT_FALSE(XtionSimulator(Only(&XtionConfig::sunlight)).Apply(Flat(2), {}, 1).cloud.is_dense);
  for (const auto& p : XtionSimulator(Only(&XtionConfig::sunlight)).Apply(Flat(2), {}, 1).cloud) {
    ASSERT_TRUE(std::isnan(p.x));
  }
  const XtionSimulator xtion{XtionConfig{}};
  const XtionFrame a = xtion.Apply(Flat(2.0), {}, 5), b = xtion.Apply(Flat(2.0), {}, 5);
  const XtionFrame c = xtion.Apply(Flat(2.0), {}, 6);
  int same = 0, differ = 0;
  for (std::size_t i = 0; i < a.cloud.size(); ++i) {
    const bool both_nan = std::isnan(a.cloud[i].x) && std::isnan(b.cloud[i].x);
    same += both_nan || a.cloud[i].x == b.cloud[i].x;
    differ +=
        !(std::isnan(a.cloud[i].x) && std::isnan(c.cloud[i].x)) && a.cloud[i].x != c.cloud[i].x;
  }
  EXPECT_EQ(same, static_cast<int>(a.cloud.size()));
  EXPECT_GT(differ, 1000);
}

// The frame is the same however many cores there are (sensors_sim/noise_slices.h: a row's spare
// normal draw carries into the next row of its slice, and the slices once followed the cores, so
// a frame on one core differed from one on two). Some pixels saw nothing, so rows draw odd
// numbers of values.
TEST(XtionTest, AFrameIsTheSameOnOneTwoThreeOrSevenCores) {
  sim::DepthImage image = Flat(2.0);
  for (std::size_t i = 0; i < image.depth.size(); i += 7) {
    image.depth[i] = std::numeric_limits<float>::quiet_NaN();
  }
  const XtionSimulator xtion{XtionConfig{}};
  const int measured = testing::MeasuredAndSameOnEveryCoreCount(
      {1, 2, 3, 7}, [&] { return xtion.Apply(image, {}, 9).cloud; });
  EXPECT_GT(measured, 200000);
}

// The whole chain on a rendered golf cart: an organized 640 x 480 cloud with the pose in
// VIEWPOINT, labels where there is data, and the measured points near the ideal ones.
TEST(XtionTest, CaptureOfTheGolfCart) {
  sim::SceneDescription scene;
  scene.vehicle = models::BuildVehicle(testing::CatalogSpec("golf_cart"));
  auto world = sim::SimWorld::Create(scene);
  ASSERT_TRUE(world.ok()) << world.error().Message();
  auto context = sim::OffscreenContext::Create(640, 480);
  ASSERT_TRUE(context.ok());
  auto renderer = sim::DepthRenderer::Create(*world.value(), *context.value());
  ASSERT_TRUE(renderer.ok());
  const Eigen::Isometry3d pose = Eigen::Translation3d(0.2, -1.6, 1.3) *
                                 Eigen::AngleAxisd(std::numbers::pi / 2, Eigen::Vector3d::UnitZ()) *
                                 Eigen::AngleAxisd(0.6, Eigen::Vector3d::UnitY());
  const XtionSimulator xtion{XtionConfig{}};
  auto frame = xtion.Capture(*world.value(), *renderer.value(), pose, 3);
  ASSERT_TRUE(frame.ok()) << frame.error().Message();
  const XtionFrame& f = frame.value();
  EXPECT_EQ(f.cloud.width, 640u);
  EXPECT_EQ(f.cloud.height, 480u);
  EXPECT_TRUE(f.cloud.sensor_origin_.head<3>().isApprox(Eigen::Vector3f(0.2f, -1.6f, 1.3f)));
  int valid = 0, floor = 0, close = 0;
  for (std::size_t i = 0; i < f.cloud.size(); ++i) {
    const bool has = !std::isnan(f.cloud[i].x);
    EXPECT_EQ(has, f.labels[i] != PartLabel::kNone);
    if (!has) continue;
    ++valid;
    floor += f.labels[i] == PartLabel::kFloor;
    if (!std::isnan(f.ideal_cloud[i].x)) {
      close += (f.cloud[i].getVector3fMap() - f.ideal_cloud[i].getVector3fMap()).norm() < 0.05f;
    }
  }
  EXPECT_GT(valid, 150000);
  EXPECT_GT(floor, 5000);
  EXPECT_GT(close, 0.9 * valid);
}

}  // namespace
}  // namespace ingress::sensors_sim
