// remps-actor: simulates the episodes the learner assigns it, under the latest
// policy parameters and the latest configuration the configurator applied,
// and streams one transition batch per assignment (actor_role.h). Started by
// `remps run --actors N`; runs until SIGINT or SIGTERM.
//
// With --record it records a data set for model fitting instead
// (recording.h) and exits; started by `remps collect`.
//
// `remps-actor --help` lists the flags.

#include <chrono>
#include <cstdio>
#include <optional>

#include "actor/actor_core.h"
#include "actor/actor_id_grant.h"
#include "actor/actor_role.h"
#include "actor/recording.h"
#include "common/base/logging.h"
#include "common/base/number_list.h"
#include "common/base/process.h"
#include "common/cli/command_line.h"
#include "common/config/experiment_config.h"
#include "common/transport/dds/dds_bus.h"
#include "common/transport/rejoining_session.h"

namespace remps {
namespace {

struct ActorFlags : RoleFlags {
  std::string record, omega_range;
  // A number, or "auto": the learner grants one (actor_id_grant.h).
  std::string actor_id = "auto";
  uint64_t transitions = 100'000, seed = 1;
  int workers = 1;
  double learner_timeout_s = kDefaultLearnerSilenceLimit.count();
};

void AddFlags(CLI::App& app, ActorFlags& flags) {
  ConfigureApp(app);
  // Not required: the recording mode joins no run.
  AddRoleFlags(app, flags, /*required=*/false);
  app.add_option("--actor-id", flags.actor_id,
                 "this actor's id, unique in the run, or auto: the learner "
                 "grants the lowest free one (not with --security, where the "
                 "id is the identity's; --record: 0)")
      ->capture_default_str()
      ->check([](const std::string& value) -> std::string {
        if (value == "auto") return "";
        const std::optional<uint64_t> id = ParseUnsigned(value);
        if (!id || *id >= kUnassignedActorId)
          return "expected a number or auto, got '" + value + "'";
        return "";
      });
  AddLearnerTimeoutFlag(app, flags.learner_timeout_s);
  app.add_option("--workers", flags.workers,
                 "rollout workers (threads, each with its own environment) "
                 "that run assignments side by side")
      ->capture_default_str()
      ->check(CLI::Range(1, kMaxActorWorkers));
  app.add_option("--record", flags.record,
                 "record a data set to this file instead of joining a run");
  app.add_option("--transitions", flags.transitions,
                 "with --record: at least this many transitions")
      ->check(CLI::PositiveNumber);
  app.add_option("--seed", flags.seed, "with --record: the seed");
  app.add_option("--omega-range", flags.omega_range,
                 "with --record: LO:HI (or LO1,LO2:HI1,HI2), the box the "
                 "configurations are drawn from (default: the space's)");
}

// --actor-id as given; none for "auto".
std::optional<uint32_t> GivenActorId(const ActorFlags& flags) {
  if (flags.actor_id == "auto") return std::nullopt;
  return static_cast<uint32_t>(*ParseUnsigned(flags.actor_id));  // checked
}

int Fail(const std::string& message, int code) {
  std::fprintf(stderr, "remps-actor: %s\n", message.c_str());
  return code;
}

// The actor's last log line; a learner that never came or fell silent is an
// error (exit 1), the run's end or a shutdown request is not.
int SayWhyItStopped(const std::optional<std::string>& reason) {
  if (!reason) {
    spdlog::info("stopping: {}", ShutdownReason());
    return kExitOk;
  }
  const bool ended = reason->rfind("the run ended", 0) == 0;
  if (ended) {
    spdlog::info("stopping: {}", *reason);
  } else {
    spdlog::error("stopping: {}", *reason);
  }
  return ended ? kExitOk : kExitFailure;
}

int RunRecording(const ActorFlags& flags,
                 const config::ExperimentConfig& config) {
  RecordingOptions options{.out = flags.record,
                           .transitions = flags.transitions,
                           .seed = flags.seed,
                           .actor_id = GivenActorId(flags).value_or(0)};
  if (!flags.omega_range.empty()) {
    const Status parsed = ParseOmegaRange(flags.omega_range, options.omega_low,
                                          options.omega_high);
    if (!parsed) return Fail(parsed.error().message(), kExitUsage);
  }
  (void)InitLogging("remps-actor-" + std::to_string(options.actor_id), "info");
  options.progress = [&](uint64_t done, uint64_t episodes) {
    spdlog::info("recorded {} transitions ({} episodes) to {}", done, episodes,
                 options.out.string());
  };
  options.cancelled = [] { return ShutdownRequested(); };
  const auto summary = RecordTransitions(config, options);
  if (!summary) return Fail(summary.error().message(), kExitFailure);
  return kExitOk;
}

int JoinRun(const ActorFlags& flags, const config::ExperimentConfig& config) {
  if (flags.run_id.empty() || flags.bus.profiles.empty())
    return Fail("give --run-id, --domain and --profiles (or --record)",
                kExitUsage);
  const std::optional<uint32_t> given = GivenActorId(flags);
  const bool granted = !given;
  if (granted && !flags.bus.security.empty()) {
    return Fail(
        "a secured actor's id is its identity's: give --actor-id K to act as "
        "actor-K of " +
            flags.bus.security,
        kExitUsage);
  }
  const DdsBusOptions bus_options{
      .domain_id = flags.bus.domain,
      .profiles = flags.bus.profiles,
      .participant_profile = flags.bus.profile,
      .security_dir = flags.bus.security,
      .identity = granted ? std::string() : "actor-" + std::to_string(*given),
      .peers = flags.bus.peers,
      .discovery_server = flags.bus.discovery_server};
  auto bus = ConnectDdsBus(bus_options);
  if (!bus) return Fail(bus.error().message(), kExitFailure);
  uint32_t actor_id = given.value_or(0);
  if (granted) {
    const auto id = RequestActorId(
        **bus, {.run_id = flags.run_id,
                .timeout = std::chrono::milliseconds(
                    static_cast<int64_t>(flags.learner_timeout_s * 1000)),
                .cancelled = [] { return ShutdownRequested(); }});
    if (!id) return Fail(id.error().message(), kExitFailure);
    actor_id = *id;
  }
  (void)InitLogging("remps-actor-" + std::to_string(actor_id), "info");
  if (granted) spdlog::info("the learner granted actor id {}", actor_id);
  if (flags.workers > 1) spdlog::info("{} rollout workers", flags.workers);
  // Only a secured handshake loses key material (join_health.h).
  const bool heal = JoinHealingWanted(!flags.bus.security.empty());
  const ActorRoleOptions role_options{
      .run_id = flags.run_id,
      .actor_id = actor_id,
      .learner_silence_limit = std::chrono::milliseconds(
          static_cast<int64_t>(flags.learner_timeout_s * 1000)),
      .workers = flags.workers,
      .make_core =
          [&] { return ActorCore::Create(config, flags.run_id, actor_id); },
      .join_health = heal
                         ? std::optional<JoinHealthOptions>(JoinHealthOptions{})
                         : std::nullopt};
  std::unique_ptr<Bus> first_bus = std::move(*bus);
  const auto outcome = RunRejoiningSession<ActorRole>(
      {.connect = [&]() -> Result<std::unique_ptr<Bus>> {
         if (first_bus) return std::move(first_bus);
         return ConnectDdsBus(bus_options);
       },
       .make_role = [&](Bus& on,
                        bool watch_join) -> Result<std::unique_ptr<ActorRole>> {
         REMPS_ASSIGN_OR_RETURN(
             auto core, ActorCore::Create(config, flags.run_id, actor_id));
         ActorRoleOptions options = role_options;
         if (!watch_join) options.join_health.reset();
         return ActorRole::Create(on, std::move(core), options);
       },
       .stop = [] { return ShutdownRequested(); },
       .max_joins = heal ? kMaxJoins : 1});
  if (!outcome) {
    spdlog::error("{}", outcome.error().message());
    return kExitFailure;
  }
  return SayWhyItStopped(outcome->stop_reason);
}

int RunActor(int argc, char** argv) {
  // First of all: a SIGTERM during start-up must still end in a clean
  // shutdown that deletes the participant and its shared-memory segments.
  InstallShutdownHandlers();
  CLI::App app("Simulates a run's episodes, or records a data set.",
               "remps-actor");
  ActorFlags flags;
  AddFlags(app, flags);
  if (const auto exit = Parse(app, argc, argv)) return *exit;
  const auto config = LoadExperimentConfig(flags.config);
  if (!config) return Fail(config.error().message(), kExitUsage);
  return flags.record.empty() ? JoinRun(flags, *config)
                              : RunRecording(flags, *config);
}

}  // namespace
}  // namespace remps

int main(int argc, char** argv) {
  return remps::GuardedMain("remps-actor", remps::RunActor, argc, argv);
}
