// The RealSense D435i and the Livox Mid-360 on the golf cart, from the G1's head beside the
// driver's door (issue 33's targets: a D435i frame at 848 x 480 with every artefact under 33 ms,
// a 0.1 s Mid-360 frame under 100 ms, on one core):
//   taskset -c 0 build/dev/tools/bench/ingress_bench --benchmark_filter='RealSense|Mid360'
#include <benchmark/benchmark.h>

#include <memory>
#include <numbers>

#include "models/catalog.h"
#include "models/vehicle_geometry.h"
#include "sensors_sim/mid360.h"
#include "sensors_sim/realsense.h"
#include "sim/depth_renderer.h"
#include "sim/offscreen_context.h"

namespace {

using namespace ingress;

// The golf cart with the Xtion's camera and the RealSense's; built once.
struct ModernScene {
  ModernScene() {
    auto catalog = models::LoadCatalog(models::DefaultCatalogDirectory());
    scene.vehicle =
        models::BuildVehicle(models::FindVehicle(catalog.value(), "golf_cart").value().spec);
    scene.cameras.push_back(sensors_sim::RealSenseCamera(config));
    world = std::move(sim::SimWorld::Create(scene)).value();
    context = std::move(sim::OffscreenContext::Create(config.width, config.height)).value();
    renderer = std::move(sim::DepthRenderer::Create(*world, *context, 1)).value();
  }
  sensors_sim::RealSenseConfig config;
  sim::SceneDescription scene;
  std::unique_ptr<sim::SimWorld> world;
  std::unique_ptr<sim::OffscreenContext> context;
  std::unique_ptr<sim::DepthRenderer> renderer;
};

ModernScene& Shared() {
  static ModernScene scene;
  return scene;
}

// Beside the driver's door at the G1's head height (1.2 m), facing the cab.
const Eigen::Isometry3d kHead = Eigen::Translation3d(0.2, 1.3, 1.2) *
                                Eigen::AngleAxisd(-std::numbers::pi / 2, Eigen::Vector3d::UnitZ());
// The D435i 47.6 deg down and the Mid-360 upside down (the G1's mounts).
const Eigen::Isometry3d kCamera = kHead * Eigen::AngleAxisd(0.8308, Eigen::Vector3d::UnitY());
const Eigen::Isometry3d kLidar =
    kHead * Eigen::AngleAxisd(std::numbers::pi, Eigen::Vector3d::UnitX());

void BM_RealSenseRender(benchmark::State& state) {
  ModernScene& s = Shared();
  s.world->SetSensorPose(kCamera);
  for (auto _ : state) {
    auto image = s.renderer->Render();
    benchmark::DoNotOptimize(image.value().depth.data());
  }
}
BENCHMARK(BM_RealSenseRender)->Unit(benchmark::kMillisecond);

// The model alone on a rendered frame: every artefact.
void BM_RealSenseModel(benchmark::State& state) {
  ModernScene& s = Shared();
  s.world->SetSensorPose(kCamera);
  const sim::DepthImage ideal = s.renderer->Render().value();
  const sensors_sim::RealSenseSimulator camera(s.config);
  std::uint64_t seed = 0;
  for (auto _ : state) {
    const sensors_sim::RealSenseFrame frame = camera.Apply(ideal, kCamera, seed++);
    benchmark::DoNotOptimize(frame.depth_mm.data());
  }
}
BENCHMARK(BM_RealSenseModel)->Unit(benchmark::kMillisecond);

// Render and model: one frame as the runner takes it.
void BM_RealSenseFrameAllEffects(benchmark::State& state) {
  ModernScene& s = Shared();
  const sensors_sim::RealSenseSimulator camera(s.config);
  std::uint64_t seed = 0;
  for (auto _ : state) {
    auto frame = camera.Capture(*s.world, *s.renderer, kCamera, seed++);
    benchmark::DoNotOptimize(frame.value().depth_mm.data());
  }
}
BENCHMARK(BM_RealSenseFrameAllEffects)->Unit(benchmark::kMillisecond);

// One 10 Hz frame (0.1 s, 20,000 rays) and a 1 s integration, walking at 0.5 m/s.
void BM_Mid360Frame(benchmark::State& state) {
  ModernScene& s = Shared();
  sensors_sim::Mid360Config config;
  config.integration_time = static_cast<double>(state.range(0)) / 1000;
  const sensors_sim::Mid360Simulator lidar(config);
  const sensors_sim::MovingPose motion{kLidar, Eigen::Vector3d(0.5, 0, 0), Eigen::Vector3d::Zero()};
  std::uint64_t seed = 0;
  std::size_t points = 0;
  for (auto _ : state) {
    const sensors_sim::Mid360Scan scan = lidar.Scan(*s.world, motion, seed++);
    points += scan.cloud.size();
    benchmark::DoNotOptimize(scan.cloud.points.data());
  }
  state.counters["points"] =
      benchmark::Counter(static_cast<double>(points), benchmark::Counter::kAvgIterations);
}
BENCHMARK(BM_Mid360Frame)->Arg(100)->Arg(1000)->Unit(benchmark::kMillisecond);

}  // namespace
