// ingress run | report | gate | tune: the harness's main job (DESIGN.md, The harness). `run`
// generates, captures, perceives and grades every scene of a scenario into a batch folder and
// writes its report; `report` merges batch folders (shards) into one report; `gate` checks a
// batch against the thresholds of a gates file; `tune` runs a scenario per parameter value.
#include <CLI/CLI.hpp>
#include <atomic>
#include <csignal>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "models/catalog.h"
#include "scenarios/batch.h"
#include "scenarios/gates.h"
#include "scenarios/metrics_table.h"
#include "scenarios/report.h"
#include "scenarios/scenario.h"
#include "scenarios/scene_plan.h"
#include "scenarios/tuning.h"
#include "tools/commands.h"
#include "tools/config_options.h"
#include "tools/exit_codes.h"
#include "tools/progress_bar.h"
#include "tools/submit.h"

namespace ingress::tools {
namespace {

namespace fs = std::filesystem;

constexpr std::size_t kMaxLinkedSceneFigures = 50;

std::atomic<bool> stop_requested{false};

// The first Ctrl-C (or SIGTERM) asks the batch to stop after the running steps; the second one
// ends the process at once. Either way the finished scenes stay finished.
extern "C" void RequestStop(int signal) {
  stop_requested.store(true);
  std::signal(signal, SIG_DFL);
}

struct RunArgs {
  std::string scenario;
  std::string out;
  std::string shard = "1/1";
  int workers = 0;
  bool no_figures = false;
  ConfigOptions config;
};

bool ParseShard(const std::string& text, int& shard, int& shards) {
  const auto slash = text.find('/');
  if (slash == std::string::npos) return false;
  try {
    std::size_t used = 0;
    shard = std::stoi(text.substr(0, slash), &used);
    if (used != slash) return false;
    shards = std::stoi(text.substr(slash + 1), &used);
    if (used != text.size() - slash - 1) return false;
  } catch (const std::exception&) {
    return false;
  }
  return shards >= 1 && shard >= 1 && shard <= shards;
}

std::vector<std::string> SceneFigures(const std::string& batch) {
  std::vector<std::string> figures;
  std::error_code ec;
  const fs::path scenes = fs::path(batch) / "scenes";
  for (const auto& entry : fs::directory_iterator(scenes, ec)) {
    const fs::path figure = entry.path() / "figures" / "model.png";
    if (fs::exists(figure, ec)) figures.push_back(fs::relative(figure, batch, ec).string());
  }
  std::sort(figures.begin(), figures.end());
  if (figures.size() > kMaxLinkedSceneFigures) figures.resize(kMaxLinkedSceneFigures);
  return figures;
}

// The scenario's name from a batch folder's batch.json ("" when there is none).
nlohmann::json BatchInfo(const std::string& batch) {
  std::ifstream in(fs::path(batch) / "batch.json");
  if (!in) return nlohmann::json::object();
  std::stringstream text;
  text << in.rdbuf();
  nlohmann::json doc = nlohmann::json::parse(text.str(), nullptr, false);
  return doc.is_object() ? doc : nlohmann::json::object();
}

int Report(const std::vector<std::string>& batches, const std::string& out,
           const std::string& title) {
  auto collected = scenarios::CollectRows(batches);
  if (!collected.ok()) {
    PrintError(collected.error().Message());
    return kExitFailure;
  }
  scenarios::ReportContext context{title, batches, {}, {}, {}};
  // The scenario's gates, for the summary (a scenario without gates has none to show).
  const std::string source = BatchInfo(batches.front()).value("source", "");
  if (!source.empty()) {
    if (auto gates = scenarios::LoadGates(source); gates.ok()) {
      context.gates = scenarios::EvaluateGates(gates.value(), collected.value().rows);
    }
  }
  for (const std::string& batch : batches) {
    for (const std::string& figure : SceneFigures(batch)) {
      std::error_code ec;
      context.scene_figures.push_back(
          fs::relative(fs::path(batch) / figure, out, ec).lexically_normal().string());
    }
  }
  auto written = scenarios::WriteReport(collected.value(), context, out);
  if (!written.ok()) {
    PrintError(written.error().Message());
    return kExitFailure;
  }
  for (const std::string& warning : written.value()) {
    std::cerr << "ingress: warning: figure not drawn: " << warning << "\n";
  }
  std::cout << "report: " << (fs::path(out) / "report.md").string() << " ("
            << collected.value().scenes << " scenes, " << collected.value().rows.size()
            << " rows), " << (fs::path(out) / "metrics.csv").string() << "\n";
  return kExitOk;
}

// Runs the scenario's scenes, captured into `out`, perceived and graded once per variant; prints
// a progress bar. Returns the exit code.
// `ran` tells whether the batch ran at all (a failed scene still lets it run; a misspelt vehicle
// does not).
int RunScenario(const scenarios::Scenario& scenario,
                const std::vector<scenarios::BatchVariant>& variants, const std::string& out,
                scenarios::BatchStage stage, int shard, int shards, int workers, bool figures,
                const std::string& what, bool& ran) {
  const std::string unit = stage == scenarios::BatchStage::kPerceive ? "pairs" : "scenes";
  ran = false;
  std::unique_ptr<ProgressBar> bar;
  scenarios::BatchOptions options;
  options.out = out;
  options.workers = workers;
  options.stage = stage;
  options.shard = shard, options.shards = shards;
  options.figures = figures;
  options.catalog_directory = models::DefaultCatalogDirectory();
  options.stop = &stop_requested;
  options.progress = [&](int done, int total) {
    if (!bar) bar = std::make_unique<ProgressBar>(what, unit, total);
    bar->Update(done);
  };
  auto summary = scenarios::RunBatch(scenario, variants, options);
  if (bar) bar->Finish();
  if (!summary.ok()) {
    PrintError(summary.error().Message());
    return kExitFailure;
  }
  ran = true;
  const scenarios::BatchSummary& s = summary.value();
  std::cout << what << ": " << s.scenes << " " << unit << ": " << s.skipped << " finished before, "
            << s.ran << " run now, " << s.failed << " failed";
  if (s.captures_read > 0) {
    std::cout << " (captures read back, not taken again: " << s.captures_read << ")";
  }
  std::cout << "\n";
  for (const std::string& failure : s.failures) PrintError(failure);
  if (s.interrupted) {
    std::cerr << "ingress: stopped; the finished scenes are kept: run the same command again to "
                 "finish the others\n";
    return kExitInterrupted;
  }
  return s.failed > 0 ? kExitFailure : kExitOk;
}

void InstallStopHandlers() {
  std::signal(SIGINT, RequestStop);
  std::signal(SIGTERM, RequestStop);
}

int Run(const RunArgs& args) {
  scenarios::Scenario scenario;
  perception::Config config;
  int exit_code = kExitOk;
  if (!LoadScenarioAndConfig(args.scenario, args.config, scenario, config, exit_code)) {
    return exit_code;
  }
  int shard = 1, shards = 1;
  if (!ParseShard(args.shard, shard, shards)) {
    PrintError("--shard: '" + args.shard + "' is not K/N with 1 <= K <= N");
    return kExitUsage;
  }
  InstallStopHandlers();
  bool ran = false;
  const int code =
      RunScenario(scenario, {{config, args.out}}, args.out, scenarios::BatchStage::kAll, shard - 1,
                  shards, args.workers, !args.no_figures, "run " + scenario.name, ran);
  if (code == kExitInterrupted || !ran) return code;
  const int report = Report({args.out}, args.out, scenario.name);
  return code != kExitOk ? code : report;
}

struct GateArgs {
  std::vector<std::string> batches;
  std::string gates;
};

int Gate(const GateArgs& args) {
  std::string gates_file = args.gates;
  if (gates_file.empty()) gates_file = BatchInfo(args.batches.front()).value("source", "");
  if (gates_file.empty()) {
    PrintError(args.batches.front() + ": no batch.json naming its scenario: give --gates FILE");
    return kExitUsage;
  }
  auto gates = scenarios::LoadGates(gates_file);
  if (!gates.ok()) {
    PrintError(gates.error().Message());
    return kExitFailure;
  }
  auto collected = scenarios::CollectRows(args.batches);
  if (!collected.ok()) {
    PrintError(collected.error().Message());
    return kExitFailure;
  }
  int misses = 0;
  for (const scenarios::GateOutcome& o :
       scenarios::EvaluateGates(gates.value(), collected.value().rows)) {
    std::ostringstream value;
    value << o.value;
    std::cout << (o.passed ? "pass  " : "MISS  ") << o.gate.Describe() << ": " << value.str()
              << " over " << o.rows << " rows  [" << o.gate.where << "]\n";
    if (!o.passed) ++misses;
  }
  if (misses > 0) {
    PrintError(std::to_string(misses) + " of " + std::to_string(gates.value().size()) +
               " gates missed (marked MISS above)");
    return kExitFailure;
  }
  std::cout << "all " << gates.value().size() << " gates passed\n";
  return kExitOk;
}

struct TuneArgs {
  std::string scenario;
  std::string out;
  std::vector<std::string> sweeps;
  std::string objective = "floor_found:rate:views";
  int workers = 0;
  std::string shard = "1/1";
  std::string stage = "all";  // all, capture, perceive (scenarios::BatchStage)
  SlurmOptions slurm;         // --tasks N: submitted to Slurm instead of run here
  ConfigOptions config;
};

// `ingress tune --tasks N` in two array jobs: the captures, each scene once, split by scene over
// at most N tasks (`--stage capture`); then the (value, scene) pairs split over N tasks
// (`--stage perceive`), each perceiving its pairs from the shared captures in OUT/captures. The
// merge job runs the unsharded tune, which finds every pair finished and writes the reports.
int SubmitTune(const TuneArgs& args, const scenarios::Scenario& scenario,
               const std::vector<scenarios::BatchVariant>& variants) {
  const int pairs = scenario.count * static_cast<int>(variants.size());
  const int tasks = args.slurm.tasks;
  if (tasks > pairs) {
    PrintError("--tasks " + std::to_string(tasks) + ": the sweep has " + std::to_string(pairs) +
               " (value, scene) pairs, and a task perceives at least one (at most " +
               std::to_string(pairs) + " tasks)");
    return kExitUsage;
  }
  const std::string scenario_path = fs::absolute(args.scenario).lexically_normal().string();
  const std::string out = fs::absolute(args.out).lexically_normal().string();
  std::vector<std::string> common = {"tune", scenario_path, "--out",
                                     out,    "--objective", args.objective};
  for (const std::string& sweep : args.sweeps) common.insert(common.end(), {"--sweep", sweep});
  AppendConfigArguments(args.config, common);
  std::vector<std::string> folders;
  for (const scenarios::BatchVariant& variant : variants) folders.push_back(variant.out);
  const std::string captures = (fs::path(args.out) / "captures").string();
  auto has_work = [&scenario, folders, captures](scenarios::BatchStage stage, int shards) {
    return [&scenario, folders, captures, stage, shards](int k) {
      return TaskHasWork(scenario, captures, folders, stage, k, shards);
    };
  };
  const int capture_tasks = std::min(tasks, scenario.count);
  ShardedJob job;
  job.out = out;
  ShardedStage capture;
  capture.stem = "capture";
  capture.what = "the captures of shard K of the scenes";
  capture.tasks = capture_tasks;
  capture.task_arguments = common;
  capture.task_arguments.insert(
      capture.task_arguments.end(),
      {"--stage", "capture", "--shard", "{K}/" + std::to_string(capture_tasks)});
  capture.has_work = has_work(scenarios::BatchStage::kCapture, capture_tasks);
  capture.resources = EstimateTaskResources(scenario, capture_tasks, args.slurm.cpus_per_task);
  ShardedStage perceive;
  perceive.stem = "perceive";
  perceive.what = "shard K of the (value, scene) pairs, from the captures";
  perceive.tasks = tasks;
  perceive.task_arguments = common;
  perceive.task_arguments.insert(perceive.task_arguments.end(), {"--stage", "perceive", "--shard",
                                                                 "{K}/" + std::to_string(tasks)});
  perceive.has_work = has_work(scenarios::BatchStage::kPerceive, tasks);
  perceive.resources = EstimatePairTaskResources(scenario, pairs, tasks, args.slurm.cpus_per_task);
  job.stages = {capture, perceive};
  std::vector<std::string> merge = common;
  merge.insert(merge.end(), {"--workers", "1"});
  job.merge_commands.push_back(merge);
  return SubmitToSlurm(scenario, args.slurm, job);
}

int Tune(const TuneArgs& args) {
  scenarios::Scenario scenario;
  perception::Config base;
  int exit_code = kExitOk;
  if (!LoadScenarioAndConfig(args.scenario, args.config, scenario, base, exit_code)) {
    return exit_code;
  }
  std::vector<scenarios::Sweep> sweeps;
  for (const std::string& text : args.sweeps) {
    auto sweep = scenarios::ParseSweep(text);
    if (!sweep.ok()) {
      PrintError(sweep.error().Message());
      return kExitUsage;
    }
    sweeps.push_back(sweep.value());
  }
  auto objective = scenarios::ParseObjective(args.objective);
  if (!objective.ok()) {
    PrintError(objective.error().Message());
    return kExitUsage;
  }
  const auto grid = scenarios::SweepGrid(sweeps);
  constexpr std::size_t kMaxGridPoints = 1000;
  if (grid.size() > kMaxGridPoints) {
    PrintError("--sweep: the grid has " + std::to_string(grid.size()) + " points (at most " +
               std::to_string(kMaxGridPoints) + ")");
    return kExitUsage;
  }
  // Every value is checked before anything runs: a bad key or value fails now, not in an hour.
  std::vector<perception::Config> configs;
  for (const auto& point : grid) {
    perception::Config config = base;
    for (const std::string& assignment : point.assignments) {
      if (Status s = perception::ApplyConfigAssignment(assignment, config); !s.ok()) {
        PrintError("--sweep: " + s.error().Message());
        return kExitUsage;
      }
    }
    if (Status s = perception::ValidateConfig(config); !s.ok()) {
      PrintError("--sweep: " + s.error().what);
      return kExitUsage;
    }
    configs.push_back(config);
  }
  int shard = 1, shards = 1;
  if (!ParseShard(args.shard, shard, shards)) {
    PrintError("--shard: '" + args.shard + "' is not K/N with 1 <= K <= N");
    return kExitUsage;
  }
  if ((shards > 1 || args.stage != "all") && args.slurm.tasks > 0) {
    PrintError("--shard or --stage with --tasks: a submitted sweep chooses its own shards");
    return kExitUsage;
  }
  const scenarios::BatchStage stage = args.stage == "capture"    ? scenarios::BatchStage::kCapture
                                      : args.stage == "perceive" ? scenarios::BatchStage::kPerceive
                                                                 : scenarios::BatchStage::kAll;
  // Each scene is captured once (into OUT/captures) and perceived with every value.
  std::vector<scenarios::TuningPoint> points;
  std::vector<scenarios::BatchVariant> variants;
  for (std::size_t k = 0; k < grid.size(); ++k) {
    scenarios::TuningPoint point;
    point.assignments = grid[k].assignments;
    point.values = grid[k].values;
    std::string name;
    for (const std::string& a : point.assignments) name += (name.empty() ? "" : ",") + a;
    point.folder = (fs::path(args.out) / name).string();
    variants.push_back({configs[k], point.folder});
    points.push_back(point);
  }
  if (args.slurm.tasks > 0) return SubmitTune(args, scenario, variants);
  InstallStopHandlers();
  bool ran = false;
  const std::string what = "tune " + scenario.name + (args.stage == "all" ? "" : " " + args.stage);
  const int code =
      RunScenario(scenario, variants, (fs::path(args.out) / "captures").string(), stage, shard - 1,
                  shards, args.workers, /*figures=*/false, what, ran);
  if (code == kExitInterrupted || !ran) return code;
  if (shards > 1 || stage != scenarios::BatchStage::kAll) {
    // A shard or a stage of a sweep has only part of it: the report is the whole tune's, which
    // reruns nothing that is finished.
    if (code == kExitOk) {
      std::cout << what << " shard " << shard << "/" << shards << ": finished; `ingress tune` "
                << "without --shard and --stage on the same folder writes the report\n";
    }
    return code;
  }
  for (scenarios::TuningPoint& point : points) {
    auto collected = scenarios::CollectRows({point.folder});
    if (!collected.ok()) {
      PrintError(collected.error().Message());
      return kExitFailure;
    }
    scenarios::SummarizeTuningPoint(collected.value().rows, objective.value(), point);
    // Each value's own metrics.csv and report.md, to see what the summary hides.
    if (const int report = Report({point.folder}, point.folder, scenario.name); report != kExitOk) {
      return report;
    }
  }
  auto written = scenarios::WriteTuningReport(sweeps, points, objective.value(), args.out);
  if (!written.ok()) {
    PrintError(written.error().Message());
    return kExitFailure;
  }
  for (const std::string& warning : written.value()) {
    std::cerr << "ingress: warning: plot not drawn: " << warning << "\n";
  }
  const int best = scenarios::BestTuningPoint(points, objective.value());
  std::cout << "tune: " << (fs::path(args.out) / "tune.md").string() << "; best: "
            << (best >= 0 ? fs::path(points[best].folder).filename().string() : "none") << "\n";
  return kExitOk;
}

}  // namespace

void AddRunCommands(CLI::App& app, int& exit_code) {
  {
    auto args = std::make_shared<RunArgs>();
    CLI::App* run = app.add_subcommand(
        "run", "generate, capture, perceive and grade every scene of a scenario, then report");
    run->add_option("scenario", args->scenario,
                    "scenario file (e.g. scenarios/paper_golf_cart.yaml)")
        ->required();
    run->add_option("--out", args->out, "batch folder (created; a finished scene is not redone)")
        ->required();
    run->add_option("--shard", args->shard,
                    "run only slice K of N (1-based): scenes with index mod N = K - 1")
        ->capture_default_str();
    run->add_option("--workers", args->workers, "scenes run at once (0: one per core)")
        ->check(CLI::Range(0, 64))
        ->capture_default_str();
    run->add_flag("--no-figures", args->no_figures, "skip the per-scene figures");
    AddConfigOptions(*run, args->config);
    run->callback([args, &exit_code] { exit_code = Run(*args); });
  }
  {
    auto batches = std::make_shared<std::vector<std::string>>();
    auto out = std::make_shared<std::string>();
    CLI::App* report = app.add_subcommand(
        "report", "merge batch folders (shards of one scenario) into metrics.csv and report.md");
    report->add_option("batch", *batches, "batch folders")
        ->required()
        ->check(CLI::ExistingDirectory);
    report->add_option("--out", *out, "where to write (default: the first batch folder)");
    report->callback([batches, out, &exit_code] {
      const std::string folder = out->empty() ? batches->front() : *out;
      exit_code = Report(*batches, folder, BatchInfo(batches->front()).value("scenario", "batch"));
    });
  }
  {
    auto args = std::make_shared<GateArgs>();
    CLI::App* gate = app.add_subcommand(
        "gate", "check a batch against accuracy gates; exit 1 naming every gate missed");
    gate->add_option("batch", args->batches, "batch folders (the shards of one scenario)")
        ->required()
        ->check(CLI::ExistingDirectory);
    gate->add_option("--gates", args->gates,
                     "YAML file with a gates: list (default: the batch's scenario file)")
        ->check(CLI::ExistingFile);
    gate->callback([args, &exit_code] { exit_code = Gate(*args); });
  }
  {
    auto args = std::make_shared<TuneArgs>();
    CLI::App* tune = app.add_subcommand(
        "tune", "run a scenario for each value of perception parameters; report the best");
    tune->add_option("scenario", args->scenario, "scenario file")->required();
    tune->add_option("--out", args->out, "tuning folder (one batch per value inside)")->required();
    tune->add_option("--sweep", args->sweeps,
                     "KEY=FIRST:LAST:STEP or KEY=V1,V2,... (repeatable: a grid)")
        ->required()
        ->multi_option_policy(CLI::MultiOptionPolicy::TakeAll);
    tune->add_option("--objective", args->objective,
                     "METRIC:STATISTIC[:SENSOR] to optimize (rates up, errors down)")
        ->capture_default_str();
    tune->add_option("--workers", args->workers, "scenes run at once (0: one per core)")
        ->check(CLI::Range(0, 64));
    tune->add_option("--shard", args->shard,
                     "run only slice K of N (1-based): of the scenes, with every value; of the "
                     "(value, scene) pairs with --stage perceive")
        ->capture_default_str();
    tune->add_option("--stage", args->stage,
                     "all; or capture (the scenes' captures alone), then perceive (pairs from "
                     "those captures): a sweep split finer than by scene")
        ->check(CLI::IsMember({"all", "capture", "perceive"}))
        ->capture_default_str();
    AddSlurmOptions(*tune, args->slurm, /*tasks_required=*/false);
    AddConfigOptions(*tune, args->config);
    tune->callback([args, &exit_code] { exit_code = Tune(*args); });
  }
}

}  // namespace ingress::tools
