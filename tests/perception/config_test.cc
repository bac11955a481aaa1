#include "perception/config.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "tests/support/settings_tree.h"
#include "tests/support/temp_dir.h"

namespace ingress::perception {
namespace {

constexpr double kDegree = std::numbers::pi / 180.0;

TEST(ConfigTest, DefaultsAreThePapersValues) {
  const Config config;
  EXPECT_DOUBLE_EQ(config.ground.removal_height, 0.05);
  EXPECT_DOUBLE_EQ(config.ground.ransac_threshold, 0.01);
  EXPECT_DOUBLE_EQ(config.ground.rough_band, 0.1);
  EXPECT_DOUBLE_EQ(config.ground.view_max_range, 2.0);
  EXPECT_DOUBLE_EQ(config.heightmap.resolution, 0.01);
  EXPECT_DOUBLE_EQ(config.vehicle.free_weight, 0.5);
  EXPECT_DOUBLE_EQ(config.vehicle.frame_width, 0.2);
  EXPECT_EQ(config.vehicle.particles, 200);
  EXPECT_EQ(config.vehicle.iterations, 250);
  EXPECT_DOUBLE_EQ(config.registration.height_tolerance, 0.1);
  EXPECT_EQ(config.registration.coarse_downsample, 4);
  EXPECT_EQ(config.registration.fine_downsample, 2);
  EXPECT_NEAR(config.registration.coarse_angle_step, 1 * kDegree, 1e-15);
  EXPECT_NEAR(config.registration.fine_angle_range, 5 * kDegree, 1e-15);
  EXPECT_NEAR(config.registration.fine_angle_step, 0.5 * kDegree, 1e-15);
  EXPECT_DOUBLE_EQ(config.floor.z_min, 0.15);
  EXPECT_DOUBLE_EQ(config.floor.z_max, 0.50);  // ours: the paper's 0.40 misses real floors
  EXPECT_NEAR(config.floor.max_tilt, 5 * kDegree, 1e-15);
  EXPECT_EQ(config.floor.iterations, 10);
  EXPECT_NEAR(config.wheel.tilt_min, 20 * kDegree, 1e-15);
  EXPECT_NEAR(config.wheel.tilt_max, 70 * kDegree, 1e-15);
  EXPECT_DOUBLE_EQ(config.wheel.height_contrast, 0.05);
  EXPECT_DOUBLE_EQ(config.wheel.min_score, 0.5);
  EXPECT_EQ(config.wheel.iterations, 200);
  // The vehicle bounds are the published golf cart and Big Red figures scaled by 0.9 and 1.1.
  EXPECT_NEAR(config.vehicle.length_min, 0.9 * 2.32, 1e-9);
  EXPECT_NEAR(config.vehicle.length_max, 1.1 * 2.913, 1e-9);
  EXPECT_NEAR(config.vehicle.width_min, 0.9 * 1.20, 1e-9);
  EXPECT_NEAR(config.vehicle.width_max, 1.1 * 1.626, 1e-9);
  EXPECT_TRUE(ValidateConfig(config).ok());
}

TEST(ConfigTest, DumpReadsBackToTheSameValues) {
  Config changed;
  changed.floor.z_max = 0.45;
  changed.wheel.tilt_min = 25 * kDegree;
  changed.vehicle.particles = 321;
  changed.seed = 987654321;
  const std::string yaml = DumpConfigYaml(changed);
  Result<Config> parsed = ParseConfigYaml(yaml, "<dump>");
  ASSERT_TRUE(parsed.ok()) << parsed.error().Message();
  EXPECT_EQ(DumpConfigYaml(parsed.value()), yaml);
  EXPECT_DOUBLE_EQ(parsed.value().floor.z_max, 0.45);
  EXPECT_NEAR(parsed.value().wheel.tilt_min, 25 * kDegree, 1e-12);
  EXPECT_EQ(parsed.value().vehicle.particles, 321);
  EXPECT_EQ(parsed.value().seed, 987654321u);
}

// Every field of every group is reached by exactly one key: a field added without its row in the
// table fails here, before anyone finds it cannot be set.
TEST(ConfigTest, EveryFieldHasExactlyOneKey) {
  using testing::KeysDirectlyUnder;
  using testing::MemberCount;
  const SettingsTableBase& table = ConfigTable();
  EXPECT_EQ(MemberCount<GroundConfig>(), KeysDirectlyUnder(table, "ground."));
  EXPECT_EQ(MemberCount<HeightmapConfig>(), KeysDirectlyUnder(table, "heightmap."));
  EXPECT_EQ(MemberCount<VehicleConfig>(), KeysDirectlyUnder(table, "vehicle."));
  EXPECT_EQ(MemberCount<RegistrationConfig>(), KeysDirectlyUnder(table, "registration."));
  EXPECT_EQ(MemberCount<FloorConfig>(), KeysDirectlyUnder(table, "floor."));
  EXPECT_EQ(MemberCount<WheelConfig>(), KeysDirectlyUnder(table, "wheel."));
  EXPECT_EQ(MemberCount<PartsConfig>(), KeysDirectlyUnder(table, "parts."));
  // Seven groups and the seed.
  EXPECT_EQ(MemberCount<Config>(), 7 + KeysDirectlyUnder(table, ""));
  std::string problem;
  EXPECT_TRUE(ConfigTable().FieldsDistinct(&problem)) << problem;
}

TEST(ConfigTest, EveryKeyRoundTripsThroughSetDumpAndYaml) {
  testing::ExpectEveryKeyRoundTrips(ConfigTable(), Config{});
}

TEST(ConfigTest, FlagsAreTrueOrFalse) {
  Config config;
  ASSERT_TRUE(ApplyConfigAssignment("wheel.ridge_test=false", config).ok());
  EXPECT_FALSE(config.wheel.ridge_test);
  EXPECT_NE(DumpConfigYaml(config).find("ridge_test: false  #"), std::string::npos);
  // Configurations written when flags were 1 and 0 still read.
  ASSERT_TRUE(ApplyConfigAssignment("wheel.ridge_test=1", config).ok());
  EXPECT_TRUE(config.wheel.ridge_test);
  const Status status = ApplyConfigAssignment("wheel.ridge_test=yes please", config);
  ASSERT_FALSE(status.ok());
  EXPECT_EQ(status.error().Message(),
            "--set: wheel.ridge_test must be true or false, got 'yes please'");
}

TEST(ConfigTest, DumpNamesEveryKeyOnce) {
  const std::string yaml = DumpConfigYaml(Config{});
  for (const ConfigKey& key : ListConfigKeys()) {
    const std::string leaf = key.name.substr(key.name.find('.') + 1);
    EXPECT_NE(yaml.find(leaf + ": "), std::string::npos) << key.name;
  }
  EXPECT_NE(yaml.find("tilt_min_deg: 20  #"), std::string::npos) << yaml;
}

TEST(ConfigTest, YamlOverridesOnlyTheKeysItNames) {
  Result<Config> parsed = ParseConfigYaml("floor:\n  z_max: 0.35\nseed: 7\n", "test.yaml");
  ASSERT_TRUE(parsed.ok()) << parsed.error().Message();
  EXPECT_DOUBLE_EQ(parsed.value().floor.z_max, 0.35);
  EXPECT_DOUBLE_EQ(parsed.value().floor.z_min, 0.15);
  EXPECT_EQ(parsed.value().seed, 7u);
}

TEST(ConfigTest, EmptyYamlKeepsTheBase) {
  Result<Config> parsed = ParseConfigYaml("", "empty.yaml");
  ASSERT_TRUE(parsed.ok());
  EXPECT_EQ(DumpConfigYaml(parsed.value()), DumpConfigYaml(Config{}));
}

TEST(ConfigTest, UnknownKeyNamesKeyAndLine) {
  Result<Config> parsed = ParseConfigYaml("floor:\n  z_min: 0.1\n  zmax: 0.3\n", "my.yaml");
  ASSERT_FALSE(parsed.ok());
  EXPECT_EQ(parsed.error().where, "my.yaml:3");
  EXPECT_NE(parsed.error().what.find("unknown key 'floor.zmax'"), std::string::npos);
}

TEST(ConfigTest, UnknownGroupIsAnError) {
  Result<Config> parsed = ParseConfigYaml("flor: 3\n", "my.yaml");
  ASSERT_FALSE(parsed.ok());
  EXPECT_NE(parsed.error().Message().find("my.yaml:1: unknown key 'flor'"), std::string::npos);
}

TEST(ConfigTest, WrongTypeNamesKeyAndValue) {
  Result<Config> parsed = ParseConfigYaml("vehicle:\n  particles: 2.5\n", "my.yaml");
  ASSERT_FALSE(parsed.ok());
  EXPECT_EQ(parsed.error().where, "my.yaml:2");
  EXPECT_NE(parsed.error().what.find("vehicle.particles must be a whole number, got '2.5'"),
            std::string::npos);
  parsed = ParseConfigYaml("floor:\n  z_max: [1, 2]\n", "my.yaml");
  ASSERT_FALSE(parsed.ok());
  EXPECT_NE(parsed.error().what.find("floor.z_max must be a single value"), std::string::npos);
}

TEST(ConfigTest, OutOfRangeNamesTheRange) {
  Result<Config> parsed = ParseConfigYaml("heightmap:\n  resolution: -0.01\n", "my.yaml");
  ASSERT_FALSE(parsed.ok());
  EXPECT_NE(parsed.error().what.find("heightmap.resolution = '-0.01' is outside its range"),
            std::string::npos)
      << parsed.error().what;
}

TEST(ConfigTest, NonFiniteNumbersAreRefused) {
  Config config;
  for (const char* value : {"nan", "inf", "-inf", "1e999"}) {
    Status status = ApplyConfigAssignment(std::string("floor.z_max=") + value, config);
    ASSERT_FALSE(status.ok()) << value;
    EXPECT_NE(status.error().what.find("floor.z_max must be a finite number"), std::string::npos);
  }
}

TEST(ConfigTest, MalformedYamlNamesTheLine) {
  Result<Config> parsed = ParseConfigYaml("floor:\n  z_max: [0.3\n", "bad.yaml");
  ASSERT_FALSE(parsed.ok());
  EXPECT_NE(parsed.error().Message().find("bad.yaml:"), std::string::npos);
  EXPECT_NE(parsed.error().what.find("not valid YAML"), std::string::npos);
}

TEST(ConfigTest, TopLevelMustBeAMapping) {
  Result<Config> parsed = ParseConfigYaml("- 1\n- 2\n", "list.yaml");
  ASSERT_FALSE(parsed.ok());
  EXPECT_NE(parsed.error().what.find("mapping"), std::string::npos);
}

TEST(ConfigTest, RelationsBetweenKeysAreChecked) {
  Result<Config> parsed = ParseConfigYaml("floor:\n  z_min: 0.6\n", "my.yaml");
  ASSERT_FALSE(parsed.ok());
  EXPECT_NE(parsed.error().what.find("floor.z_min = 0.6 must be below floor.z_max = 0.5"),
            std::string::npos)
      << parsed.error().what;
}

TEST(ConfigTest, AssignmentSetsDegreesAsRadians) {
  Config config;
  ASSERT_TRUE(ApplyConfigAssignment("wheel.tilt_max_deg=60", config).ok());
  EXPECT_NEAR(config.wheel.tilt_max, 60 * kDegree, 1e-15);
  ASSERT_TRUE(ApplyConfigAssignment("floor.z_max=+0.45", config).ok());
  EXPECT_DOUBLE_EQ(config.floor.z_max, 0.45);
}

TEST(ConfigTest, BadAssignmentsNameTheKey) {
  Config config;
  Status status = ApplyConfigAssignment("floor.z_max=abc", config);
  ASSERT_FALSE(status.ok());
  EXPECT_EQ(status.error().Message(), "--set: floor.z_max must be a finite number, got 'abc'");
  status = ApplyConfigAssignment("floor.zmax=1", config);
  ASSERT_FALSE(status.ok());
  EXPECT_NE(status.error().what.find("unknown key 'floor.zmax'"), std::string::npos);
  status = ApplyConfigAssignment("floor.z_max", config);
  ASSERT_FALSE(status.ok());
  EXPECT_NE(status.error().what.find("expected group.field=value"), std::string::npos);
  status = ApplyConfigAssignment("vehicle.particles=12abc", config);
  ASSERT_FALSE(status.ok());
  EXPECT_DOUBLE_EQ(config.floor.z_max, 0.50) << "a failed assignment must change nothing";
}

TEST(ConfigTest, ValidateCatchesBadValuesSetInCode) {
  Config config;
  config.heightmap.resolution = std::nan("");
  Status status = ValidateConfig(config);
  ASSERT_FALSE(status.ok());
  EXPECT_NE(status.error().Message().find("heightmap.resolution"), std::string::npos);
}

TEST(ConfigTest, LoadsAFile) {
  testing::TempDir dir;
  const std::string path = dir.Write("c.yaml", "registration:\n  fine_angle_step_deg: 0.25\n");
  Result<Config> loaded = LoadConfigFile(path);
  ASSERT_TRUE(loaded.ok()) << loaded.error().Message();
  EXPECT_NEAR(loaded.value().registration.fine_angle_step, 0.25 * kDegree, 1e-15);
  Result<Config> missing = LoadConfigFile(dir.File("nope.yaml"));
  ASSERT_FALSE(missing.ok());
  EXPECT_EQ(missing.error().where, dir.File("nope.yaml"));
}

}  // namespace
}  // namespace ingress::perception
