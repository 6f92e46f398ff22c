// `remps run CONFIG [--set field.path=value]... [--out DIR | --resume DIR]
//  [--actors N] [--domain D] [--profiles XML] [--profile NAME]`: loads a
// text-format experiment config, applies the overrides in order, validates the
// result and runs it — with N actor processes (deploy/launcher.h; N defaults
// to the number of cores) or, with --actors 0, in-process
// (learner/runner/runner.h) — printing one progress line per iteration. The
// run directory defaults to runs/<config name>.

#ifndef REMPS_DEPLOY_CLI_RUN_COMMAND_H_
#define REMPS_DEPLOY_CLI_RUN_COMMAND_H_

#include <filesystem>
#include <string>
#include <vector>

#include "common/base/status.h"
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
// absolute. Errors name the file, the override or the field.
Result<config::ExperimentConfig> LoadConfigWithOverrides(
    const std::string& config_path, const std::vector<std::string>& overrides);

// The default number of actor processes: one per core.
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
