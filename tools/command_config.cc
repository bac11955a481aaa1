// ingress config: the perception configuration tree, and the simulated sensors' beside it.
#include <CLI/CLI.hpp>
#include <iostream>
#include <memory>

#include "perception/config.h"
#include "sensors_sim/simulation_settings.h"
#include "tools/commands.h"
#include "tools/config_options.h"
#include "tools/exit_codes.h"

namespace ingress::tools {

void AddConfigCommand(CLI::App& app, int& exit_code) {
  CLI::App* config = app.add_subcommand(
      "config", "inspect the perception configuration and the simulated sensors' settings");
  config->require_subcommand(1);

  auto options = std::make_shared<ConfigOptions>();
  auto sensors = std::make_shared<bool>(false);
  CLI::App* dump = config->add_subcommand(
      "dump", "print the effective configuration as YAML (readable by --config)");
  AddConfigOptions(*dump, *options);
  dump->add_flag("--sensors", *sensors,
                 "print the simulated sensors' and the walkaround's settings instead (the keys "
                 "a scenario's simulation: and --set take)");
  dump->callback([options, sensors, &exit_code] {
    if (*sensors) {
      ConfigOptions rest = *options;
      sensors_sim::SimulationSettings settings;
      if (!TakeSimulationAssignments(rest, settings, exit_code)) return;
      if (!rest.assignments.empty()) {
        PrintError("--set: " + rest.assignments.front() + " is not a simulation key");
        exit_code = kExitUsage;
        return;
      }
      std::cout << sensors_sim::SimulationSettingsTable().Dump(settings);
      exit_code = kExitOk;
      return;
    }
    perception::Config resolved;
    if (!ResolveConfig(*options, resolved, exit_code)) return;
    std::cout << perception::DumpConfigYaml(resolved);
    exit_code = kExitOk;
  });

  CLI::App* keys = config->add_subcommand(
      "keys",
      "list every key with its unit, range and meaning: perception's, then the "
      "simulated sensors'");
  keys->callback([&exit_code] {
    for (const SettingsTableBase* table :
         {static_cast<const SettingsTableBase*>(&perception::ConfigTable()),
          static_cast<const SettingsTableBase*>(&sensors_sim::SimulationSettingsTable())}) {
      for (const SettingKey& key : table->Keys()) {
        std::cout << key.name << "\t" << key.unit << "\t";
        if (key.unit != SettingUnitName(SettingUnit::kFlag)) {
          std::cout << "[" << key.min << ", " << key.max << "]";
        }
        std::cout << "\t" << key.help << "\n";
      }
    }
    exit_code = kExitOk;
  });
}

}  // namespace ingress::tools
