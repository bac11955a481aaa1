// Exit codes of the ingress command, which scripts can rely on.
#ifndef INGRESS_TOOLS_EXIT_CODES_H_
#define INGRESS_TOOLS_EXIT_CODES_H_

namespace ingress::tools {

enum ExitCode : int {
  kExitOk = 0,             // the command did what it was asked
  kExitFailure = 1,        // it ran and failed: an unreadable or invalid input file, a failed write
  kExitUsage = 2,          // the command line is wrong: unknown option, missing argument, bad --set
  kExitInterrupted = 130,  // a batch stopped by Ctrl-C or SIGTERM; running it again finishes it
};

}  // namespace ingress::tools

#endif  // INGRESS_TOOLS_EXIT_CODES_H_
