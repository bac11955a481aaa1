// The batch scripts `ingress submit` and `ingress tune --tasks` hand to Slurm's sbatch: array
// jobs whose task K runs one shard of the work (`ingress run ... --shard K/N`; a sweep's
// `ingress tune --stage capture` then `--stage perceive`) on a shared file system, and a merge
// job, started after the last array (afterany), that checks every task's exit status and then
// merges the shards (`ingress report`, `ingress gate`, or the sweep's report). Slurm does the
// scheduling; these only say what to run. Pure text: nothing here touches the cluster.
#ifndef INGRESS_TOOLS_SLURM_SCRIPTS_H_
#define INGRESS_TOOLS_SLURM_SCRIPTS_H_

#include <string>
#include <vector>

namespace ingress::tools {

// One array job: task K (1..tasks) runs one shard of the work.
struct SlurmArray {
  // Names its script, logs and exit statuses: OUT/slurm/STEM.sh, logs/STEM-K.log, status/STEM-K.
  std::string stem = "shard";
  std::string what;          // what task K does, for the script's comment
  int tasks = 1;             // N: shards 1..N
  std::vector<int> pending;  // the shards to run now (1-based), ascending; empty: none
  // What task K runs, after the binary: every word shell-quoted by the script, and "{K}" in a
  // word replaced by the task's shard number.
  std::vector<std::string> task_arguments;
  int cpus_per_task = 1;
  int memory_mb = 1024;   // per task
  int time_minutes = 60;  // per task
};

struct SlurmJob {
  std::string name;     // the job name's stem (the scenario's name)
  std::string out;      // the batch (or tuning) folder, absolute
  std::string ingress;  // the ingress binary, absolute (a job's $INGRESS overrides it)
  std::string catalog;  // the vehicle catalog folder, absolute (a job's $INGRESS_CATALOG too)
  // In order, each submitted to start after the one before it has ended (afterany): a tuning
  // sweep's captures, then its perceptions.
  std::vector<SlurmArray> arrays;
  // What the merge job runs after every task of every array succeeded, one ingress command a
  // line (arguments after the binary).
  std::vector<std::vector<std::string>> merge_commands;
  int merge_time_minutes = 30;
  std::string partition, account;          // "": the cluster's default
  std::vector<std::string> extra_options;  // --slurm-option: passed to every job as written
};

// Where the scripts, the tasks' logs and exit statuses, and the failure record live.
std::string SlurmFolder(const SlurmJob& job);                               // OUT/slurm
std::string ArrayScriptFile(const SlurmJob& job, const SlurmArray& array);  // OUT/slurm/STEM.sh
std::string MergeScriptFile(const SlurmJob& job);                           // OUT/slurm/merge.sh
std::string TaskLogPattern(const SlurmJob& job, const SlurmArray& array);   // logs/STEM-%a.log
std::string TaskLog(const SlurmJob& job, const SlurmArray& array, int task);
std::string TaskStatusFile(const SlurmJob& job, const SlurmArray& array, int task);
std::string MergeLog(const SlurmJob& job);       // OUT/slurm/logs/merge.log
std::string FailureRecord(const SlurmJob& job);  // OUT/slurm/failed.txt

// Slurm's array specification of `pending`: "1-3,5".
std::string ArraySpec(const std::vector<int>& pending);

// An array job's script: task K runs `$INGRESS task_arguments` with {K} = K and writes its exit
// status to TaskStatusFile (so the merge job can tell a failed task from one Slurm killed, which
// writes none).
std::string ArrayScript(const SlurmJob& job, const SlurmArray& array);

// The merge job's script: every task's status read, array by array (a task with none, or with a
// non-zero one, is listed with its log in FailureRecord and the job fails), then merge_commands
// in order.
std::string MergeScript(const SlurmJob& job);

// A word quoted for bash: 'it'\''s'.
std::string ShellQuote(const std::string& word);

}  // namespace ingress::tools

#endif  // INGRESS_TOOLS_SLURM_SCRIPTS_H_
