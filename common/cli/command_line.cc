#include "common/cli/command_line.h"

#include <arpa/inet.h>

#include <algorithm>
#include <cstdio>

#include "common/base/number_list.h"

namespace remps {
namespace {

// Every long flag of `app` and of its subcommands, with its dashes
// ("--config").
std::vector<std::string> LongFlags(const CLI::App& app) {
  std::vector<std::string> names;
  for (const CLI::Option* option : app.get_options()) {
    for (const std::string& name : option->get_lnames())
      names.push_back("--" + name);
  }
  for (const CLI::App* sub : app.get_subcommands({})) {
    for (std::string& name : LongFlags(*sub)) names.push_back(std::move(name));
  }
  return names;
}

// The first argument that looks like a long flag `app` does not know.
std::optional<std::string> UnknownFlag(const CLI::App& app,
                                       const std::vector<std::string>& args) {
  const std::vector<std::string> known = LongFlags(app);
  for (const std::string& arg : args) {
    if (arg == "--") break;
    if (arg.size() < 3 || arg.rfind("--", 0) != 0) continue;
    const std::string flag = arg.substr(0, arg.find('='));
    if (std::find(known.begin(), known.end(), flag) == known.end()) return flag;
  }
  return std::nullopt;
}

}  // namespace

std::string_view RempsVersion() {
  return REMPS_VERSION " (built for " REMPS_BUILD_ARCH ")";
}

void ConfigureApp(CLI::App& app) {
  app.option_defaults()->always_capture_default();
  app.set_version_flag("--version", std::string(RempsVersion()));
  app.get_formatter()->column_width(34);
}

Result<bool> ParseArgs(CLI::App& app, const std::vector<std::string>& args) {
  if (const auto unknown = UnknownFlag(app, args)) {
    const auto closest = ClosestName(*unknown, LongFlags(app));
    return InvalidArgumentError(
        "unknown flag " + *unknown +
        (closest ? "; did you mean " + *closest + "?" : std::string()));
  }
  std::vector<std::string> reversed(args.rbegin(), args.rend());
  try {
    app.parse(reversed);
  } catch (const CLI::CallForHelp&) {
    std::printf("%s", app.help().c_str());
    return false;
  } catch (const CLI::CallForVersion&) {
    std::printf("%s %s\n", app.get_name().c_str(), RempsVersion().data());
    return false;
  } catch (const CLI::ParseError& error) {
    return InvalidArgumentError(error.what());
  }
  return true;
}

std::optional<int> Parse(CLI::App& app, const std::vector<std::string>& args) {
  const Result<bool> parsed = ParseArgs(app, args);
  if (!parsed) {
    std::fprintf(stderr, "%s: %s (see --help)\n", app.get_name().c_str(),
                 parsed.error().message().c_str());
    return kExitUsage;
  }
  if (!*parsed) return kExitOk;
  return std::nullopt;
}

std::optional<int> Parse(CLI::App& app, int argc, const char* const* argv) {
  return Parse(app, std::vector<std::string>(argv + 1, argv + argc));
}

void AddBusFlags(CLI::App& app, BusFlags& flags, bool required) {
  app.add_option("--domain", flags.domain, "DDS domain id of the run")
      ->check(CLI::Range(0, 232))
      ->required(required);
  app.add_option("--profiles", flags.profiles,
                 "DDS XML profile file (deploy/dds/profiles.xml)")
      ->check(CLI::ExistingFile)
      ->required(required);
  app.add_option("--profile", flags.profile,
                 "participant profile: remps_shm (one machine) or remps_udp "
                 "(several, docs/operations.md)");
  app.add_option("--security", flags.security,
                 "DDS Security: the directory remps security init made (this "
                 "process takes its role's identity in it; docs/security.md)")
      ->check(CLI::ExistingDirectory);
  app.add_option("--peers", flags.peers,
                 "hosts (names or IPv4 addresses, comma-separated) to "
                 "announce this participant to: discovery without multicast "
                 "or a discovery server, as secured runs across machines "
                 "need (docs/operations.md)")
      ->delimiter(',');
  app.add_option("--discovery-server", flags.discovery_server,
                 "IPv4:PORT of a Fast DDS discovery server to be a client of "
                 "(as ROS_DISCOVERY_SERVER=IPv4:PORT does; unsecured runs "
                 "across machines, docs/operations.md)")
      ->check(DiscoveryServerProblem);
}

std::string DiscoveryServerProblem(const std::string& value) {
  const size_t colon = value.rfind(':');
  const std::optional<uint64_t> port =
      colon == std::string::npos ? std::nullopt
                                 : ParseUnsigned(value.substr(colon + 1));
  in_addr address{};
  if (colon == std::string::npos || !port || *port == 0 || *port > 65535 ||
      inet_pton(AF_INET, value.substr(0, colon).c_str(), &address) != 1)
    return "expected IPv4:PORT (a port from 1 to 65535), e.g. "
           "10.0.0.1:11811, got '" +
           value + "'";
  return "";
}

int GuardedMain(std::string_view program, int (*body)(int, char**), int argc,
                char** argv) {
  try {
    return body(argc, argv);
  } catch (const std::bad_alloc&) {
    std::fprintf(stderr, "%s: out of memory\n", program.data());
  } catch (const std::exception& e) {
    std::fprintf(stderr, "%s: internal error: %s\n", program.data(), e.what());
  } catch (...) {
    std::fprintf(stderr, "%s: internal error: an unknown exception\n",
                 program.data());
  }
  return kExitFailure;
}

void AddRoleFlags(CLI::App& app, RoleFlags& flags, bool required) {
  app.add_option("--config", flags.config, "experiment config (text format)")
      ->required()
      ->check(CLI::ExistingFile);
  app.add_option("--run-id", flags.run_id, "the run's id on the bus")
      ->required(required);
  AddBusFlags(app, flags.bus, required);
}

void AddLearnerTimeoutFlag(CLI::App& app, double& seconds) {
  app.add_option("--learner-timeout", seconds,
                 "exit when no learner of the run was heard of for this many "
                 "seconds")
      ->check(CLI::Range(0.1, 1e6));
}

}  // namespace remps
