#include "deploy/cli/monitor_command.h"

#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <filesystem>

#include "common/base/process.h"
#include "common/cli/command_line.h"
#include "common/transport/dds/dds_bus.h"
#include "configurator/approval_box.h"
#include "deploy/cli/bus_file.h"
#include "deploy/cli/monitor_view.h"

namespace remps {
namespace {

using namespace std::chrono_literals;

struct MonitorOptions {
  BusAddress bus;
  std::chrono::milliseconds interval{1000};
  bool once = false;
  std::chrono::milliseconds timeout{10000};
};

std::chrono::milliseconds Milliseconds(double seconds) {
  return std::chrono::milliseconds(static_cast<int64_t>(seconds * 1000));
}

// Parses the flags; nothing after --help.
Result<std::optional<MonitorOptions>> ParseMonitor(
    const std::vector<std::string>& args) {
  CLI::App app("A live view of a running system: actors, learner, "
               "configurator.",
               "remps monitor");
  ConfigureApp(app);
  std::string run_dir;
  BusFlags bus;
  double interval_s = 1, timeout_s = 10;
  MonitorOptions options;
  app.add_option("RUN_DIR", run_dir,
                 "a run directory (its bus.txt says where the run meets)");
  AddBusFlags(app, bus, /*required=*/false);
  app.add_option("--run-id", options.bus.run_id, "show only this run");
  app.add_option("--interval", interval_s, "seconds between redraws")
      ->check(CLI::Range(1e-3, 1e6));
  app.add_flag("--once", options.once,
               "print one view once every process was heard of, and exit");
  app.add_option("--timeout", timeout_s,
                 "with --once: seconds to wait for the processes")
      ->check(CLI::Range(1e-3, 1e6));
  REMPS_ASSIGN_OR_RETURN(const bool go_on, ParseArgs(app, args));
  if (!go_on) return std::nullopt;
  const std::string run_id = options.bus.run_id;
  if (!run_dir.empty()) {
    REMPS_ASSIGN_OR_RETURN(options.bus, ReadBusFile(run_dir));
  } else if (bus.profiles.empty() || app.count("--domain") == 0) {
    return InvalidArgumentError(
        "give a run directory, or --domain and --profiles");
  }
  if (app.count("--domain")) options.bus.domain_id = bus.domain;
  if (!bus.profiles.empty()) options.bus.profiles = bus.profiles;
  if (app.count("--profile") || run_dir.empty())
    options.bus.participant_profile = bus.profile;
  if (!run_id.empty()) options.bus.run_id = run_id;
  options.interval = Milliseconds(interval_s);
  options.timeout = Milliseconds(timeout_s);
  return options;
}

}  // namespace

int MonitorCommand(const std::vector<std::string>& args) {
  const auto parsed = ParseMonitor(args);
  if (!parsed) {
    std::fprintf(stderr, "remps monitor: %s\n",
                 parsed.error().message().c_str());
    return 2;
  }
  if (!*parsed) return 0;  // --help
  const auto& options = *parsed;
  InstallShutdownHandlers();
  auto bus = ConnectDdsBus({.domain_id = options->bus.domain_id,
                            .profiles = options->bus.profiles,
                            .participant_profile =
                                options->bus.participant_profile});
  if (!bus) {
    std::fprintf(stderr, "remps monitor: %s\n", bus.error().message().c_str());
    return 1;
  }
  auto reader = (*bus)->SubscribeReports();
  if (!reader) {
    std::fprintf(stderr, "remps monitor: %s\n",
                 reader.error().message().c_str());
    return 1;
  }
  MonitorView view(options->bus.run_id);
  const bool terminal = ::isatty(STDOUT_FILENO);
  const auto start = MonitorView::Clock::now();
  auto next_render = start + options->interval;
  bool heard = false;
  while (!ShutdownRequested()) {
    (*reader)->WaitForData(100ms);
    const auto now = MonitorView::Clock::now();
    while (auto delivery = (*reader)->Take()) {
      if (!delivery->message) continue;
      view.Update(*delivery->message, now);
      heard = true;
    }
    if (options->once) {
      if (view.complete() || now - start > options->timeout) {
        std::printf("%s", view.Render(now).c_str());
        if (!heard) {
          std::fprintf(stderr,
                       "remps monitor: no remps process heard of on domain %u "
                       "within %.1f s\n",
                       options->bus.domain_id, options->timeout.count() / 1e3);
        }
        return heard ? 0 : 1;
      }
      continue;
    }
    if (now >= next_render) {
      // Redraw in place on a terminal; append views when piped to a file.
      std::printf("%s%s\n", terminal ? "\033[H\033[2J" : "",
                  view.Render(now).c_str());
      std::fflush(stdout);
      next_render = now + options->interval;
    }
  }
  return 0;
}

int ApproveCommand(const std::vector<std::string>& args) {
  CLI::App app("The verdict on the configuration waiting for manual approval.",
               "remps approve");
  ConfigureApp(app);
  std::string run_dir, reason;
  app.add_option("RUN_DIR", run_dir, "the run directory")->required();
  auto* reject = app.add_option("--reject", reason,
                                "reject the configuration, with this reason");
  if (const auto exit = Parse(app, args)) return *exit;
  const ApprovalBox box(run_dir);
  const auto pending = box.Pending();
  if (!pending && std::filesystem::exists(std::filesystem::path(run_dir) /
                                          "summary.txt")) {
    std::fprintf(stderr,
                 "remps approve: the run in '%s' has ended; nothing waits for "
                 "approval\n",
                 run_dir.c_str());
    return 1;
  }
  if (!pending) {
    std::fprintf(stderr,
                 "remps approve: no configuration waits for approval in '%s'\n",
                 run_dir.c_str());
    return 1;
  }
  const bool rejected = reject->count() > 0;
  const Status given =
      box.Give(*pending, {.approved = !rejected, .reason = reason});
  if (!given) {
    std::fprintf(stderr, "remps approve: %s\n",
                 given.error().message().c_str());
    return 1;
  }
  std::printf("configuration version %llu %s\n",
              static_cast<unsigned long long>(*pending),
              rejected ? "rejected" : "approved");
  return 0;
}

}  // namespace remps
