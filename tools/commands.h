// The subcommands of the ingress command. Each Add* function registers one subcommand (with its
// own --help) on the top-level app; when it is chosen, its callback runs it and stores the exit
// code in `exit_code`.
#ifndef INGRESS_TOOLS_COMMANDS_H_
#define INGRESS_TOOLS_COMMANDS_H_

namespace CLI {
class App;
}

namespace ingress::tools {

void AddConfigCommand(CLI::App& app, int& exit_code);     // config dump | keys
void AddCloudCommand(CLI::App& app, int& exit_code);      // cloud info | convert
void AddHeightmapCommand(CLI::App& app, int& exit_code);  // heightmap CLOUD --data --figure
void AddVehiclesCommand(CLI::App& app, int& exit_code);   // vehicles [--bounds]
void AddModelCommand(CLI::App& app, int& exit_code);      // model NAME --out DIR
void AddCaptureCommand(CLI::App& app, int& exit_code);    // capture NAME --out DIR
void AddPerceiveCommand(CLI::App& app, int& exit_code);   // perceive CLOUD [--out --figures]
void AddRunCommands(CLI::App& app, int& exit_code);       // run | report | gate | tune
void AddSubmitCommand(CLI::App& app, int& exit_code);     // submit SCENARIO --tasks N (Slurm)

}  // namespace ingress::tools

#endif  // INGRESS_TOOLS_COMMANDS_H_
