// Fuzzes the perception configuration reader; an accepted configuration must validate.
#include "perception/config.h"
#include "tests/robustness/fuzz/fuzz_target.h"

INGRESS_FUZZ_TARGET(ConfigYaml) {
  auto config = perception::ParseConfigYaml(InputAsText(data, size), "fuzz.yaml");
  if (config.ok() && !perception::ValidateConfig(config.value()).ok()) __builtin_trap();
}
