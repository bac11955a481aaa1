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

struct BatchOptions {
  std::string out;  // the batch folder
  int workers = 0;  // <= 0: one per core (core/parallel.h's default)
  int shard = 0, shards = 1;
  bool figures = true;
  std::string catalog_directory;
  const std::atomic<bool>* stop = nullptr;  // set (by a signal handler) to stop soon
  // Called once before the first scene (0 done) and after each scene, from the worker that ran
  // it, one call at a time; `total` counts the scenes this run does (finished ones excluded).
  std::function<void(int done, int total)> progress;
};

struct BatchSummary {
  int scenes = 0;   // in this shard
  int skipped = 0;  // finished by an earlier run
  int ran = 0;      // finished now
  int failed = 0;   // a scene whose generation failed (its results.json says why)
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

// The indices of the scenes of shard `shard` (0-based) of `shards` that are not finished in every
// one of `folders` (a batch folder; or each value's folder of a tuning sweep): what a run of that
// shard would do. A scene is finished when its results.json reads back.
std::vector<int> UnfinishedScenes(const Scenario& scenario, const std::vector<std::string>& folders,
                                  int shard, int shards);

}  // namespace ingress::scenarios

#endif  // INGRESS_SCENARIOS_BATCH_H_
