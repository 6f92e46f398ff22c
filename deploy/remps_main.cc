// `remps`: the command-line entry point of the system.
//
//   remps demo [--transitions N] [--seed S]   simulate chain and cart-pole,
//   print stats
//
// Exit status: 0 on success, 2 for bad usage or input, 1 for a failure while
// running.

#include <cstdio>
#include <string>
#include <vector>

#include "deploy/aggregate.h"
#include "deploy/demo.h"
#include "deploy/run_command.h"

namespace {

constexpr char kUsage[] =
    "usage: remps <command> [flags]\n"
    "commands:\n"
    "  demo [--transitions N] [--seed S]  simulate the chain and the cart-pole "
    "under\n"
    "                                     their thesis start parameters and "
    "print the\n"
    "                                     sample statistics and the exact J "
    "where known\n";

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
