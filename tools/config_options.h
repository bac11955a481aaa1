// The --config FILE and --set KEY=VALUE options every command that runs perception shares.
#ifndef INGRESS_TOOLS_CONFIG_OPTIONS_H_
#define INGRESS_TOOLS_CONFIG_OPTIONS_H_

#include <string>
#include <utility>
#include <vector>

#include "perception/config.h"
#include "sensors_sim/simulation_settings.h"

namespace CLI {
class App;
}

namespace ingress::scenarios {
struct Scenario;
}

namespace ingress::tools {

struct ConfigOptions {
  std::string file;                      // --config
  std::vector<std::string> assignments;  // --set, in the order given
};

void AddConfigOptions(CLI::App& command, ConfigOptions& options);

// The effective configuration: the defaults (with the catalog's bounds, CatalogDefaultConfig),
// then `base_assignments` (KEY=VALUE, e.g. a scenario's perception: overrides, named by
// `base_source` in errors), then the file, then each --set. On error prints the message to
// stderr and sets `exit_code` (1 for a bad file or base assignment, 2 for a bad --set).
bool ResolveConfig(const ConfigOptions& options, perception::Config& config, int& exit_code,
                   const std::vector<std::string>& base_assignments = {},
                   const std::string& base_source = "");

// Applies the --set assignments of the simulated sensors' and the walkaround's keys (xtion.*,
// hokuyo.*, walkaround.*) to `settings` and removes them from `options`; the result is validated.
// On a bad one prints it and sets `exit_code` (2), leaving `settings` as it was. Commands that
// simulate call it before ResolveConfig; for the others such a key is an error there.
bool TakeSimulationAssignments(ConfigOptions& options, sensors_sim::SimulationSettings& settings,
                               int& exit_code);

// A scenario file and the configuration its scenes run with: the scenario's simulation section
// and then the command line's simulation keys (TakeSimulationAssignments), the perception
// defaults with the scenario's perception overrides, then the file and each --set
// (ResolveConfig). On error prints it and sets `exit_code` (1 for a bad file, 2 for a bad --set).
bool LoadScenarioAndConfig(const std::string& path, const ConfigOptions& config_options,
                           scenarios::Scenario& scenario, perception::Config& config,
                           int& exit_code);

// Prints "ingress: error: MESSAGE" to stderr.
void PrintError(const std::string& message);

}  // namespace ingress::tools

#endif  // INGRESS_TOOLS_CONFIG_OPTIONS_H_
