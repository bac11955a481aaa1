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
#include "scenarios/scene_capture.h"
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
  std::vector<std::string> variant_folders;
  for (const BatchVariant& variant : variants) variant_folders.push_back(variant.out);
  auto pending = PendingWork(scenario, variant_folders, options);
  if (!pending.ok()) return pending.error();
  const bool pairs = options.stage == BatchStage::kPerceive;
  const int max_workers = options.workers > 0 ? options.workers : DefaultWorkerCount();
  std::vector<SceneWork> todo = std::move(pending).value();
  if (pairs && static_cast<int>(todo.size()) < max_workers) {
    // Fewer scenes than workers (a task of a sweep's pairs holds a few scenes, each with many
    // values): a pair each, each reading its capture, so that every worker has work.
    std::vector<SceneWork> split;
    for (const SceneWork& work : todo) {
      for (const int v : work.variants) split.push_back({work.scene, {v}});
    }
    todo = std::move(split);
  }
  // What one piece of work counts: a scene, or in the perceive stage each of its pairs.
  auto units = [&](const SceneWork& work) {
    return pairs ? static_cast<int>(work.variants.size()) : 1;
  };

  BatchSummary summary;
  summary.scenes =
      pairs ? static_cast<int>(PairShard(scenario.count, static_cast<int>(variants.size()),
                                         options.shard, options.shards)
                                   .size())
            : static_cast<int>(ShardIndices(scenario.count, options.shard, options.shards).size());
  int to_run = 0;
  for (const SceneWork& work : todo) to_run += units(work);
  summary.skipped = summary.scenes - to_run;

  std::mutex mutex;  // guards summary and progress
  std::atomic<std::size_t> next{0};
  int done = 0;
  if (options.progress) options.progress(done, to_run);
  const SceneRunOptions run{options.catalog_directory, options.figures, options.stop};
  // One scene's work: its outcome, or its failure.
  auto do_scene = [&](const ScenePlan& plan,
                      const std::vector<SceneVariant>& scene_variants) -> Result<SceneOutcome> {
    const std::string capture_folder = SceneFolder(options.out, plan.id);
    switch (options.stage) {
      case BatchStage::kAll:
        return RunScene(plan, scene_variants, capture_folder, run);
      case BatchStage::kCapture: {
        // Perceives nothing: scene_variants only record a failed capture (below).
        CaptureOptions capture_options;
        capture_options.catalog_directory = options.catalog_directory;
        capture_options.stop = options.stop;
        auto captured = CaptureScene(plan, capture_folder, capture_options);
        if (!captured.ok()) return captured.error();
        return SceneOutcome{{}, !captured.value().has_value()};
      }
      case BatchStage::kPerceive: {
        auto loaded = LoadSceneCapture(plan, capture_folder, options.catalog_directory);
        if (!loaded.ok()) return loaded.error();
        if (!loaded.value()) {
          return Error{capture_folder,
                       "no whole capture: the capture stage has not finished this scene "
                       "(ingress tune --stage capture)"};
        }
        auto outcome = PerceiveScene(plan, *loaded.value(), scene_variants, run);
        if (outcome.ok()) outcome.value().capture_read = true;
        return outcome;
      }
    }
    return Error{plan.id, "unknown batch stage"};
  };
  auto worker = [&] {
    for (std::size_t k = next++; k < todo.size(); k = next++) {
      if (options.stop != nullptr && options.stop->load()) return;
      const ScenePlan plan = PlanScene(scenario, todo[k].scene, names.value());
      std::vector<SceneVariant> scene_variants;
      for (const int v : todo[k].variants) {
        scene_variants.push_back({&variants[v].config, SceneFolder(variants[v].out, plan.id)});
      }
      Result<SceneOutcome> outcome = do_scene(plan, scene_variants);
      std::lock_guard<std::mutex> lock(mutex);
      if (outcome.ok() && outcome.value().interrupted) return;
      if (!outcome.ok()) {
        summary.failed += units(todo[k]);
        summary.failures.push_back(plan.id + ": " + outcome.error().Message());
        // The failure is the scene's result: a resumed batch does not retry what would fail the
        // same way again, and the report counts it. Not in the perceive stage, where a missing
        // or unreadable capture is the capture stage's to redo.
        if (!pairs) {
          SceneNotes notes;
          notes.notes.push_back({"scene", "failed: " + outcome.error().Message()});
          for (const SceneVariant& variant : scene_variants) {
            (void)WriteSceneResults(variant.folder + "/results.json", plan, {}, notes);
          }
        }
      } else if (outcome.value().capture_read) {
        ++summary.captures_read;
      }
      summary.ran += units(todo[k]);
      done += units(todo[k]);
      if (options.progress) options.progress(done, to_run);
    }
  };
  const int workers = std::max(1, std::min(max_workers, static_cast<int>(todo.size())));
  std::vector<std::thread> pool;
  for (int t = 1; t < workers; ++t) pool.emplace_back(worker);
  worker();
  for (std::thread& t : pool) t.join();
  summary.interrupted = summary.skipped + summary.ran < summary.scenes;
  return summary;
}

std::vector<ScenePair> PairShard(int scenes, int variants, int shard, int shards) {
  const long long total = static_cast<long long>(scenes) * variants;
  const long long first = total * shard / shards, last = total * (shard + 1) / shards;
  std::vector<ScenePair> pairs;
  for (long long p = first; p < last; ++p) {
    pairs.push_back({static_cast<int>(p / variants), static_cast<int>(p % variants)});
  }
  return pairs;
}

Result<std::vector<SceneWork>> PendingWork(const Scenario& scenario,
                                           const std::vector<std::string>& variant_folders,
                                           const BatchOptions& options) {
  auto finished = [&](int scene, int variant) {
    return ReadSceneResults(SceneFolder(variant_folders[variant], SceneId(scene)) + "/results.json")
        .ok();
  };
  const int variants = static_cast<int>(variant_folders.size());
  std::vector<SceneWork> todo;
  if (options.stage == BatchStage::kPerceive) {
    for (const ScenePair& pair :
         PairShard(scenario.count, variants, options.shard, options.shards)) {
      if (finished(pair.scene, pair.variant)) continue;
      if (todo.empty() || todo.back().scene != pair.scene) todo.push_back({pair.scene, {}});
      todo.back().variants.push_back(pair.variant);
    }
    return todo;
  }
  std::vector<std::string> names;
  if (options.stage == BatchStage::kCapture) {
    auto catalog = CatalogVehicleNames(options.catalog_directory);
    if (!catalog.ok()) return catalog.error();
    names = std::move(catalog).value();
  }
  for (const int scene : ShardIndices(scenario.count, options.shard, options.shards)) {
    SceneWork work{scene, {}};
    for (int v = 0; v < variants; ++v) {
      if (!finished(scene, v)) work.variants.push_back(v);
    }
    if (work.variants.empty()) continue;
    if (options.stage == BatchStage::kCapture) {
      if (CaptureComplete(PlanScene(scenario, scene, names),
                          SceneFolder(options.out, SceneId(scene)))) {
        continue;
      }
    }
    todo.push_back(std::move(work));
  }
  return todo;
}

}  // namespace ingress::scenarios
