#include "deploy/cli/launcher.h"

#include <google/protobuf/text_format.h>
#include <signal.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <map>
#include <thread>
#include <vector>

#include "common/base/data_dir.h"
#include "common/base/file_io.h"
#include "common/base/process.h"
#include "common/transport/dds/shared_memory_files.h"
#include "deploy/monitoring/metrics_endpoint.h"
#include "learner/runner/checkpoint_io.h"

namespace remps {

using namespace std::chrono_literals;

pid_t Spawn(const std::vector<std::string>& argv, const RunDirLock* lock) {
  const pid_t parent = getpid();
  const pid_t pid = fork();
  if (pid != 0) return pid;
  if (lock != nullptr) lock->HandToChild();
  // A child of a launcher that dies (even by SIGKILL) is told to stop: no
  // process of a run outlives its launcher.
  prctl(PR_SET_PDEATHSIG, SIGTERM);
  if (getppid() != parent) _exit(1);  // the launcher died before prctl
  std::vector<char*> args;
  for (const std::string& a : argv)
    args.push_back(const_cast<char*>(a.c_str()));
  args.push_back(nullptr);
  execv(args[0], args.data());
  std::fprintf(stderr, "remps: cannot start %s\n", args[0]);
  _exit(127);
}

void StopAll(std::vector<pid_t>& children) {
  for (pid_t pid : children) kill(pid, SIGTERM);
  const auto deadline = std::chrono::steady_clock::now() + 10s;
  for (pid_t& pid : children) {
    while (pid > 0) {
      if (waitpid(pid, nullptr, WNOHANG) == pid) {
        pid = 0;
      } else if (std::chrono::steady_clock::now() > deadline) {
        kill(pid, SIGKILL);
        waitpid(pid, nullptr, 0);
        pid = 0;
      } else {
        std::this_thread::sleep_for(10ms);
      }
    }
  }
  children.clear();
}

namespace {

// The processes of one run on this machine.
struct Processes {
  pid_t configurator = 0, learner = 0;
  pid_t monitor = 0;               // the metrics exporter, with --prometheus
  std::vector<pid_t> actors;       // the live ones
  std::map<pid_t, int> actor_ids;  // every actor started: its --actor-id
  std::vector<pid_t> started;      // every process started, for the clean-up

  std::vector<pid_t> helpers() const {
    std::vector<pid_t> all;
    if (configurator > 0) all.push_back(configurator);
    all.insert(all.end(), actors.begin(), actors.end());
    if (monitor > 0) all.push_back(monitor);
    return all;
  }
  // The helpers and the learner.
  std::vector<pid_t> all() const {
    std::vector<pid_t> all = helpers();
    if (learner > 0) all.push_back(learner);
    return all;
  }
};

// The most the exporter goes on after the run's end, waiting for a scrape to
// read the last figures (it exits at that scrape: within a second with
// deploy/prometheus/remps.yml, within Prometheus's default 15 s elsewhere);
// the launcher waits that long and a little more for it before stopping it.
constexpr int kExporterLingerSeconds = 30;

// With security, every process needs its identity in the material.
Status CheckIdentities(const LaunchOptions& options) {
  if (options.security_dir.empty()) return OkStatus();
  std::vector<std::string> identities = {"learner", "configurator"};
  if (!options.prometheus.empty()) identities.push_back("monitor");
  for (int a = 0; a < options.actors; ++a)
    identities.push_back("actor-" + std::to_string(a));
  for (const std::string& identity : identities) {
    if (!std::filesystem::exists(options.security_dir / identity /
                                 "cert.pem")) {
      return NotFoundError(
          "no identity '" + identity + "' in " + options.security_dir.string() +
          (identity.rfind("actor-", 0) == 0
               ? " (remps security add-actor " + options.security_dir.string() +
                     " " + identity.substr(6) + ")"
               : " (made by remps security init?)"));
    }
  }
  return OkStatus();
}

// Creates the run directory (refusing one that holds a run unless resuming)
// and writes the config the processes read; returns its path.
Result<std::filesystem::path> PrepareRunDirectory(
    const LaunchOptions& options) {
  REMPS_RETURN_IF_ERROR(CheckIdentities(options));
  std::error_code error;
  std::filesystem::create_directories(options.run_dir, error);
  if (error) {
    return IoError("run directory '" + options.run_dir.string() +
                   "' cannot be created");
  }
  if (!options.resume &&
      std::filesystem::exists(options.run_dir / "metrics.csv")) {
    return FailedPreconditionError(
        "run directory '" + options.run_dir.string() + "' already holds a run");
  }
  if (options.resume) {
    // A resume the learner would refuse is refused before any file of the run
    // directory changes.
    REMPS_ASSIGN_OR_RETURN(const state::Checkpoint checkpoint,
                           ReadCheckpoint(options.run_dir / "checkpoint.pb"));
    REMPS_RETURN_IF_ERROR(CheckResumable(checkpoint.config(), options.config));
    const uint64_t iterations =
        options.config.has_iterations() ? options.config.iterations() : 100;
    if (checkpoint.completed_iterations() >= iterations) {
      return FailedPreconditionError(
          "the run in '" + options.run_dir.string() + "' has " +
          std::to_string(checkpoint.completed_iterations()) +
          " iterations already; resume it with more (--set iterations=N, N > " +
          std::to_string(checkpoint.completed_iterations()) + ")");
    }
  }
  const std::filesystem::path config_path =
      options.run_dir / "launch_config.txt";
  std::string text;
  google::protobuf::TextFormat::PrintToString(options.config, &text);
  REMPS_RETURN_IF_ERROR(WriteFileAtomically(config_path, text));
  return config_path;
}

Processes StartProcesses(const LaunchOptions& options,
                         const std::filesystem::path& config_path,
                         const std::string& run_id, const RunDirLock& lock) {
  const std::filesystem::path bin = ExecutableDir();
  std::vector<std::string> common = {
      "--config",   config_path.string(),
      "--run-id",   run_id,
      "--domain",   std::to_string(options.domain_id),
      "--profiles", options.profiles.string(),
      "--profile",  options.participant_profile};
  if (!options.security_dir.empty()) {
    common.push_back("--security");
    common.push_back(options.security_dir.string());
  }
  auto with = [&](std::string exe, std::vector<std::string> extra) {
    std::vector<std::string> argv = {(bin / exe).string()};
    argv.insert(argv.end(), common.begin(), common.end());
    argv.insert(argv.end(), extra.begin(), extra.end());
    return argv;
  };
  Processes p;
  if (!options.prometheus.empty()) {
    p.monitor =
        Spawn({(bin / "remps").string(), "monitor", options.run_dir.string(),
               "--prometheus", options.prometheus, "--quiet", "--linger",
               std::to_string(kExporterLingerSeconds)});
  }
  p.configurator = Spawn(
      with("remps-configurator", {"--run-dir", options.run_dir.string()}));
  for (int a = 0; a < options.actors; ++a) {
    p.actors.push_back(Spawn(
        with("remps-actor", {"--actor-id", std::to_string(a), "--workers",
                             std::to_string(options.workers_per_actor)})));
    p.actor_ids[p.actors.back()] = a;
  }
  std::vector<std::string> learner_flags = {
      "--run-dir", options.run_dir.string(), "--min-actors",
      std::to_string(options.actors)};
  if (options.resume) learner_flags.push_back("--resume");
  // The learner holds the run directory's lock with the launcher: it stays
  // locked while the learner writes, even if the launcher is killed.
  p.learner = Spawn(with("remps-learner", learner_flags), &lock);
  p.started = p.all();
  return p;
}

// Who is who, for operators (and fault tests) that need to signal one process.
void WriteProcessesFile(const std::filesystem::path& run_dir,
                        const Processes& p) {
  std::ofstream processes(run_dir / "processes.txt");
  processes << "configurator " << p.configurator << "\n";
  for (size_t a = 0; a < p.actors.size(); ++a)
    processes << "actor " << a << " " << p.actors[a] << "\n";
  processes << "learner " << p.learner << "\n";
  if (p.monitor > 0) processes << "monitor " << p.monitor << "\n";
}

std::string Describe(int status) {
  if (WIFSIGNALED(status)) {
    const int signal = WTERMSIG(status);
    return "was killed by signal " + std::to_string(signal) + " (" +
           (sigabbrev_np(signal) ? std::string("SIG") + sigabbrev_np(signal)
                                 : std::string("?")) +
           ")";
  }
  return "exited with status " + std::to_string(WEXITSTATUS(status));
}

// The role a pid of `p` is, for messages.
std::string RoleOf(const Processes& p, pid_t pid) {
  if (pid == p.learner)
    return "remps-learner (pid " + std::to_string(pid) + ")";
  if (pid == p.configurator)
    return "remps-configurator (pid " + std::to_string(pid) + ")";
  if (pid == p.monitor)
    return "remps monitor (pid " + std::to_string(pid) + ")";
  if (const auto id = p.actor_ids.find(pid); id != p.actor_ids.end()) {
    return "remps-actor " + std::to_string(id->second) + " (pid " +
           std::to_string(pid) + ")";
  }
  return "pid " + std::to_string(pid);
}

// Gives the exporter the time it lingers after the run's end (bounded), so
// that the run's last figures are scraped.
void LetTheExporterFinish(Processes& p) {
  if (p.monitor <= 0) return;
  const auto deadline = std::chrono::steady_clock::now() +
                        std::chrono::seconds(kExporterLingerSeconds + 5);
  while (std::chrono::steady_clock::now() < deadline) {
    if (waitpid(p.monitor, nullptr, WNOHANG) == p.monitor) {
      p.monitor = 0;
      return;
    }
    std::this_thread::sleep_for(20ms);  // polling waitpid, bounded
  }
}

// Waits for the learner, watching every child: a role that exits on its own
// with an error ends the run (its message is already on stderr); a role
// killed by a signal is a fault the run survives (another actor redoes the
// work; a configurator can be restarted by hand). Stops everything on
// SIGINT/SIGTERM (130).
int SuperviseUntilTheLearnerEnds(Processes& p) {
  while (true) {
    int status = 0;
    const pid_t done = waitpid(-1, &status, WNOHANG);
    if (done == p.learner) {
      LetTheExporterFinish(p);
      std::vector<pid_t> helpers = p.helpers();
      StopAll(helpers);
      if (WIFEXITED(status)) return WEXITSTATUS(status);
      std::fprintf(stderr, "remps run: %s %s; every process stopped\n",
                   RoleOf(p, done).c_str(), Describe(status).c_str());
      return 1;
    }
    if (done > 0) {
      // A role that exits cleanly has heard the run's end (the learner's last
      // word) and left before the learner finished writing: not worth a line.
      const bool clean = WIFEXITED(status) && WEXITSTATUS(status) == 0;
      if (!clean) {
        std::fprintf(stderr, "remps run: %s %s before the run ended\n",
                     RoleOf(p, done).c_str(), Describe(status).c_str());
      }
      if (done == p.configurator) p.configurator = 0;
      if (done == p.monitor) p.monitor = 0;
      std::erase(p.actors, done);
      if (WIFEXITED(status) && WEXITSTATUS(status) != 0) {
        std::vector<pid_t> all = p.all();
        StopAll(all);
        std::fprintf(stderr, "remps run: the run is stopped\n");
        return 1;
      }
    }
    if (ShutdownRequested()) {
      std::vector<pid_t> all = p.all();
      StopAll(all);
      std::fprintf(stderr, "remps run: interrupted; every process stopped\n");
      return 130;
    }
    std::this_thread::sleep_for(20ms);  // polling waitpid, bounded by the loop
  }
}

// More processes than cores is right for environments that wait (a remote
// simulator) and wasteful for those that compute; many processes on one host
// is what Fast DDS scales worst in. Either way the operator is told.
void WarnAboutTheLayout(const LaunchOptions& options) {
  const unsigned cores = std::max(1u, std::thread::hardware_concurrency());
  if (static_cast<unsigned>(options.actors) > cores) {
    std::fprintf(stderr,
                 "remps run: warning: %d actor processes on %u cores; unless "
                 "the environment waits rather than computes, fewer processes "
                 "with more workers each (--workers-per-actor) go as fast\n",
                 options.actors, cores);
  }
}

}  // namespace

int LaunchDistributedRun(const LaunchOptions& options) {
  // An exporter that cannot listen would stop the run once it has begun.
  if (!options.prometheus.empty()) {
    if (const Status can = CheckCanListen(options.prometheus); !can) {
      std::fprintf(stderr, "remps run: --prometheus: %s\n",
                   can.error().message().c_str());
      return 1;
    }
  }
  // Before anything of the run is written: a second run or resume of this
  // directory is refused here, not after it has overwritten the config.
  auto lock = RunDirLock::Acquire(options.run_dir);
  if (!lock) {
    std::fprintf(stderr, "remps run: %s\n", lock.error().message().c_str());
    return 1;
  }
  const auto config_path = PrepareRunDirectory(options);
  if (!config_path) {
    std::fprintf(stderr, "remps run: %s\n",
                 config_path.error().message().c_str());
    return 1;
  }
  const std::string run_id =
      options.config.name() + "-" + std::to_string(getpid());
  InstallShutdownHandlers();
  Processes processes = StartProcesses(options, *config_path, run_id, *lock);
  WriteProcessesFile(options.run_dir, processes);
  const std::string workers =
      options.workers_per_actor > 1
          ? " of " + std::to_string(options.workers_per_actor) + " workers"
          : "";
  const std::string secured = options.security_dir.empty()
                                  ? ""
                                  : ", secured with DDS Security (" +
                                        options.security_dir.string() + ")";
  std::printf(
      "remps run: %s on domain %u with %d actors%s (run id %s)%s -> %s\n",
      options.config.name().c_str(), options.domain_id, options.actors,
      workers.c_str(), run_id.c_str(), secured.c_str(),
      options.run_dir.c_str());
  WarnAboutTheLayout(options);
  std::fflush(stdout);
  const int status = SuperviseUntilTheLearnerEnds(processes);
  // Every process of the run is reaped: remove the port files Fast DDS left
  // (a role stopped by SIGKILL, or a port reopened while the run shut down).
  RemoveUnusedDomainPorts(options.domain_id);
  // And the data-sharing pools of roles killed with SIGKILL.
  RemoveDataSharingFilesOf(
      std::vector<int64_t>(processes.started.begin(), processes.started.end()));
  return status;
}

}  // namespace remps
