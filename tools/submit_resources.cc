#include "tools/submit_resources.h"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace ingress::tools {
namespace {

// Measured (docs/measurements.md, "Cluster jobs"): `ingress run --workers 1 --no-figures` on
// one golf-cart scene with 40 and 100 walkaround frames and 1 and 16 views (views x sensors),
// user + sys time and maximum resident set size from /usr/bin/time: 10.1, 21.6 and 25.5 CPU-s,
// 334, 501 and 507 MB; `ingress vehicles` (the process alone) 121 MB.
constexpr double kSceneSeconds = 2.4;   // s, a scene's fixed part
constexpr double kFrameSeconds = 0.19;  // s per walkaround frame
constexpr double kViewSeconds = 0.26;   // s per view and sensor
constexpr double kBaseMemoryMb = 121;   // MB, the process
constexpr double kSceneMemoryMb = 100;  // MB, a scene's fixed part
constexpr double kFrameMemoryMb = 2.8;  // MB per walkaround frame (kept for the pose graph)
// Measured the same way on `ingress tune --stage perceive --workers 1` over one scene's capture
// (docs/measurements.md, "Cluster jobs"), 1 and 3 values, 1 and 16 views: 0.25 and 0.98 CPU-s
// per pair; 149 and 221 MB. A pair is its capture read back, the model's perception and each
// view's.
constexpr double kPairSeconds = 0.2;       // s, a pair's fixed part
constexpr double kPairViewSeconds = 0.05;  // s per view and sensor
constexpr double kPairMemoryMb = 100;      // MB, a pair on a worker
// Slurm kills a task past its memory where it enforces it: half as much again as measured, for
// larger vehicles (mesh imports), clutter and other machines' allocators.
constexpr double kMemoryMargin = 1.5;
constexpr int kMaxDefaultCpus = 4;
constexpr double kTimeMargin = 3;  // the limit over the expected time
constexpr int kMinTimeMinutes = 10;

double ViewsTimesSensors(const scenarios::Scenario& scenario) {
  return static_cast<double>(scenario.views.presets.size() +
                             static_cast<std::size_t>(scenario.views.random)) *
         static_cast<double>(scenario.sensors.size());
}

// `units` scenes (or pairs) over `tasks` tasks of `cpus` CPUs (0: as many as a task has units,
// at most kMaxDefaultCpus), each unit costing `cost` on a worker.
TaskResources Estimate(const SceneCost& cost, int units, int tasks, int cpus, const char* unit) {
  const int per_task = (units + tasks - 1) / tasks;  // the largest task's
  TaskResources out;
  out.cpus_per_task = cpus > 0 ? cpus : std::clamp(per_task, 1, kMaxDefaultCpus);
  const int workers = std::min(out.cpus_per_task, per_task);
  out.memory_mb =
      static_cast<int>(std::ceil(kMemoryMargin * (kBaseMemoryMb + workers * cost.memory_mb)));
  const double seconds = per_task * cost.cpu_seconds / workers;
  out.time_minutes =
      std::max(kMinTimeMinutes, static_cast<int>(std::ceil(kTimeMargin * seconds / 60)));
  std::ostringstream why;
  why << "estimated per " << unit << ": " << std::round(cost.cpu_seconds * 10) / 10 << " CPU-s, "
      << std::lround(cost.memory_mb) << " MB; " << per_task << " " << unit << "s per task on "
      << workers << " workers: " << out.memory_mb << " MB, " << out.time_minutes << " min ("
      << kTimeMargin << " x the expected ";
  if (seconds < 60) {
    why << std::lround(seconds) << " s)";
  } else {
    why << std::round(seconds / 6) / 10 << " min)";
  }
  out.reasoning = why.str();
  return out;
}

}  // namespace

SceneCost EstimateSceneCost(const scenarios::Scenario& scenario) {
  const double frames = scenario.simulation.walkaround.frames;
  return {kSceneSeconds + kFrameSeconds * frames + kViewSeconds * ViewsTimesSensors(scenario),
          kSceneMemoryMb + kFrameMemoryMb * frames};
}

TaskResources EstimateTaskResources(const scenarios::Scenario& scenario, int tasks, int cpus) {
  return Estimate(EstimateSceneCost(scenario), scenario.count, tasks, cpus, "scene");
}

TaskResources EstimatePairTaskResources(const scenarios::Scenario& scenario, int pairs, int tasks,
                                        int cpus) {
  const SceneCost pair{kPairSeconds + kPairViewSeconds * ViewsTimesSensors(scenario),
                       kPairMemoryMb};
  return Estimate(pair, pairs, tasks, cpus, "pair");
}

}  // namespace ingress::tools
