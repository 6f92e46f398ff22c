// remps-configurator: the only process that changes the environment
// configuration. It decides on each proposal of the learner
// (configuration_policy.h), publishes what it applied and why, and appends
// every decision to DIR/configurations.csv — reloading that history on restart,
// so the configuration in force survives it.
//
//   remps-configurator --config FILE --run-id ID --domain D --profiles XML
//   --run-dir DIR

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <optional>
#include <sstream>

#include "common/base/logging.h"
#include "common/base/process.h"
#include "common/config/experiment_config.h"
#include "common/registry/registry.h"
#include "common/transport/dds/conversions.h"
#include "common/transport/dds/dds_participant.h"
#include "common/transport/dds/remps_bus.h"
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

int RunConfigurator(int argc, char** argv) {
  // First of all: a SIGTERM during start-up must still end in a clean shutdown.
  InstallShutdownHandlers();
  const auto flags = ParseFlags(
      argc, argv, {"config", "run-id", "domain", "profiles", "run-dir"},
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
  const ConfigurationPolicy policy{.space = (*env)->spec().configuration_space};
  std::vector<double> current((*env)->configuration().begin(),
                              (*env)->configuration().end());
  const std::filesystem::path history =
      std::filesystem::path(flags->at("run-dir")) / "configurations.csv";
  std::filesystem::create_directories(history.parent_path());
  auto participant = DdsParticipant::Create(static_cast<uint32_t>(*domain),
                                            flags->at("profiles"),
                                            topics::kParticipantProfile);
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
  if (!proposals || !applied_writer) {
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
  wire::ConfigurationProposal sample;
  while (!ShutdownRequested()) {
    if (!(*proposals)->WaitForData(100ms)) continue;
    while ((*proposals)->Take(sample)) {
      const auto proposal = FromWire(sample);
      if (!proposal || proposal->run_id != run_id) continue;
      const ConfigurationMessage decision = Decide(policy, *proposal, current);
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
    }
  }
  return 0;
}

}  // namespace
}  // namespace remps

int main(int argc, char** argv) { return remps::RunConfigurator(argc, argv); }
