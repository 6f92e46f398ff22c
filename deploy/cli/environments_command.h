// `remps environments`: the environments this build knows by name
// (common/environment_registry), each with its summary, its declared
// parameters (default and range) and options, and whether it has an exact
// model — what a config's `environment { registered { ... } }` may say.

#ifndef REMPS_DEPLOY_CLI_ENVIRONMENTS_COMMAND_H_
#define REMPS_DEPLOY_CLI_ENVIRONMENTS_COMMAND_H_

#include <string>
#include <vector>

namespace remps {

// The listing, one block per registered environment, sorted by name.
std::string DescribeEnvironments();

int EnvironmentsCommand(const std::vector<std::string>& args);

}  // namespace remps

#endif  // REMPS_DEPLOY_CLI_ENVIRONMENTS_COMMAND_H_
