// ingress config: the perception configuration tree.
#include <CLI/CLI.hpp>
#include <iostream>
#include <memory>

#include "perception/config.h"
#include "tools/commands.h"
#include "tools/config_options.h"
#include "tools/exit_codes.h"

namespace ingress::tools {

void AddConfigCommand(CLI::App& app, int& exit_code) {
  CLI::App* config = app.add_subcommand("config", "inspect the perception configuration");
  config->require_subcommand(1);

  auto options = std::make_shared<ConfigOptions>();
  CLI::App* dump = config->add_subcommand(
      "dump", "print the effective configuration as YAML (readable by --config)");
  AddConfigOptions(*dump, *options);
  dump->callback([options, &exit_code] {
    perception::Config resolved;
    if (!ResolveConfig(*options, resolved, exit_code)) return;
    std::cout << perception::DumpConfigYaml(resolved);
    exit_code = kExitOk;
  });

  CLI::App* keys = config->add_subcommand("keys", "list every key with its unit and meaning");
  keys->callback([&exit_code] {
    for (const perception::ConfigKey& key : perception::ListConfigKeys()) {
      std::cout << key.name << "\t" << key.unit << "\t" << key.help << "\n";
    }
    exit_code = kExitOk;
  });
}

}  // namespace ingress::tools
