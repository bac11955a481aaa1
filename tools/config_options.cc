#include "tools/config_options.h"

#include <CLI/CLI.hpp>
#include <iostream>

#include "scenarios/catalog_config.h"
#include "scenarios/scenario.h"
#include "tools/exit_codes.h"

namespace ingress::tools {

void AddConfigOptions(CLI::App& command, ConfigOptions& options) {
  command.add_option("--config", options.file, "perception configuration (YAML, as `config dump`)")
      ->check(CLI::ExistingFile);
  command
      .add_option("--set", options.assignments,
                  "override one key, e.g. --set floor.z_max=0.45 (repeatable)")
      ->type_name("KEY=VALUE")
      ->allow_extra_args(false)
      ->multi_option_policy(CLI::MultiOptionPolicy::TakeAll);
}

bool ResolveConfig(const ConfigOptions& options, perception::Config& config, int& exit_code,
                   const std::vector<std::string>& base_assignments,
                   const std::string& base_source) {
  Result<perception::Config> defaults = scenarios::CatalogDefaultConfig();
  if (!defaults.ok()) {
    PrintError(defaults.error().Message());
    exit_code = kExitFailure;
    return false;
  }
  config = defaults.value();
  for (const std::string& assignment : base_assignments) {
    if (Status status = perception::ApplyConfigAssignment(assignment, config); !status.ok()) {
      PrintError(base_source + ": perception: " + status.error().Message());
      exit_code = kExitFailure;
      return false;
    }
  }
  if (Status status = perception::ValidateConfig(config); !status.ok()) {
    PrintError(base_source + ": perception: " + status.error().what);
    exit_code = kExitFailure;
    return false;
  }
  if (!options.file.empty()) {
    Result<perception::Config> loaded = perception::LoadConfigFile(options.file, config);
    if (!loaded.ok()) {
      PrintError(loaded.error().Message());
      exit_code = kExitFailure;
      return false;
    }
    config = loaded.value();
  }
  for (const std::string& assignment : options.assignments) {
    const std::string key = assignment.substr(0, assignment.find('='));
    if (!perception::ConfigTable().HasKey(key) &&
        sensors_sim::SimulationSettingsTable().HasKey(key)) {
      PrintError("--set: " + key +
                 " is a setting of the simulated sensors; this command simulates nothing (it is "
                 "for ingress run, tune and capture)");
      exit_code = kExitUsage;
      return false;
    }
    if (Status status = perception::ApplyConfigAssignment(assignment, config); !status.ok()) {
      PrintError(status.error().Message());
      exit_code = kExitUsage;
      return false;
    }
  }
  // The file alone was valid, so a failed relation here comes from a --set.
  if (Status status = perception::ValidateConfig(config); !status.ok()) {
    PrintError("--set: " + status.error().what);
    exit_code = kExitUsage;
    return false;
  }
  return true;
}

bool TakeSimulationAssignments(ConfigOptions& options, sensors_sim::SimulationSettings& settings,
                               int& exit_code) {
  const auto& table = sensors_sim::SimulationSettingsTable();
  sensors_sim::SimulationSettings applied = settings;
  std::vector<std::string> perception;
  for (const std::string& assignment : options.assignments) {
    if (!table.HasKey(assignment.substr(0, assignment.find('=')))) {
      perception.push_back(assignment);
      continue;
    }
    if (Status status = table.Apply(assignment, applied); !status.ok()) {
      PrintError(status.error().Message());
      exit_code = kExitUsage;
      return false;
    }
  }
  if (Status status = sensors_sim::ValidateSimulationSettings(applied); !status.ok()) {
    PrintError("--set: " + status.error().Message());
    exit_code = kExitUsage;
    return false;
  }
  settings = std::move(applied);
  options.assignments = std::move(perception);
  return true;
}

void PrintError(const std::string& message) { std::cerr << "ingress: error: " << message << "\n"; }

bool LoadScenarioAndConfig(const std::string& path, const ConfigOptions& config_options,
                           scenarios::Scenario& scenario, perception::Config& config,
                           int& exit_code) {
  auto loaded = scenarios::LoadScenario(path);
  if (!loaded.ok()) {
    PrintError(loaded.error().Message());
    exit_code = kExitFailure;
    return false;
  }
  scenario = loaded.value();
  // The command line's simulation keys join the scenario's, after them.
  ConfigOptions options = config_options;
  if (!TakeSimulationAssignments(options, scenario.simulation, exit_code)) return false;
  std::vector<std::string> overrides;
  for (const auto& [key, value] : scenario.perception) overrides.push_back(key + "=" + value);
  return ResolveConfig(options, config, exit_code, overrides, path);
}

}  // namespace ingress::tools
