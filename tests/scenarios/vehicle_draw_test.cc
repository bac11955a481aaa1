// A scenario's figures and features drawn onto a scene's vehicle (scenarios/vehicle_draw.h), and
// the scenario format's `figures:` and `features:` sections.
#include "scenarios/vehicle_draw.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "models/vehicle_features.h"
#include "scenarios/scenario.h"
#include "tests/support/catalog.h"

namespace ingress::scenarios {
namespace {

using testing::CatalogSpec;

constexpr double kDeg = std::numbers::pi / 180;

Scenario Parse(const std::string& yaml) {
  auto parsed = ParseScenarioYaml(yaml, "s.yaml", "/base");
  EXPECT_TRUE(parsed.ok()) << parsed.error().Message();
  return parsed.ok() ? parsed.value() : Scenario{};
}

std::string ParseError(const std::string& yaml) {
  auto parsed = ParseScenarioYaml(yaml, "s.yaml", "/base");
  EXPECT_FALSE(parsed.ok()) << yaml;
  return parsed.ok() ? "" : parsed.error().Message();
}

TEST(VehicleDrawTest, TheRealisticSweepDrawsValidVehiclesWithEveryFeature) {
  auto scenario = LoadScenario(std::string(INGRESS_SOURCE_DIR) + "/scenarios/realistic_sweep.yaml");
  ASSERT_TRUE(scenario.ok()) << scenario.error().Message();
  const Scenario& s = scenario.value();
  EXPECT_EQ(s.features.size(), models::FeatureOptions().size()) << "the sweep draws every option";
  std::map<std::string, int> on;
  for (const std::string& name : s.vehicles) {
    const models::VehicleSpec spec = CatalogSpec(name);
    for (std::uint64_t seed = 0; seed < 25; ++seed) {
      auto drawn = DrawVehicle(spec, s.figures, s.features, seed);
      ASSERT_TRUE(drawn.ok()) << name << " " << seed << ": " << drawn.error().Message();
      EXPECT_TRUE(models::CheckGeometry(drawn.value()).ok());
      EXPECT_GE(drawn.value().floor_height, 0.25 - 1e-12);
      EXPECT_LE(drawn.value().floor_height, 0.45 + 1e-12);
      EXPECT_GE(drawn.value().steering_wheel_tilt, 20 * kDeg - 1e-12);
      EXPECT_LE(drawn.value().steering_wheel_tilt, 60 * kDeg + 1e-12);
      for (const models::FeatureOption& option : models::FeatureOptions()) {
        on[option.key] += models::FeatureValue(drawn.value().features, option.key) != 0;
      }
    }
  }
  for (const models::FeatureOption& option : models::FeatureOptions()) {
    EXPECT_GT(on[option.key], 0) << option.key << " never drawn on";
  }
}

TEST(VehicleDrawTest, DrawsAreReproducibleAndFollowTheirProbabilities) {
  const Scenario s = Parse(R"(name: d
features:
  cage: 0.5
  cage_height: [1.8, 2.0]
  roof: 1
  gauges: {p: 0, range: [1, 3]}
  lip_depth: {p: 1, range: [0.05, 0.1]}
  floor_slope_deg: [-3, 3]
)");
  const models::VehicleSpec cart = CatalogSpec("golf_cart");
  auto a = DrawVehicle(cart, s.figures, s.features, 7);
  auto b = DrawVehicle(cart, s.figures, s.features, 7);
  ASSERT_TRUE(a.ok() && b.ok());
  EXPECT_EQ(a.value().features, b.value().features);
  int cages = 0;
  constexpr int kDraws = 400;
  for (std::uint64_t seed = 0; seed < kDraws; ++seed) {
    auto drawn = DrawVehicle(cart, s.figures, s.features, seed);
    ASSERT_TRUE(drawn.ok()) << drawn.error().Message();
    const models::VehicleFeatures& f = drawn.value().features;
    cages += f.cage > 0;
    EXPECT_EQ(f.roof, f.cage) << "a roof whenever there is a cage to carry it, none without";
    EXPECT_EQ(f.gauges, 0);
    EXPECT_GE(f.lip_depth, 0.05);
    EXPECT_LE(f.lip_depth, 0.1);
    EXPECT_LE(std::abs(f.floor_slope), 3 * kDeg + 1e-12);
  }
  // Binomial(400, 0.5): 5 standard deviations either side.
  EXPECT_NEAR(cages, kDraws / 2, 5 * std::sqrt(kDraws * 0.25));
}

TEST(VehicleDrawTest, ImpossibleDrawsAreAnError) {
  const Scenario s = Parse("name: d\nfeatures:\n  pedal_forward: [0.19, 0.2]\n");
  auto drawn = DrawVehicle(CatalogSpec("golf_cart"), s.figures, s.features, 1);
  ASSERT_FALSE(drawn.ok());
  EXPECT_NE(drawn.error().what.find("features.pedal_forward"), std::string::npos)
      << drawn.error().what;
}

TEST(VehicleDrawTest, BadSectionsNameTheKey) {
  EXPECT_NE(ParseError("name: d\nfeatures:\n  gizmo: 0.5\n").find("features.gizmo"),
            std::string::npos);
  EXPECT_NE(ParseError("name: d\nfeatures:\n  floor_slope: [1, 2]\n").find("_deg"),
            std::string::npos);
  EXPECT_NE(ParseError("name: d\nfeatures:\n  cage: 1.5\n").find("s.yaml:3"), std::string::npos);
  EXPECT_NE(ParseError("name: d\nfeatures:\n  cage: {p: 0.5, range: [1, 1]}\n")
                .find("unknown key 'features.cage.range'"),
            std::string::npos);
  EXPECT_NE(ParseError("name: d\nfeatures:\n  lip_depth: {p: 0.5}\n").find("needs its range"),
            std::string::npos);
  EXPECT_NE(ParseError("name: d\nfeatures:\n  lip_depth: [0.1, 0.5]\n").find("not in [0, 0.2]"),
            std::string::npos);
  EXPECT_NE(ParseError("name: d\nfigures:\n  floor_height: [0.3, 0.2]\n").find("min is above max"),
            std::string::npos);
  EXPECT_NE(ParseError("name: d\nfigures:\n  steering_wheel_tilt: [20, 30]\n")
                .find("figures.steering_wheel_tilt"),
            std::string::npos);
  const Scenario s = Parse("name: d\nfigures:\n  steering_wheel_tilt_deg: [20, 30]\n");
  ASSERT_EQ(s.figures.size(), 1u);
  EXPECT_NEAR(s.figures[0].range.max, 30 * kDeg, 1e-12);
}

}  // namespace
}  // namespace ingress::scenarios
