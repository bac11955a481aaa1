// Tuning: sweeps parse to exact values, grids are every combination, and the best point is the
// objective's best.
#include "scenarios/tuning.h"

#include <gtest/gtest.h>

#include "tests/support/temp_dir.h"

namespace ingress::scenarios {
namespace {

TEST(TuningTest, ARangeSweepGivesExactValuesFromFirstToLast) {
  auto sweep = ParseSweep("floor.z_max=0.30:0.50:0.02");
  ASSERT_TRUE(sweep.ok()) << sweep.error().Message();
  EXPECT_EQ(sweep.value().key, "floor.z_max");
  ASSERT_EQ(sweep.value().values.size(), 11u);
  EXPECT_EQ(sweep.value().values.front(), 0.30);
  EXPECT_EQ(sweep.value().values[7], 0.44);  // not 0.43999...
  EXPECT_EQ(sweep.value().values.back(), 0.50);
  auto list = ParseSweep("wheel.particles=20,40,80");
  ASSERT_TRUE(list.ok());
  EXPECT_EQ(list.value().values, (std::vector<double>{20, 40, 80}));
}

TEST(TuningTest, ABadSweepSaysWhatIsWrong) {
  for (const char* bad : {"floor.z_max", "=1:2:1", "floor.z_max=0.5:0.3:0.1", "a=0:1:0", "a=0:1",
                          "a=1,x", "a=0:1000000:1", "a="}) {
    auto sweep = ParseSweep(bad);
    EXPECT_FALSE(sweep.ok()) << bad;
    if (!sweep.ok()) {
      EXPECT_EQ(sweep.error().where, "--sweep");
    }
  }
}

TEST(TuningTest, AGridIsEveryCombinationFirstSweepSlowest) {
  const auto grid = SweepGrid({{"a", {1, 2}}, {"b", {10, 20, 30}}});
  ASSERT_EQ(grid.size(), 6u);
  EXPECT_EQ(grid[0].assignments, (std::vector<std::string>{"a=1", "b=10"}));
  EXPECT_EQ(grid[2].values, (std::vector<double>{1, 30}));
  EXPECT_EQ(grid[5].assignments, (std::vector<std::string>{"a=2", "b=30"}));
}

TEST(TuningTest, TheBestPointIsTheObjectivesBest) {
  auto rate = ParseObjective("floor_found:rate:views");
  auto error = ParseObjective("floor_height_error_m:p95");
  ASSERT_TRUE(rate.ok() && error.ok());
  EXPECT_TRUE(rate.value().maximize);
  EXPECT_FALSE(error.value().maximize);
  std::vector<TuningPoint> points(4);
  const double objectives[] = {0.5, NAN, 0.9, 0.9};
  for (int k = 0; k < 4; ++k) points[k].objective = objectives[k];
  EXPECT_EQ(BestTuningPoint(points, rate.value()), 2);  // ties keep the first
  EXPECT_EQ(BestTuningPoint(points, error.value()), 0);
  EXPECT_EQ(BestTuningPoint(std::vector<TuningPoint>(2), rate.value()), -1);
  EXPECT_FALSE(ParseObjective("floor_found").ok());
  EXPECT_FALSE(ParseObjective("speed:rate").ok());
  EXPECT_FALSE(ParseObjective("floor_found:mode").ok());
}

TEST(TuningTest, TheReportMarksTheBestValue) {
  testing::TempDir dir;
  auto objective = ParseObjective("floor_found:rate");
  ASSERT_TRUE(objective.ok());
  std::vector<TuningPoint> points(3);
  for (int k = 0; k < 3; ++k) {
    points[k].values = {0.3 + 0.1 * k};
    points[k].assignments = {"floor.z_max=" + std::to_string(0.3 + 0.1 * k)};
    points[k].objective = k == 1 ? 1.0 : 0.5;
  }
  auto written = WriteTuningReport({{"floor.z_max", {0.3, 0.4, 0.5}}}, points, objective.value(),
                                   dir.path().string());
  ASSERT_TRUE(written.ok()) << written.error().Message();
  const std::string csv = testing::ReadFile(dir.File("tune.csv"));
  EXPECT_NE(csv.find("0.4,1,"), std::string::npos) << csv;
  EXPECT_NE(csv.find(",best\n"), std::string::npos);
  EXPECT_NE(testing::ReadFile(dir.File("tune.md")).find("**best**"), std::string::npos);
}

}  // namespace
}  // namespace ingress::scenarios
