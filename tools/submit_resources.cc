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
// Slurm kills a task past its memory where it enforces it: half as much again as measured, for
// larger vehicles (mesh imports), clutter and other machines' allocators.
constexpr double kMemoryMargin = 1.5;
constexpr int kMaxDefaultCpus = 4;
constexpr double kTimeMargin = 3;  // the limit over the expected time
constexpr int kMinTimeMinutes = 10;

}  // namespace

SceneCost EstimateSceneCost(const scenarios::Scenario& scenario) {
  const double frames = scenario.simulation.walkaround.frames;
  const double views = static_cast<double>(scenario.views.presets.size() +
                                           static_cast<std::size_t>(scenario.views.random)) *
                       static_cast<double>(scenario.sensors.size());
  return {kSceneSeconds + kFrameSeconds * frames + kViewSeconds * views,
          kSceneMemoryMb + kFrameMemoryMb * frames};
}

TaskResources EstimateTaskResources(const scenarios::Scenario& scenario, int tasks, int cpus) {
  const SceneCost scene = EstimateSceneCost(scenario);
  const int scenes = (scenario.count + tasks - 1) / tasks;  // the largest task's
  TaskResources out;
  out.cpus_per_task = cpus > 0 ? cpus : std::clamp(scenes, 1, kMaxDefaultCpus);
  const int workers = std::min(out.cpus_per_task, scenes);
  out.memory_mb =
      static_cast<int>(std::ceil(kMemoryMargin * (kBaseMemoryMb + workers * scene.memory_mb)));
  const double seconds = scenes * scene.cpu_seconds / workers;
  out.time_minutes =
      std::max(kMinTimeMinutes, static_cast<int>(std::ceil(kTimeMargin * seconds / 60)));
  std::ostringstream why;
  why << "estimated per scene: " << std::lround(scene.cpu_seconds) << " CPU-s, "
      << std::lround(scene.memory_mb) << " MB; " << scenes << " scenes per task on " << workers
      << " workers: " << out.memory_mb << " MB, " << out.time_minutes << " min (" << kTimeMargin
      << " x the expected " << std::round(seconds / 6) / 10 << " min)";
  out.reasoning = why.str();
  return out;
}

}  // namespace ingress::tools
