// results.json round-trips every row, and a broken one is refused naming the file and the field.
#include "scenarios/results_file.h"

#include <gtest/gtest.h>

#include <cmath>

#include "tests/support/temp_dir.h"

namespace ingress::scenarios {
namespace {

MetricRow Row(const std::string& source, double error) {
  MetricRow row;
  row.scene = "scene_0004", row.vehicle = "golf_cart", row.source = source, row.sensor = "xtion";
  row.Set(Metric::kRegistered, 1);
  row.Set(Metric::kFloorHeightError, error);
  return row;
}

TEST(ResultsFileTest, RowsRoundTripWithMetricsThatDoNotApplyLeftOut) {
  testing::TempDir dir;
  ScenePlan plan;
  plan.id = "scene_0004";
  const std::vector<MetricRow> rows = {Row("PassengerMid", 0.004), Row("DriverSteering", 1e-9)};
  SceneNotes notes;
  notes.notes.push_back({"DriverSteering", "a note"});
  ASSERT_TRUE(WriteSceneResults(dir.File("results.json"), plan, rows, notes).ok());
  auto read = ReadSceneResults(dir.File("results.json"));
  ASSERT_TRUE(read.ok()) << read.error().Message();
  ASSERT_EQ(read.value().size(), 2u);
  for (std::size_t k = 0; k < rows.size(); ++k) {
    EXPECT_EQ(read.value()[k].source, rows[k].source);
    for (std::size_t i = 0; i < rows[k].values.size(); ++i) {
      const double a = rows[k].values[i], b = read.value()[k].values[i];
      EXPECT_TRUE((std::isnan(a) && std::isnan(b)) || a == b) << Metrics()[i].name;
    }
  }
  EXPECT_NE(testing::ReadFile(dir.File("results.json")).find("a note"), std::string::npos);
}

TEST(ResultsFileTest, ABrokenFileIsRefusedNamingWhatIsWrong) {
  testing::TempDir dir;
  struct Case {
    std::string text, says;
  };
  const Case cases[] = {
      {"", "not valid JSON"},
      {"{\"rows\": [", "not valid JSON"},
      {"[1, 2]", "not an ingress results file"},
      {R"({"format": "ingress.results", "version": 9, "rows": []})", "version 9 is not 1"},
      {R"({"format": "ingress.results", "version": 1})", "no \"rows\" array"},
      {R"({"format": "ingress.results", "version": 1, "rows": [3]})", "rows[0] is not an object"},
      {R"({"format": "ingress.results", "version": 1, "rows": [{"scene": "s"}]})",
       "rows[0].vehicle must be a string"},
      {R"({"format": "ingress.results", "version": 1, "rows": [{"scene": "s", "vehicle": "v",
          "source": "m", "sensor": "x", "metrics": {"speed": 1}}]})",
       "unknown metric 'speed'"},
      {R"({"format": "ingress.results", "version": 1, "rows": [{"scene": "s", "vehicle": "v",
          "source": "m", "sensor": "x", "metrics": {"registered": "yes"}}]})",
       "rows[0].metrics.registered must be a finite number"},
  };
  for (const Case& c : cases) {
    const std::string path = dir.Write("results.json", c.text);
    auto read = ReadSceneResults(path);
    ASSERT_FALSE(read.ok()) << c.text;
    EXPECT_EQ(read.error().where, path);
    EXPECT_NE(read.error().what.find(c.says), std::string::npos) << read.error().what;
  }
  EXPECT_FALSE(ReadSceneResults(dir.File("missing.json")).ok());
}

}  // namespace
}  // namespace ingress::scenarios
