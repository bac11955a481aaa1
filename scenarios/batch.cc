#include "scenarios/batch.h"

#include <algorithm>
#include <filesystem>
#include <mutex>
#include <nlohmann/json.hpp>
#include <thread>

#include "core/atomic_file.h"
#include "core/parallel.h"
#include "models/catalog.h"
#include "scenarios/catalog_config.h"
#include "scenarios/results_file.h"
#include "scenarios/scene_plan.h"
#include "scenarios/scene_run.h"

namespace ingress::scenarios {
namespace {

namespace fs = std::filesystem;

std::string BatchJson(const Scenario& scenario, const BatchOptions& options) {
  const nlohmann::json doc = {{"format", "ingress.batch"},
                              {"version", 1},
                              {"scenario", scenario.name},
                              {"source", fs::absolute(scenario.source).lexically_normal().string()},
                              {"seed", scenario.seed},
                              {"count", scenario.count},
                              {"shard", options.shard},
                              {"shards", options.shards}};
  return doc.dump(2) + "\n";
}

}  // namespace

std::string SceneFolder(const std::string& batch, const std::string& scene_id) {
  return (fs::path(batch) / "scenes" / scene_id).string();
}

Result<BatchSummary> RunBatch(const Scenario& scenario, const perception::Config& config,
                              const BatchOptions& options) {
  return RunBatch(scenario, std::vector<BatchVariant>{{config, options.out}}, options);
}

Result<BatchSummary> RunBatch(const Scenario& scenario, const std::vector<BatchVariant>& variants,
                              const BatchOptions& options) {
  if (options.shards < 1 || options.shard < 0 || options.shard >= options.shards) {
    return Error{"--shard", "shard " + std::to_string(options.shard + 1) + " of " +
                                std::to_string(options.shards) + " does not exist"};
  }
  auto names = CatalogVehicleNames(options.catalog_directory);
  if (!names.ok()) return names.error();
  // A misspelt vehicle fails now, naming the scenario, not in every scene it would be drawn for.
  for (const std::string& vehicle : scenario.vehicles) {
    const bool is_file = vehicle.find('/') != std::string::npos || vehicle.ends_with(".yaml");
    std::error_code ec;
    if (is_file ? !fs::is_regular_file(vehicle, ec)
                : vehicle != "random" && std::find(names.value().begin(), names.value().end(),
                                                   vehicle) == names.value().end()) {
      std::string known;
      for (const std::string& name : names.value()) known += (known.empty() ? "" : ", ") + name;
      return Error{scenario.source,
                   "vehicles: '" + vehicle + "' is " +
                       (is_file ? "not a file" : "not in the catalog (" + known + ", random)")};
    }
    if (IsModelFile(vehicle) && !fs::is_regular_file(LabelsFileFor(vehicle), ec)) {
      return Error{scenario.source, "vehicles: '" + vehicle + "' has no labels file (" +
                                        LabelsFileFor(vehicle) + ")"};
    }
  }
  std::vector<std::string> folders = {options.out};
  for (const BatchVariant& variant : variants) folders.push_back(variant.out);
  for (const std::string& folder : folders) {
    std::error_code ec;
    fs::create_directories(fs::path(folder) / "scenes", ec);
    if (ec) return Error{folder, "cannot create the batch folder: " + ec.message()};
    INGRESS_RETURN_IF_ERROR(WriteTextFileAtomically((fs::path(folder) / "batch.json").string(),
                                                    BatchJson(scenario, options)));
  }
  auto finished = [&](const std::string& id, const BatchVariant& variant) {
    return ReadSceneResults(SceneFolder(variant.out, id) + "/results.json").ok();
  };

  BatchSummary summary;
  summary.scenes =
      static_cast<int>(ShardIndices(scenario.count, options.shard, options.shards).size());
  std::vector<std::string> variant_folders;
  for (const BatchVariant& variant : variants) variant_folders.push_back(variant.out);
  const std::vector<int> todo =
      UnfinishedScenes(scenario, variant_folders, options.shard, options.shards);
  summary.skipped = summary.scenes - static_cast<int>(todo.size());

  std::mutex mutex;  // guards summary and progress
  std::atomic<std::size_t> next{0};
  int done = 0;
  const int to_run = static_cast<int>(todo.size());
  if (options.progress) options.progress(done, to_run);
  auto worker = [&] {
    for (std::size_t k = next++; k < todo.size(); k = next++) {
      if (options.stop != nullptr && options.stop->load()) return;
      const ScenePlan plan = PlanScene(scenario, todo[k], names.value());
      std::vector<SceneVariant> scene_variants;
      for (const BatchVariant& variant : variants) {
        if (!finished(plan.id, variant)) {
          scene_variants.push_back({&variant.config, SceneFolder(variant.out, plan.id)});
        }
      }
      SceneRunOptions run{options.catalog_directory, options.figures, options.stop};
      Result<SceneOutcome> outcome =
          RunScene(plan, scene_variants, SceneFolder(options.out, plan.id), run);
      std::lock_guard<std::mutex> lock(mutex);
      if (outcome.ok() && outcome.value().interrupted) return;
      if (!outcome.ok()) {
        // The failure is the scene's result: a resumed batch does not retry what would fail the
        // same way again, and the report counts it.
        ++summary.failed;
        summary.failures.push_back(plan.id + ": " + outcome.error().Message());
        SceneNotes notes;
        notes.notes.push_back({"scene", "failed: " + outcome.error().Message()});
        for (const SceneVariant& variant : scene_variants) {
          (void)WriteSceneResults(variant.folder + "/results.json", plan, {}, notes);
        }
      }
      ++summary.ran;
      ++done;
      if (options.progress) options.progress(done, to_run);
    }
  };
  const int workers =
      std::max(1, std::min(options.workers > 0 ? options.workers : DefaultWorkerCount(),
                           static_cast<int>(todo.size())));
  std::vector<std::thread> pool;
  for (int t = 1; t < workers; ++t) pool.emplace_back(worker);
  worker();
  for (std::thread& t : pool) t.join();
  summary.interrupted = summary.skipped + summary.ran < summary.scenes;
  return summary;
}

std::vector<int> UnfinishedScenes(const Scenario& scenario, const std::vector<std::string>& folders,
                                  int shard, int shards) {
  std::vector<int> unfinished;
  for (const int index : ShardIndices(scenario.count, shard, shards)) {
    const bool done = std::all_of(folders.begin(), folders.end(), [&](const std::string& folder) {
      return ReadSceneResults(SceneFolder(folder, SceneId(index)) + "/results.json").ok();
    });
    if (!done) unfinished.push_back(index);
  }
  return unfinished;
}

}  // namespace ingress::scenarios
