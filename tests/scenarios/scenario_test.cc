// Scenario files: the built-in ones load, every key of the format reaches the struct, and every
// kind of bad input is an error naming the file, the line and the key.
#include "scenarios/scenario.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <string>

#include "scenarios/gates.h"
#include "tests/support/temp_dir.h"

namespace ingress::scenarios {
namespace {

constexpr double kDeg = std::numbers::pi / 180;

std::string BuiltIn(const std::string& name) {
  return std::string(INGRESS_SOURCE_DIR) + "/scenarios/" + name;
}

Error ParseError(const std::string& yaml) {
  auto parsed = ParseScenarioYaml(yaml, "s.yaml", "/base");
  EXPECT_FALSE(parsed.ok()) << yaml;
  return parsed.ok() ? Error{} : parsed.error();
}

TEST(ScenarioTest, BuiltInScenariosLoadWithTheirGates) {
  for (const char* name :
       {"paper_golf_cart.yaml", "catalog_sweep.yaml", "realistic_sweep.yaml", "gates.yaml"}) {
    auto scenario = LoadScenario(BuiltIn(name));
    ASSERT_TRUE(scenario.ok()) << scenario.error().Message();
    EXPECT_FALSE(scenario.value().name.empty());
  }
  for (const char* name : {"paper_golf_cart.yaml", "gates.yaml", "realistic_sweep.yaml"}) {
    auto gates = LoadGates(BuiltIn(name));
    ASSERT_TRUE(gates.ok()) << gates.error().Message();
    EXPECT_GE(gates.value().size(), 2u);
  }
}

TEST(ScenarioTest, ThePaperScenarioIsThePaperExperiment) {
  auto loaded = LoadScenario(BuiltIn("paper_golf_cart.yaml"));
  ASSERT_TRUE(loaded.ok()) << loaded.error().Message();
  const Scenario& s = loaded.value();
  EXPECT_EQ(s.vehicles, std::vector<std::string>{"golf_cart"});
  EXPECT_EQ(s.count, 1);
  EXPECT_EQ(s.views.presets.size(), 4u);
  EXPECT_EQ(s.sensors.size(), 2u);
  EXPECT_EQ(s.simulation.walkaround.frames, 100);
  EXPECT_EQ(s.ground.kind, GroundKind::kFlat);
}

TEST(ScenarioTest, EveryKeyReachesTheStruct) {
  auto parsed = ParseScenarioYaml(R"(name: all
seed: 42
count: 7
vehicles: [golf_cart, random, my/cart.yaml]
drive: right
jitter: 0.1
pose: {x: [-2, 2], y: 1.5, yaw_deg: [10, 20]}
ground: {kind: tilted, tilt_deg: [2, 4]}
clutter: {count: [1, 3], kinds: [barrel, person]}
walkaround: {frames: 40}
sensors: [hokuyo]
views: {presets: [DS, PassengerMid], random: 2, standoff: [0.6, 0.9], height: 1.2}
head_error: {height_sigma: 0.05, tilt_sigma_deg: 1}
perception: {floor.z_max: 0.45, seed: 3}
)",
                                  "s.yaml", "/base");
  ASSERT_TRUE(parsed.ok()) << parsed.error().Message();
  const Scenario& s = parsed.value();
  EXPECT_EQ(s.name, "all");
  EXPECT_EQ(s.seed, 42u);
  EXPECT_EQ(s.count, 7);
  ASSERT_EQ(s.vehicles.size(), 3u);
  EXPECT_EQ(s.vehicles[1], "random");
  EXPECT_EQ(s.vehicles[2], "/base/my/cart.yaml");  // resolved against the scenario's folder
  EXPECT_EQ(s.drive, DriveChoice::kRight);
  EXPECT_DOUBLE_EQ(s.jitter, 0.1);
  EXPECT_DOUBLE_EQ(s.x.min, -2);
  EXPECT_DOUBLE_EQ(s.y.min, 1.5);
  EXPECT_DOUBLE_EQ(s.y.max, 1.5);
  EXPECT_NEAR(s.yaw.max, 20 * kDeg, 1e-12);
  EXPECT_EQ(s.ground.kind, GroundKind::kTilted);
  EXPECT_NEAR(s.ground.tilt.min, 2 * kDeg, 1e-12);
  EXPECT_EQ(s.clutter.min, 1);
  EXPECT_EQ(s.clutter.max, 3);
  EXPECT_EQ(s.clutter.kinds, (std::vector{sim::ClutterKind::kBarrel, sim::ClutterKind::kPerson}));
  EXPECT_EQ(s.simulation.walkaround.frames, 40);
  EXPECT_EQ(s.sensors, std::vector<SensorKind>{SensorKind::kHokuyo});
  EXPECT_EQ(s.views.presets, (std::vector{sensors_sim::ViewPreset::kDriverSteering,
                                          sensors_sim::ViewPreset::kPassengerMid}));
  EXPECT_EQ(s.views.random, 2);
  EXPECT_DOUBLE_EQ(s.views.height.min, 1.2);
  EXPECT_DOUBLE_EQ(s.head_error.height_sigma, 0.05);
  EXPECT_NEAR(s.head_error.tilt_sigma, 1 * kDeg, 1e-12);
  ASSERT_EQ(s.perception.size(), 2u);
  EXPECT_EQ(s.perception[0], (std::pair<std::string, std::string>{"floor.z_max", "0.45"}));
}

TEST(ScenarioTest, AHeadBringsItsSensorsUnlessTheScenarioNamesThem) {
  auto g1 = ParseScenarioYaml("name: x\nhead: g1\n", "s.yaml", ".");
  ASSERT_TRUE(g1.ok()) << g1.error().Message();
  EXPECT_EQ(g1.value().head, "g1");
  EXPECT_EQ(g1.value().sensors, (std::vector<SensorKind>{SensorKind::kD435i, SensorKind::kMid360}));
  auto d455 = ParseScenarioYaml("name: x\nhead: h1\nsensors: [d455]\n", "s.yaml", ".");
  ASSERT_TRUE(d455.ok()) << d455.error().Message();
  EXPECT_EQ(d455.value().sensors, std::vector<SensorKind>{SensorKind::kD455});
  auto paper = ParseScenarioYaml("name: x\n", "s.yaml", ".");
  ASSERT_TRUE(paper.ok());
  EXPECT_EQ(paper.value().head, "paper");
  for (const SensorKind sensor : {SensorKind::kXtion, SensorKind::kHokuyo, SensorKind::kD435i,
                                  SensorKind::kD455, SensorKind::kMid360}) {
    EXPECT_EQ(SensorFromName(SensorName(sensor)), sensor);
  }
  // The walkaround fuses the frames of the camera the robot carries, unless the file names one.
  EXPECT_EQ(g1.value().walkaround_camera, SensorKind::kD435i);
  EXPECT_EQ(d455.value().walkaround_camera, SensorKind::kD455);
  EXPECT_EQ(paper.value().walkaround_camera, SensorKind::kXtion);
  auto lidar_only = ParseScenarioYaml("name: x\nhead: g1\nsensors: [mid360]\n", "s.yaml", ".");
  ASSERT_TRUE(lidar_only.ok());
  EXPECT_EQ(lidar_only.value().walkaround_camera, SensorKind::kD435i);
  auto named = ParseScenarioYaml("name: x\nhead: g1\nwalkaround: {camera: xtion}\n", "s.yaml", ".");
  ASSERT_TRUE(named.ok()) << named.error().Message();
  EXPECT_EQ(named.value().walkaround_camera, SensorKind::kXtion);
  // Their settings are in the tree beside the Xtion's.
  auto tuned = ParseScenarioYaml(
      "name: x\nhead: g1\nsimulation: {d435i.subpixel_rms: 0.2, mid360.integration_time: 0.5}\n",
      "s.yaml", ".");
  ASSERT_TRUE(tuned.ok()) << tuned.error().Message();
  EXPECT_DOUBLE_EQ(tuned.value().simulation.d435i.subpixel_rms, 0.2);
  EXPECT_DOUBLE_EQ(tuned.value().simulation.mid360.integration_time, 0.5);
}

TEST(ScenarioTest, UnknownKeysNameTheLineAndTheKey) {
  Error e = ParseError("name: x\ncount: 2\nvehicle: [golf_cart]\n");
  EXPECT_EQ(e.where, "s.yaml:3");
  EXPECT_NE(e.what.find("unknown key 'vehicle'"), std::string::npos) << e.what;
  e = ParseError("name: x\nviews:\n  presets: all\n  randoms: 2\n");
  EXPECT_EQ(e.where, "s.yaml:4");
  EXPECT_NE(e.what.find("'views.randoms'"), std::string::npos) << e.what;
}

TEST(ScenarioTest, BadValuesNameTheLineTheKeyAndTheValue) {
  struct Case {
    std::string yaml;
    std::string where;
    std::string says;
  };
  const Case cases[] = {
      {"name: x\njitter: 0.5\n", "s.yaml:2", "jitter: 0.5 is not in [0, 0.2]"},
      {"name: x\ncount: 0\n", "s.yaml:2", "count: 0 is not in [1, 1000000]"},
      {"name: x\ncount: 2.5\n", "s.yaml:2", "count: '2.5' is not a whole number"},
      {"name: x\npose:\n  yaw_deg: north\n", "s.yaml:3", "pose.yaw_deg: 'north' is not a number"},
      {"name: x\npose:\n  x: [2, 1]\n", "s.yaml:3", "pose.x: min is above max"},
      {"name: x\npose:\n  x: .nan\n", "s.yaml:3", "pose.x: '.nan' is not a number"},
      {"name: x\nsensors: [lidar]\n", "s.yaml:2",
       "sensors: 'lidar' is not xtion, hokuyo, d435i, d455 or mid360"},
      {"name: x\nsensors: [d435i]\n", "s.yaml:2",
       "sensors: 'd435i' is not on the paper head (it carries xtion, hokuyo; head: paper, g1, h1)"},
      {"name: x\nhead: g1\nsensors: [xtion]\n", "s.yaml:3", "'xtion' is not on the g1 head"},
      {"name: x\nhead: nao\n", "s.yaml:2", "head: 'nao' is not a head (paper, g1, h1)"},
      {"name: x\ndrive: both\n", "s.yaml:2", "drive: 'both' is not catalog"},
      {"name: x\nground: {kind: tilted}\n", "s.yaml:2", "ground.tilt_deg: a tilted ground"},
      {"name: x\nground: {kind: icy}\n", "s.yaml:2", "ground.kind: 'icy'"},
      {"name: x\nground: {kind: tilted, tilt_deg: 40}\n", "s.yaml:2", "ground.tilt_deg: 40"},
      {"name: x\nclutter: {count: [1.5, 2]}\n", "s.yaml:2", "clutter.count: must be whole"},
      {"name: x\nclutter: {kinds: [car]}\n", "s.yaml:2", "clutter.kinds: 'car'"},
      {"name: x\nviews: {presets: [Front]}\n", "s.yaml:2", "views.presets: 'Front'"},
      {"name: x\nviews: {presets: []}\n", "s.yaml:1", "nothing to capture"},
      {"name: x\nwalkaround: {frames: 3}\n", "s.yaml:2", "walkaround.frames: 3 is not in [10"},
      {"name: x\nwalkaround: {camera: mid360}\n", "s.yaml:2",
       "walkaround.camera: 'mid360' is not a depth camera (xtion, d435i, d455)"},
      {"name: x\nhead_error: {tilt_sigma_deg: -1}\n", "s.yaml:2", "head_error.tilt_sigma_deg"},
      {"name: x\nperception: [floor.z_max]\n", "s.yaml:2", "perception: must be a mapping"},
      {"count: 2\n", "s.yaml:1", "name: every scenario needs a name"},
      {"name: x\nvehicles: []\n", "s.yaml:2", "vehicles: must be a name or a non-empty list"},
      {"", "s.yaml", "the scenario is empty"},
      {"- a\n- b\n", "s.yaml:1", "the scenario must be a mapping"},
      {"name: [x\n", "s.yaml:2", "not valid YAML"},
      {"name: x\n\xff\xfe: 1\n", "s.yaml:2", "unknown key"},
  };
  for (const Case& c : cases) {
    const Error e = ParseError(c.yaml);
    EXPECT_EQ(e.where, c.where) << c.yaml;
    EXPECT_NE(e.what.find(c.says), std::string::npos) << c.yaml << " -> " << e.what;
  }
}

TEST(ScenarioTest, AMissingFileIsAnErrorNamingIt) {
  auto loaded = LoadScenario("/nonexistent/s.yaml");
  ASSERT_FALSE(loaded.ok());
  EXPECT_EQ(loaded.error().where, "/nonexistent/s.yaml");
  testing::TempDir dir;
  auto folder = LoadScenario(dir.path().string());
  ASSERT_FALSE(folder.ok());
  EXPECT_NE(folder.error().what.find("no such scenario file"), std::string::npos);
}

}  // namespace
}  // namespace ingress::scenarios
