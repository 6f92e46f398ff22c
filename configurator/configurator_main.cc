// remps-configurator: the only process that changes the environment
// configuration (configurator_role.h): it decides on each proposal of the
// learner, publishes what it applied and why, and appends every decision to
// RUN_DIR/configurations.csv — reloading that history on restart, so the
// configuration in force survives it. `remps-configurator --help` lists the
// flags.

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <optional>
#include <string_view>

#include "common/base/logging.h"
#include "common/base/process.h"
#include "common/cli/bus_file.h"
#include "common/cli/command_line.h"
#include "common/config/experiment_config.h"
#include "common/registry/registry.h"
#include "common/transport/dds/dds_bus.h"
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
  const auto omega = (*env)->configuration();
  // A secured join is watched (the handshake can lose key material,
  // docs/security.md) and made again on a new participant when it stalls, up
  // to kMaxJoins participants; the last one is not watched. The history file
  // carries every decision from one participant to the next, as across a
  // restart. REMPS_JOIN_HEAL=0 turns this off (the control of
  // deploy/bench/secured_starts.sh).
  constexpr int kMaxJoins = 5;
  const char* heal_setting = std::getenv("REMPS_JOIN_HEAL");
  const bool heal =
      !flags.bus.security.empty() &&
      !(heal_setting != nullptr && std::string_view(heal_setting) == "0");
  std::unique_ptr<Bus> bus;
  std::unique_ptr<ConfiguratorRole> role;
  for (int joins = 1;; ++joins) {
    auto history = ConfigurationHistory::Open(
        std::filesystem::path(flags.run_dir) / "configurations.csv");
    if (!history) return Fail(history.error().message(), kExitFailure);
    auto connected = ConnectDdsBus(bus_options);
    if (!connected) return Fail(connected.error().message(), kExitFailure);
    bus = std::move(*connected);
    // Any role's run directory is enough for `remps monitor RUN_DIR`, also
    // on a machine the learner does not share its directory with (the
    // history made the directory).
    if (joins == 1) {
      if (const Status written = WriteBusFile(
              flags.run_dir, BusAddressOf(flags.bus, flags.run_id));
          !written) {
        return Fail(written.error().message(), kExitFailure);
      }
    }
    auto made = ConfiguratorRole::Create(
        *bus, *policy, std::move(*history), ApprovalBox(flags.run_dir),
        {.run_id = flags.run_id,
         .initial_omega = {omega.begin(), omega.end()},
         .manual_approval = config->configurator().manual_approval(),
         .learner_silence_limit = std::chrono::milliseconds(
             static_cast<int64_t>(flags.learner_timeout_s * 1000)),
         .join_window = heal && joins < kMaxJoins
                            ? std::optional<std::chrono::milliseconds>(
                                  std::chrono::seconds(5))
                            : std::nullopt});
    if (!made) return Fail(made.error().message(), kExitFailure);
    role = std::move(*made);
    const Status ran = role->Run([] { return ShutdownRequested(); });
    if (!ran) {
      spdlog::error("{}", ran.error().message());
      return kExitFailure;
    }
    const std::optional<std::string> stalled = role->StalledJoin();
    if (!stalled || ShutdownRequested()) break;
    spdlog::warn(
        "the join stalled ({}); leaving and joining again on a new "
        "participant ({} of {}{})",
        *stalled, joins + 1, kMaxJoins,
        joins + 1 == kMaxJoins ? ", the last, not watched" : "");
    role.reset();  // before the bus, whose endpoints it holds
    bus.reset();
  }
  const auto reason = role->StopReason();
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
