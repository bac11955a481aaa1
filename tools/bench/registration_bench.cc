// View registration (paper III-B) on the golf cart's 100-frame walkaround model and its four
// preset Xtion views (rectified from the true head pose), both made once:
//   tools/run bench --benchmark_filter=Registration
// BM_RegistrationFast is the default (branch and bound, second peak, ICP), per view;
// BM_RegistrationPaperVsFast runs the paper's exhaustive search, the exhaustive search over the
// default's angles and the default on the same views once and reports the times, their ratios and
// the optima (matching cells at 1/2 resolution); BM_RegistrationSearchTuning sweeps the branch and
// bound's tunables.
#include <benchmark/benchmark.h>

#include <chrono>

#include "tools/bench/golf_cart_scene.h"

namespace {

using namespace ingress;

bench::GolfCartViews& Views() { return bench::SharedGolfCartViews(); }

void BM_RegistrationFast(benchmark::State& state) {
  bench::GolfCartViews& g = Views();
  const auto& view = g.views[static_cast<std::size_t>(state.range(0))].above_ground;
  perception::ViewRegistration r;
  for (auto _ : state) {
    r = perception::RegisterView(g.target(), view, g.config);
    benchmark::DoNotOptimize(r.best.score);
  }
  state.SetLabel(std::string(sensors_sim::ViewName(sensors_sim::kAllViews[state.range(0)])));
  state.counters["search_ms"] = r.timing.search_ms;
  state.counters["second_peak_ms"] = r.timing.second_peak_ms;
  state.counters["icp_ms"] = r.timing.icp_ms;
  state.counters["tilt_icp_ms"] = r.timing.tilt_icp_ms;
  state.counters["bounds"] = static_cast<double>(r.search_stats.bounds);
  state.counters["leaves"] = static_cast<double>(r.search_stats.leaves);
  state.counters["rotations"] = r.rotations;
  state.counters["view_cells"] = r.view_cells;
}
BENCHMARK(BM_RegistrationFast)->DenseRange(0, 3)->Unit(benchmark::kMillisecond);

// The branch and bound's two tunables (registration.root_level, registration.rotation_group) over
// the four views: the search's time per view (both stages and the second peak, no ICP) and the
// bounds and leaves it evaluated. The default (4, 16) is not the fastest here: (5, 1) was 12 %
// faster, but bounds no rotation range (config.h, RegistrationConfig).
void BM_RegistrationSearchTuning(benchmark::State& state) {
  bench::GolfCartViews& g = Views();
  perception::Config config = g.config;
  config.registration.root_level = static_cast<int>(state.range(0));
  config.registration.rotation_group = static_cast<int>(state.range(1));
  double search_ms = 0, bounds = 0, leaves = 0, runs = 0;
  for (auto _ : state) {
    for (const auto& view : g.views) {
      const auto r = perception::RegisterView(g.target(), view.above_ground, config);
      search_ms += r.timing.search_ms + r.timing.second_peak_ms;
      bounds += static_cast<double>(r.search_stats.bounds);
      leaves += static_cast<double>(r.search_stats.leaves);
      ++runs;
    }
  }
  state.counters["search_ms_per_view"] = search_ms / runs;
  state.counters["bounds_per_view"] = bounds / runs;
  state.counters["leaves_per_view"] = leaves / runs;
}
BENCHMARK(BM_RegistrationSearchTuning)
    ->ArgsProduct({{3, 4, 5, 6}, {1, 4, 8, 16, 32}})
    ->Unit(benchmark::kMillisecond);

void BM_RegistrationPaperVsFast(benchmark::State& state) {
  bench::GolfCartViews& g = Views();
  struct Totals {
    double ms = 0, search_ms = 0, cells = 0;
    void Add(const perception::ViewRegistration& r, double elapsed_ms) {
      ms += elapsed_ms;
      search_ms += r.timing.search_ms + r.timing.second_peak_ms;
      cells += r.best.score;
    }
  };
  Totals paper, exhaustive, fast;
  using Clock = std::chrono::steady_clock;
  auto run = [&](const auto& view, perception::SearchMethod method, Totals& totals) {
    const Clock::time_point start = Clock::now();
    const auto r = perception::RegisterView(g.target(), view.above_ground, g.config, method);
    totals.Add(r, std::chrono::duration<double, std::milli>(Clock::now() - start).count());
  };
  for (auto _ : state) {
    for (const auto& view : g.views) {
      run(view, perception::SearchMethod::kPaperExhaustive, paper);
      run(view, perception::SearchMethod::kExhaustive, exhaustive);
      run(view, perception::SearchMethod::kBranchAndBound, fast);
    }
  }
  const double views = static_cast<double>(g.views.size());
  state.counters["paper_ms_per_view"] = paper.ms / views;
  state.counters["fast_ms_per_view"] = fast.ms / views;
  state.counters["speedup"] = paper.ms / fast.ms;
  // The searches alone (both stages and the second peak; ICP and trimming are the same work in
  // all three), and the exhaustive search over the fast one's own angles, whose optimum it equals.
  state.counters["paper_search_ms"] = paper.search_ms / views;
  state.counters["exhaustive_search_ms"] = exhaustive.search_ms / views;
  state.counters["fast_search_ms"] = fast.search_ms / views;
  state.counters["search_speedup"] = paper.search_ms / fast.search_ms;
  state.counters["exhaustive_speedup"] = exhaustive.search_ms / fast.search_ms;
  state.counters["paper_cells"] = paper.cells / views;
  state.counters["exhaustive_cells"] = exhaustive.cells / views;
  state.counters["fast_cells"] = fast.cells / views;
}
BENCHMARK(BM_RegistrationPaperVsFast)->Iterations(1)->Unit(benchmark::kSecond);

}  // namespace
