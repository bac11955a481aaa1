// The first perception stage (paper III-A): ground and rectification of a 300,000-point cloud, and
// the vehicle rectangle search on the golf cart's walkaround model:
//   tools/run bench --benchmark_filter=Rectify|VehicleSearch
#include <benchmark/benchmark.h>

#include <random>

#include "perception/ground.h"
#include "perception/heightmap.h"
#include "perception/internal/rectangle_scorer.h"
#include "perception/scene_vehicle.h"
#include "perception/vehicle_rectangle.h"
#include "sensors_sim/walkaround.h"
#include "tools/bench/golf_cart_scene.h"

namespace {

using namespace ingress;

// 200,000 ground points on a 2 deg slope with 3 mm noise and 100,000 points above it.
pcl::PointCloud<pcl::PointXYZ> SlopedScene() {
  std::mt19937 rng(5);
  std::uniform_real_distribution<float> u(-4.0f, 4.0f), h(0.0f, 1.8f);
  std::normal_distribution<float> noise(0.0f, 0.003f);
  const float slope = 0.035f;
  pcl::PointCloud<pcl::PointXYZ> cloud;
  for (int i = 0; i < 200'000; ++i) {
    const float x = u(rng), y = u(rng);
    cloud.push_back(pcl::PointXYZ(x, y, slope * x + noise(rng)));
  }
  for (int i = 0; i < 100'000; ++i) {
    const float x = u(rng) * 0.3f, y = u(rng) * 0.15f;
    cloud.push_back(pcl::PointXYZ(x, y, slope * x + h(rng)));
  }
  return cloud;
}

void BM_RectifyScene300k(benchmark::State& state) {
  const pcl::PointCloud<pcl::PointXYZ> cloud = SlopedScene();
  const perception::GroundConfig config;
  for (auto _ : state) {
    auto result = perception::RectifyScene(cloud, config);
    benchmark::DoNotOptimize(result.value().above_ground.points.data());
  }
}
BENCHMARK(BM_RectifyScene300k)->Unit(benchmark::kMillisecond);

// The golf cart's walkaround model (40 frames, made once) and its rectified scene heightmap.
struct GolfCartModel {
  GolfCartModel() {
    bench::GolfCartScene& s = bench::SharedGolfCartScene();
    sensors_sim::WalkaroundConfig walk;
    walk.frames = 40;
    const sensors_sim::XtionSimulator xtion{sensors_sim::XtionConfig{}};
    cloud = sensors_sim::CaptureWalkaround(
                *s.world, sensors_sim::XtionDepthCamera(xtion, *s.world, *s.renderer), s.truth,
                s.scene.placement, walk, 1)
                .value()
                .cloud;
    auto ground = perception::RectifyScene(cloud, config.ground);
    heightmap =
        perception::BuildHeightmap(ground.value().above_ground, config.heightmap).value().heightmap;
  }
  perception::Config config;
  pcl::PointCloud<pcl::PointXYZ> cloud;
  perception::Heightmap heightmap{{0, 0}, 0.01, 0, 0};
};

GolfCartModel& Model() {
  static GolfCartModel model;
  return model;
}

void BM_VehicleSearchGolfCart(benchmark::State& state) {
  GolfCartModel& m = Model();
  for (auto _ : state) {
    auto found = perception::FindVehicleRectangle(m.heightmap, m.config.vehicle, 1);
    benchmark::DoNotOptimize(found.value().score);
  }
}
BENCHMARK(BM_VehicleSearchGolfCart)->Unit(benchmark::kMillisecond);

void BM_VehicleScorerBuildGolfCart(benchmark::State& state) {
  GolfCartModel& m = Model();
  for (auto _ : state) {
    auto scorer = perception::RectangleScorer::Build(m.heightmap, m.config.vehicle);
    benchmark::DoNotOptimize(scorer.value().cell_size());
  }
}
BENCHMARK(BM_VehicleScorerBuildGolfCart)->Unit(benchmark::kMillisecond);

void BM_FindSceneVehicleGolfCart(benchmark::State& state) {
  GolfCartModel& m = Model();
  for (auto _ : state) {
    auto found = perception::FindSceneVehicle(m.cloud, m.config);
    benchmark::DoNotOptimize(found.value().vehicle.score);
  }
}
BENCHMARK(BM_FindSceneVehicleGolfCart)->Unit(benchmark::kMillisecond);

}  // namespace
