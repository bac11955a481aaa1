// Fuzzes the scenario and gates readers with arbitrary YAML text.
#include "scenarios/gates.h"
#include "scenarios/scenario.h"
#include "tests/robustness/fuzz/fuzz_target.h"

INGRESS_FUZZ_TARGET(ScenarioYaml) {
  const std::string text = InputAsText(data, size);
  (void)scenarios::ParseScenarioYaml(text, "fuzz.yaml", ".");
  (void)scenarios::ParseGatesYaml(text, "fuzz.yaml");
}
