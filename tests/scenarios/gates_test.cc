// Gates: a threshold at the measured value passes, one tightened past it fails, a gate with no
// row to judge fails, and a bad gates file names the line.
#include "scenarios/gates.h"

#include <gtest/gtest.h>

namespace ingress::scenarios {
namespace {

std::vector<MetricRow> Rows() {
  std::vector<MetricRow> rows;
  const double errors[] = {0.002, 0.004, 0.006, 0.008, 0.010};
  for (int k = 0; k < 5; ++k) {
    MetricRow row;
    row.scene = "scene_000" + std::to_string(k), row.sensor = k == 0 ? "walkaround" : "hokuyo";
    row.Set(Metric::kFloorHeightError, errors[k]);
    row.Set(Metric::kRimVisible, k < 3 ? 1 : 0);
    row.Set(Metric::kWheelFound, k < 2 ? 1 : 0);
    rows.push_back(row);
  }
  return rows;
}

std::vector<GateOutcome> Evaluate(const std::string& yaml) {
  auto gates = ParseGatesYaml(yaml, "g.yaml");
  EXPECT_TRUE(gates.ok()) << gates.error().Message();
  return gates.ok() ? EvaluateGates(gates.value(), Rows()) : std::vector<GateOutcome>{};
}

TEST(GatesTest, AGateAtTheMeasuredValuePassesAndTightenedPastItFails) {
  const auto outcomes = Evaluate(R"(gates:
  - {metric: floor_height_error_m, statistic: median, sensor: any, max: 0.006}
  - {metric: floor_height_error_m, statistic: median, sensor: any, max: 0.0059}
  - {metric: floor_height_error_m, statistic: max, sensor: views, max: 0.01}
  - {metric: wheel_found, statistic: rate, sensor: any, when: rim_visible >= 0.5, min: 0.66}
  - {metric: wheel_found, statistic: rate, sensor: any, when: rim_visible >= 0.5, min: 0.67}
  - {metric: wheel_found, statistic: max, sensor: any, when: rim_visible <= 0, max: 0}
)");
  ASSERT_EQ(outcomes.size(), 6u);
  EXPECT_TRUE(outcomes[5].passed);  // no false wheel where no rim was visible
  EXPECT_EQ(outcomes[5].rows, 2u);
  EXPECT_EQ(outcomes[5].gate.Describe(), "max wheel_found (any, rim_visible <= 0) <= 0");
  EXPECT_TRUE(outcomes[0].passed);
  EXPECT_DOUBLE_EQ(outcomes[0].value, 0.006);
  EXPECT_FALSE(outcomes[1].passed);
  EXPECT_TRUE(outcomes[2].passed);
  EXPECT_EQ(outcomes[2].rows, 4u);
  EXPECT_TRUE(outcomes[3].passed);  // 2 of the 3 rows with the rim visible
  EXPECT_EQ(outcomes[3].rows, 3u);
  EXPECT_FALSE(outcomes[4].passed);
  EXPECT_EQ(outcomes[1].gate.where, "g.yaml:3");
  EXPECT_EQ(outcomes[1].gate.Describe(), "median floor_height_error_m (any) <= 0.0059");
}

TEST(GatesTest, AGateWithNoRowToJudgeFails) {
  const auto outcomes = Evaluate(
      "gates:\n  - {metric: wheel_diameter_error_m, statistic: median, sensor: any, max: 1}\n");
  ASSERT_EQ(outcomes.size(), 1u);
  EXPECT_FALSE(outcomes[0].passed);
  EXPECT_EQ(outcomes[0].rows, 0u);
}

TEST(GatesTest, ABadGatesFileNamesTheLine) {
  struct Case {
    std::string yaml, where, says;
  };
  const Case cases[] = {
      {"name: x\n", "g.yaml", "no gates: list"},
      {"gates: []\n", "g.yaml:1", "non-empty list"},
      {"gates:\n  - {metric: speed, statistic: max, max: 1}\n", "g.yaml:2",
       "'speed' is not a metric"},
      {"gates:\n  - {metric: registered, statistic: mode, min: 1}\n", "g.yaml:2", "'mode'"},
      {"gates:\n  - {metric: registered, statistic: rate}\n", "g.yaml:2", "needs max or min"},
      {"gates:\n  - {metric: registered, statistic: rate, min: high}\n", "g.yaml:2",
       "min: 'high' is not a number"},
      {"gates:\n  - {metric: registered, statistic: rate, min: 1, sensor: lidar}\n", "g.yaml:2",
       "'lidar'"},
      {"gates:\n  - {metric: registered, statistic: rate, min: 1, when: rim_visible > 1}\n",
       "g.yaml:2", "is not 'METRIC >= NUMBER'"},
      {"gates:\n  - {metric: registered, statistic: rate, min: 1, unit: mm}\n", "g.yaml:2",
       "unknown key 'unit'"},
      {"gates:\n  - 3\n", "g.yaml:2", "each gate must be a mapping"},
  };
  for (const Case& c : cases) {
    auto gates = ParseGatesYaml(c.yaml, "g.yaml");
    ASSERT_FALSE(gates.ok()) << c.yaml;
    EXPECT_EQ(gates.error().where, c.where) << c.yaml;
    EXPECT_NE(gates.error().what.find(c.says), std::string::npos) << gates.error().what;
  }
}

}  // namespace
}  // namespace ingress::scenarios
