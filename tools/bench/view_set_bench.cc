// The whole view pipeline (perception::PerceiveView) over a fixed set of views drawn as the runs
// draw them: the first eight scenes of scenarios/catalog_sweep.yaml (each catalog vehicle once, at
// a random pose among clutter, either drive side, its spec jittered), each with its walkaround
// model, the paper's four views and two random heads, both sensors: 96 views. The four preset
// views of the golf cart alone are BM_PerceiveView (parts_bench.cc).
//
// Each stage is one benchmark, timed by the stage's own clock (the stage times of results.json and
// report.md, so the two compare directly), its counters the distribution over the views of each
// view's least time in three passes. INGRESS_BENCH_SET="key=value ..." perceives with those
// settings; INGRESS_BENCH_TABLE=PATH writes every view's stage times.
// The scenes are captured once into INGRESS_BENCH_VIEW_SET (the build tree's bench_view_set/) and
// read back after (a few minutes the first time); the models are perceived at start-up.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <array>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include "core/check.h"
#include "core/stopwatch.h"
#include "models/catalog.h"
#include "perception/pipeline.h"
#include "scenarios/catalog_config.h"
#include "scenarios/metrics_table.h"
#include "scenarios/scenario.h"
#include "scenarios/scene_capture.h"
#include "scenarios/scene_plan.h"

namespace {

using namespace ingress;

constexpr int kScenes = 8;
constexpr int kViewsPerScene = 12;  // 4 presets and 2 random heads, Xtion and Hokuyo

struct View {
  std::string name;  // "scene_0003 Random1_hokuyo"
  const perception::ModelPerception* model;
  perception::Config config;  // the scene's (its perception seed)
  pcl::PointCloud<pcl::PointXYZ> cloud;
  perception::HeadReport report;
};

struct ViewSet {
  std::vector<std::unique_ptr<perception::ModelPerception>> models;
  std::vector<View> views;
};

ViewSet BuildViewSet() {
  const std::string catalog = models::DefaultCatalogDirectory();
  auto scenario = scenarios::LoadScenario(INGRESS_SOURCE_DIR "/scenarios/catalog_sweep.yaml");
  INGRESS_CHECK(scenario.ok(), "scenarios/catalog_sweep.yaml loads");
  auto names = scenarios::CatalogVehicleNames(catalog);
  INGRESS_CHECK(names.ok(), "the catalog lists its vehicles");
  auto base = scenarios::CatalogDefaultConfig();
  INGRESS_CHECK(base.ok(), "the catalog's default configuration");
  ViewSet set;
  for (int index = 0; index < kScenes; ++index) {
    const scenarios::ScenePlan plan = scenarios::PlanScene(scenario.value(), index, names.value());
    const std::string folder = std::string(INGRESS_BENCH_VIEW_SET) + "/" + plan.id;
    auto loaded = scenarios::LoadSceneCapture(plan, folder, catalog);
    INGRESS_CHECK(loaded.ok(), "a cached capture of the view set reads back");
    if (!loaded.value()) {
      std::fprintf(stderr, "view set: capturing %s into %s\n", plan.id.c_str(), folder.c_str());
      scenarios::CaptureOptions options;
      options.catalog_directory = catalog;
      auto captured = scenarios::CaptureScene(plan, folder, options);
      INGRESS_CHECK(captured.ok() && captured.value(), "the view set's scene captures");
      loaded = std::move(captured);
    }
    const scenarios::SceneCapture& capture = *loaded.value();
    perception::Config config = base.value();
    config.seed = scenarios::PerceptionSeed(plan);
    // INGRESS_BENCH_SET="key=value key=value": settings over the catalog's, to compare a tuning.
    if (const char* settings = std::getenv("INGRESS_BENCH_SET")) {
      std::istringstream assignments(settings);
      for (std::string a; assignments >> a;) {
        INGRESS_CHECK(perception::ApplyConfigAssignment(a, config).ok(),
                      "INGRESS_BENCH_SET's assignments apply");
      }
    }
    auto model = perception::PerceiveModel(capture.model, config);
    INGRESS_CHECK(model.ok(), "the view set's models are perceived");
    set.models.push_back(std::make_unique<perception::ModelPerception>(std::move(model).value()));
    INGRESS_CHECK(capture.views.size() == kViewsPerScene, "12 views a scene");
    for (const scenarios::SceneCapture::View& v : capture.views) {
      set.views.push_back(
          {plan.id + " " + v.name, set.models.back().get(), config, v.cloud, v.report});
    }
  }
  return set;
}

const ViewSet& SharedViewSet() {
  static const ViewSet set = BuildViewSet();
  return set;
}

// The stages, as the runner's metrics name them (scenarios/metric.cc), over the views each runs
// on, as the runner's rows hold them: the second peak and the tilt correction where they ran, the
// parts where the view registered; the rest on every view that rectified, and the whole view on
// every view.
struct Stage {
  const char* name;
  // The stage's time on the view (null where PerceiveView failed), or a negative number where
  // the stage has no row.
  double (*of)(const perception::ViewPerception* view, double whole_ms);
};
double Registration(const perception::ViewPerception& v) {
  const auto& t = v.registration.timing;
  return t.heightmap_ms + t.search_ms + t.second_peak_ms + t.icp_ms + t.tilt_icp_ms + t.trim_ms;
}
const std::array<Stage, 11> kStages = {{
    {"rectify",
     [](const perception::ViewPerception* v, double) { return v ? v->timing.rectify_ms : -1; }},
    {"registration",
     [](const perception::ViewPerception* v, double) { return v ? Registration(*v) : -1; }},
    {"reg_search",
     [](const perception::ViewPerception* v, double) {
       return v ? v->registration.timing.heightmap_ms + v->registration.timing.search_ms : -1;
     }},
    {"reg_second_peak",
     [](const perception::ViewPerception* v, double) {
       return v && v->registration.timing.second_peak_ms > 0 ? v->registration.timing.second_peak_ms
                                                             : -1;
     }},
    {"reg_icp", [](const perception::ViewPerception* v,
                   double) { return v ? v->registration.timing.icp_ms : -1; }},
    {"reg_tilt",
     [](const perception::ViewPerception* v, double) {
       return v && v->registration.timing.tilt_icp_ms > 0 ? v->registration.timing.tilt_icp_ms : -1;
     }},
    {"reg_trim", [](const perception::ViewPerception* v,
                    double) { return v ? v->registration.timing.trim_ms : -1; }},
    {"floor", [](const perception::ViewPerception* v,
                 double) { return v && v->parts ? v->parts->timing.floor_ms : -1; }},
    {"wheel", [](const perception::ViewPerception* v,
                 double) { return v && v->parts ? v->parts->timing.wheel_ms : -1; }},
    {"parts_rest", [](const perception::ViewPerception* v,
                      double) { return v && v->parts ? v->parts->timing.rest_ms : -1; }},
    {"view", [](const perception::ViewPerception*, double whole_ms) { return whole_ms; }},
}};

// Every stage's time on every view, the least of kPasses passes over the 96 views (this machine's
// timings vary by a third from one run to the next, with neighbours on the host; the least of a
// few is what the code costs), taken once and shared by the stages' benchmarks. Views a stage has
// no row for hold a negative time. INGRESS_BENCH_TABLE=PATH writes them as a table, a view a row.
constexpr int kPasses = 3;
using StageTimes = std::vector<std::array<double, kStages.size()>>;  // per view

const StageTimes& SharedStageTimes() {
  static const StageTimes times = [] {
    const ViewSet& view_set = SharedViewSet();
    StageTimes least(view_set.views.size());
    for (int pass = 0; pass < kPasses; ++pass) {
      for (std::size_t i = 0; i < view_set.views.size(); ++i) {
        const View& view = view_set.views[i];
        const Clock::time_point start = Clock::now();
        const auto perceived =
            perception::PerceiveView(view.cloud, view.report, *view.model, view.config);
        const double whole_ms = MillisecondsSince(start);
        for (std::size_t k = 0; k < kStages.size(); ++k) {
          const double ms = kStages[k].of(perceived.ok() ? &perceived.value() : nullptr, whole_ms);
          least[i][k] = pass == 0 ? ms : std::min(least[i][k], ms);
        }
      }
    }
    if (const char* path = std::getenv("INGRESS_BENCH_TABLE")) {
      if (std::FILE* table = std::fopen(path, "w")) {
        std::fprintf(table, "view points");
        for (const Stage& stage : kStages) std::fprintf(table, " %s_ms", stage.name);
        std::fprintf(table, "\n");
        for (std::size_t i = 0; i < view_set.views.size(); ++i) {
          std::string name = view_set.views[i].name;
          std::replace(name.begin(), name.end(), ' ', '/');
          std::fprintf(table, "%s %zu", name.c_str(), view_set.views[i].cloud.size());
          for (const double ms : least[i]) std::fprintf(table, " %.3f", ms);
          std::fprintf(table, "\n");
        }
        std::fclose(table);
      } else {
        std::fprintf(stderr, "INGRESS_BENCH_TABLE: cannot write %s\n", path);
      }
    }
    return least;
  }();
  return times;
}

// A stage's time over the views is the benchmark's time, and its distribution over them its
// counters (ms; the report's median and p95):
//   tools/run bench --benchmark_filter=ViewSet --benchmark_counters_tabular=true
void BM_ViewSet(benchmark::State& state) {
  const std::size_t k = static_cast<std::size_t>(state.range(0));
  std::vector<double> times;
  for (auto _ : state) {
    times.clear();
    double total_ms = 0;
    for (const auto& view : SharedStageTimes()) {
      if (view[k] < 0) continue;
      times.push_back(view[k]);
      total_ms += view[k];
    }
    state.SetIterationTime(total_ms / 1000);
  }
  using scenarios::Statistic;
  state.counters["median_ms"] = scenarios::Compute(Statistic::kMedian, times);
  state.counters["p95_ms"] = scenarios::Compute(Statistic::kP95, times);
  state.counters["max_ms"] = scenarios::Compute(Statistic::kMax, times);
  state.counters["views"] = static_cast<double>(times.size());
  state.SetLabel(kStages[k].name);
}
BENCHMARK(BM_ViewSet)
    ->DenseRange(0, static_cast<int>(kStages.size()) - 1)
    ->Iterations(1)
    ->UseManualTime()
    ->Unit(benchmark::kMillisecond);

}  // namespace
