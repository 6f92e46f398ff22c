// `remps racing-sweep [--track NAME|FILE] [--parameter K|all]
//                     [--values V1,V2,...] [--omega W0,...,W6]`:
// how the car setup changes lap times. For each parameter K (0–6, thesis
// Table 5.5 order; default all) and each normalised value (default
// 0,0.1,…,1), the other parameters at --omega (default 0.5 each), prints the
// reference driver's best standing-start lap (common/racing/driver.h) as CSV:
//   parameter,name,value,completed,lap_time_s,grip
// An empty lap time means no aggression level finished the lap (the car spun
// or left the track).

#ifndef REMPS_DEPLOY_CLI_RACING_SWEEP_COMMAND_H_
#define REMPS_DEPLOY_CLI_RACING_SWEEP_COMMAND_H_

#include <string>
#include <vector>

namespace remps {

int RacingSweepCommand(const std::vector<std::string>& args);

}  // namespace remps

#endif  // REMPS_DEPLOY_CLI_RACING_SWEEP_COMMAND_H_
