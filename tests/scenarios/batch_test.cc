// The runner on real simulated scenes: the same scenario gives byte-identical clouds and identical
// grades with one worker or two and split into shards; a batch stopped after its first scene
// resumes without redoing it and ends where an uninterrupted run ends; a scene that cannot be
// made is recorded, not retried; a misspelt vehicle fails before any scene runs.
#include "scenarios/batch.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <memory>

#include "models/catalog.h"
#include "scenarios/catalog_config.h"
#include "scenarios/metrics_table.h"
#include "tests/support/temp_dir.h"

namespace ingress::scenarios {
namespace {

namespace fs = std::filesystem;

Scenario Tiny() {
  Scenario s;
  s.source = "tiny.yaml";
  s.name = "tiny";
  s.seed = 3;
  s.count = 3;
  s.vehicles = {"golf_cart"};
  s.x = {-0.5, 0.5}, s.y = {-0.5, 0.5}, s.yaw = {0, 6.28};
  s.clutter.min = 0, s.clutter.max = 2;
  s.simulation.walkaround.frames = 12;  // few: what is compared is the files, not the accuracy
  s.sensors = {SensorKind::kHokuyo};
  s.views.presets = {sensors_sim::ViewPreset::kDriverSteering};
  return s;
}

perception::Config Config() {
  auto config = CatalogDefaultConfig();
  EXPECT_TRUE(config.ok());
  return config.ok() ? config.value() : perception::Config{};
}

BatchOptions Options(const fs::path& out, int workers) {
  BatchOptions options;
  options.out = out.string();
  options.workers = workers;
  options.catalog_directory = models::DefaultCatalogDirectory();
  options.figures = false;
  return options;
}

// The rows of batch folders without the timings, which no two runs share.
std::vector<MetricRow> Untimed(const std::vector<std::string>& folders) {
  auto collected = CollectRows(folders);
  EXPECT_TRUE(collected.ok()) << collected.error().Message();
  if (!collected.ok()) return {};
  std::vector<MetricRow> rows = collected.value().rows;
  for (MetricRow& row : rows) {
    for (std::size_t i = 0; i < row.values.size(); ++i) {
      if (Metrics()[i].unit == MetricUnit::kMilliseconds) row.values[i] = NAN;
    }
  }
  return rows;
}

void ExpectSameRows(const std::vector<MetricRow>& a, const std::vector<MetricRow>& b) {
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t k = 0; k < a.size(); ++k) {
    EXPECT_EQ(a[k].scene, b[k].scene);
    EXPECT_EQ(a[k].source, b[k].source);
    for (std::size_t i = 0; i < a[k].values.size(); ++i) {
      const double x = a[k].values[i], y = b[k].values[i];
      EXPECT_TRUE((std::isnan(x) && std::isnan(y)) || x == y)
          << a[k].scene << " " << a[k].source << " " << Metrics()[i].name << ": " << x << " vs "
          << y;
    }
  }
}

// Every cloud of batch `a`, byte for byte in batch `b` (or one of `b`s).
void ExpectSameClouds(const fs::path& a, const std::vector<fs::path>& b) {
  int compared = 0;
  for (const auto& entry : fs::recursive_directory_iterator(a / "scenes")) {
    if (entry.path().extension() != ".pcd") continue;
    const fs::path relative = fs::relative(entry.path(), a);
    bool found = false;
    for (const fs::path& other : b) {
      if (!fs::exists(other / relative)) continue;
      found = true;
      EXPECT_EQ(testing::ReadFile(entry.path().string()),
                testing::ReadFile((other / relative).string()))
          << relative;
      ++compared;
    }
    EXPECT_TRUE(found) << relative;
  }
  EXPECT_GE(compared, 3 * 3);  // per scene: the walkaround, the view and its labels
}

// One test, so that the reference batch is made once: two workers; then one worker in two
// shards; then one worker stopped after its first scene and resumed.
TEST(BatchTest, SameCloudsAndGradesWithOneOrTwoWorkersInShardsAndAfterAStop) {
  testing::TempDir dir;
  const fs::path reference = dir.path() / "reference";
  auto full = RunBatch(Tiny(), Config(), Options(reference, 2));
  ASSERT_TRUE(full.ok()) << full.error().Message();
  EXPECT_EQ(full.value().ran, 3);
  EXPECT_EQ(full.value().failed, 0);
  const std::vector<MetricRow> expected = Untimed({reference.string()});
  EXPECT_GE(expected.size(), 4u);  // three models and at least one registered view

  const fs::path first = dir.path() / "shard1", second = dir.path() / "shard2";
  BatchOptions options = Options(first, 1);
  options.shard = 0, options.shards = 2;
  auto a = RunBatch(Tiny(), Config(), options);
  options = Options(second, 1);
  options.shard = 1, options.shards = 2;
  auto b = RunBatch(Tiny(), Config(), options);
  ASSERT_TRUE(a.ok() && b.ok());
  EXPECT_EQ(a.value().scenes, 2);  // scenes 0 and 2
  EXPECT_EQ(b.value().scenes, 1);  // scene 1
  ExpectSameRows(Untimed({first.string(), second.string()}), expected);
  ExpectSameClouds(reference, {first, second});

  const fs::path resumed_folder = dir.path() / "resumed";
  std::atomic<bool> stop{false};
  options = Options(resumed_folder, 1);
  options.stop = &stop;
  options.progress = [&](int done, int) {
    if (done >= 1) stop = true;  // as Ctrl-C after the first scene
  };
  auto stopped = RunBatch(Tiny(), Config(), options);
  ASSERT_TRUE(stopped.ok());
  EXPECT_TRUE(stopped.value().interrupted);
  EXPECT_EQ(stopped.value().ran, 1);
  const std::string finished = (resumed_folder / "scenes/scene_0000/results.json").string();
  ASSERT_TRUE(fs::exists(finished));
  EXPECT_FALSE(fs::exists(resumed_folder / "scenes/scene_0001/results.json"));
  const auto written = fs::last_write_time(finished);
  const std::string contents = testing::ReadFile(finished);
  stop = false;
  options.progress = nullptr;
  auto resumed = RunBatch(Tiny(), Config(), options);
  ASSERT_TRUE(resumed.ok());
  EXPECT_FALSE(resumed.value().interrupted);
  EXPECT_EQ(resumed.value().skipped, 1);
  EXPECT_EQ(resumed.value().ran, 2);
  EXPECT_EQ(fs::last_write_time(finished), written);  // not redone
  EXPECT_EQ(testing::ReadFile(finished), contents);
  ExpectSameRows(Untimed({resumed_folder.string()}), expected);
}

TEST(BatchTest, ASceneThatCannotBeMadeIsRecordedAndNotRetried) {
  testing::TempDir dir;
  Scenario crowded = Tiny();
  crowded.count = 1;
  crowded.clutter.min = crowded.clutter.max = 100;  // more than the ring around the cart holds
  auto summary = RunBatch(crowded, Config(), Options(dir.path(), 1));
  ASSERT_TRUE(summary.ok()) << summary.error().Message();
  EXPECT_EQ(summary.value().failed, 1);
  ASSERT_EQ(summary.value().failures.size(), 1u);
  EXPECT_NE(summary.value().failures[0].find("scene_0000"), std::string::npos);
  auto collected = CollectRows({dir.path().string()});
  ASSERT_TRUE(collected.ok());
  EXPECT_EQ(collected.value().failed_scenes, 1);
  auto again = RunBatch(crowded, Config(), Options(dir.path(), 1));
  ASSERT_TRUE(again.ok());
  EXPECT_EQ(again.value().skipped, 1);
  EXPECT_EQ(again.value().ran, 0);
}

TEST(BatchTest, AMisspeltVehicleFailsBeforeAnySceneRuns) {
  testing::TempDir dir;
  Scenario misspelt = Tiny();
  misspelt.vehicles = {"golf_kart"};
  auto summary = RunBatch(misspelt, Config(), Options(dir.path(), 1));
  ASSERT_FALSE(summary.ok());
  EXPECT_EQ(summary.error().where, "tiny.yaml");
  EXPECT_NE(summary.error().what.find("'golf_kart' is not in the catalog"), std::string::npos);
  EXPECT_FALSE(fs::exists(dir.path() / "scenes" / "scene_0000"));
  BatchOptions bad_shard = Options(dir.path(), 1);
  bad_shard.shard = 2, bad_shard.shards = 2;
  EXPECT_FALSE(RunBatch(Tiny(), Config(), bad_shard).ok());
}

}  // namespace
}  // namespace ingress::scenarios
