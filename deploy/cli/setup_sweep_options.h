// The setup options the lap-time sweep commands share (`remps racing-sweep`,
// `remps torcs-sweep`): the setup the swept parameter varies around, and which
// parameters are swept. Errors name the flag and what was wrong.

#ifndef REMPS_DEPLOY_CLI_SETUP_SWEEP_OPTIONS_H_
#define REMPS_DEPLOY_CLI_SETUP_SWEEP_OPTIONS_H_

#include <string>
#include <vector>

#include "common/base/status.h"

namespace remps {

// `--omega`: `dims` numbers in [0, 1]; empty text means 0.5 each.
Result<std::vector<double>> ParseBaseSetup(const std::string& omega_text,
                                           int dims);

// `--parameter`: one index 0 … dims − 1 (a single digit) or "all".
Result<std::vector<int>> ParseSweptParameters(const std::string& which,
                                              int dims);

}  // namespace remps

#endif  // REMPS_DEPLOY_CLI_SETUP_SWEEP_OPTIONS_H_
