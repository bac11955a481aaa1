// The G1's head in a real scene: the walkaround model fused from D435i frames, its D435i and
// Mid-360 captured from the mounts, written as PCD
// files that PCL and `ingress perceive` read (the Mid-360's with its per-point fields), each with
// its own head report, perceived as a robot would and graded; and the capture read back gives the
// same grades.
#include <gtest/gtest.h>

#include <filesystem>
#include <nlohmann/json.hpp>
#include <numbers>

#include "models/catalog.h"
#include "perception/cloud_io.h"
#include "scenarios/batch.h"
#include "scenarios/catalog_config.h"
#include "scenarios/metrics_table.h"
#include "scenarios/report.h"
#include "tests/support/temp_dir.h"

namespace ingress::scenarios {
namespace {

namespace fs = std::filesystem;

TEST(ModernSensorsTest, TheG1HeadsSensorsAreCapturedPerceivedAndGraded) {
  auto parsed = ParseScenarioYaml(R"(name: g1
seed: 4
count: 1
vehicles: [golf_cart]
head: g1
walkaround: {frames: 40}
views: {presets: [DriverSteering, PassengerMid]}
)",
                                  "g1.yaml", ".");
  ASSERT_TRUE(parsed.ok()) << parsed.error().Message();
  const Scenario& scenario = parsed.value();
  auto config = CatalogDefaultConfig();
  ASSERT_TRUE(config.ok());
  testing::TempDir dir;
  BatchOptions options;
  options.out = dir.File("batch");
  options.workers = 1;
  options.figures = false;
  options.catalog_directory = models::DefaultCatalogDirectory();
  auto summary = RunBatch(scenario, config.value(), options);
  ASSERT_TRUE(summary.ok()) << summary.error().Message();
  ASSERT_EQ(summary.value().failed, 0) << summary.value().failures.front();

  const fs::path clouds = fs::path(options.out) / "scenes" / "scene_0000" / "clouds";
  // The world a user opens in MuJoCo has the D435i's camera beside the Xtion's.
  EXPECT_NE(testing::ReadFile((clouds.parent_path() / "world.xml").string())
                .find("<camera name=\"d435i\""),
            std::string::npos);
  auto camera = perception::ReadPcdXyz((clouds / "DriverSteering_d435i.pcd").string(),
                                       {.drop_non_finite = false});
  ASSERT_TRUE(camera.ok()) << camera.error().Message();
  EXPECT_EQ(camera.value().cloud.width, 848u);
  EXPECT_EQ(camera.value().cloud.height, 480u);
  // Its z16 image beside it: a 16-bit greyscale PNG of the frame's size (the IHDR chunk: width,
  // height, bit depth 16, colour type 0) with its units in a tEXt chunk.
  const std::string png = testing::ReadFile((clouds / "DriverSteering_d435i_depth.png").string());
  ASSERT_GT(png.size(), 26u);
  EXPECT_EQ(png.substr(1, 3), "PNG");
  EXPECT_EQ(png.substr(12, 4), "IHDR");
  auto be32 = [&](std::size_t at) {
    std::uint32_t v = 0;
    for (std::size_t i = 0; i < 4; ++i) v = v << 8 | static_cast<unsigned char>(png[at + i]);
    return v;
  };
  EXPECT_EQ(be32(16), 848u);
  EXPECT_EQ(be32(20), 480u);
  EXPECT_EQ(png[24], 16);
  EXPECT_EQ(png[25], 0);
  EXPECT_NE(png.find("ingress.depth_unit_m"), std::string::npos);
  const std::string lidar = testing::ReadFile((clouds / "DriverSteering_mid360.pcd").string());
  EXPECT_NE(lidar.find("FIELDS x y z intensity tag line timestamp"), std::string::npos);
  EXPECT_GT(
      perception::ReadPcdXyz((clouds / "DriverSteering_mid360.pcd").string()).value().cloud.size(),
      5000u);
  // Each mounted sensor's own report: the camera looks 47.6 deg further down than the head.
  const auto head =
      nlohmann::json::parse(testing::ReadFile((clouds / "DriverSteering.json").string()));
  const auto d435i =
      nlohmann::json::parse(testing::ReadFile((clouds / "DriverSteering_d435i.json").string()));
  EXPECT_NEAR(
      d435i["reported_head"]["pitch"].get<double>() - head["reported_head"]["pitch"].get<double>(),
      47.6 * std::numbers::pi / 180, 0.03);

  // The model was fused from the D435i's frames, and holds the vehicle and its floor.
  const auto plan =
      nlohmann::json::parse(testing::ReadFile((clouds.parent_path() / "scene.json").string()));
  EXPECT_EQ(plan["scene"]["walkaround_camera"], "d435i");
  auto rows = CollectRows({options.out});
  ASSERT_TRUE(rows.ok()) << rows.error().Message();
  int graded = 0;
  for (const MetricRow& row : rows.value().rows) {
    if (row.source == "model") {
      EXPECT_EQ(row.Get(Metric::kVehicleFound), 1);
      EXPECT_LT(row.Get(Metric::kFloorHeightError), 0.01);
      continue;
    }
    EXPECT_TRUE(row.sensor == "d435i" || row.sensor == "mid360") << row.sensor;
    // Every view is graded: what it saw, and whether and how well it registered.
    EXPECT_TRUE(std::isfinite(row.Get(Metric::kRegistered))) << row.source << " " << row.sensor;
    EXPECT_TRUE(std::isfinite(row.Get(Metric::kFloorVisible))) << row.source << " " << row.sensor;
    ++graded;
  }
  EXPECT_EQ(graded, 4);
  // The report has a column per sensor the rows have.
  ReportContext context;
  context.title = "g1";
  const std::string report = ReportMarkdown(rows.value(), context);
  EXPECT_NE(
      report.find("| metric | model (walkaround) | D435i views | Mid-360 views |\n|---|---|---|"
                  "---|\n"),
      std::string::npos)
      << report;

  // Perceived again from the capture read back: the same grades.
  fs::remove(fs::path(options.out) / "scenes" / "scene_0000" / "results.json");
  const std::vector<MetricRow> first = rows.value().rows;
  auto again = RunBatch(scenario, config.value(), options);
  ASSERT_TRUE(again.ok());
  EXPECT_EQ(again.value().captures_read, 1);
  auto reread = CollectRows({options.out});
  ASSERT_TRUE(reread.ok());
  ASSERT_EQ(reread.value().rows.size(), first.size());
  for (std::size_t i = 0; i < first.size(); ++i) {
    for (const Metric metric : {Metric::kRegistered, Metric::kRegTranslationError,
                                Metric::kFloorHeightError, Metric::kFloorVisible}) {
      const double a = first[i].Get(metric), b = reread.value().rows[i].Get(metric);
      EXPECT_TRUE((std::isnan(a) && std::isnan(b)) || a == b) << i;
    }
  }
}

}  // namespace
}  // namespace ingress::scenarios
