// The runner: every scene of a scenario (or of one shard of it) generated, captured, perceived
// and graded, one scene per worker thread, into DIR/scenes/<id>/. A scene is finished when its
// results.json exists, so a batch that is stopped (Ctrl-C, a killed job) and started again
// skips the finished scenes and redoes only the ones that were cut off; since a scene depends
// only on the scenario and its index, the resumed batch ends with the same results.
#ifndef INGRESS_SCENARIOS_BATCH_H_
#define INGRESS_SCENARIOS_BATCH_H_

#include <atomic>
#include <functional>
#include <string>
#include <vector>

#include "core/result.h"
#include "perception/config.h"
#include "scenarios/scenario.h"

namespace ingress::scenarios {

// What a run does. kAll: each scene captured (or its whole capture read back) and perceived with
// every variant. A tuning sweep on a cluster splits that in two (`ingress tune --stage`):
// kCapture takes each scene's capture once, into the batch folder, and perceives nothing;
// kPerceive then perceives the (scene, variant) pairs of its shard from those captures. It never
// captures, since two tasks would write one scene's capture at once: a pair whose scene has no
// whole capture fails and writes nothing, so that a later run does it.
enum class BatchStage { kAll, kCapture, kPerceive };

struct BatchOptions {
  std::string out;  // the batch folder; the captures' with variants
  int workers = 0;  // <= 0: one per core (core/parallel.h's default)
  BatchStage stage = BatchStage::kAll;
  // Of the scenes; of the (scene, variant) pairs in the perceive stage (PairShard).
  int shard = 0, shards = 1;
  bool figures = true;
  std::string catalog_directory;
  const std::atomic<bool>* stop = nullptr;  // set (by a signal handler) to stop soon
  // Called once before the first scene (0 done) and after each scene, from the worker that ran
  // it, one call at a time; `total` counts the scenes this run does (finished ones excluded).
  std::function<void(int done, int total)> progress;
};

// Counts of scenes; of (scene, variant) pairs in the perceive stage.
struct BatchSummary {
  int scenes = 0;   // in this shard
  int skipped = 0;  // finished by an earlier run
  int ran = 0;      // finished now
  int failed = 0;   // a scene whose generation failed (its results.json says why)
  int captures_read = 0;  // scenes perceived from a whole capture read back, not taken again
  bool interrupted = false;
  std::vector<std::string> failures;  // one message per failed scene
};

// The folder of a scene inside a batch folder.
std::string SceneFolder(const std::string& batch, const std::string& scene_id);

// Writes DIR/batch.json (the scenario, its source, the shard) and runs the scenes. Fails only
// when the batch itself cannot run (a folder that cannot be made, a catalog that cannot be read);
// a scene that fails is counted and reported, and the others go on.
Result<BatchSummary> RunBatch(const Scenario& scenario, const perception::Config& config,
                              const BatchOptions& options);

// The same scenes perceived with several configurations: each scene is captured once into
// options.out and graded once per variant into the variant's own batch folder. A scene is
// finished when every variant's results.json exists.
struct BatchVariant {
  perception::Config config;
  std::string out;
};
Result<BatchSummary> RunBatch(const Scenario& scenario, const std::vector<BatchVariant>& variants,
                              const BatchOptions& options);

// The pairs of shard `shard` (0-based) of `shards` of every (scene, variant) pair, in order scene
// by scene (pair p is scene p / variants, variant p % variants): a contiguous block, so that a
// task reads few captures, the blocks' sizes within one of each other.
struct ScenePair {
  int scene = 0, variant = 0;
};
std::vector<ScenePair> PairShard(int scenes, int variants, int shard, int shards);

// A scene a run does, with the variants (indices into the run's) it perceives the scene with (in
// the capture stage, those a capture that fails is recorded in, as a whole run would).
struct SceneWork {
  int scene = 0;
  std::vector<int> variants;
};

// What RunBatch(scenario, variants, options) would do: for its stage and shard, the scenes with
// a variant whose results.json does not read back, with those variants (in the perceive stage
// only the shard's pairs; in the capture stage only scenes without a whole capture).
Result<std::vector<SceneWork>> PendingWork(const Scenario& scenario,
                                           const std::vector<std::string>& variant_folders,
                                           const BatchOptions& options);

}  // namespace ingress::scenarios

#endif  // INGRESS_SCENARIOS_BATCH_H_
