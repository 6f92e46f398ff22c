// `remps`: the command-line entry point of the system.
//
// `remps help` lists the commands.
//
// Exit status: 0 on success, 2 for bad usage or input, 1 for a failure while
// running.

#include <cstdio>
#include <string>
#include <vector>

#include "deploy/aggregate.h"
#include "deploy/demo.h"
#include "deploy/model_commands.h"
#include "deploy/monitor_command.h"
#include "deploy/plot.h"
#include "deploy/racing_sweep_command.h"
#include "deploy/run_command.h"
#include "deploy/scr_server_command.h"
#include "deploy/sweep_command.h"

namespace {

constexpr char kUsage[] = R"(usage: remps <command> [flags]
commands:
  demo [--transitions N] [--seed S]
      simulate the chain and the cart-pole at their thesis start parameters
  run CONFIG [--set field=value]... [--out DIR] [--resume DIR]
             [--actors N] [--domain D] [--profiles XML] [--profile NAME]
      run an experiment: in-process with --actors 0, else a learner, a
      configurator and N actor processes (N defaults to the number of cores)
  monitor [RUN_DIR] [--domain D --profiles XML] [--once] [--interval S]
      a live view of a running system: actors, learner, configurator
  approve RUN_DIR [--reject REASON]
      the verdict on the configuration waiting for manual approval
  plot [--out DIR] [--columns a,b] [--group NAME] RUN_DIR... [--group ...]
      return, episode length and omega per iteration, mean and 95% band over
      the runs of each group, to PNG and SVG (gnuplot)
  collect CONFIG --out DIR [--transitions N] [--actors K] [--omega-range LO:HI]
      actors record transitions under the config's initial policy and random
      configurations, for model fitting
  fit DATA... --out MODEL [--hidden W,W] [--epochs N] [--held-out F] ...
      fit a diagonal Gaussian MLP transition model to recordings
  evaluate MODEL DATA... [--exact CONFIG]
      a fitted model's log-likelihood on recordings (and the exact model's)
  sweep RUN_DIR --omega W1,W2,... [--episodes N] [--seed S]
      the return of a run's final policy under other configurations (CSV)
  racing-sweep [--track NAME] [--parameter K|all] [--values V,...]
      lap times of a reference driver as the car setup changes (CSV)
  scr-server [--port P] [--track NAME] [--max-steps N]
      the racing simulator behind TORCS's SCR protocol on loopback, for
      configs with environment { scr { ... } }
  aggregate, chain-surface
      result tables of the chain experiments (see docs/results-chain.md)
)";

int Demo(const std::vector<std::string>& args) {
  const auto options = remps::ParseDemoOptions(args);
  if (!options) {
    std::fprintf(stderr, "remps demo: %s\n", options.error().message().c_str());
    return 2;
  }
  std::printf("remps demo: %llu transitions per environment, seed %llu\n",
              static_cast<unsigned long long>(options->transitions),
              static_cast<unsigned long long>(options->seed));
  const auto reports = remps::RunDemo(*options);
  if (!reports) {
    std::fprintf(stderr, "remps demo: %s\n",
                 reports.error().ToString().c_str());
    return 1;
  }
  for (const auto& report : *reports) {
    std::printf("%s\n", remps::FormatDemoReport(report).c_str());
  }
  return 0;
}

int Run(const std::vector<std::string>& args) {
  const auto command = remps::ParseRunCommand(args);
  if (!command) {
    std::fprintf(stderr, "remps run: %s\n", command.error().message().c_str());
    return 2;
  }
  return remps::ExecuteRunCommand(*command);
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2) {
    std::fputs(kUsage, stderr);
    return 2;
  }
  const std::string command = argv[1];
  const std::vector<std::string> args(argv + 2, argv + argc);
  if (command == "demo") return Demo(args);
  if (command == "run") return Run(args);
  if (command == "collect") return remps::CollectCommand(args);
  if (command == "fit") return remps::FitCommand(args);
  if (command == "evaluate") return remps::EvaluateCommand(args);
  if (command == "sweep") return remps::SweepCommand(args);
  if (command == "racing-sweep") return remps::RacingSweepCommand(args);
  if (command == "scr-server") return remps::ScrServerCommand(args);
  if (command == "monitor") return remps::MonitorCommand(args);
  if (command == "approve") return remps::ApproveCommand(args);
  if (command == "plot") return remps::PlotCommand(args);
  if (command == "aggregate") return remps::AggregateCommand(args);
  if (command == "chain-surface") return remps::ChainSurfaceCommand(args);
  if (command == "help" || command == "--help" || command == "-h") {
    std::fputs(kUsage, stdout);
    return 0;
  }
  std::fprintf(stderr, "remps: unknown command '%s'\n%s", command.c_str(),
               kUsage);
  return 2;
}
