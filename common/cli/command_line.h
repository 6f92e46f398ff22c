// Command-line parsing for every remps executable and `remps` subcommand, on
// CLI11: one parser, `--help` that lists every flag with its default, and
// usage errors that name the closest valid flag or command.
//
// Exit codes (every executable): 0 success or --help/--version, 2 bad usage
// or input, 1 a failure while running.

#ifndef REMPS_COMMON_CLI_COMMAND_LINE_H_
#define REMPS_COMMON_CLI_COMMAND_LINE_H_

#include <CLI/CLI.hpp>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "common/base/closest_name.h"
#include "common/base/status.h"

namespace remps {

inline constexpr int kExitOk = 0;
inline constexpr int kExitFailure = 1;
inline constexpr int kExitUsage = 2;

// The version `--version` prints, with the instruction set the build needs:
// "0.1.0 (built for x86-64-v4)".
std::string_view RempsVersion();

// An App whose --help shows defaults and which knows --version.
void ConfigureApp(CLI::App& app);

// Parses `args` (without the program name) with `app`. Returns nothing to go
// on, or the exit code to return at once: kExitOk after --help or --version
// (printed to stdout), kExitUsage after a usage error (printed to stderr with
// the command's name, and "did you mean --x?" for an unknown flag).
std::optional<int> Parse(CLI::App& app, const std::vector<std::string>& args);
// The same without printing usage errors: true to go on, false after --help
// or --version (printed), or the usage error (kInvalidArgument).
Result<bool> ParseArgs(CLI::App& app, const std::vector<std::string>& args);
std::optional<int> Parse(CLI::App& app, int argc, const char* const* argv);

// The flags that say where a run's processes meet: every role executable
// and `remps monitor` take them.
struct BusFlags {
  uint32_t domain = 0;
  std::string profiles;               // the DDS XML profile file
  std::string profile = "remps_shm";  // its participant profile
  // DDS Security: the directory `remps security init` made; empty: none.
  std::string security;
  // Hosts whose participants this one announces itself to (unicast discovery
  // without multicast or a discovery server, the way secured runs cross
  // machines); empty: the profile's discovery.
  std::vector<std::string> peers;
  // A Fast DDS discovery server (IP:PORT) to be a client of, as
  // ROS_DISCOVERY_SERVER does; empty: that variable, or the profile's
  // discovery.
  std::string discovery_server;
};
// Adds --domain and --profiles (required when `required`) and --profile.
void AddBusFlags(CLI::App& app, BusFlags& flags, bool required = true);

// The flags every role executable takes: the config, the run id and the bus.
struct RoleFlags {
  std::string config, run_id;
  BusFlags bus;
};
// Adds --config (always required) and --run-id and the bus flags (required
// when `required`).
void AddRoleFlags(CLI::App& app, RoleFlags& flags, bool required = true);
// Adds --learner-timeout (seconds) for the roles that wait for a learner.
void AddLearnerTimeoutFlag(CLI::App& app, double& seconds);

// Why `value` is not a discovery server's IPv4:PORT (an IPv4 address and a
// port from 1 to 65535), or "" when it is one.
std::string DiscoveryServerProblem(const std::string& value);

// Runs an executable's main so that no exception escapes it: one that does
// (a library's, or a bug's) becomes a clear last line on stderr and exit code
// kExitFailure instead of an abort.
int GuardedMain(std::string_view program, int (*body)(int, char**), int argc,
                char** argv);

}  // namespace remps

#endif  // REMPS_COMMON_CLI_COMMAND_LINE_H_
