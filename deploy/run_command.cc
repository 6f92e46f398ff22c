#include "deploy/run_command.h"

#include <unistd.h>

#include <cstdio>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <thread>

#include "common/config/experiment_config.h"
#include "common/config/overrides.h"
#include "common/racing/track.h"
#include "deploy/launcher.h"
#include "learner/runner/runner.h"

namespace remps {

namespace {

Result<uint64_t> ParseCount(const std::string& flag, const std::string& text,
                            uint64_t max) {
  try {
    size_t used = 0;
    const unsigned long long value = std::stoull(text, &used);
    if (used == text.size() && text.front() != '-' && value <= max)
      return value;
  } catch (const std::exception&) {
  }
  return InvalidArgumentError(flag + " expects an integer in [0, " +
                              std::to_string(max) + "], got '" + text + "'");
}

}  // namespace

Result<config::ExperimentConfig> LoadConfigWithOverrides(
    const std::string& config_path, const std::vector<std::string>& overrides) {
  if (config_path.empty()) return InvalidArgumentError("missing CONFIG file");
  std::ifstream in(config_path);
  if (!in) return IoError("cannot open config file '" + config_path + "'");
  std::ostringstream text;
  text << in.rdbuf();
  REMPS_ASSIGN_OR_RETURN(config::ExperimentConfig config,
                         ParseExperimentConfig(text.str(), config_path));
  for (const std::string& assignment : overrides) {
    REMPS_RETURN_IF_ERROR(ApplyOverride(assignment, config));
  }
  const Status valid = ValidateExperimentConfig(config);
  if (!valid) return std::unexpected(valid.error().WithContext(config_path));
  // The learner may run elsewhere (another directory, a run directory's
  // copy of the config): a relative model path is fixed here.
  auto& env = *config.mutable_environment();
  if (env.has_racing() && NamesTrackFile(env.racing().track())) {
    env.mutable_racing()->set_track(
        std::filesystem::absolute(env.racing().track()).string());
  }
  if (!config.model().learned_model_path().empty()) {
    config.mutable_model()->set_learned_model_path(
        std::filesystem::absolute(config.model().learned_model_path())
            .string());
  }
  return config;
}

// One actor per core: on this workload the learner sleeps while actors
// simulate and the actors sleep while it optimises.
int DefaultActors() {
  return static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
}

Result<RunCommand> ParseRunCommand(const std::vector<std::string>& args) {
  std::string config_path;
  std::vector<std::string> overrides;
  std::map<std::string, std::string>
      values;  // --out, --actors, --domain, --profiles
  const std::set<std::string> valued = {"--out",      "--actors",  "--domain",
                                        "--profiles", "--profile", "--resume"};
  for (size_t i = 0; i < args.size(); ++i) {
    std::string arg = args[i], value;
    const size_t equals = arg.find('=');
    const bool inline_value =
        arg.rfind("--", 0) == 0 && equals != std::string::npos;
    if (inline_value) {
      value = arg.substr(equals + 1);
      arg = arg.substr(0, equals);
    }
    if (arg == "--set" || valued.count(arg)) {
      if (!inline_value) {
        if (i + 1 == args.size())
          return InvalidArgumentError(arg + " needs a value");
        value = args[++i];
      }
      if (arg == "--set") {
        overrides.push_back(value);
      } else {
        values[arg] = value;
      }
    } else if (arg.rfind("--", 0) == 0) {
      return InvalidArgumentError(
          "unknown flag '" + arg +
          "' (use --set, --out, --resume, --actors, --domain, --profiles, "
          "--profile)");
    } else if (config_path.empty()) {
      config_path = arg;
    } else {
      return InvalidArgumentError("unexpected argument '" + arg +
                                  "': one CONFIG only");
    }
  }
  REMPS_ASSIGN_OR_RETURN(config::ExperimentConfig config,
                         LoadConfigWithOverrides(config_path, overrides));
  RunCommand command{
      .config = config,
      .run_dir = values.count("--out")
                     ? std::filesystem::path(values["--out"])
                     : std::filesystem::path("runs") / config.name(),
      .domain_id = static_cast<uint32_t>(1 + ::getpid() % 200),
      .profiles = values.count("--profiles")
                      ? std::filesystem::path(values["--profiles"])
                      : std::filesystem::path(REMPS_DDS_PROFILES),
      .actors = DefaultActors()};
  if (values.count("--resume")) {
    if (values.count("--out")) {
      return InvalidArgumentError(
          "--resume DIR continues DIR; do not give --out");
    }
    command.run_dir = values["--resume"];
    command.resume = true;
  }
  if (values.count("--actors")) {
    REMPS_ASSIGN_OR_RETURN(const uint64_t n,
                           ParseCount("--actors", values["--actors"], 256));
    command.actors = static_cast<int>(n);
  }
  if (values.count("--profile")) {
    if (values["--profile"].empty())
      return InvalidArgumentError("--profile needs a participant profile name");
    command.participant_profile = values["--profile"];
  }
  if (values.count("--domain")) {
    REMPS_ASSIGN_OR_RETURN(const uint64_t d,
                           ParseCount("--domain", values["--domain"], 232));
    command.domain_id = static_cast<uint32_t>(d);
  }
  return command;
}

int ExecuteRunCommand(const RunCommand& command) {
  if (command.actors > 0) {
    return LaunchDistributedRun(
        {.config = command.config,
         .run_dir = command.run_dir,
         .actors = command.actors,
         .domain_id = command.domain_id,
         .profiles = command.profiles,
         .participant_profile = command.participant_profile,
         .resume = command.resume});
  }
  std::printf("remps run: %s -> %s\n", command.config.name().c_str(),
              command.run_dir.c_str());
  std::fflush(stdout);
  const auto outcome =
      RunExperiment(command.config, {.run_dir = command.run_dir,
                                     .resume = command.resume,
                                     .progress = [](const std::string& line) {
                                       std::printf("%s\n", line.c_str());
                                       std::fflush(stdout);
                                     }});
  if (!outcome) {
    std::fprintf(stderr, "remps run: %s\n", outcome.error().ToString().c_str());
    return 1;
  }
  return 0;
}

}  // namespace remps
