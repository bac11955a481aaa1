// Heightmap build and window counts at the sizes the pipeline meets: one Xtion frame (640 x 480 =
// 307,200 points) over a 4 x 3 m footprint at the paper's 0.01 m cells.
//   tools/run bench --benchmark_filter=Heightmap
#include <benchmark/benchmark.h>
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include <random>

#include "perception/heightmap.h"
#include "perception/internal/summed_area_table.h"

namespace {

using ingress::perception::BuildHeightmap;
using ingress::perception::CellWindow;
using ingress::perception::HeightmapConfig;
using ingress::perception::SummedAreaTable;

constexpr int kXtionWidth = 640;
constexpr int kXtionHeight = 480;

// A frame-sized cloud spread over a vehicle-sized footprint, heights up to 1.5 m.
pcl::PointCloud<pcl::PointXYZ> FrameCloud() {
  std::mt19937 rng(7);
  std::uniform_real_distribution<float> x(-2.0f, 2.0f), y(-1.5f, 1.5f), z(0.0f, 1.5f);
  pcl::PointCloud<pcl::PointXYZ> cloud(kXtionWidth, kXtionHeight);
  for (pcl::PointXYZ& p : cloud.points) p = {x(rng), y(rng), z(rng)};
  return cloud;
}

void BM_HeightmapBuildXtionFrame(benchmark::State& state) {
  const auto cloud = FrameCloud();
  const HeightmapConfig config;
  for (auto _ : state) {
    auto built = BuildHeightmap(cloud, config);
    benchmark::DoNotOptimize(built.value().heightmap.heights().data());
  }
  state.SetItemsProcessed(state.iterations() * static_cast<int64_t>(cloud.size()));
}
BENCHMARK(BM_HeightmapBuildXtionFrame)->Unit(benchmark::kMillisecond);

void BM_SummedAreaTableBuild(benchmark::State& state) {
  const auto built = BuildHeightmap(FrameCloud(), HeightmapConfig{});
  for (auto _ : state) {
    auto table = SummedAreaTable::OccupiedCells(built.value().heightmap);
    benchmark::DoNotOptimize(&table);
  }
  state.SetItemsProcessed(state.iterations() *
                          static_cast<int64_t>(built.value().heightmap.cell_count()));
}
BENCHMARK(BM_SummedAreaTableBuild)->Unit(benchmark::kMillisecond);

void BM_SummedAreaTableWindowCount(benchmark::State& state) {
  const auto built = BuildHeightmap(FrameCloud(), HeightmapConfig{});
  const auto table = SummedAreaTable::OccupiedCells(built.value().heightmap);
  std::mt19937 rng(11);
  std::uniform_int_distribution<int> col(0, table.cols()), row(0, table.rows());
  std::vector<CellWindow> windows(4096);
  for (CellWindow& w : windows) {
    const int c0 = col(rng), c1 = col(rng), r0 = row(rng), r1 = row(rng);
    w = {std::min(c0, c1), std::min(r0, r1), std::max(c0, c1), std::max(r0, r1)};
  }
  std::size_t i = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(table.Count(windows[i++ & (windows.size() - 1)]));
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_SummedAreaTableWindowCount);

}  // namespace
