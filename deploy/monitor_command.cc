#include "deploy/monitor_command.h"

#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <filesystem>

#include "common/base/process.h"
#include "common/transport/dds/dds_bus.h"
#include "configurator/approval_box.h"
#include "deploy/bus_file.h"
#include "deploy/monitor_view.h"

namespace remps {
namespace {

using namespace std::chrono_literals;

struct MonitorOptions {
  BusAddress bus;
  std::chrono::milliseconds interval{1000};
  bool once = false;
  std::chrono::milliseconds timeout{10000};
};

// argv-style view of `args` for ParseFlags, with the positional RUN_DIR (if
// first) split off.
struct SplitArgs {
  std::string positional;
  std::vector<std::string> storage;
  std::vector<char*> argv;
};

SplitArgs Split(const std::vector<std::string>& args) {
  SplitArgs split;
  size_t first = 0;
  if (!args.empty() && args[0].rfind("--", 0) != 0) {
    split.positional = args[0];
    first = 1;
  }
  split.storage.push_back("remps");
  split.storage.insert(split.storage.end(), args.begin() + first, args.end());
  for (std::string& s : split.storage) split.argv.push_back(s.data());
  return split;
}

Result<std::chrono::milliseconds> Seconds(const std::string& flag,
                                          const std::string& text) {
  try {
    size_t used = 0;
    const double seconds = std::stod(text, &used);
    if (used == text.size() && seconds > 0 && seconds < 1e6)
      return std::chrono::milliseconds(static_cast<int64_t>(seconds * 1000));
  } catch (const std::exception&) {
  }
  return InvalidArgumentError("--" + flag +
                              " must be a positive number of "
                              "seconds, got '" +
                              text + "'");
}

Result<MonitorOptions> ParseMonitor(const std::vector<std::string>& args) {
  SplitArgs split = Split(args);
  REMPS_ASSIGN_OR_RETURN(
      auto flags,
      ParseFlags(
          static_cast<int>(split.argv.size()), split.argv.data(),
          {"domain", "profiles", "run-id", "interval", "once", "timeout"}, {}));
  MonitorOptions options;
  if (!split.positional.empty()) {
    REMPS_ASSIGN_OR_RETURN(options.bus, ReadBusFile(split.positional));
  } else {
    if (!flags.count("domain") || !flags.count("profiles")) {
      return InvalidArgumentError(
          "give a run directory, or --domain and --profiles");
    }
    options.bus.participant_profile = kSharedMemoryProfile;
  }
  if (flags.count("domain")) {
    REMPS_ASSIGN_OR_RETURN(const uint64_t domain,
                           FlagAsUnsigned(flags, "domain"));
    options.bus.domain_id = static_cast<uint32_t>(domain);
  }
  if (flags.count("profiles")) options.bus.profiles = flags["profiles"];
  if (flags.count("profile"))
    options.bus.participant_profile = flags["profile"];
  if (flags.count("run-id")) options.bus.run_id = flags["run-id"];
  if (flags.count("interval")) {
    REMPS_ASSIGN_OR_RETURN(options.interval,
                           Seconds("interval", flags["interval"]));
  }
  if (flags.count("timeout")) {
    REMPS_ASSIGN_OR_RETURN(options.timeout,
                           Seconds("timeout", flags["timeout"]));
  }
  if (flags.count("once")) {
    if (flags["once"] != "1" && flags["once"] != "true")
      return InvalidArgumentError("--once takes no value other than 1");
    options.once = true;
  }
  return options;
}

}  // namespace

int MonitorCommand(const std::vector<std::string>& args) {
  // "--once" alone is a switch; ParseFlags wants a value.
  std::vector<std::string> normalised;
  for (const std::string& a : args)
    normalised.push_back(a == "--once" ? "--once=1" : a);
  const auto options = ParseMonitor(normalised);
  if (!options) {
    std::fprintf(stderr, "remps monitor: %s\n",
                 options.error().message().c_str());
    return 2;
  }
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
  SplitArgs split = Split(args);
  const auto flags = ParseFlags(static_cast<int>(split.argv.size()),
                                split.argv.data(), {"reject"}, {});
  if (!flags || split.positional.empty()) {
    std::fprintf(stderr, "remps approve: %s\n",
                 flags ? "usage: remps approve RUN_DIR [--reject REASON]"
                       : flags.error().message().c_str());
    return 2;
  }
  const ApprovalBox box(split.positional);
  const auto pending = box.Pending();
  if (!pending) {
    std::fprintf(stderr,
                 "remps approve: no configuration waits for approval in '%s'\n",
                 split.positional.c_str());
    return 1;
  }
  const bool reject = flags->count("reject") > 0;
  const Status given = box.Give(
      *pending, {.approved = !reject,
                 .reason = reject ? flags->at("reject") : std::string()});
  if (!given) {
    std::fprintf(stderr, "remps approve: %s\n",
                 given.error().message().c_str());
    return 1;
  }
  std::printf("configuration version %llu %s\n",
              static_cast<unsigned long long>(*pending),
              reject ? "rejected" : "approved");
  return 0;
}

}  // namespace remps
