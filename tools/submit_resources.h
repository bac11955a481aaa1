// What `ingress submit` asks Slurm for when the user does not say: CPUs, memory and a time limit
// per array task, from the scenario's size. The figures are measured on this project's reference
// machine (docs/measurements.md, "Cluster jobs"); they are a first guess a user overrides with
// --cpus-per-task, --mem and --time once sacct shows what the tasks really used.
#ifndef INGRESS_TOOLS_SUBMIT_RESOURCES_H_
#define INGRESS_TOOLS_SUBMIT_RESOURCES_H_

#include <string>

#include "scenarios/scenario.h"

namespace ingress::tools {

// One scene on one worker: CPU time and peak resident memory.
struct SceneCost {
  double cpu_seconds = 0;
  double memory_mb = 0;
};

// The cost grows with the walkaround's frames (rendered, tracked and fused one by one; the
// frames are kept for the pose graph), and with the views (each rendered and perceived).
SceneCost EstimateSceneCost(const scenarios::Scenario& scenario);

struct TaskResources {
  int cpus_per_task = 1;
  int memory_mb = 0;
  int time_minutes = 0;
  std::string reasoning;  // one line: how the figures came about
};

// For `tasks` array tasks: `cpus` CPUs each (0: as many as a task has scenes, at most 4, since the
// runner runs one scene per worker and more workers than scenes idle), memory for that many
// scenes at once (half as much again as measured), and a time limit of three times the expected
// run (at least 10 minutes).
TaskResources EstimateTaskResources(const scenarios::Scenario& scenario, int tasks, int cpus);

// For `tasks` tasks perceiving `pairs` (value, scene) pairs from captures read back (the perceive
// stage of a sweep): the model's perception and each view's, per pair; memory for one capture
// per worker.
TaskResources EstimatePairTaskResources(const scenarios::Scenario& scenario, int pairs, int tasks,
                                        int cpus);

}  // namespace ingress::tools

#endif  // INGRESS_TOOLS_SUBMIT_RESOURCES_H_
