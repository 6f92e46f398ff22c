// `remps run CONFIG [--set field.path=value]... [--out DIR | --resume DIR]
//  [--actors N] [--workers-per-actor W] [--domain D] [--profiles XML]
//  [--profile NAME]`: loads a text-format experiment config, applies the
// overrides in order, validates the result and runs it — with N actor
// processes of W rollout workers each (deploy/launcher.h; by default one
// worker per core, DefaultActorLayout()) or, with --actors 0, in-process
// (learner/runner/runner.h) — printing one progress line per iteration. The
// run directory defaults to runs/<config name>.

#ifndef REMPS_DEPLOY_CLI_RUN_COMMAND_H_
#define REMPS_DEPLOY_CLI_RUN_COMMAND_H_

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "common/base/status.h"
#include "common/cmdp/conf_mdp.h"
#include "experiment.pb.h"

namespace remps {

struct RunCommand {
  config::ExperimentConfig config;  // overrides applied, validated
  std::filesystem::path run_dir;
  uint32_t domain_id = 0;          // DDS domain of a distributed run
  std::filesystem::path profiles;  // DDS XML profiles of a distributed run
  // 0 (--actors 0): in-process; N: learner, configurator, N actors. Default:
  // the number of cores.
  int actors = 1;
  int workers_per_actor = 1;  // rollout workers (threads) of each actor
  std::string participant_profile = "remps_shm";  // --profile
  bool resume = false;  // --resume DIR: continue the run in DIR
  // --prometheus ADDR:PORT: export the run's metrics (remps monitor).
  std::string prometheus;
  // --security DIR: DDS Security with that material (remps security init).
  std::filesystem::path security_dir;
  bool help_shown = false;  // --help or --version: nothing to run
};

// Reads a text-format config, applies `overrides` ("field.path=value") in
// order and validates the result; a relative model.learned_model_path is made
// absolute. Errors name the file, the override or the field. The environment
// is made once to check the config against it; with `spec`, its spec is kept
// there for the caller's own checks.
Result<config::ExperimentConfig> LoadConfigWithOverrides(
    const std::string& config_path, const std::vector<std::string>& overrides,
    std::optional<EnvSpec>* spec = nullptr);

// How a run's rollout workers are spread over actor processes.
struct ActorLayout {
  int actors = 1;
  int workers_per_actor = 1;
};

// The most actor processes a run starts on one host by default. Fast DDS 2.9
// scales worst in participants per host (discovery among them, shared-memory
// ports and their locks: docs/performance.md, "Scale"), not in threads, so a
// bigger host gets more workers per process rather than more processes.
inline constexpr int kDefaultActorProcesses = 8;

// The default for a host of `cores` cores: one rollout worker per core, in
// at most kDefaultActorProcesses processes of equal size (the total rounded
// up to a multiple of the processes).
ActorLayout DefaultActorLayout(unsigned cores);

// The default number of actor processes (DefaultActorLayout's, for this host).
int DefaultActors();

// Parses the arguments after `run`. Errors name the flag, the file or the
// field.
Result<RunCommand> ParseRunCommand(const std::vector<std::string>& args);

// Runs it; returns the process exit status (0 ok, 1 failure while running).
int ExecuteRunCommand(const RunCommand& command);

// `remps run ARGS`: parses, then runs; the process exit status.
int RunCommandMain(const std::vector<std::string>& args);

}  // namespace remps

#endif  // REMPS_DEPLOY_CLI_RUN_COMMAND_H_
