// remps-configurator: the only process that changes the environment
// configuration. It decides on each proposal of the learner
// (configuration_policy.h), publishes what it applied and why, and appends
// every decision to DIR/configurations.csv — reloading that history on restart,
// so the configuration in force survives it.
//
//   remps-configurator --config FILE --run-id ID --domain D --profiles XML
//   --run-dir DIR [--profile NAME]

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <optional>
#include <sstream>
#include <thread>

#include "common/base/logging.h"
#include "common/base/process.h"
#include "common/config/experiment_config.h"
#include "common/registry/registry.h"
#include "common/transport/dds/conversions.h"
#include "common/transport/dds/dds_participant.h"
#include "common/transport/dds/remps_bus.h"
#include "configurator/approval_box.h"
#include "configurator/configuration_policy.h"
#include "remps_topicsPubSubTypes.h"

namespace remps {
namespace {

using namespace std::chrono_literals;

std::string StatusName(ConfigurationMessage::Status status) {
  switch (status) {
    case ConfigurationMessage::Status::kProposed:
      return "proposed";
    case ConfigurationMessage::Status::kApplied:
      return "applied";
    case ConfigurationMessage::Status::kAppliedClipped:
      return "clipped";
    case ConfigurationMessage::Status::kRejected:
      return "rejected";
  }
  return "?";
}

// The last applied configuration of a previous life of this configurator, if
// any.
std::optional<ConfigurationMessage> LastApplied(
    const std::filesystem::path& history, const std::string& run_id) {
  std::ifstream in(history);
  std::optional<ConfigurationMessage> last;
  for (std::string line; std::getline(in, line);) {
    std::stringstream row(line);
    std::string version, status, omega;
    if (!std::getline(row, version, ',') || !std::getline(row, status, ',') ||
        !std::getline(row, omega, ',') || version == "version" ||
        status == "rejected") {
      continue;
    }
    ConfigurationMessage m{.run_id = run_id,
                           .status = ConfigurationMessage::Status::kApplied};
    try {
      m.version = std::stoull(version);
      std::stringstream values(omega);
      for (std::string v; std::getline(values, v, ' ');) {
        if (!v.empty()) m.omega.push_back(std::stod(v));
      }
    } catch (const std::exception&) {
      continue;  // a torn last line after a crash
    }
    last = m;
  }
  return last;
}

// Writes `decision` for an operator and waits for the verdict, publishing the
// wait as status; nothing if the process is shutting down.
template <typename PublishStatus>
std::optional<ApprovalVerdict> AwaitVerdict(
    const ApprovalBox& approvals, const ConfigurationMessage& decision,
    const PublishStatus& publish_status) {
  const Status requested = approvals.Request(decision);
  if (!requested) spdlog::error("{}", requested.error().message());
  spdlog::info("configuration version {} waits for approval (remps approve)",
               decision.version);
  const std::string waiting =
      "waiting for approval of version " + std::to_string(decision.version);
  while (!ShutdownRequested()) {
    if (auto verdict = approvals.Verdict(decision.version)) {
      approvals.Clear();
      return verdict;
    }
    publish_status(waiting);
    std::this_thread::sleep_for(200ms);  // polling a file the operator writes
  }
  return std::nullopt;
}

int RunConfigurator(int argc, char** argv) {
  // First of all: a SIGTERM during start-up must still end in a clean shutdown.
  InstallShutdownHandlers();
  const auto flags = ParseFlags(
      argc, argv,
      {"config", "run-id", "domain", "profiles", "run-dir", "profile"},
      {"config", "run-id", "domain", "profiles", "run-dir"});
  if (!flags) {
    std::fprintf(stderr, "remps-configurator: %s\n",
                 flags.error().message().c_str());
    return 2;
  }
  const auto domain = FlagAsUnsigned(*flags, "domain");
  const auto config = LoadExperimentConfig(flags->at("config"));
  if (!domain || !config) {
    std::fprintf(stderr, "remps-configurator: %s\n",
                 (!domain ? domain.error() : config.error()).message().c_str());
    return 2;
  }
  (void)InitLogging("remps-configurator", "info");
  const std::string run_id = flags->at("run-id");
  auto env = MakeEnvironment(config->environment());
  if (!env) {
    spdlog::error("{}", env.error().ToString());
    return 1;
  }
  const auto policy = MakeConfigurationPolicy(
      config->configurator(), (*env)->spec().configuration_space);
  if (!policy) {
    spdlog::error("{}", policy.error().ToString());
    return 2;
  }
  const bool manual = config->configurator().manual_approval();
  std::vector<double> current((*env)->configuration().begin(),
                              (*env)->configuration().end());
  const std::filesystem::path history =
      std::filesystem::path(flags->at("run-dir")) / "configurations.csv";
  std::filesystem::create_directories(history.parent_path());
  auto participant = DdsParticipant::Create(
      static_cast<uint32_t>(*domain), flags->at("profiles"),
      flags->count("profile") ? flags->at("profile")
                              : topics::kParticipantProfile);
  if (!participant) {
    spdlog::error("{}", participant.error().ToString());
    return 1;
  }
  auto proposals = (*participant)
                       ->CreateReader<wire::ConfigurationProposalPubSubType>(
                           topics::kProposals, topics::kLatestProfile);
  auto applied_writer =
      (*participant)
          ->CreateWriter<wire::AppliedConfigurationPubSubType>(
              topics::kConfigurations, topics::kLatestProfile);
  auto status_writer = (*participant)
                           ->CreateWriter<wire::ProcessStatusPubSubType>(
                               topics::kStatus, topics::kCommandProfile);
  if (!proposals || !applied_writer || !status_writer) {
    spdlog::error("cannot create the configurator's dds endpoints");
    return 1;
  }
  std::optional<uint64_t> last_version;
  if (const auto previous = LastApplied(history, run_id)) {
    current = previous->omega;
    last_version = previous->version;
    wire::AppliedConfiguration sample;
    ToWire(*previous, sample);
    (void)(*applied_writer)->Write(sample);
    spdlog::info("restored configuration version {} from {}", previous->version,
                 history.string());
  }
  const bool new_history = !std::filesystem::exists(history);
  std::ofstream log(history, std::ios::app);
  if (new_history) log << "version,status,omega,reason\n" << std::flush;
  const ApprovalBox approvals(flags->at("run-dir"));
  std::string last_decision = "no proposal yet";
  auto last_status = std::chrono::steady_clock::now() - 1s;
  // Status is advisory: a failed write never stops the configurator.
  const auto publish_status = [&](const std::string& message) {
    wire::ProcessStatus out;
    ToWire(StatusMessage{.run_id = run_id,
                         .role = StatusMessage::Role::kConfigurator,
                         .iteration = last_version.value_or(0),
                         .configuration_version = last_version.value_or(0),
                         .message = message},
           out);
    (void)(*status_writer)->Write(out);
    last_status = std::chrono::steady_clock::now();
  };
  wire::ConfigurationProposal sample;
  while (!ShutdownRequested()) {
    if (std::chrono::steady_clock::now() - last_status > 500ms)
      publish_status(last_decision);
    // Take whatever is there whether or not the wait saw it arrive: a proposal
    // delivered while this process was starting (a restart) raises no new
    // notification.
    (*proposals)->WaitForData(100ms);
    while ((*proposals)->Take(sample)) {
      const auto proposal = FromWire(sample);
      if (!proposal || proposal->run_id != run_id) continue;
      ConfigurationMessage decision = Decide(*policy, *proposal, current);
      if (manual &&
          decision.status != ConfigurationMessage::Status::kRejected) {
        const auto verdict = AwaitVerdict(approvals, decision, publish_status);
        if (!verdict) break;  // shutting down
        if (!verdict->approved) {
          decision.status = ConfigurationMessage::Status::kRejected;
          decision.omega = current;
          decision.reason = "rejected by the operator: " + verdict->reason;
        }
      }
      if (decision.status != ConfigurationMessage::Status::kRejected)
        current = decision.omega;
      last_version = decision.version;
      std::ostringstream omega;
      for (size_t i = 0; i < decision.omega.size(); ++i) {
        omega << (i ? " " : "") << std::setprecision(17) << decision.omega[i];
      }
      log << decision.version << "," << StatusName(decision.status) << ","
          << omega.str() << "," << decision.reason << "\n"
          << std::flush;
      wire::AppliedConfiguration out;
      ToWire(decision, out);
      Status written = (*applied_writer)->Write(out);
      if (!written) spdlog::warn("{}", written.error().message());
      last_decision = StatusName(decision.status) + " version " +
                      std::to_string(decision.version) + ": " + decision.reason;
      publish_status(last_decision);
    }
  }
  return 0;
}

}  // namespace
}  // namespace remps

int main(int argc, char** argv) { return remps::RunConfigurator(argc, argv); }
