// remps-learner: runs the experiment loop (learner/runner) with the
// distributed sampler: samples come from remps-actor processes,
// configurations are applied by remps-configurator. Started by `remps run
// --actors N`; `remps-learner --help` lists the flags.

#include <cstdio>
#include <filesystem>
#include <fstream>

#include "common/base/logging.h"
#include "common/base/process.h"
#include "common/base/run_dir_lock.h"
#include "common/cli/bus_file.h"
#include "common/cli/command_line.h"
#include "common/config/experiment_config.h"
#include "common/transport/dds/actor_identities.h"
#include "common/transport/dds/dds_bus.h"
#include "learner/runner/runner.h"
#include "learner/sampling/distributed_sampler.h"

namespace remps {
namespace {

struct LearnerFlags : RoleFlags {
  std::string run_dir;
  bool resume = false;
  uint32_t min_actors = 0;
};

void AddFlags(CLI::App& app, LearnerFlags& flags) {
  ConfigureApp(app);
  AddRoleFlags(app, flags);
  app.add_option("--run-dir", flags.run_dir, "the run directory")->required();
  app.add_flag("--resume", flags.resume,
               "continue the run in --run-dir from its checkpoint");
  app.add_option("--min-actors", flags.min_actors,
                 "the first iteration waits (bounded) for this many actors")
      ->check(CLI::Range(0, 4096));
}

// Rejected batches per kind, for operators and the bad-input tests; the
// same counts the learner's reports carry to the monitor. With security, also
// the participants the learner refused at authentication: they never matched,
// so nothing of theirs was even counted as a batch.
void WriteBatchAccounting(const std::filesystem::path& run_dir,
                          const BatchAccounting& accounting,
                          uint64_t refused_participants) {
  std::ofstream out(run_dir / "rejected_batches.txt");
  out << "participants refused at authentication (never matched): "
      << refused_participants << "\n";
  out << "late (finished after its iteration closed, not an error): "
      << accounting.late << "\n";
  for (const BatchRejection kind : kAllBatchRejections) {
    const auto found = accounting.rejected.find(kind);
    out << BatchRejectionName(kind) << ": "
        << (found == accounting.rejected.end() ? 0 : found->second) << "\n";
  }
}

// Tells every role of the run that it is over, so that none outlives it.
void AnnounceTheEnd(Publisher<ProcessReport>& reports,
                    Publisher<ParameterMessage>& parameters,
                    const std::string& run_id, const std::string& how) {
  // Actors hear it on the parameters topic, which keeps it for late joiners.
  if (!PublishWithRetry(
          parameters, ParameterMessage{.run_id = run_id, .run_ended = true},
          "the run's end", [] { return false; }, std::chrono::seconds(5)) ||
      !parameters.WaitForAcknowledgments(std::chrono::seconds(2))) {
    spdlog::warn("not every actor acknowledged the run's end");
  }
  const ProcessReport last{.run_id = run_id,
                           .role = ProcessReport::Role::kLearner,
                           .run_ended = true,
                           .message = how};
  if (!PublishWithRetry(
          reports, last, "the run's end", [] { return false; },
          std::chrono::seconds(5)) ||
      !reports.WaitForAcknowledgments(std::chrono::seconds(2))) {
    spdlog::warn(
        "not every role acknowledged the run's end; they stop when "
        "they find the learner gone");
  }
  spdlog::info("run {} ended: {}", run_id, how);
}

int RunLearner(int argc, char** argv) {
  // First of all: a SIGTERM during start-up must still end in a clean
  // shutdown.
  InstallShutdownHandlers();
  CLI::App app("Runs a distributed run's learner.", "remps-learner");
  LearnerFlags flags;
  AddFlags(app, flags);
  if (const auto exit = Parse(app, argc, argv)) return *exit;
  const auto config = LoadExperimentConfig(flags.config);
  if (!config) {
    std::fprintf(stderr, "remps-learner: %s\n",
                 config.error().message().c_str());
    return kExitUsage;
  }
  (void)InitLogging("remps-learner", "info");
  // Held (or adopted from the launcher) before anything of the run is
  // written, until the learner's last file is: one run per directory.
  auto run_dir_lock = RunDirLock::Acquire(flags.run_dir);
  if (!run_dir_lock) {
    std::fprintf(stderr, "remps-learner: %s\n",
                 run_dir_lock.error().message().c_str());
    return kExitFailure;
  }
  auto bus = ConnectDdsBus({.domain_id = flags.bus.domain,
                            .profiles = flags.bus.profiles,
                            .participant_profile = flags.bus.profile,
                            .security_dir = flags.bus.security,
                            .identity = "learner",
                            .peers = flags.bus.peers,
                            .discovery_server = flags.bus.discovery_server,
                            .log_departures = true});
  if (!bus) {
    std::fprintf(stderr, "remps-learner: %s\n", bus.error().message().c_str());
    return kExitFailure;
  }
  // Where the run meets, for `remps monitor RUN_DIR` — a run started by hand
  // has no launcher to write it.
  const Status bus_written =
      WriteBusFile(flags.run_dir, BusAddressOf(flags.bus, flags.run_id));
  if (!bus_written) {
    std::fprintf(stderr, "remps-learner: %s\n",
                 bus_written.error().message().c_str());
    return kExitFailure;
  }
  // Kept for the whole run, so that the last word below reaches every role.
  auto reports = (*bus)->PublishReports();
  auto last_parameters = (*bus)->PublishParameters();
  if (!reports || !last_parameters) {
    std::fprintf(stderr, "remps-learner: %s\n",
                 (!reports ? reports.error() : last_parameters.error())
                     .message()
                     .c_str());
    return kExitFailure;
  }
  // Secured: which actor each participant is follows from its certificate,
  // so that one actor's credential cannot act as another.
  std::optional<ActorIdentities> identities;
  if (!flags.bus.security.empty()) {
    auto loaded = ActorIdentities::Load(flags.bus.security);
    if (!loaded) {
      std::fprintf(stderr, "remps-learner: %s\n",
                   loaded.error().message().c_str());
      return kExitFailure;
    }
    identities = std::move(*loaded);
  }
  const DistributedSamplerOptions options{
      .run_id = flags.run_id,
      .authenticated_actor =
          identities
              ? std::function<std::optional<uint32_t>(const ParticipantId&)>(
                    [&](const ParticipantId& sender) {
                      return identities->ActorOf(sender);
                    })
              : nullptr,
      .min_actors = flags.min_actors,
      .max_episodes = EpisodeLimit(*config),
      .cancelled = [] { return ShutdownRequested(); }};
  const auto outcome = RunExperiment(
      *config,
      {.run_dir = flags.run_dir,
       .make_sampler = [&](const ConfMdp& env, const Policy&,
                           uint64_t) -> Result<std::unique_ptr<Sampler>> {
         REMPS_ASSIGN_OR_RETURN(auto sampler, DistributedSampler::Create(
                                                  **bus, options, env.spec()));
         return std::unique_ptr<Sampler>(std::move(sampler));
       },
       .resume = flags.resume,
       .run_dir_locked = true,
       .progress =
           [](const std::string& line) {
             std::printf("%s\n", line.c_str());
             std::fflush(stdout);
           },
       .sampler_note = "distributed: " + std::to_string(flags.min_actors) +
                       " actor(s) expected at the start"});
  WriteBatchAccounting(flags.run_dir, *options.accounting,
                       (*bus)->refused_participants());
  AnnounceTheEnd(**reports, **last_parameters, flags.run_id,
                 outcome ? "done"
                 : ShutdownRequested()
                     ? "stopped: " + ShutdownReason()
                     : "failed: " + outcome.error().message());
  if (!outcome) {
    std::fprintf(stderr, "remps-learner: %s\n",
                 outcome.error().message().c_str());
    return kExitFailure;
  }
  return kExitOk;
}

}  // namespace
}  // namespace remps

int main(int argc, char** argv) {
  return remps::GuardedMain("remps-learner", remps::RunLearner, argc, argv);
}
