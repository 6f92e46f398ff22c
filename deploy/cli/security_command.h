// `remps security init DIR --actors N [--protection encrypt|sign]` and
// `remps security add-actor DIR K`: the DDS Security material of secured runs
// (certificates, keys, governance, per-role permissions), made by
// share/remps/security/remps-security.sh with OpenSSL. docs/security.md says
// what it protects.

#ifndef REMPS_DEPLOY_CLI_SECURITY_COMMAND_H_
#define REMPS_DEPLOY_CLI_SECURITY_COMMAND_H_

#include <string>
#include <vector>

namespace remps {

int SecurityCommand(const std::vector<std::string>& args);

}  // namespace remps

#endif  // REMPS_DEPLOY_CLI_SECURITY_COMMAND_H_
