// The accuracy suites' scene: a catalog vehicle at a random pose with clutter, rendered, its
// walkaround model fused, and the vehicle found in it with the catalog's default configuration;
// and the (vehicle, seed) cases they run over. Failures are test failures, not crashes.
#ifndef INGRESS_TESTS_SUPPORT_WALKAROUND_SCENE_H_
#define INGRESS_TESTS_SUPPORT_WALKAROUND_SCENE_H_

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <initializer_list>
#include <numbers>
#include <optional>
#include <ostream>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "models/vehicle_geometry.h"
#include "models/vehicle_truth.h"
#include "perception/pipeline.h"
#include "scenarios/catalog_config.h"
#include "sensors_sim/walkaround.h"
#include "sensors_sim/xtion.h"
#include "sim/clutter.h"
#include "tests/support/catalog.h"
#include "tests/support/rendered_scene.h"

namespace ingress::testing {

struct CatalogCase {
  std::string vehicle;
  std::uint64_t seed;
};
inline void PrintTo(const CatalogCase& c, std::ostream* out) {
  *out << c.vehicle << " seed " << c.seed;
}
// The seeds an accuracy suite runs: those INGRESS_ACCURACY_SEEDS lists ("1,2,3", for the issues'
// tables) when it is set, else `defaults` (what CI runs). A malformed list stops the program with
// the value it could not read: the cases are made before any test runs.
inline std::vector<std::uint64_t> AccuracySeeds(std::initializer_list<std::uint64_t> defaults) {
  const char* listed = std::getenv("INGRESS_ACCURACY_SEEDS");
  if (listed == nullptr || *listed == '\0') return defaults;
  std::vector<std::uint64_t> seeds;
  std::stringstream items(listed);
  std::string item;
  while (std::getline(items, item, ',')) {
    // Digits only (std::stoull alone would take "-1" and " 2"), and no more than 19 of them.
    if (item.empty() || item.size() > 19 ||
        item.find_first_not_of("0123456789") != std::string::npos) {
      std::fprintf(stderr,
                   "INGRESS_ACCURACY_SEEDS=\"%s\": \"%s\" is not a seed (want e.g. 1,2,3)\n",
                   listed, item.c_str());
      std::exit(2);
    }
    seeds.push_back(std::stoull(item));
  }
  return seeds;
}
// Every catalog vehicle with each seed.
inline std::vector<CatalogCase> CatalogCases(const std::vector<std::uint64_t>& seeds) {
  std::vector<CatalogCase> cases;
  for (const models::CatalogEntry& entry : Catalog()) {
    for (const std::uint64_t seed : seeds) cases.push_back({entry.spec.name, seed});
  }
  return cases;
}
// "golf_cart_seed1": the name INSTANTIATE_TEST_SUITE_P gives each case.
inline std::string CatalogCaseName(const ::testing::TestParamInfo<CatalogCase>& info) {
  return info.param.vehicle + "_seed" + std::to_string(info.param.seed);
}

struct WalkaroundScene {
  sim::SceneDescription scene;
  models::VehicleTruth truth;
  RenderedScene rendered;
  sensors_sim::WalkaroundModel model;
  perception::Config config;  // the catalog's defaults, seeded with the case's seed
  std::optional<perception::ModelPerception> perceived;  // the model through the pipeline
};

// Builds `out` for the case: the placement draws from `rng` (callers keep drawing from it), six
// clutter objects beyond the walkaround path as a parking lot would have them, a walkaround of
// `frames` Xtion frames. Use as ASSERT_NO_FATAL_FAILURE(MakeWalkaroundScene(c, rng, scene)).
inline void MakeWalkaroundScene(const CatalogCase& c, std::mt19937_64& rng, WalkaroundScene& out,
                                int frames = sensors_sim::WalkaroundConfig{}.frames) {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  out.scene.vehicle = models::BuildVehicle(CatalogSpec(c.vehicle));
  out.scene.placement = {-1 + 2 * u(rng), -1 + 2 * u(rng), 2 * std::numbers::pi * u(rng)};
  out.truth = models::ComputeTruth(out.scene.vehicle.spec);
  auto clutter = sim::PlaceClutter({.count = 6}, out.truth, out.scene.placement, c.seed);
  ASSERT_TRUE(clutter.ok()) << clutter.error().Message();
  out.scene.clutter = clutter.value();
  out.rendered = MakeRenderedScene(out.scene);
  ASSERT_TRUE(out.rendered.ok());
  sensors_sim::WalkaroundConfig walk;
  walk.frames = frames;
  const sensors_sim::XtionSimulator xtion{sensors_sim::XtionConfig{}};
  auto model = sensors_sim::CaptureWalkaround(
      *out.rendered.world,
      sensors_sim::XtionDepthCamera(xtion, *out.rendered.world, *out.rendered.renderer), out.truth,
      out.scene.placement, walk, c.seed);
  ASSERT_TRUE(model.ok()) << model.error().Message();
  out.model = std::move(model).value();
  auto config = scenarios::CatalogDefaultConfig();
  ASSERT_TRUE(config.ok()) << config.error().Message();
  out.config = config.value();
  out.config.seed = c.seed;
  auto perceived = perception::PerceiveModel(out.model.cloud, out.config);
  ASSERT_TRUE(perceived.ok()) << perceived.error().Message();
  out.perceived = std::move(perceived).value();
}

// The first perception stage graded on the scene: the rectangle found in the walkaround
// model against the truth footprint, in the world frame, at the targets: centre under
// 5 cm, heading under 1.5 deg (modulo 180: front and back are resolved later), length and width
// under 5 cm. Measured on seeds 1 to 3, all eight vehicles: length +15.8 to +34.2 mm, width +11.7
// to +35.8 mm, always over (the fused surface lies a little outside the true one; on an ideal
// walkaround, true poses and no noise, the golf cart's errors are 0.9 mm and 0.9 mm, so the
// estimator is not what limits this). The walkaround accuracy suite calls this on each of its
// scenes, so the rectangle is graded on its walkarounds without rendering any of its own. Prints
// one row of the table the issue asks for.
inline void ExpectRectangleMatchesTheTruth(const CatalogCase& c, const WalkaroundScene& s) {
  ASSERT_TRUE(s.perceived.has_value());
  constexpr double kDeg = std::numbers::pi / 180;
  const perception::VehicleRectangle& r = s.perceived->scene.vehicle.rectangle;
  const Eigen::Isometry3d world_from_rectified =
      s.perceived->scene.ground.rectified_from_input.inverse();
  const Eigen::Vector3d centre = world_from_rectified * Eigen::Vector3d(r.x, r.y, 0);
  const Eigen::Vector3d axis =
      world_from_rectified.linear() * Eigen::Vector3d(std::cos(r.theta), std::sin(r.theta), 0);
  const Eigen::Vector3d true_centre = s.scene.placement.WorldFromVehicle() *
                                      Eigen::Vector3d(s.truth.footprint.x, s.truth.footprint.y, 0);
  const double true_heading = s.scene.placement.yaw + s.truth.footprint.theta;
  const double centre_error = (centre - true_centre).head<2>().norm();
  double heading_error =
      std::fmod(std::abs(std::atan2(axis.y(), axis.x()) - true_heading), std::numbers::pi);
  heading_error = std::min(heading_error, std::numbers::pi - heading_error);
  const double length_error = r.length - s.truth.footprint.length;
  const double width_error = r.width - s.truth.footprint.width;
  std::printf(
      "rectangle | %-26s | %2llu | centre %6.1f mm | heading %5.2f deg | length %+6.1f mm "
      "| width %+6.1f mm | %6.1f ms |\n",
      c.vehicle.c_str(), static_cast<unsigned long long>(c.seed), centre_error * 1000,
      heading_error / kDeg, length_error * 1000, width_error * 1000,
      s.perceived->scene.timing.vehicle_ms);
  EXPECT_LT(centre_error, 0.05);
  EXPECT_LT(heading_error, 1.5 * kDeg);
  EXPECT_LT(std::abs(length_error), 0.05);
  EXPECT_LT(std::abs(width_error), 0.05);
}

}  // namespace ingress::testing

#endif  // INGRESS_TESTS_SUPPORT_WALKAROUND_SCENE_H_
