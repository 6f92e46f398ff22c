// `remps`: the command-line entry point of the system. `remps --help` lists
// the commands, `remps COMMAND --help` each one's flags with their defaults.
//
// Exit status: 0 on success, 2 for bad usage or input, 1 for a failure while
// running.

#include <algorithm>
#include <cstdio>
#include <string>
#include <vector>

#include "common/cli/command_line.h"
#include "deploy/cli/aggregate.h"
#include "deploy/cli/config_command.h"
#include "deploy/cli/demo.h"
#include "deploy/cli/environments_command.h"
#include "deploy/cli/model_commands.h"
#include "deploy/cli/monitor_command.h"
#include "deploy/cli/plot.h"
#include "deploy/cli/racing_sweep_command.h"
#include "deploy/cli/run_command.h"
#include "deploy/cli/scr_server_command.h"
#include "deploy/cli/security_command.h"
#include "deploy/cli/sweep_command.h"
#include "deploy/cli/torcs_sweep_command.h"

namespace remps {
namespace {

struct Command {
  const char* name;
  const char* summary;
  int (*main)(const std::vector<std::string>& args);
};

constexpr Command kCommands[] = {
    {"demo",
     "simulate the chain and the cart-pole at their thesis start "
     "parameters",
     DemoCommand},
    {"run",
     "run an experiment: in-process (--actors 0) or as a learner, a "
     "configurator and N actor processes",
     RunCommandMain},
    {"config",
     "the config as a run would use it: overrides applied, checked (for "
     "launchers that start the roles themselves)",
     ConfigCommand},
    {"monitor",
     "a live view of a running system: actors, learner, "
     "configurator",
     MonitorCommand},
    {"approve", "the verdict on the configuration waiting for manual approval",
     ApproveCommand},
    {"plot", "per-iteration mean and 95% band over runs, to PNG and SVG",
     PlotCommand},
    {"aggregate", "per-iteration mean and 95% interval of a column (CSV)",
     AggregateCommand},
    {"environments",
     "the registered environments, their parameters and options",
     EnvironmentsCommand},
    {"collect", "record transitions for model fitting", CollectCommand},
    {"fit", "fit a diagonal Gaussian MLP transition model to recordings",
     FitCommand},
    {"evaluate", "a fitted model's log-likelihood on recordings",
     EvaluateCommand},
    {"sweep", "the return of a run's final policy under other configurations",
     SweepCommand},
    {"racing-sweep", "lap times of a reference driver as the car setup changes",
     RacingSweepCommand},
    {"torcs-sweep",
     "lap times of real TORCS with a built-in robot as the setup changes",
     TorcsSweepCommand},
    {"scr-server",
     "the racing simulator behind TORCS's SCR protocol on "
     "loopback",
     ScrServerCommand},
    {"chain-surface", "the chain's exact J(theta, omega) on a grid (CSV)",
     ChainSurfaceCommand},
    {"security",
     "DDS Security material for secured runs (init DIR --actors N, add-actor "
     "DIR K)",
     SecurityCommand},
};

void PrintUsage(std::FILE* out) {
  std::fprintf(out,
               "usage: remps COMMAND [flags]   (remps COMMAND --help for its "
               "flags)\ncommands:\n");
  for (const Command& c : kCommands)
    std::fprintf(out, "  %-14s %s\n", c.name, c.summary);
  std::fprintf(out, "  --version      print the version\n");
}

int Main(int argc, char** argv) {
  if (argc < 2) {
    PrintUsage(stderr);
    return kExitUsage;
  }
  const std::string name = argv[1];
  const std::vector<std::string> args(argv + 2, argv + argc);
  if (name == "help" || name == "--help" || name == "-h") {
    PrintUsage(stdout);
    return kExitOk;
  }
  if (name == "--version") {
    std::printf("remps %s\n", RempsVersion().data());
    return kExitOk;
  }
  std::vector<std::string> names;
  for (const Command& c : kCommands) {
    if (name != c.name) {
      names.push_back(c.name);
      continue;
    }
    // Every subcommand takes --version, whatever parses the rest of its
    // flags (CLI11, or a script such as `security`'s).
    if (std::find(args.begin(), args.end(), "--version") != args.end()) {
      std::printf("remps %s %s\n", c.name, RempsVersion().data());
      return kExitOk;
    }
    return c.main(args);
  }
  const auto closest = ClosestName(name, names);
  std::fprintf(stderr,
               "remps: unknown command '%s'%s%s%s (remps --help lists "
               "them)\n",
               name.c_str(), closest ? "; did you mean '" : "",
               closest ? closest->c_str() : "", closest ? "'?" : "");
  return kExitUsage;
}

}  // namespace
}  // namespace remps

int main(int argc, char** argv) {
  return remps::GuardedMain("remps", remps::Main, argc, argv);
}
