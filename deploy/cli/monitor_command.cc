#include "deploy/cli/monitor_command.h"

#include <sys/resource.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <thread>

#include "common/base/data_dir.h"
#include "common/base/file_io.h"
#include "common/base/process.h"
#include "common/base/run_dir_lock.h"
#include "common/cli/bus_file.h"
#include "common/cli/command_line.h"
#include "common/transport/dds/dds_bus.h"
#include "configurator/approval_box.h"
#include "deploy/cli/finished_run_view.h"
#include "deploy/cli/monitor_view.h"
#include "deploy/monitoring/metrics_endpoint.h"
#include "deploy/monitoring/run_metrics.h"

namespace remps {
namespace {

using namespace std::chrono_literals;

struct MonitorOptions {
  BusAddress bus;
  std::filesystem::path run_dir;  // empty: the bus was given by flags
  std::chrono::milliseconds interval{1000};
  bool once = false;
  std::chrono::milliseconds timeout{10000};
  std::string prometheus;  // ADDR:PORT to export metrics on; empty: none
  bool quiet = false;      // no table (an exporter started with a run)
  std::chrono::milliseconds linger{0};
};

std::chrono::milliseconds Milliseconds(double seconds) {
  return std::chrono::milliseconds(static_cast<int64_t>(seconds * 1000));
}

// Parses the flags; nothing after --help. The bus of a run directory is read
// later (WaitForBus), since the run may be starting.
Result<std::optional<MonitorOptions>> ParseMonitor(
    const std::vector<std::string>& args, BusFlags& bus, bool& bus_flags) {
  CLI::App app(
      "A live view of a running system: actors, learner, "
      "configurator.",
      "remps monitor");
  ConfigureApp(app);
  std::string run_dir;
  double interval_s = 1, timeout_s = 10, linger_s = 0;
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
                 "seconds to wait for the run directory's bus.txt, and with "
                 "--once for the processes")
      ->check(CLI::Range(1e-3, 1e6));
  app.add_option("--prometheus", options.prometheus,
                 "export the run's metrics for Prometheus on ADDR:PORT "
                 "(loopback unless ADDR says otherwise; port 0: any free one)");
  app.add_flag("--quiet", options.quiet, "no table, only the exporter");
  app.add_option("--linger", linger_s,
                 "the most seconds to go on exporting after the run ended: "
                 "the exporter exits once a scrape has read the last figures "
                 "(after 3 s if nothing had scraped it)")
      ->check(CLI::Range(0.0, 3600.0));
  REMPS_ASSIGN_OR_RETURN(const bool go_on, ParseArgs(app, args));
  if (!go_on) return std::nullopt;
  if (run_dir.empty() && app.count("--domain") == 0) {
    return InvalidArgumentError(
        "give a run directory, or --domain (with --run-id, and "
        "--discovery-server or --peers for a run across machines)");
  }
  // Without a run directory the installed profiles serve.
  if (run_dir.empty() && bus.profiles.empty())
    bus.profiles = (DataDir() / "dds" / "profiles.xml").string();
  if (options.quiet && options.prometheus.empty())
    return InvalidArgumentError("--quiet is for --prometheus");
  if (!options.prometheus.empty()) {
    REMPS_RETURN_IF_ERROR(ParseListenAddress(options.prometheus));
  }
  bus_flags = app.count("--domain") > 0;
  if (!run_dir.empty() && !app.count("--profile")) bus.profile.clear();
  options.run_dir = run_dir;
  options.interval = Milliseconds(interval_s);
  options.timeout = Milliseconds(timeout_s);
  options.linger = Milliseconds(linger_s);
  return options;
}

// Fills options.bus: from the run directory's bus.txt — waiting up to
// options.timeout for a run that is starting — and the flags over it.
Status WaitForBus(MonitorOptions& options, const BusFlags& flags,
                  bool domain_given) {
  const std::string run_id = options.bus.run_id;
  if (!options.run_dir.empty()) {
    const auto path = options.run_dir / "bus.txt";
    const auto deadline = std::chrono::steady_clock::now() + options.timeout;
    bool said = false;
    while (!std::filesystem::exists(path) && !ShutdownRequested() &&
           std::chrono::steady_clock::now() < deadline) {
      if (!said) {
        // Said at once: a mistyped directory is seen now, not at the timeout.
        if (!std::filesystem::is_directory(options.run_dir)) {
          std::fprintf(stderr,
                       "remps monitor: there is no run directory '%s' (yet); "
                       "waiting up to %lld s for a run to start there\n",
                       options.run_dir.c_str(),
                       static_cast<long long>(
                           std::chrono::duration_cast<std::chrono::seconds>(
                               options.timeout)
                               .count()));
        } else {
          std::fprintf(stderr, "remps monitor: waiting for %s\n",
                       path.c_str());
        }
        said = true;
      }
      std::this_thread::sleep_for(100ms);  // polling a file, bounded
    }
    REMPS_ASSIGN_OR_RETURN(options.bus, ReadBusFile(options.run_dir));
  } else {
    options.bus.participant_profile = flags.profile;
  }
  if (domain_given) options.bus.domain_id = flags.domain;
  if (!flags.profiles.empty()) options.bus.profiles = flags.profiles;
  if (!flags.profile.empty()) options.bus.participant_profile = flags.profile;
  if (!flags.security.empty()) options.bus.security_dir = flags.security;
  if (!flags.peers.empty()) options.bus.peers = flags.peers;
  if (!flags.discovery_server.empty())
    options.bus.discovery_server = flags.discovery_server;
  if (!run_id.empty()) options.bus.run_id = run_id;
  return OkStatus();
}

// Where Prometheus's file-based discovery (deploy/prometheus/remps.yml) finds
// a run's exporter: prometheus_targets/<run dir name>.json beside the run
// directory — one directory for every run under runs/, since discovery globs
// only a file name.
std::filesystem::path TargetsFile(const std::filesystem::path& run_dir) {
  const auto absolute = std::filesystem::absolute(run_dir).lexically_normal();
  const auto dir = absolute.has_filename() ? absolute : absolute.parent_path();
  return dir.parent_path() / "prometheus_targets" /
         (dir.filename().string() + ".json");
}

Status WriteTargetsFile(const std::filesystem::path& run_dir, int port,
                        const std::string& address) {
  std::string host = address.substr(0, address.rfind(':'));
  if (host == "0.0.0.0") {
    char name[256] = {};
    ::gethostname(name, sizeof(name) - 1);
    host = name;
  }
  const auto path = TargetsFile(run_dir);
  std::error_code error;
  std::filesystem::create_directories(path.parent_path(), error);
  if (error) {
    return IoError("cannot create " + path.parent_path().string() + ": " +
                   error.message());
  }
  return WriteFileAtomically(path, "[{\"targets\": [\"" + host + ":" +
                                       std::to_string(port) + "\"]}]\n");
}

// The exporter, when asked for: the metrics and their endpoint.
struct Exporter {
  RunMetrics metrics;
  std::unique_ptr<MetricsEndpoint> endpoint;
};

Result<std::unique_ptr<Exporter>> StartExporter(const MonitorOptions& options) {
  if (options.prometheus.empty()) return nullptr;
  auto exporter = std::make_unique<Exporter>();
  REMPS_ASSIGN_OR_RETURN(
      exporter->endpoint,
      MetricsEndpoint::Start(options.prometheus, exporter->metrics.registry()));
  std::printf("remps monitor: metrics on %s\n",
              exporter->endpoint->url().c_str());
  std::fflush(stdout);
  if (!options.run_dir.empty()) {
    REMPS_RETURN_IF_ERROR(
        WriteTargetsFile(options.run_dir, exporter->endpoint->port(),
                         *ParseListenAddress(options.prometheus)));
  }
  return exporter;
}

// Whether the monitor may exit, `since_end` after the run's end. Without an
// exporter: after `linger`. With one: once a scrape has begun after the end
// (it carries the last figures), at most `linger` — and at most
// kUnscrapedLinger where nothing had scraped it before the end, since then
// likely nothing will.
constexpr std::chrono::milliseconds kUnscrapedLinger{3000};
bool DoneLingering(const Exporter* exporter, uint64_t scrapes_at_end,
                   MonitorView::Clock::duration since_end,
                   std::chrono::milliseconds linger) {
  if (since_end >= linger) return true;
  if (exporter == nullptr) return false;
  if (exporter->endpoint->scrapes() > scrapes_at_end) return true;
  return scrapes_at_end == 0 && since_end >= kUnscrapedLinger;
}

int Fail(const std::string& message) {
  std::fprintf(stderr, "remps monitor: %s\n", message.c_str());
  return 1;
}

}  // namespace

int MonitorCommand(const std::vector<std::string>& args) {
  BusFlags flags;
  bool domain_given = false;
  auto parsed = ParseMonitor(args, flags, domain_given);
  if (!parsed) {
    std::fprintf(stderr, "remps monitor: %s\n",
                 parsed.error().message().c_str());
    return 2;
  }
  if (!*parsed) return 0;  // --help
  MonitorOptions& options = **parsed;
  // A run that has ended: its final figures, from its files.
  if (options.once && !options.run_dir.empty() &&
      RunHasEnded(options.run_dir)) {
    const auto view = RenderFinishedRun(options.run_dir);
    if (!view) return Fail(view.error().message());
    std::printf("%s", view->c_str());
    return 0;
  }
  InstallShutdownHandlers();
  if (const Status bus = WaitForBus(options, flags, domain_given); !bus)
    return Fail(bus.error().message());
  auto bus =
      ConnectDdsBus({.domain_id = options.bus.domain_id,
                     .profiles = options.bus.profiles,
                     .participant_profile = options.bus.participant_profile,
                     .security_dir = options.bus.security_dir,
                     .identity = "monitor",
                     .peers = options.bus.peers,
                     .discovery_server = options.bus.discovery_server});
  if (!bus) return Fail(bus.error().message());
  auto reader = (*bus)->SubscribeReports();
  if (!reader) return Fail(reader.error().message());
  auto exporter = StartExporter(options);
  if (!exporter) return Fail(exporter.error().message());
  MonitorView view(options.bus.run_id);
  const bool terminal = ::isatty(STDOUT_FILENO);
  const auto start = MonitorView::Clock::now();
  auto next_render = start + options.interval;
  std::optional<MonitorView::Clock::time_point> ended_at;
  uint64_t scrapes_at_end = 0;
  bool heard = false;
  int status = 0;
  while (!ShutdownRequested()) {
    (*reader)->WaitForData(100ms);
    const auto now = MonitorView::Clock::now();
    while (auto delivery = (*reader)->Take()) {
      if (!delivery->message) continue;
      view.Update(*delivery->message, now);
      if (*exporter && delivery->message->run_id == view.run_id())
        (*exporter)->metrics.Update(*delivery->message, now);
      heard = true;
    }
    if (*exporter) (*exporter)->metrics.Refresh(now);
    if (options.once) {
      // Two seconds of reports give the end-to-end rates something to go on.
      const bool rates = now - start >= 2s;
      if ((view.complete() && rates) || view.ended() ||
          now - start > options.timeout) {
        std::printf("%s", view.Render(now).c_str());
        if (!heard) {
          std::fprintf(stderr,
                       "remps monitor: no remps process heard of on domain %u "
                       "within %.1f s\n",
                       options.bus.domain_id, options.timeout.count() / 1e3);
        }
        status = heard ? 0 : 1;
        break;
      }
      continue;
    }
    if (view.ended() && !ended_at) {
      ended_at = now;
      if (*exporter) scrapes_at_end = (*exporter)->endpoint->scrapes();
      if (!options.quiet) std::printf("%s\n", view.Render(now).c_str());
      std::printf("remps monitor: run %s ended (%s)\n", view.run_id().c_str(),
                  view.learner_message().c_str());
      std::fflush(stdout);
    }
    if (ended_at) {
      if (DoneLingering(exporter->get(), scrapes_at_end, now - *ended_at,
                        options.linger))
        break;
      continue;
    }
    if (!options.quiet && now >= next_render) {
      // Redraw in place on a terminal; append views when piped to a file.
      std::printf("%s%s\n", terminal ? "\033[H\033[2J" : "",
                  view.Render(now).c_str());
      std::fflush(stdout);
      next_render = now + options.interval;
    }
  }
  if (*exporter) {
    if (ended_at) {
      std::printf("%s\n", (*exporter)->endpoint->scrapes() > scrapes_at_end
                              ? "remps monitor: the run's last figures were "
                                "scraped"
                              : "remps monitor: no scrape after the run's end; "
                                "its last figures were not collected");
    }
    if (!options.run_dir.empty()) {
      std::error_code ignored;
      std::filesystem::remove(TargetsFile(options.run_dir), ignored);
    }
    // What exporting cost, for operators sizing a machine.
    rusage usage{};
    ::getrusage(RUSAGE_SELF, &usage);
    const double cpu_s =
        usage.ru_utime.tv_sec + usage.ru_stime.tv_sec +
        1e-6 * (usage.ru_utime.tv_usec + usage.ru_stime.tv_usec);
    std::printf("remps monitor: exported for %.1f s using %.2f s of CPU\n",
                std::chrono::duration<double>(MonitorView::Clock::now() - start)
                    .count(),
                cpu_s);
  }
  return status;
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
  if (!std::filesystem::is_directory(run_dir)) {
    std::fprintf(stderr, "remps approve: there is no run directory '%s'\n",
                 run_dir.c_str());
    return 1;
  }
  const ApprovalBox box(run_dir);
  const auto pending = box.Pending();
  // A verdict for a run that has stopped would be read by nobody, and a
  // resume asks again: say so rather than "approved".
  const bool stopped =
      RunDirLock::Probe(run_dir) == RunDirLock::Holding::kFree ||
      std::filesystem::exists(std::filesystem::path(run_dir) / "summary.txt");
  if (stopped) {
    std::fprintf(stderr,
                 "remps approve: the run in '%s' is not running (it has ended "
                 "or was stopped); nothing waits for approval%s\n",
                 run_dir.c_str(), pending ? " (a resume asks again)" : "");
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
