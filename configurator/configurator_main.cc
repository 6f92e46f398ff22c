// remps-configurator: the only process that changes the environment
// configuration (configurator_role.h): it decides on each proposal of the
// learner, publishes what it applied and why, and appends every decision to
// RUN_DIR/configurations.csv — reloading that history on restart, so the
// configuration in force survives it. `remps-configurator --help` lists the
// flags.

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <optional>

#include "common/base/logging.h"
#include "common/base/process.h"
#include "common/cli/bus_file.h"
#include "common/cli/command_line.h"
#include "common/config/experiment_config.h"
#include "common/registry/registry.h"
#include "common/transport/dds/dds_bus.h"
#include "common/transport/rejoining_session.h"
#include "configurator/configurator_role.h"

namespace remps {
namespace {

struct ConfiguratorFlags : RoleFlags {
  std::string run_dir;
  double learner_timeout_s = kDefaultLearnerSilenceLimit.count();
};

void AddFlags(CLI::App& app, ConfiguratorFlags& flags) {
  ConfigureApp(app);
  AddRoleFlags(app, flags);
  app.add_option("--run-dir", flags.run_dir,
                 "the run directory (configurations.csv, approvals)")
      ->required();
  AddLearnerTimeoutFlag(app, flags.learner_timeout_s);
}

int Fail(const std::string& message, int code) {
  std::fprintf(stderr, "remps-configurator: %s\n", message.c_str());
  return code;
}

int RunConfigurator(int argc, char** argv) {
  // First of all: a SIGTERM during start-up must still end in a clean
  // shutdown.
  InstallShutdownHandlers();
  CLI::App app("Decides on a run's configurations.", "remps-configurator");
  ConfiguratorFlags flags;
  AddFlags(app, flags);
  if (const auto exit = Parse(app, argc, argv)) return *exit;
  const auto config = LoadExperimentConfig(flags.config);
  if (!config) return Fail(config.error().message(), kExitUsage);
  (void)InitLogging("remps-configurator", "info");
  const auto env = MakeEnvironment(config->environment());
  if (!env) return Fail(env.error().message(), kExitFailure);
  auto policy = MakeConfigurationPolicy(config->configurator(),
                                        (*env)->spec().configuration_space);
  if (!policy) return Fail(policy.error().message(), kExitUsage);
  const DdsBusOptions bus_options{
      .domain_id = flags.bus.domain,
      .profiles = flags.bus.profiles,
      .participant_profile = flags.bus.profile,
      .security_dir = flags.bus.security,
      .identity = "configurator",
      .peers = flags.bus.peers,
      .discovery_server = flags.bus.discovery_server};
  // The history made the run directory; any role's run directory is enough
  // for `remps monitor RUN_DIR`, also on a machine the learner does not share
  // its directory with.
  const std::filesystem::path history_path =
      std::filesystem::path(flags.run_dir) / "configurations.csv";
  auto history = ConfigurationHistory::Open(history_path);
  if (!history) return Fail(history.error().message(), kExitFailure);
  auto bus = ConnectDdsBus(bus_options);
  if (!bus) return Fail(bus.error().message(), kExitFailure);
  if (const Status written =
          WriteBusFile(flags.run_dir, BusAddressOf(flags.bus, flags.run_id));
      !written) {
    return Fail(written.error().message(), kExitFailure);
  }
  const auto omega = (*env)->configuration();
  // A secured join is watched (the handshake can lose key material,
  // docs/security.md) and made again on a new participant when it stalls; the
  // history file carries every decision from one participant to the next, as
  // across a restart.
  const bool heal = JoinHealingWanted(!flags.bus.security.empty());
  std::unique_ptr<Bus> first_bus = std::move(*bus);
  std::optional<ConfigurationHistory> first_history = std::move(*history);
  const auto outcome = RunRejoiningSession<ConfiguratorRole>(
      {.connect = [&]() -> Result<std::unique_ptr<Bus>> {
         if (first_bus) return std::move(first_bus);
         return ConnectDdsBus(bus_options);
       },
       .make_role = [&](Bus& on, bool watch_join)
           -> Result<std::unique_ptr<ConfiguratorRole>> {
         if (!first_history) {
           REMPS_ASSIGN_OR_RETURN(auto reopened,
                                  ConfigurationHistory::Open(history_path));
           first_history.emplace(std::move(reopened));
         }
         ConfigurationHistory role_history = std::move(*first_history);
         first_history.reset();
         return ConfiguratorRole::Create(
             on, *policy, std::move(role_history), ApprovalBox(flags.run_dir),
             {.run_id = flags.run_id,
              .initial_omega = {omega.begin(), omega.end()},
              .manual_approval = config->configurator().manual_approval(),
              .learner_silence_limit = std::chrono::milliseconds(
                  static_cast<int64_t>(flags.learner_timeout_s * 1000)),
              .join_window =
                  watch_join
                      ? std::optional<std::chrono::milliseconds>(kJoinWindow)
                      : std::nullopt});
       },
       .stop = [] { return ShutdownRequested(); },
       .max_joins = heal ? kMaxJoins : 1});
  if (!outcome) {
    spdlog::error("{}", outcome.error().message());
    return kExitFailure;
  }
  const std::optional<std::string>& reason = outcome->stop_reason;
  if (reason && reason->rfind("the run ended", 0) != 0) {
    spdlog::error("stopping: {}", *reason);
    return kExitFailure;
  }
  spdlog::info("stopping: {}", reason ? *reason : ShutdownReason());
  return kExitOk;
}

}  // namespace
}  // namespace remps

int main(int argc, char** argv) {
  return remps::GuardedMain("remps-configurator", remps::RunConfigurator, argc,
                            argv);
}
