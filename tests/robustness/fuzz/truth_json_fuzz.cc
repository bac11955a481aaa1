// Fuzzes the readers of the harness's JSON files: truth, scene results, head reports.
#include "models/vehicle_truth.h"
#include "scenarios/results_file.h"
#include "tests/robustness/fuzz/fuzz_target.h"
#include "tools/perceive_view.h"

INGRESS_FUZZ_TARGET(TruthJson) {
  (void)models::TruthFromJson(InputAsText(data, size), "fuzz.json");
  const std::string path = InputAsFile(data, size, ".json");
  (void)scenarios::ReadSceneResults(path);
  (void)tools::ReadHeadReport(path);
}
