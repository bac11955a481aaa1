// The statistics against a brute-force oracle, the row filters, metrics.csv, and collecting the
// rows of several batch folders (shards) into one table.
#include "scenarios/metrics_table.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <random>

#include "scenarios/results_file.h"
#include "tests/support/temp_dir.h"

namespace ingress::scenarios {
namespace {

// The nearest-rank percentile by its definition: the smallest value v with at least p of the
// values <= v.
double BrutePercentile(const std::vector<double>& values, double p) {
  for (const double v : values) {
    const double below = static_cast<double>(
        std::count_if(values.begin(), values.end(), [&](double x) { return x <= v; }));
    bool smallest = true;
    for (const double w : values) {
      const double below_w = static_cast<double>(
          std::count_if(values.begin(), values.end(), [&](double x) { return x <= w; }));
      if (w < v && below_w >= p * static_cast<double>(values.size())) smallest = false;
    }
    if (below >= p * static_cast<double>(values.size()) && smallest) return v;
  }
  return NAN;
}

TEST(MetricsTableTest, StatisticsMatchTheirDefinitions) {
  std::mt19937_64 rng(4);
  for (int n = 1; n <= 40; ++n) {
    std::vector<double> values(n);
    for (double& v : values) v = std::uniform_real_distribution<double>(-1, 1)(rng);
    std::vector<double> sorted = values;
    std::sort(sorted.begin(), sorted.end());
    const double median = n % 2 ? sorted[n / 2] : (sorted[n / 2 - 1] + sorted[n / 2]) / 2;
    EXPECT_DOUBLE_EQ(Compute(Statistic::kMedian, values), median);
    EXPECT_DOUBLE_EQ(Compute(Statistic::kP95, values), BrutePercentile(values, 0.95)) << n;
    EXPECT_DOUBLE_EQ(Compute(Statistic::kMax, values), sorted.back());
  }
  EXPECT_DOUBLE_EQ(Compute(Statistic::kRate, {1, 0, 1, 1, NAN}), 0.75);  // NaN: not applicable
  EXPECT_TRUE(std::isnan(Compute(Statistic::kMedian, {})));
  EXPECT_TRUE(std::isnan(Compute(Statistic::kMean, {NAN})));
}

MetricRow Row(const std::string& scene, const std::string& sensor, double floor_visible,
              double found) {
  MetricRow row;
  row.scene = scene, row.vehicle = "golf_cart", row.sensor = sensor;
  row.source = sensor == "walkaround" ? "model" : "PassengerMid";
  row.Set(Metric::kFloorVisible, floor_visible);
  row.Set(Metric::kFloorFound, found);
  return row;
}

TEST(MetricsTableTest, FiltersSelectBySensorAndCondition) {
  const std::vector<MetricRow> rows = {Row("s0", "walkaround", 1, 1), Row("s0", "xtion", 0.1, 0),
                                       Row("s0", "hokuyo", 0.5, 1), Row("s1", "xtion", 0.4, 0)};
  EXPECT_EQ(SelectValues(rows, Metric::kFloorFound, SensorFilter("any")).size(), 4u);
  EXPECT_EQ(SelectValues(rows, Metric::kFloorFound, SensorFilter("views")).size(), 3u);
  EXPECT_EQ(SelectValues(rows, Metric::kFloorFound, SensorFilter("xtion")),
            (std::vector<double>{0, 0}));
  RowFilter visible = SensorFilter("views");
  visible.when_metric = Metric::kFloorVisible, visible.when_min = 0.3;
  EXPECT_EQ(SelectValues(rows, Metric::kFloorFound, visible), (std::vector<double>{1, 0}));
  EXPECT_TRUE(SelectValues(rows, Metric::kWheelFound, SensorFilter("any")).empty());  // not set
  EXPECT_FALSE(MetricByName("no_such_metric"));
  EXPECT_EQ(MetricByName("floor_found"), Metric::kFloorFound);
}

TEST(MetricsTableTest, MetricsCsvHasEveryMetricAsAColumn) {
  const std::string csv = MetricsCsv({Row("s0", "xtion", 0.25, 1)});
  const std::string header = csv.substr(0, csv.find('\n'));
  EXPECT_EQ(std::count(header.begin(), header.end(), ','), static_cast<long>(kMetricCount) + 3);
  EXPECT_NE(csv.find("s0,golf_cart,PassengerMid,xtion,"), std::string::npos);
  EXPECT_NE(csv.find(",0.25,"), std::string::npos);
}

void WriteScene(const std::filesystem::path& batch, const std::string& id,
                const std::vector<MetricRow>& rows) {
  std::filesystem::create_directories(batch / "scenes" / id);
  ScenePlan plan;
  plan.id = id;
  ASSERT_TRUE(
      WriteSceneResults((batch / "scenes" / id / "results.json").string(), plan, rows, {}).ok());
}

TEST(MetricsTableTest, ShardsCollectIntoOneTableInSceneOrder) {
  testing::TempDir dir;
  const auto a = dir.path() / "a", b = dir.path() / "b";
  WriteScene(a, "scene_0002", {Row("scene_0002", "walkaround", 1, 1)});
  WriteScene(b, "scene_0001", {Row("scene_0001", "walkaround", 1, 0)});
  WriteScene(b, "scene_0003", {});  // a scene that could not be made
  WriteScene(b, "scene_0002", {Row("scene_0002", "walkaround", 1, 0)});  // also in a
  std::filesystem::create_directories(a / "scenes" / "scene_0009");      // unfinished: no results
  auto collected = CollectRows({a.string(), b.string()});
  ASSERT_TRUE(collected.ok()) << collected.error().Message();
  EXPECT_EQ(collected.value().scenes, 3);
  EXPECT_EQ(collected.value().failed_scenes, 1);
  EXPECT_EQ(collected.value().duplicates, std::vector<std::string>{"scene_0002"});
  ASSERT_EQ(collected.value().rows.size(), 2u);
  EXPECT_EQ(collected.value().rows[0].scene, "scene_0001");
  EXPECT_EQ(collected.value().rows[1].Get("floor_found"), 1);  // the first folder's copy
}

TEST(MetricsTableTest, AFolderThatIsNoBatchOrABrokenResultIsAnError) {
  testing::TempDir dir;
  auto none = CollectRows({dir.path().string()});
  ASSERT_FALSE(none.ok());
  EXPECT_NE(none.error().what.find("not a batch folder"), std::string::npos);
  std::filesystem::create_directories(dir.path() / "scenes" / "scene_0000");
  dir.Write("scenes/scene_0000/results.json", "{ broken");
  auto broken = CollectRows({dir.path().string()});
  ASSERT_FALSE(broken.ok());
  EXPECT_NE(broken.error().where.find("scene_0000/results.json"), std::string::npos);
}

}  // namespace
}  // namespace ingress::scenarios
