// `remps scr-server [--port P] [--host H] [--track NAME|FILE] [--max-steps N]
// [--seed S]`: serves the project's racing simulator over the SCR protocol of
// TORCS on the loopback interface (common/scr/scr_server.h), so that a config
// with `environment { scr { port: P } }` drives it as it would a patched TORCS.
// Runs until SIGINT or SIGTERM, with a line of counts every 10 s.

#ifndef REMPS_DEPLOY_CLI_SCR_SERVER_COMMAND_H_
#define REMPS_DEPLOY_CLI_SCR_SERVER_COMMAND_H_

#include <string>
#include <vector>

namespace remps {

int ScrServerCommand(const std::vector<std::string>& args);

}  // namespace remps

#endif  // REMPS_DEPLOY_CLI_SCR_SERVER_COMMAND_H_
