// The simulated sensors' settings tree: every field reached by one key, every key round-tripping,
// and a scenario's simulation: section changing what the sensors capture.
#include "sensors_sim/simulation_settings.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "models/vehicle_geometry.h"
#include "models/vehicle_truth.h"
#include "scenarios/scenario.h"
#include "scenarios/scene_plan.h"
#include "sensors_sim/sensor_poses.h"
#include "tests/support/catalog.h"
#include "tests/support/rendered_scene.h"
#include "tests/support/settings_tree.h"

namespace ingress::sensors_sim {
namespace {

TEST(SimulationSettingsTest, EveryFieldHasExactlyOneKey) {
  using testing::KeysDirectlyUnder;
  using testing::MemberCount;
  const SettingsTableBase& table = SimulationSettingsTable();
  EXPECT_EQ(MemberCount<XtionConfig>(), KeysDirectlyUnder(table, "xtion."));
  EXPECT_EQ(MemberCount<HokuyoConfig>(), KeysDirectlyUnder(table, "hokuyo."));
  // The walkaround's own keys, its tsdf group and its stereo group.
  EXPECT_EQ(MemberCount<WalkaroundConfig>(), KeysDirectlyUnder(table, "walkaround.") + 2);
  EXPECT_EQ(MemberCount<TsdfConfig>(), KeysDirectlyUnder(table, "walkaround.tsdf."));
  EXPECT_EQ(MemberCount<WalkaroundConfig::FrameUse>(),
            KeysDirectlyUnder(table, "walkaround.stereo."));
  EXPECT_EQ(MemberCount<RealSenseConfig>(), KeysDirectlyUnder(table, "d435i."));
  EXPECT_EQ(MemberCount<RealSenseConfig>(), KeysDirectlyUnder(table, "d455."));
  EXPECT_EQ(MemberCount<Mid360Config>(), KeysDirectlyUnder(table, "mid360."));
  EXPECT_EQ(MemberCount<SimulationSettings>(), 6u);
  EXPECT_EQ(KeysDirectlyUnder(table, ""), 0u);
  std::string problem;
  EXPECT_TRUE(SimulationSettingsTable().FieldsDistinct(&problem)) << problem;
}

TEST(SimulationSettingsTest, EveryKeyRoundTripsThroughSetDumpAndYaml) {
  testing::ExpectEveryKeyRoundTrips(SimulationSettingsTable(), SimulationSettings{});
}

TEST(SimulationSettingsTest, DefaultsAreValidAndListsReadBack) {
  EXPECT_TRUE(ValidateSimulationSettings({}).ok());
  SimulationSettings settings;
  ASSERT_TRUE(SimulationSettingsTable()
                  .Apply("walkaround.icp_fallback_correspondences=0.06, 0.12", settings)
                  .ok());
  EXPECT_EQ(settings.walkaround.icp_fallback_correspondences, (std::vector<double>{0.06, 0.12}));
  EXPECT_NE(SimulationSettingsTable().Dump(settings).find(
                "icp_fallback_correspondences: [0.06, 0.12]  #"),
            std::string::npos);
  // The walkaround's own checks run too: the gates must ascend.
  ASSERT_TRUE(SimulationSettingsTable()
                  .Apply("walkaround.icp_fallback_correspondences=0.2,0.1", settings)
                  .ok());
  const Status status = ValidateSimulationSettings(settings);
  ASSERT_FALSE(status.ok());
  EXPECT_EQ(status.error().where, "walkaround.icp_fallback_correspondences");
}

TEST(SimulationSettingsTest, ABadScenarioValueNamesTheFileAndLine) {
  auto parsed = scenarios::ParseScenarioYaml(
      "name: t\nvehicles: [golf_cart]\nsimulation:\n  xtion:\n    max_range: 40000\n", "s.yaml",
      ".");
  ASSERT_FALSE(parsed.ok());
  EXPECT_EQ(parsed.error().where, "s.yaml:5");
  EXPECT_NE(parsed.error().what.find("xtion.max_range = '40000' is outside its range"),
            std::string::npos)
      << parsed.error().what;
}

// A scenario that switches the Xtion's sunlight on and raises the Hokuyo's noise: its scenes'
// sensors capture what those settings say, the same world and seeds otherwise.
TEST(SimulationSettingsTest, AScenarioSwitchesSunlightOnAndRaisesTheHokuyosNoise) {
  const std::string base = "name: t\nvehicles: [golf_cart]\ncount: 1\n";
  auto plain = scenarios::ParseScenarioYaml(base, "plain.yaml", ".");
  auto harsh = scenarios::ParseScenarioYaml(
      base +
          "simulation:\n  xtion:\n    sunlight: true\n  hokuyo:\n    range_sigma: 0.03\n"
          "    range_bound: 0.09\n",
      "harsh.yaml", ".");
  ASSERT_TRUE(plain.ok()) << plain.error().Message();
  ASSERT_TRUE(harsh.ok()) << harsh.error().Message();
  const auto plain_plan = scenarios::PlanScene(plain.value(), 0, {"golf_cart"});
  const auto harsh_plan = scenarios::PlanScene(harsh.value(), 0, {"golf_cart"});
  EXPECT_TRUE(harsh_plan.simulation.xtion.sunlight);
  EXPECT_DOUBLE_EQ(harsh_plan.simulation.hokuyo.range_sigma, 0.03);

  sim::SceneDescription scene;
  scene.vehicle = models::BuildVehicle(testing::CatalogSpec("golf_cart"));
  const models::VehicleTruth truth = models::ComputeTruth(scene.vehicle.spec);
  auto rendered = testing::MakeRenderedScene(scene);
  ASSERT_TRUE(rendered.ok());
  const Eigen::Isometry3d head = PresetPose(ViewPreset::kPassengerMid, truth, scene.placement);

  auto count_valid = [](const auto& cloud) {
    std::size_t n = 0;
    for (const auto& p : cloud) n += std::isfinite(p.x);
    return n;
  };
  auto plain_frame = XtionSimulator(plain_plan.simulation.xtion)
                         .Capture(*rendered.world, *rendered.renderer, head, 7);
  auto harsh_frame = XtionSimulator(harsh_plan.simulation.xtion)
                         .Capture(*rendered.world, *rendered.renderer, head, 7);
  ASSERT_TRUE(plain_frame.ok() && harsh_frame.ok());
  EXPECT_GT(count_valid(plain_frame.value().cloud), 10'000u);
  EXPECT_EQ(count_valid(harsh_frame.value().cloud), 0u) << "full sunlight blinds the pattern";

  // The Hokuyo's range error against its ideal cloud, in the median (mixed pixels aside): it
  // follows the sigma.
  auto median_error = [](const HokuyoSweep& sweep) {
    std::vector<double> errors;
    for (std::size_t i = 0; i < sweep.cloud.size(); ++i) {
      const auto& p = sweep.cloud[i];
      const auto& q = sweep.ideal_cloud[i];
      if (!std::isfinite(p.x) || !std::isfinite(q.x)) continue;
      errors.push_back(std::abs(p.getVector3fMap().norm() - q.getVector3fMap().norm()));
    }
    if (errors.empty()) return 0.0;
    std::nth_element(errors.begin(), errors.begin() + errors.size() / 2, errors.end());
    return errors[errors.size() / 2];
  };
  const HokuyoSweep plain_sweep =
      HokuyoSimulator(plain_plan.simulation.hokuyo).Sweep(*rendered.world, head, 7);
  const HokuyoSweep harsh_sweep =
      HokuyoSimulator(harsh_plan.simulation.hokuyo).Sweep(*rendered.world, head, 7);
  EXPECT_GT(plain_sweep.cloud.size(), 1000u);
  EXPECT_GT(median_error(harsh_sweep), 2 * median_error(plain_sweep));
}

}  // namespace
}  // namespace ingress::sensors_sim
