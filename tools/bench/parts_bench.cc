// The part detectors (paper IV) on the golf cart: each of its four preset Xtion views registered
// to its 100-frame walkaround model and trimmed (once), then timed per view (the wheel's rim
// fitted from the view's sensor, as FindVehicleParts does), the whole model's parts, and the whole
// view pipeline on the same views (PerceiveView):
//   tools/run bench --benchmark_filter='Floor|SteeringWheel|VehicleParts|PerceiveView'
// Views: 0 PassengerMid, 1 PassengerRear, 2 DriverSteering, 3 PassengerSteering.
#include <benchmark/benchmark.h>

#include "perception/floor.h"
#include "perception/pipeline.h"
#include "perception/steering_wheel.h"
#include "perception/vehicle_parts.h"
#include "tools/bench/golf_cart_scene.h"

namespace {

using namespace ingress;

struct TrimmedViews {
  TrimmedViews() {
    bench::GolfCartViews& g = bench::SharedGolfCartViews();
    extent = g.model->extent;
    model = g.model->vehicle_points;
    for (std::size_t k = 0; k < g.clouds.size(); ++k) {
      const perception::ViewPerception view =
          perception::PerceiveView(g.clouds[k], g.reports[k], *g.model, g.config).value();
      views.push_back(view.registration.trimmed);
      viewpoints.push_back(view.sensor->origin);
    }
  }
  perception::VehicleExtent extent;
  pcl::PointCloud<pcl::PointXYZ> model;
  std::vector<pcl::PointCloud<pcl::PointXYZ>> views;
  std::vector<Eigen::Vector3d> viewpoints;  // each view's sensor, as the views' wheels fit from
};

TrimmedViews& Trimmed() {
  static TrimmedViews views;
  return views;
}

// Second argument: floor.layer_candidates (0: the RANSAC plane alone; 2, the default: the
// slice's other layers too).
void BM_Floor(benchmark::State& state) {
  TrimmedViews& t = Trimmed();
  const auto& view = t.views[static_cast<std::size_t>(state.range(0))];
  perception::Config config;
  config.floor.layer_candidates = static_cast<int>(state.range(1));
  perception::FloorEstimate floor;
  for (auto _ : state) {
    floor = perception::FindFloor(view, t.extent, config.floor, config.seed);
    benchmark::DoNotOptimize(&floor);
  }
  state.counters["found"] = floor.status == perception::PartStatus::kFound;
  state.counters["height_mm"] = 1000 * floor.height;
  state.counters["impingements"] = static_cast<double>(floor.impingements.size());
  state.counters["points"] = static_cast<double>(view.size());
}
BENCHMARK(BM_Floor)->ArgsProduct({{0, 1, 2, 3}, {0, 2}})->Unit(benchmark::kMillisecond);

void BM_SteeringWheel(benchmark::State& state) {
  TrimmedViews& t = Trimmed();
  const auto index = static_cast<std::size_t>(state.range(0));
  const auto& view = t.views[index];
  const perception::Config config;
  perception::SteeringWheelEstimate wheel;
  for (auto _ : state) {
    wheel = perception::FindSteeringWheel(view, t.extent, config.wheel, config.seed, {},
                                          t.viewpoints[index]);
    benchmark::DoNotOptimize(&wheel);
  }
  state.counters["found"] = wheel.status == perception::PartStatus::kFound;
  state.counters["search_ms"] = wheel.timing.search_ms;
  state.counters["fit_ms"] = wheel.timing.fit_ms;
}
BENCHMARK(BM_SteeringWheel)->DenseRange(0, 3)->Unit(benchmark::kMillisecond);

void BM_VehiclePartsOfTheModel(benchmark::State& state) {
  TrimmedViews& t = Trimmed();
  const perception::Config config;
  perception::VehicleParts parts;
  for (auto _ : state) {
    parts = perception::FindVehicleParts(t.model, t.extent, config);
    benchmark::DoNotOptimize(&parts);
  }
  state.counters["points"] = static_cast<double>(t.model.size());
}
BENCHMARK(BM_VehiclePartsOfTheModel)->Unit(benchmark::kMillisecond);

// The whole view pipeline a robot runs per view (perception::PerceiveView): rectification,
// registration with its tilt correction and trimming, and every part.
void BM_PerceiveView(benchmark::State& state) {
  bench::GolfCartViews& g = bench::SharedGolfCartViews();
  const auto index = static_cast<std::size_t>(state.range(0));
  std::optional<perception::ViewPerception> view;
  for (auto _ : state) {
    view = perception::PerceiveView(g.clouds[index], g.reports[index], *g.model, g.config).value();
    benchmark::DoNotOptimize(&*view);
  }
  state.counters["registered"] = view->registered();
  state.counters["points"] = static_cast<double>(g.clouds[index].size());
}
BENCHMARK(BM_PerceiveView)->DenseRange(0, 3)->Unit(benchmark::kMillisecond);

}  // namespace
