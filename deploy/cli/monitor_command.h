// `remps monitor [RUN_DIR] [--domain D --profiles XML] [--profile NAME]
//                [--run-id ID]
//                [--interval S] [--once] [--timeout S]`
// A live view of a running system (deploy/monitor_view.h), refreshed every
// --interval seconds (default 1) until SIGINT. RUN_DIR gives the bus of a run
// started by `remps run` (its bus.txt); otherwise --domain and --profiles do.
// --once prints one view as soon as the learner, the configurator and every
// actor the learner counts live were heard of and
// exits (0), or after --timeout seconds (default 10) with what was heard of —
// 1 if nothing was.
//
// `remps approve RUN_DIR [--reject REASON]`: the verdict on the configuration
// waiting for manual approval (configurator/approval_box.h).

#ifndef REMPS_DEPLOY_CLI_MONITOR_COMMAND_H_
#define REMPS_DEPLOY_CLI_MONITOR_COMMAND_H_

#include <string>
#include <vector>

namespace remps {

// Both return the process exit status (2 for bad usage).
int MonitorCommand(const std::vector<std::string>& args);
int ApproveCommand(const std::vector<std::string>& args);

}  // namespace remps

#endif  // REMPS_DEPLOY_CLI_MONITOR_COMMAND_H_
