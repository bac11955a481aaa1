// The accuracy suites' scene: a catalog vehicle at a random pose with clutter, rendered, its
// walkaround model fused, and the vehicle found in it with the catalog's default configuration;
// and the (vehicle, seed) cases they run over. Failures are test failures, not crashes.
#ifndef INGRESS_TESTS_SUPPORT_WALKAROUND_SCENE_H_
#define INGRESS_TESTS_SUPPORT_WALKAROUND_SCENE_H_

#include <gtest/gtest.h>

#include <cstdint>
#include <initializer_list>
#include <numbers>
#include <optional>
#include <ostream>
#include <random>
#include <string>
#include <vector>

#include "models/vehicle_geometry.h"
#include "models/vehicle_truth.h"
#include "perception/scene_vehicle.h"
#include "sensors_sim/walkaround.h"
#include "sensors_sim/xtion.h"
#include "sim/clutter.h"
#include "tests/support/catalog.h"
#include "tests/support/rendered_scene.h"
#include "scenarios/catalog_config.h"

namespace ingress::testing {

struct CatalogCase {
  std::string vehicle;
  std::uint64_t seed;
};
inline void PrintTo(const CatalogCase& c, std::ostream* out) {
  *out << c.vehicle << " seed " << c.seed;
}
// Every catalog vehicle with each seed.
inline std::vector<CatalogCase> CatalogCases(std::initializer_list<std::uint64_t> seeds) {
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
  std::optional<perception::SceneVehicle> found;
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
  auto model =
      sensors_sim::CaptureWalkaround(*out.rendered.world, *out.rendered.renderer,
                                     sensors_sim::XtionSimulator{sensors_sim::XtionConfig{}},
                                     out.truth, out.scene.placement, walk, c.seed);
  ASSERT_TRUE(model.ok()) << model.error().Message();
  out.model = std::move(model).value();
  auto config = scenarios::CatalogDefaultConfig();
  ASSERT_TRUE(config.ok()) << config.error().Message();
  out.config = config.value();
  out.config.seed = c.seed;
  auto found = perception::FindSceneVehicle(out.model.cloud, out.config);
  ASSERT_TRUE(found.ok()) << found.error().Message();
  out.found = std::move(found).value();
}

}  // namespace ingress::testing

#endif  // INGRESS_TESTS_SUPPORT_WALKAROUND_SCENE_H_
