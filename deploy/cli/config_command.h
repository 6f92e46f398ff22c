// `remps config CONFIG [--set path=value]... [--out FILE]`: the config as a
// run would use it — the file with its overrides applied, checked as
// `remps run` checks it before anything starts (validity, the environment it
// makes, the configurator's rules, the memory estimate), with relative paths
// made absolute — printed in the text format, or written to FILE atomically.
// For launchers that start the roles themselves (deploy/slurm/remps.sbatch
// --set) and for checking a config without running it.

#ifndef REMPS_DEPLOY_CLI_CONFIG_COMMAND_H_
#define REMPS_DEPLOY_CLI_CONFIG_COMMAND_H_

#include <string>
#include <vector>

namespace remps {

int ConfigCommand(const std::vector<std::string>& args);

}  // namespace remps

#endif  // REMPS_DEPLOY_CLI_CONFIG_COMMAND_H_
