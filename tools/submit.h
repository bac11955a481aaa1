// Batches on a Slurm cluster: the options every command that submits shares (`ingress submit`,
// `ingress tune --tasks`), and the submission itself: an array job over a scenario's shards and
// a merge job after it (tools/slurm_scripts.h).
#ifndef INGRESS_TOOLS_SUBMIT_H_
#define INGRESS_TOOLS_SUBMIT_H_

#include <functional>
#include <string>
#include <vector>

#include "scenarios/batch.h"
#include "scenarios/scenario.h"
#include "tools/config_options.h"
#include "tools/submit_resources.h"

namespace CLI {
class App;
}

namespace ingress::tools {

struct SlurmOptions {
  int tasks = 0;          // N array tasks; 0: not submitted (tune runs locally)
  int cpus_per_task = 0;  // 0: estimated (tools/submit_resources.h)
  int memory_mb = 0;      // 0: estimated
  int time_minutes = 0;   // 0: estimated
  std::string partition, account;
  std::vector<std::string> extra;  // --slurm-option, as written
  bool dry_run = false;
};

// --tasks (required when `tasks_required`), --cpus-per-task, --mem, --time, --partition,
// --account, --slurm-option, --dry-run.
void AddSlurmOptions(CLI::App& command, SlurmOptions& options, bool tasks_required);

// One array job of a submission.
struct ShardedStage {
  std::string stem;  // SlurmArray::stem: "shard", "capture", "perceive"
  std::string what;  // SlurmArray::what
  int tasks = 1;
  // What task K runs after the binary, "{K}" standing for K (see SlurmArray::task_arguments);
  // "--workers C" is appended.
  std::vector<std::string> task_arguments;
  // Whether task K (1-based) has work left (a scene or pair unfinished): only those run.
  std::function<bool(int task)> has_work;
  TaskResources resources;  // estimated; SlurmOptions' figures override them
};

struct ShardedJob {
  std::string out;                   // the batch or tuning folder
  std::vector<ShardedStage> stages;  // in order, each after the one before
  // The merge job's ingress commands, after every task succeeded.
  std::vector<std::vector<std::string>> merge_commands;
};

// Whether task `task` (1-based) of `tasks` of a stage has work left: scenarios::PendingWork for
// its shard, with its captures in `out` and its results in `variant_folders`. A folder that
// cannot be read counts as work left (the task will say what is wrong).
bool TaskHasWork(const scenarios::Scenario& scenario, const std::string& out,
                 const std::vector<std::string>& variant_folders, scenarios::BatchStage stage,
                 int task, int tasks);

// The --config (made absolute) and --set options of `config`, as a task passes them on.
void AppendConfigArguments(const ConfigOptions& config, std::vector<std::string>& arguments);

// Writes OUT/slurm/STEM.sh for each stage and merge.sh, submits each stage's array over its tasks
// with work left, each after the one before, and the merge after the last (afterany), and prints
// the job ids, how to follow them and where the logs go; with dry_run prints the scripts instead.
// Returns the exit code.
int SubmitToSlurm(const scenarios::Scenario& scenario, const SlurmOptions& options,
                  const ShardedJob& sharded);

}  // namespace ingress::tools

#endif  // INGRESS_TOOLS_SUBMIT_H_
