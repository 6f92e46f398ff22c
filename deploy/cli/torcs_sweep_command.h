// `remps torcs-sweep`: laps of real TORCS (Debian's `torcs`, a built-in robot,
// command-line races) as the car setup changes, as CSV on stdout — each setup
// parameter in turn over --values with the others at --omega, or --random N
// setups drawn uniformly from [0, 1]^7. Evaluations run --jobs at a time, each
// in a private directory (common/torcs/torcs_evaluator.h); a progress line per
// evaluation goes to stderr. A failed evaluation (TORCS crashed, stalled or
// ran past --timeout-ms) is a row with its error and no times, and the exit
// status is then 1.
//   kind,parameter,name,value,omega_0..omega_6,completed,time_s,best_lap_s,
//   top_speed_mps,damage,wall_s,error

#ifndef REMPS_DEPLOY_CLI_TORCS_SWEEP_COMMAND_H_
#define REMPS_DEPLOY_CLI_TORCS_SWEEP_COMMAND_H_

#include <string>
#include <vector>

namespace remps {

int TorcsSweepCommand(const std::vector<std::string>& args);

}  // namespace remps

#endif  // REMPS_DEPLOY_CLI_TORCS_SWEEP_COMMAND_H_
