#include "deploy/cli/run_command.h"

#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <optional>
#include <sstream>
#include <thread>

#include "common/base/data_dir.h"
#include "common/base/file_io.h"
#include "common/cli/command_line.h"
#include "common/config/experiment_config.h"
#include "common/config/overrides.h"
#include "common/racing/track.h"
#include "common/registry/registry.h"
#include "common/transport/messages.h"
#include "configurator/configuration_policy.h"
#include "deploy/cli/launcher.h"
#include "deploy/monitoring/metrics_endpoint.h"
#include "learner/runner/memory_estimate.h"
#include "learner/runner/runner.h"
#include "learner/sampling/distributed_sampler.h"

namespace remps {

Result<config::ExperimentConfig> LoadConfigWithOverrides(
    const std::string& config_path, const std::vector<std::string>& overrides,
    std::optional<EnvSpec>* spec) {
  if (config_path.empty()) return InvalidArgumentError("missing CONFIG file");
  auto text = ReadRegularFile(config_path, kMaxConfigFileBytes, "config");
  if (!text && text.error().code() == ErrorCode::kNotFound) {
    // Relative paths are read from where the command runs.
    std::error_code ignored;
    return NotFoundError(
        text.error().message() + " (looked for in " +
        std::filesystem::current_path(ignored).string() +
        "; the shipped configs are in deploy/configs/ of the source tree and "
        "share/remps/configs/ of an installed package)");
  }
  if (!text) return std::unexpected(text.error());
  REMPS_ASSIGN_OR_RETURN(config::ExperimentConfig config,
                         ParseExperimentConfig(*text, config_path));
  for (const std::string& assignment : overrides) {
    REMPS_RETURN_IF_ERROR(ApplyOverride(assignment, config));
  }
  const Status valid = ValidateExperimentConfig(config);
  if (!valid) return std::unexpected(valid.error().WithContext(config_path));
  // What the configurator will check is checked here too, for every mode and
  // before any process starts.
  REMPS_ASSIGN_OR_RETURN(const auto probe,
                         MakeEnvironment(config.environment()));
  const auto rules = MakeConfigurationPolicy(config.configurator(),
                                             probe->spec().configuration_space);
  if (!rules) return std::unexpected(rules.error().WithContext(config_path));
  const Status fits = CheckRunFitsInMemory(config, probe->spec());
  if (!fits) return std::unexpected(fits.error().WithContext(config_path));
  if (spec != nullptr) *spec = probe->spec();
  // The learner may run elsewhere (another directory, a run directory's
  // copy of the config): a relative model path is fixed here.
  auto& env = *config.mutable_environment();
  if (env.has_racing() && NamesTrackFile(env.racing().track())) {
    env.mutable_racing()->set_track(
        std::filesystem::absolute(env.racing().track()).string());
  }
  if (env.has_registered()) {
    const EnvironmentRegistration* registration =
        FindRegisteredEnvironment(env.registered().name());
    auto& options = *env.mutable_registered()->mutable_options();
    for (const OptionSpec& option : registration->options) {
      auto value = options.find(option.name);
      if (!option.path || value == options.end()) continue;
      const std::string& v = value->second;
      if (v.find('/') != std::string::npos || v.ends_with(".py")) {
        value->second = std::filesystem::absolute(v).string();
      }
    }
  }
  if (!config.model().learned_model_path().empty()) {
    config.mutable_model()->set_learned_model_path(
        std::filesystem::absolute(config.model().learned_model_path())
            .string());
  }
  if (config.model().has_refit()) {
    for (std::string& path :
         *config.mutable_model()->mutable_refit()->mutable_initial_data()) {
      path = std::filesystem::absolute(path).string();
    }
  }
  return config;
}

// One worker per core: on this workload the learner sleeps while actors
// simulate and the actors sleep while it optimises.
ActorLayout DefaultActorLayout(unsigned cores) {
  const int workers = static_cast<int>(std::max(1u, cores));
  const int actors = std::min(workers, kDefaultActorProcesses);
  return {.actors = actors,
          .workers_per_actor = (workers + actors - 1) / actors};
}

int DefaultActors() {
  return DefaultActorLayout(std::thread::hardware_concurrency()).actors;
}

namespace {

struct RunFlags {
  std::string config, out, resume,
      profiles = (DataDir() / "dds" / "profiles.xml").string(),
      profile = "remps_shm";
  std::vector<std::string> overrides;
  std::optional<int> actors, workers_per_actor;
  std::optional<uint32_t> domain;
  std::string prometheus;
  std::string security;
};

void AddRunFlags(CLI::App& app, RunFlags& flags) {
  ConfigureApp(app);
  app.add_option("CONFIG", flags.config,
                 "experiment config (text format); with --resume, the run "
                 "directory's own config.txt when left out");
  app.add_option("--set", flags.overrides,
                 "override one field: --set field.path=value (repeatable, "
                 "applied in order)")
      ->take_all()
      ->expected(1)
      ->multi_option_policy(CLI::MultiOptionPolicy::TakeAll);
  auto* out = app.add_option("--out", flags.out,
                             "run directory (default runs/<config name>)");
  app.add_option("--resume", flags.resume,
                 "continue the run in this directory from its checkpoint")
      ->excludes(out);
  app.add_option("--actors", flags.actors,
                 "actor processes; 0 runs in-process (default: one rollout "
                 "worker per core, in at most " +
                     std::to_string(kDefaultActorProcesses) + " processes)")
      ->check(CLI::Range(0, kMaxActorProcesses));
  app.add_option("--workers-per-actor", flags.workers_per_actor,
                 "rollout workers (threads, each with its own environment) of "
                 "each actor process (default 1 with --actors, else as many "
                 "as make one per core)")
      ->check(CLI::Range(1, kMaxActorWorkers));
  app.add_option("--domain", flags.domain,
                 "DDS domain id (default: derived from the process id)")
      ->check(CLI::Range(0, 232));
  app.add_option("--profiles", flags.profiles, "DDS XML profile file")
      ->check(CLI::ExistingFile);
  app.add_option("--profile", flags.profile,
                 "participant profile: remps_shm or remps_udp")
      ->check([](const std::string& name) {
        return name.empty() ? std::string("must not be empty") : "";
      });
  app.add_option("--security", flags.security,
                 "DDS Security: the material remps security init made in this "
                 "directory (docs/security.md)")
      ->check(CLI::ExistingDirectory);
  app.add_option(
         "--prometheus", flags.prometheus,
         "export the run's metrics for Prometheus on ADDR:PORT "
         "(loopback unless ADDR says otherwise; port 0: any free one; "
         "the address is written to prometheus_targets/<run>.json beside "
         "the run directory)")
      ->check([](const std::string& text) {
        const auto address = ParseListenAddress(text);
        return address ? std::string() : address.error().message();
      });
}

}  // namespace

Result<RunCommand> ParseRunCommand(const std::vector<std::string>& args) {
  CLI::App app("Runs an experiment in-process or as a distributed run.",
               "remps run");
  RunFlags flags;
  AddRunFlags(app, flags);
  REMPS_ASSIGN_OR_RETURN(const bool go_on, ParseArgs(app, args));
  if (!go_on) return RunCommand{.help_shown = true};
  if (flags.config.empty()) {
    if (flags.resume.empty()) {
      return InvalidArgumentError(
          "CONFIG is required (or --resume RUN_DIR, which continues a run "
          "under the config it recorded)");
    }
    // A resume continues the run it finds, under the config it recorded.
    flags.config =
        (std::filesystem::path(flags.resume) / "config.txt").string();
  }
  std::optional<EnvSpec> spec;
  REMPS_ASSIGN_OR_RETURN(
      config::ExperimentConfig config,
      LoadConfigWithOverrides(flags.config, flags.overrides, &spec));
  RunCommand command{
      .config = config,
      .run_dir = !flags.resume.empty() ? std::filesystem::path(flags.resume)
                 : !flags.out.empty()
                     ? std::filesystem::path(flags.out)
                     : std::filesystem::path("runs") / config.name(),
      .domain_id =
          flags.domain.value_or(static_cast<uint32_t>(1 + ::getpid() % 200)),
      .profiles = flags.profiles,
      .actors = 0,
      .participant_profile = flags.profile,
      .resume = !flags.resume.empty(),
      .prometheus = flags.prometheus,
      .security_dir = flags.security.empty()
                          ? std::filesystem::path()
                          : std::filesystem::absolute(flags.security)};
  const ActorLayout layout =
      DefaultActorLayout(std::thread::hardware_concurrency());
  command.actors = flags.actors.value_or(layout.actors);
  command.workers_per_actor = flags.workers_per_actor.value_or(
      flags.actors ? 1 : layout.workers_per_actor);
  if (command.actors == 0 && flags.workers_per_actor) {
    return InvalidArgumentError(
        "--workers-per-actor sets the threads of actor processes; with "
        "--actors 0 the run is in-process and has none");
  }
  // Refused here, not after the learner has waited out its progress timeout
  // for batches it rejects.
  if (command.actors > 0)
    REMPS_RETURN_IF_ERROR(CheckTransitionsFitTheWire(*spec));
  if (!command.security_dir.empty() && command.actors == 0) {
    return InvalidArgumentError(
        "--security secures the processes of a distributed run; give "
        "--actors 1 or more");
  }
  if (!command.prometheus.empty() && command.actors == 0) {
    return InvalidArgumentError(
        "--prometheus exports what the processes of a distributed run report; "
        "give --actors 1 or more");
  }
  if (!command.prometheus.empty()) {
    const auto address = ParseListenAddress(command.prometheus);
    if (!address)
      return InvalidArgumentError("--prometheus: " + address.error().message());
  }
  return command;
}

int RunCommandMain(const std::vector<std::string>& args) {
  const auto command = ParseRunCommand(args);
  if (!command) {
    std::fprintf(stderr, "remps run: %s\n", command.error().message().c_str());
    return kExitUsage;
  }
  if (command->help_shown) return kExitOk;
  return ExecuteRunCommand(*command);
}

int ExecuteRunCommand(const RunCommand& command) {
  if (command.actors > 0) {
    return LaunchDistributedRun(
        {.config = command.config,
         .run_dir = command.run_dir,
         .actors = command.actors,
         .workers_per_actor = command.workers_per_actor,
         .domain_id = command.domain_id,
         .profiles = command.profiles,
         .participant_profile = command.participant_profile,
         .resume = command.resume,
         .prometheus = command.prometheus,
         .security_dir = command.security_dir});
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
    std::fprintf(stderr, "remps run: %s\n", outcome.error().message().c_str());
    return 1;
  }
  return 0;
}

}  // namespace remps
