// Bring your own vehicle, end to end: the golf cart exported by ingress as a mesh vehicle (URDF,
// binary STL, labels.yaml) is named in a scenario and run through a whole scene (walkaround
// model, the four preset views with the Xtion and the Hokuyo, perception, grading) beside the
// parametric golf cart in the same scene (same seed: same pose, clutter, views and noise). The
// oracle is the parametric run: the same truth, clouds that differ by less than the sensors'
// noise, and grades that differ by less than the accuracy targets.
#include <gtest/gtest.h>
#include <pcl/kdtree/kdtree_flann.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <iostream>
#include <map>

#include "core/atomic_file.h"
#include "models/catalog.h"
#include "models/mesh_export.h"
#include "models/urdf.h"
#include "models/vehicle_truth.h"
#include "perception/cloud_io.h"
#include "scenarios/batch.h"
#include "scenarios/catalog_config.h"
#include "scenarios/metrics_table.h"
#include "tests/support/catalog.h"
#include "tests/support/temp_dir.h"

namespace ingress::scenarios {
namespace {

namespace fs = std::filesystem;

Scenario OneScene(const std::string& vehicle) {
  Scenario s;
  s.source = "mesh_vehicle.yaml";
  s.name = "mesh_vehicle";
  s.seed = 4;
  s.count = 1;
  s.vehicles = {vehicle};
  s.x = {-0.5, 0.5}, s.y = {-0.5, 0.5}, s.yaw = {0, 6.28};
  s.clutter.min = 2, s.clutter.max = 4;
  return s;
}

std::string RunOne(const std::string& vehicle, const fs::path& out) {
  auto config = CatalogDefaultConfig();
  EXPECT_TRUE(config.ok());
  BatchOptions options;
  options.out = out.string();
  options.workers = 1;
  options.catalog_directory = models::DefaultCatalogDirectory();
  options.figures = false;
  auto summary = RunBatch(OneScene(vehicle), config.value(), options);
  EXPECT_TRUE(summary.ok()) << summary.error().Message();
  return SceneFolder(out.string(), "scene_0000");
}

// The median distance from each point of `a` to its nearest point of `b`.
double MedianNearestDistance(const pcl::PointCloud<pcl::PointXYZ>& a,
                             const pcl::PointCloud<pcl::PointXYZ>& b) {
  pcl::KdTreeFLANN<pcl::PointXYZ> tree;
  tree.setInputCloud(b.makeShared());
  std::vector<int> index(1);
  std::vector<float> squared(1);
  std::vector<double> distances;
  for (const auto& p : a) {
    if (tree.nearestKSearch(p, 1, index, squared) == 1) distances.push_back(std::sqrt(squared[0]));
  }
  std::nth_element(distances.begin(), distances.begin() + distances.size() / 2, distances.end());
  return distances[distances.size() / 2];
}

TEST(MeshVehicleTest, ImportedGolfCartScenesLikeTheParametricOne) {
  testing::TempDir dir;
  // The mesh vehicle, as `ingress model golf_cart --as-mesh` writes it.
  const models::VehicleModel parametric = models::BuildVehicle(testing::CatalogSpec("golf_cart"));
  const models::VehicleModel mesh = models::TriangulatedVehicle(parametric);
  const fs::path vehicle_folder = dir.path() / "golf_cart_mesh";
  ASSERT_TRUE(models::WriteMeshFiles(mesh, vehicle_folder.string()).ok());
  ASSERT_TRUE(WriteTextFileAtomically((vehicle_folder / "vehicle.urdf").string(),
                                      models::VehicleToUrdf(mesh))
                  .ok());
  ASSERT_TRUE(WriteTextFileAtomically(
                  (vehicle_folder / "labels.yaml").string(),
                  models::LabelsYaml(models::ComputeTruth(parametric.spec), mesh, "vehicle.urdf"))
                  .ok());

  const fs::path a = RunOne("golf_cart", dir.path() / "parametric");
  const fs::path b = RunOne((vehicle_folder / "vehicle.urdf").string(), dir.path() / "mesh");

  // The same truth, and the same placement in the world.
  auto truth_a = models::ReadTruthFile((a / "truth.json").string());
  auto truth_b = models::ReadTruthFile((b / "truth.json").string());
  ASSERT_TRUE(truth_a.ok() && truth_b.ok());
  EXPECT_NEAR(truth_a.value().world_x, truth_b.value().world_x, 1e-9);
  EXPECT_NEAR(truth_a.value().world_yaw, truth_b.value().world_yaw, 1e-9);
  EXPECT_NEAR(truth_a.value().floor.height, truth_b.value().floor.height, 1e-6);
  EXPECT_NEAR(truth_a.value().steering_wheel.radius, truth_b.value().steering_wheel.radius, 1e-6);
  EXPECT_TRUE(fs::exists(b / "meshes"));  // the scene's world.xml names them

  // Every cloud: within the sensors' noise of the parametric one (the Xtion's axial noise is
  // several millimetres at these ranges, the Hokuyo's 10 mm; the facets are under a millimetre
  // off the round shapes).
  int clouds = 0;
  for (const auto& entry : fs::directory_iterator(a / "clouds")) {
    if (entry.path().extension() != ".pcd" || entry.path().stem().string().ends_with("_labels")) {
      continue;
    }
    auto ca = perception::ReadPcdXyz(entry.path().string());
    auto cb = perception::ReadPcdXyz((b / "clouds" / entry.path().filename()).string());
    ASSERT_TRUE(ca.ok() && cb.ok()) << entry.path();
    const double na = static_cast<double>(ca.value().cloud.size());
    const double nb = static_cast<double>(cb.value().cloud.size());
    const double median = MedianNearestDistance(cb.value().cloud, ca.value().cloud);
    std::cout << entry.path().filename().string() << ": " << na << " and " << nb
              << " points, median distance " << median * 1000 << " mm\n";
    EXPECT_NEAR(nb / na, 1, 0.02) << entry.path().filename();
    EXPECT_LT(median, 0.005) << entry.path().filename();
    ++clouds;
  }
  EXPECT_EQ(clouds, 9);  // the walkaround model and 4 views x 2 sensors

  // The grades, row by row (the model and each view): found alike, errors within the targets.
  auto rows_a = CollectRows({a.parent_path().parent_path().string()});
  auto rows_b = CollectRows({b.parent_path().parent_path().string()});
  ASSERT_TRUE(rows_a.ok() && rows_b.ok());
  ASSERT_EQ(rows_a.value().rows.size(), rows_b.value().rows.size());
  const std::map<std::string, double> targets = {
      {"rect_centre_error_m", 0.05},     {"rect_heading_error_deg", 1.5},
      {"rect_length_error_m", 0.05},     {"rect_width_error_m", 0.05},
      {"reg_translation_error_m", 0.02}, {"reg_yaw_error_deg", 0.5},
      {"floor_height_error_m", 0.01},    {"wheel_diameter_error_m", 0.005},
      {"wheel_centre_error_m", 0.02},    {"wheel_tilt_error_deg", 3},
      {"seat_height_error_m", 0.01}};
  std::vector<std::string> names;
  for (const MetricInfo& m : Metrics()) names.emplace_back(m.name);
  int compared = 0, found_differently = 0;
  for (std::size_t r = 0; r < rows_a.value().rows.size(); ++r) {
    const MetricRow& ra = rows_a.value().rows[r];
    const MetricRow& rb = rows_b.value().rows[r];
    ASSERT_EQ(ra.source, rb.source);
    for (std::size_t i = 0; i < names.size(); ++i) {
      const double x = ra.values[i], y = rb.values[i];
      // Yes-or-no outcomes (pedals_found is a count, of floor impingements).
      if ((names[i].ends_with("_found") && names[i] != "pedals_found") ||
          names[i] == "registered") {
        const bool differ = (std::isnan(x) != std::isnan(y)) || (!std::isnan(x) && x != y);
        if (differ) std::cout << ra.source << " " << names[i] << ": " << x << " vs " << y << "\n";
        found_differently += differ;
      }
      const auto target = targets.find(names[i]);
      if (target == targets.end() || std::isnan(x) || std::isnan(y)) continue;
      // Where the parametric cart meets the target the mesh cart must be as close to it; where
      // the parametric one misses it (a detector's weak view) there is nothing to hold the mesh
      // to (seen: the fused model's wheel diameter, 9.6 mm off parametric, 1.0 mm mesh).
      if (x >= target->second) continue;
      EXPECT_LT(std::abs(x - y), target->second)
          << ra.source << " " << names[i] << ": " << x << " (parametric) vs " << y << " (mesh)";
      ++compared;
    }
  }
  std::cout << compared << " errors compared, " << found_differently
            << " found/registered flags differ\n";
  EXPECT_GT(compared, 40);
  // A part at the edge of a detector's threshold may flip, most of all on the walkaround model,
  // whose 100 tracked frames carry a millimetre's difference into every later one.
  EXPECT_LE(found_differently, 1);
}

}  // namespace
}  // namespace ingress::scenarios
