// The two batch scripts `ingress submit` hands to Slurm's sbatch: an array job whose task K runs
// one shard of a batch (`ingress run ... --shard K/N`, or `ingress tune ... --shard K/N`) on a
// shared file system, and a merge job, started after the array (afterany), that checks every
// task's exit status and then merges the shards (`ingress report`, `ingress gate`). Slurm does the
// scheduling; these only say what to run. Pure text: nothing here touches the cluster.
#ifndef INGRESS_TOOLS_SLURM_SCRIPTS_H_
#define INGRESS_TOOLS_SLURM_SCRIPTS_H_

#include <string>
#include <vector>

namespace ingress::tools {

struct SlurmJob {
  std::string name;          // the job name's stem (the scenario's name)
  std::string out;           // the batch (or tuning) folder, absolute
  std::string ingress;       // the ingress binary, absolute (a job's $INGRESS overrides it)
  std::string catalog;       // the vehicle catalog folder, absolute (a job's $INGRESS_CATALOG too)
  int tasks = 1;             // N: shards 1..N
  std::vector<int> pending;  // the shards to run now (1-based), ascending; empty: merge only
  // What task K runs, after the binary: every word shell-quoted by the script, and "{K}" in a
  // word replaced by the task's shard number.
  std::vector<std::string> task_arguments;
  // What the merge job runs after every task succeeded, one ingress command a line (arguments
  // after the binary).
  std::vector<std::vector<std::string>> merge_commands;
  int cpus_per_task = 1;
  int memory_mb = 1024;   // per task
  int time_minutes = 60;  // per task
  int merge_time_minutes = 30;
  std::string partition, account;          // "": the cluster's default
  std::vector<std::string> extra_options;  // --slurm-option: passed to both jobs as written
};

// Where the scripts, the tasks' logs and exit statuses, and the failure record live.
std::string SlurmFolder(const SlurmJob& job);               // OUT/slurm
std::string TaskLogPattern(const SlurmJob& job);            // OUT/slurm/logs/task-%a.log
std::string TaskLog(const SlurmJob& job, int task);         // OUT/slurm/logs/task-K.log
std::string TaskStatusFile(const SlurmJob& job, int task);  // OUT/slurm/status/task-K
std::string MergeLog(const SlurmJob& job);                  // OUT/slurm/logs/merge.log
std::string FailureRecord(const SlurmJob& job);             // OUT/slurm/failed.txt

// Slurm's array specification of `pending`: "1-3,5".
std::string ArraySpec(const std::vector<int>& pending);

// The array job's script: task K runs `$INGRESS task_arguments` with {K} = K and writes its exit
// status to TaskStatusFile (so the merge job can tell a failed task from one Slurm killed, which
// writes none).
std::string ArrayScript(const SlurmJob& job);

// The merge job's script: every task's status read (a task with none, or with a non-zero one, is
// listed with its log in FailureRecord and the job fails), then merge_commands in order.
std::string MergeScript(const SlurmJob& job);

// A word quoted for bash: 'it'\''s'.
std::string ShellQuote(const std::string& word);

}  // namespace ingress::tools

#endif  // INGRESS_TOOLS_SLURM_SCRIPTS_H_
