// View registration (paper III-B) on the golf cart's 100-frame walkaround model and its four
// preset Xtion views (rectified from the true head pose), both made once:
//   tools/run bench --benchmark_filter=Registration
// BM_RegistrationFast is the default (branch and bound, second peak, ICP), per view;
// BM_RegistrationPaperVsFast runs the paper's exhaustive search and the default on the same views
// once and reports both times, their ratio and both optima (matching cells at 1/2 resolution).
#include <benchmark/benchmark.h>

#include <chrono>

#include "tools/bench/golf_cart_scene.h"

namespace {

using namespace ingress;

bench::GolfCartViews& Views() { return bench::SharedGolfCartViews(); }

void BM_RegistrationFast(benchmark::State& state) {
  bench::GolfCartViews& g = Views();
  const auto& view = g.views[static_cast<std::size_t>(state.range(0))];
  perception::ViewRegistration r;
  for (auto _ : state) {
    r = perception::RegisterView(*g.target, view, g.config);
    benchmark::DoNotOptimize(r.best.score);
  }
  state.SetLabel(std::string(sensors_sim::ViewName(sensors_sim::kAllViews[state.range(0)])));
  state.counters["search_ms"] = r.timing.search_ms;
  state.counters["second_peak_ms"] = r.timing.second_peak_ms;
  state.counters["icp_ms"] = r.timing.icp_ms;
}
BENCHMARK(BM_RegistrationFast)->DenseRange(0, 3)->Unit(benchmark::kMillisecond);

void BM_RegistrationPaperVsFast(benchmark::State& state) {
  bench::GolfCartViews& g = Views();
  using Clock = std::chrono::steady_clock;
  double paper_ms = 0, fast_ms = 0, paper_cells = 0, fast_cells = 0;
  for (auto _ : state) {
    for (const auto& view : g.views) {
      Clock::time_point start = Clock::now();
      const auto paper = perception::RegisterView(*g.target, view, g.config,
                                                  perception::SearchMethod::kPaperExhaustive);
      paper_ms += std::chrono::duration<double, std::milli>(Clock::now() - start).count();
      start = Clock::now();
      const auto fast = perception::RegisterView(*g.target, view, g.config);
      fast_ms += std::chrono::duration<double, std::milli>(Clock::now() - start).count();
      paper_cells += paper.best.score;
      fast_cells += fast.best.score;
    }
  }
  const double views = static_cast<double>(g.views.size());
  state.counters["paper_ms_per_view"] = paper_ms / views;
  state.counters["fast_ms_per_view"] = fast_ms / views;
  state.counters["speedup"] = paper_ms / fast_ms;
  state.counters["paper_cells"] = paper_cells / views;
  state.counters["fast_cells"] = fast_cells / views;
}
BENCHMARK(BM_RegistrationPaperVsFast)->Iterations(1)->Unit(benchmark::kSecond);

}  // namespace
