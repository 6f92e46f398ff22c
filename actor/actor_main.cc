// remps-actor: simulates the episodes the learner assigns it, under the latest
// policy parameters and the latest configuration the configurator applied, and
// streams one transition batch per assignment. Started by `remps run --actors
// N`; runs until SIGINT or SIGTERM.
//
//   remps-actor --config FILE --run-id ID --actor-id N --domain D --profiles
//   XML [--profile NAME]
// NAME is the participant profile of XML (default remps_shm; remps_udp for
// several machines, see docs/operations.md).
//
//   remps-actor --config FILE --record OUT --transitions N [--seed S]
//   [--actor-id K] [--omega-range LO:HI]
// records a data set for model fitting instead (actor/recording.h) and exits;
// started by `remps collect`.

#include <chrono>
#include <cstdio>
#include <deque>
#include <mutex>
#include <thread>

#include "actor/actor_core.h"
#include "actor/recording.h"
#include "common/base/logging.h"
#include "common/base/process.h"
#include "common/config/experiment_config.h"
#include "common/transport/dds/conversions.h"
#include "common/transport/dds/dds_participant.h"
#include "common/transport/dds/remps_bus.h"
#include "remps_topicsPubSubTypes.h"

namespace remps {
namespace {

using namespace std::chrono_literals;
using Clock = std::chrono::steady_clock;

int RunRecording(int argc, char** argv) {
  InstallShutdownHandlers();
  const auto flags = ParseFlags(
      argc, argv,
      {"config", "record", "transitions", "seed", "actor-id", "omega-range"},
      {"config", "record", "transitions"});
  if (!flags) {
    std::fprintf(stderr, "remps-actor: %s\n", flags.error().message().c_str());
    return 2;
  }
  const auto config = LoadExperimentConfig(flags->at("config"));
  const auto transitions = FlagAsUnsigned(*flags, "transitions");
  if (!config || !transitions) {
    std::fprintf(
        stderr, "remps-actor: %s\n",
        (!config ? config.error() : transitions.error()).message().c_str());
    return 2;
  }
  RecordingOptions options{.out = flags->at("record"),
                           .transitions = *transitions};
  for (const char* name : {"seed", "actor-id"}) {
    if (!flags->count(name)) continue;
    const auto value = FlagAsUnsigned(*flags, name);
    if (!value) {
      std::fprintf(stderr, "remps-actor: %s\n",
                   value.error().message().c_str());
      return 2;
    }
    if (std::string(name) == "seed") {
      options.seed = *value;
    } else {
      options.actor_id = static_cast<uint32_t>(*value);
    }
  }
  if (flags->count("omega-range")) {
    const Status parsed = ParseOmegaRange(
        flags->at("omega-range"), options.omega_low, options.omega_high);
    if (!parsed) {
      std::fprintf(stderr, "remps-actor: %s\n",
                   parsed.error().message().c_str());
      return 2;
    }
  }
  (void)InitLogging("remps-actor-" + std::to_string(options.actor_id), "info");
  options.progress = [&](uint64_t done, uint64_t episodes) {
    spdlog::info("recorded {} transitions ({} episodes) to {}", done, episodes,
                 options.out.string());
  };
  options.cancelled = [] { return ShutdownRequested(); };
  const auto summary = RecordTransitions(*config, options);
  if (!summary) {
    std::fprintf(stderr, "remps-actor: %s\n",
                 summary.error().message().c_str());
    return 1;
  }
  return 0;
}

int RunActor(int argc, char** argv) {
  for (int i = 1; i < argc; ++i) {
    if (std::string(argv[i]) == "--record") return RunRecording(argc, argv);
  }
  // First of all: a SIGTERM during start-up must still end in a clean shutdown
  // that deletes the participant and its shared-memory segments.
  InstallShutdownHandlers();
  const auto flags = ParseFlags(
      argc, argv,
      {"config", "run-id", "actor-id", "domain", "profiles", "profile"},
      {"config", "run-id", "actor-id", "domain", "profiles"});
  if (!flags) {
    std::fprintf(stderr, "remps-actor: %s\n", flags.error().message().c_str());
    return 2;
  }
  const auto actor_id = FlagAsUnsigned(*flags, "actor-id");
  const auto domain = FlagAsUnsigned(*flags, "domain");
  const auto config = LoadExperimentConfig(flags->at("config"));
  if (!actor_id || !domain || !config) {
    std::fprintf(stderr, "remps-actor: %s\n",
                 (!actor_id ? actor_id.error()
                  : !domain ? domain.error()
                            : config.error())
                     .message()
                     .c_str());
    return 2;
  }
  const std::string run_id = flags->at("run-id");
  (void)InitLogging("remps-actor-" + std::to_string(*actor_id), "info");
  auto core =
      ActorCore::Create(*config, run_id, static_cast<uint32_t>(*actor_id));
  auto participant = DdsParticipant::Create(
      static_cast<uint32_t>(*domain), flags->at("profiles"),
      flags->count("profile") ? flags->at("profile")
                              : topics::kParticipantProfile);
  if (!core || !participant) {
    spdlog::error("{}",
                  (!core ? core.error() : participant.error()).ToString());
    return 1;
  }
  DdsParticipant& bus = **participant;
  auto parameters = bus.CreateReader<wire::ParameterUpdatePubSubType>(
      topics::kParameters, topics::kLatestProfile);
  auto configurations = bus.CreateReader<wire::AppliedConfigurationPubSubType>(
      topics::kConfigurations, topics::kLatestProfile);
  auto assignments = bus.CreateReader<wire::WorkAssignmentPubSubType>(
      topics::kAssignments, topics::kCommandProfile);
  auto batches = bus.CreateWriter<wire::TransitionBatchPubSubType>(
      topics::kTransitions, topics::kStreamProfile);
  auto status = bus.CreateWriter<wire::ProcessStatusPubSubType>(
      topics::kStatus, topics::kCommandProfile);
  if (!parameters || !configurations || !assignments || !batches || !status) {
    spdlog::error("cannot create the actor's dds endpoints");
    return 1;
  }
  std::deque<AssignmentMessage> pending;
  uint64_t transitions = 0, episodes = 0;
  double busy_s = 0;
  const auto start = Clock::now();
  // The status, published every 200 ms by a thread of its own, busy or not:
  // the learner presumes an actor silent for a second dead, and an assignment
  // may take longer than that (an environment in another process, such as the
  // SCR bridge's, steps at a few thousand steps per second).
  std::mutex status_mutex;
  StatusMessage latest_status{.run_id = run_id,
                              .role = StatusMessage::Role::kActor,
                              .process_id = static_cast<uint32_t>(*actor_id),
                              .idle_share = 1,
                              .message = "ready"};
  const auto update_status = [&](const char* state) {
    const double elapsed =
        std::chrono::duration<double>(Clock::now() - start).count();
    const std::lock_guard lock(status_mutex);
    latest_status.policy_version = (*core)->policy_version().value_or(0);
    latest_status.configuration_version =
        (*core)->configuration_version().value_or(0);
    latest_status.transitions = transitions;
    latest_status.episodes = episodes;
    latest_status.transitions_per_second =
        busy_s > 0 ? transitions / busy_s : 0;
    latest_status.idle_share = elapsed > 0 ? 1 - busy_s / elapsed : 1;
    latest_status.message = state;
  };
  std::jthread heartbeat([&](std::stop_token stop) {
    wire::ProcessStatus sample;
    while (!stop.stop_requested() && !ShutdownRequested()) {
      {
        const std::lock_guard lock(status_mutex);
        ToWire(latest_status, sample);
      }
      (void)(*status)->Write(sample);
      std::this_thread::sleep_for(200ms);  // the heartbeat's period
    }
  });
  wire::ParameterUpdate parameter_sample;
  wire::AppliedConfiguration configuration_sample;
  wire::WorkAssignment assignment_sample;
  wire::TransitionBatch batch_sample;
  BatchMessage batch;  // reused by every assignment
  while (!ShutdownRequested()) {
    while ((*parameters)->Take(parameter_sample)) {
      const auto message = FromWire(parameter_sample);
      if (message && message->run_id == run_id) {
        const bool first = !(*core)->policy_version().has_value();
        const Status applied = (*core)->SetParameters(*message);
        if (!applied)
          spdlog::warn("parameters rejected: {}", applied.error().message());
        else if (first)
          spdlog::info("joined run {} at parameters version {}", run_id,
                       message->version);
      }
    }
    while ((*configurations)->Take(configuration_sample)) {
      const auto message = FromWire(configuration_sample);
      if (message && message->run_id == run_id &&
          message->status != ConfigurationMessage::Status::kRejected) {
        const Status applied = (*core)->SetConfiguration(*message);
        if (!applied)
          spdlog::warn("configuration rejected: {}", applied.error().message());
      }
    }
    while ((*assignments)->Take(assignment_sample)) {
      const auto message = FromWire(assignment_sample);
      if (message && message->run_id == run_id &&
          message->actor_id == *actor_id) {
        pending.push_back(*message);
      }
    }
    // Drop assignments older than what this actor holds; wait for newer
    // versions.
    while (!pending.empty() && (*core)->policy_version() &&
           pending.front().policy_version < *(*core)->policy_version()) {
      pending.pop_front();
    }
    update_status(pending.empty() ? "ready" : "simulating");
    if (!pending.empty() && (*core)->Ready(pending.front())) {
      const auto work_start = Clock::now();
      const Status ran = (*core)->Run(pending.front(), batch);
      const size_t assigned_episodes = pending.front().episode_ids.size();
      pending.pop_front();
      if (ran) {
        ToWire(batch, batch_sample);
        Status written = (*batches)->Write(batch_sample);
        while (!written && !ShutdownRequested())
          written = (*batches)->Write(batch_sample);
        transitions += batch.batch.size();
        episodes += assigned_episodes;
      } else {
        spdlog::warn("assignment failed: {}", ran.error().message());
      }
      busy_s +=
          std::chrono::duration<double>(Clock::now() - work_start).count();
      continue;
    }
    // Block on the assignment stream rather than spin: an idle actor costs
    // nothing.
    (*assignments)->WaitForData(50ms);
  }
  return 0;
}

}  // namespace
}  // namespace remps

int main(int argc, char** argv) { return remps::RunActor(argc, argv); }
