// ingress submit: a scenario's batch as a Slurm array job (task K runs `ingress run --shard K/N`
// into OUT/shards/K) and a merge job after it (`ingress report`, then `ingress gate` when the
// scenario has gates) into OUT. Slurm schedules; this writes the two scripts
// (tools/slurm_scripts.h), submits them with sbatch and says how to follow them. Resubmitting
// runs only the shards that have unfinished scenes, and the runner redoes only those scenes.
#include <CLI/CLI.hpp>
#include <algorithm>
#include <array>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include "core/atomic_file.h"
#include "models/catalog.h"
#include "scenarios/batch.h"
#include "scenarios/gates.h"
#include "tools/commands.h"
#include "tools/config_options.h"
#include "tools/exit_codes.h"
#include "tools/slurm_scripts.h"
#include "tools/submit.h"
#include "tools/submit_resources.h"

namespace ingress::tools {
namespace {

namespace fs = std::filesystem;

struct SubmitArgs {
  std::string scenario;
  std::string out;
  bool no_figures = false;
  SlurmOptions slurm;
  ConfigOptions config;
};

// The path of the running binary, so that the jobs run the same ingress.
std::string ThisBinary() {
  std::error_code ec;
  const fs::path self = fs::read_symlink("/proc/self/exe", ec);
  return ec ? std::string("ingress") : self.string();
}

// Runs `command` (through the shell) and returns what it printed; `ok` tells whether it exited
// with 0.
std::string Capture(const std::string& command, bool& ok) {
  std::string output;
  FILE* pipe = popen((command + " 2>&1").c_str(), "r");
  ok = false;
  if (pipe == nullptr) return "cannot start: " + command;
  std::array<char, 512> buffer{};
  while (std::fgets(buffer.data(), static_cast<int>(buffer.size()), pipe) != nullptr) {
    output += buffer.data();
  }
  ok = pclose(pipe) == 0;
  return output;
}

// sbatch --parsable prints "JOBID" or "JOBID;CLUSTER".
std::string SubmitScript(const std::string& options, const std::string& script, bool& ok) {
  std::string printed = Capture("sbatch --parsable " + options + ShellQuote(script), ok);
  while (!printed.empty() && (printed.back() == '\n' || printed.back() == '\r')) printed.pop_back();
  if (!ok) return printed;
  const std::string id = printed.substr(0, printed.find(';'));
  ok =
      !id.empty() && std::all_of(id.begin(), id.end(), [](char c) { return c >= '0' && c <= '9'; });
  return ok ? id : printed;
}

bool Written(const std::string& path, const std::string& text) {
  if (Status s = WriteTextFileAtomically(path, text); !s.ok()) {
    PrintError(s.error().Message());
    return false;
  }
  return true;
}

int Submit(const SubmitArgs& args) {
  // The configuration is checked here, not in an hour on the cluster.
  scenarios::Scenario scenario;
  perception::Config config;
  int exit_code = kExitOk;
  if (!LoadScenarioAndConfig(args.scenario, args.config, scenario, config, exit_code)) {
    return exit_code;
  }
  const int tasks = args.slurm.tasks;
  if (tasks > scenario.count) {
    PrintError("--tasks " + std::to_string(tasks) + ": " + scenario.source + " has " +
               std::to_string(scenario.count) + " scenes, and a task runs at least one (at most " +
               std::to_string(scenario.count) + " tasks)");
    return kExitUsage;
  }
  ShardedJob job;
  job.out = args.out;
  const std::string scenario_path = fs::absolute(args.scenario).lexically_normal().string();
  const std::string shards = (fs::absolute(args.out).lexically_normal() / "shards").string();
  ShardedStage stage;
  stage.stem = "shard";
  stage.what = "shard K of the scenes";
  stage.tasks = tasks;
  stage.task_arguments = {"run",           scenario_path, "--out",
                          shards + "/{K}", "--shard",     "{K}/" + std::to_string(tasks)};
  if (args.no_figures) stage.task_arguments.push_back("--no-figures");
  AppendConfigArguments(args.config, stage.task_arguments);
  stage.has_work = [&scenario, shards, tasks](int k) {
    const std::string folder = shards + "/" + std::to_string(k);
    return TaskHasWork(scenario, folder, {folder}, scenarios::BatchStage::kAll, k, tasks);
  };
  stage.resources = EstimateTaskResources(scenario, tasks, args.slurm.cpus_per_task);
  job.stages.push_back(stage);
  std::vector<std::string> report = {"report"}, gate = {"gate"};
  for (int k = 1; k <= tasks; ++k) {
    report.push_back(shards + "/" + std::to_string(k));
    gate.push_back(shards + "/" + std::to_string(k));
  }
  report.insert(report.end(), {"--out", fs::absolute(args.out).lexically_normal().string()});
  job.merge_commands.push_back(report);
  if (auto gates = scenarios::LoadGates(scenario_path); gates.ok() && !gates.value().empty()) {
    job.merge_commands.push_back(gate);
  }
  return SubmitToSlurm(scenario, args.slurm, job);
}

}  // namespace

bool TaskHasWork(const scenarios::Scenario& scenario, const std::string& out,
                 const std::vector<std::string>& variant_folders, scenarios::BatchStage stage,
                 int task, int tasks) {
  scenarios::BatchOptions options;
  options.out = out;
  options.stage = stage;
  options.shard = task - 1, options.shards = tasks;
  options.catalog_directory = models::DefaultCatalogDirectory();
  auto pending = scenarios::PendingWork(scenario, variant_folders, options);
  return !pending.ok() || !pending.value().empty();
}

void AppendConfigArguments(const ConfigOptions& config, std::vector<std::string>& arguments) {
  if (!config.file.empty()) {
    arguments.insert(arguments.end(), {"--config", fs::absolute(config.file).string()});
  }
  for (const std::string& assignment : config.assignments) {
    arguments.insert(arguments.end(), {"--set", assignment});
  }
}

void AddSlurmOptions(CLI::App& command, SlurmOptions& options, bool tasks_required) {
  CLI::Option* tasks = command.add_option(
      "--tasks", options.tasks, "Slurm array tasks N: task K runs shard K/N (tools/submit.h)");
  tasks->check(CLI::Range(1, 10000));
  if (tasks_required) tasks->required();
  // The others mean nothing without --tasks (tune would otherwise run here, ignoring them).
  command
      .add_option("--cpus-per-task", options.cpus_per_task,
                  "CPUs of each task, its scenes' workers (default: estimated)")
      ->check(CLI::Range(1, 256))
      ->needs(tasks);
  command.add_option("--mem", options.memory_mb, "memory of each task, MB (default: estimated)")
      ->check(CLI::Range(64, 4'000'000))
      ->needs(tasks);
  command
      .add_option("--time", options.time_minutes,
                  "time limit of each task, minutes (default: estimated)")
      ->check(CLI::Range(1, 60 * 24 * 30))
      ->needs(tasks);
  command.add_option("--partition", options.partition, "Slurm partition (default: the cluster's)")
      ->needs(tasks);
  command.add_option("--account", options.account, "Slurm account (default: the user's)")
      ->needs(tasks);
  command
      .add_option("--slurm-option", options.extra,
                  "an sbatch option for both jobs, e.g. --slurm-option=--qos=short (repeatable)")
      ->multi_option_policy(CLI::MultiOptionPolicy::TakeAll)
      ->needs(tasks);
  command.add_flag("--dry-run", options.dry_run, "print the Slurm scripts; submit nothing")
      ->needs(tasks);
}

int SubmitToSlurm(const scenarios::Scenario& scenario, const SlurmOptions& options,
                  const ShardedJob& sharded) {
  SlurmJob job;
  job.name = scenario.name;
  job.out = fs::absolute(sharded.out).lexically_normal().string();
  job.ingress = ThisBinary();
  job.catalog = fs::absolute(models::DefaultCatalogDirectory()).lexically_normal().string();
  job.partition = options.partition;
  job.account = options.account;
  job.extra_options = options.extra;
  job.merge_commands = sharded.merge_commands;
  for (const ShardedStage& stage : sharded.stages) {
    SlurmArray array;
    array.stem = stage.stem;
    array.what = stage.what;
    array.tasks = stage.tasks;
    array.cpus_per_task = stage.resources.cpus_per_task;
    array.memory_mb = options.memory_mb > 0 ? options.memory_mb : stage.resources.memory_mb;
    array.time_minutes =
        options.time_minutes > 0 ? options.time_minutes : stage.resources.time_minutes;
    array.task_arguments = stage.task_arguments;
    array.task_arguments.insert(array.task_arguments.end(),
                                {"--workers", std::to_string(array.cpus_per_task)});
    // Only the tasks with work left run (again).
    for (int k = 1; k <= stage.tasks; ++k) {
      if (stage.has_work(k)) array.pending.push_back(k);
    }
    job.arrays.push_back(array);
  }

  if (options.dry_run) {
    std::string after;  // the dependency on the array before
    for (std::size_t i = 0; i < job.arrays.size(); ++i) {
      const SlurmArray& array = job.arrays[i];
      std::cout << "# " << array.stem << ": " << sharded.stages[i].resources.reasoning << "\n";
      if (array.pending.empty()) continue;
      std::cout << "# " << ArrayScriptFile(job, array) << ": sbatch --parsable " << after
                << ArrayScriptFile(job, array) << "\n"
                << ArrayScript(job, array) << "\n";
      after = "--dependency=afterany:" + array.stem + "_JOB_ID ";
    }
    std::cout << "# " << MergeScriptFile(job) << ": sbatch --parsable " << after
              << MergeScriptFile(job) << "\n"
              << MergeScript(job);
    return kExitOk;
  }

  std::error_code ec;
  for (const char* folder : {"logs", "status"}) {
    fs::create_directories(fs::path(SlurmFolder(job)) / folder, ec);
    if (ec) {
      PrintError(SlurmFolder(job) + ": cannot create: " + ec.message());
      return kExitFailure;
    }
  }
  // A task with nothing left that does not run again counts as succeeded; one that runs gets a
  // new status when it ends.
  for (const SlurmArray& array : job.arrays) {
    for (int k = 1; k <= array.tasks; ++k) {
      if (std::find(array.pending.begin(), array.pending.end(), k) != array.pending.end()) {
        fs::remove(TaskStatusFile(job, array, k), ec);
      } else if (!Written(TaskStatusFile(job, array, k), "0\n")) {
        return kExitFailure;
      }
    }
    if (!array.pending.empty() && !Written(ArrayScriptFile(job, array), ArrayScript(job, array))) {
      return kExitFailure;
    }
  }
  if (!Written(MergeScriptFile(job), MergeScript(job))) return kExitFailure;

  bool ok = false;
  std::string last_id, ids, submitted;
  for (const SlurmArray& array : job.arrays) {
    if (array.pending.empty()) continue;
    const std::string id =
        SubmitScript(last_id.empty() ? "" : "--dependency=afterany:" + last_id + " ",
                     ArrayScriptFile(job, array), ok);
    if (!ok) {
      PrintError("sbatch " + ArrayScriptFile(job, array) + " failed: " + id +
                 (ids.empty() ? "" : " (jobs " + ids + " are submitted)"));
      return kExitFailure;
    }
    last_id = id;
    ids += (ids.empty() ? "" : ",") + id;
    submitted += std::string(submitted.empty() ? "" : ", then ") + array.stem + " array job " + id +
                 " (tasks " + ArraySpec(array.pending) + " of " + std::to_string(array.tasks) +
                 "; " + std::to_string(array.cpus_per_task) + " CPUs, " +
                 std::to_string(array.memory_mb) + " MB, " + std::to_string(array.time_minutes) +
                 " min each)";
  }
  const std::string merge_id = SubmitScript(
      last_id.empty() ? "" : "--dependency=afterany:" + last_id + " ", MergeScriptFile(job), ok);
  if (!ok) {
    PrintError("sbatch " + MergeScriptFile(job) + " failed: " + merge_id +
               (ids.empty() ? "" : " (jobs " + ids + " are submitted)"));
    return kExitFailure;
  }
  ids += (ids.empty() ? "" : ",") + merge_id;
  if (submitted.empty()) {
    std::cout << "submit " << scenario.name << ": every task is finished; merge job " << merge_id
              << "\n";
  } else {
    std::cout << "submit " << scenario.name << ": " << submitted << ", merge job " << merge_id
              << " after it\n";
  }
  std::cout << "follow: squeue -j " << ids << "   (once they have left the queue: sacct -j " << ids
            << ", where accounting is on)\n"
            << "logs: " << SlurmFolder(job)
            << "/logs/   failed tasks, if any: " << FailureRecord(job) << "\n"
            << "result: " << job.out << " when job " << merge_id << " ends\n";
  return kExitOk;
}

void AddSubmitCommand(CLI::App& app, int& exit_code) {
  auto args = std::make_shared<SubmitArgs>();
  CLI::App* submit = app.add_subcommand(
      "submit", "run a scenario's batch on a Slurm cluster: an array job of shards, then a merge");
  submit->add_option("scenario", args->scenario, "scenario file")->required();
  submit
      ->add_option("--out", args->out,
                   "batch folder on a file system every node sees (shards in OUT/shards)")
      ->required();
  AddSlurmOptions(*submit, args->slurm, /*tasks_required=*/true);
  submit->add_flag("--no-figures", args->no_figures, "skip the per-scene figures");
  AddConfigOptions(*submit, args->config);
  submit->callback([args, &exit_code] { exit_code = Submit(*args); });
}

}  // namespace ingress::tools
