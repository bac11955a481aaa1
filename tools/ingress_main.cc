// The ingress command: the harness and the perception library from the shell.
#include <CLI/CLI.hpp>

#include "core/allocator.h"
#include "tools/commands.h"
#include "tools/exit_codes.h"

#ifndef INGRESS_VERSION
#error "INGRESS_VERSION is set by tools/CMakeLists.txt"
#endif

int main(int argc, char** argv) {
  ingress::KeepFreedMemoryForReuse();  // frame-sized buffers are reused, not mapped anew
  using namespace ingress::tools;
  CLI::App app{"ingress: functional parts of utility vehicles in 3-D point clouds"};
  app.set_version_flag("--version", "ingress " INGRESS_VERSION);
  app.require_subcommand(1);
  app.footer(
      "Exit codes: 0 ok, 1 the command failed (bad input file, failed write, a gate missed), 2\n"
      "usage error, 130 a run stopped by Ctrl-C (run it again to finish).\n"
      "Run 'ingress COMMAND --help' for the options of a command.");

  int exit_code = kExitFailure;  // a command that runs sets it
  AddConfigCommand(app, exit_code);
  AddCloudCommand(app, exit_code);
  AddHeightmapCommand(app, exit_code);
  AddVehiclesCommand(app, exit_code);
  AddModelCommand(app, exit_code);
  AddCaptureCommand(app, exit_code);
  AddPerceiveCommand(app, exit_code);
  AddRunCommands(app, exit_code);
  AddSubmitCommand(app, exit_code);

  try {
    app.parse(argc, argv);
  } catch (const CLI::Success& e) {  // --help, --version
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    app.exit(e);  // prints the message and the usage line to stderr
    return kExitUsage;
  }
  return exit_code;
}
