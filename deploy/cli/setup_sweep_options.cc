#include "deploy/cli/setup_sweep_options.h"

#include "common/base/number_list.h"

namespace remps {

Result<std::vector<double>> ParseBaseSetup(const std::string& omega_text,
                                           int dims) {
  if (omega_text.empty()) return std::vector<double>(dims, 0.5);
  REMPS_ASSIGN_OR_RETURN(auto omega,
                         ParseUnitIntervalList("--omega", omega_text));
  if (static_cast<int>(omega.size()) != dims) {
    return InvalidArgumentError("--omega needs " + std::to_string(dims) +
                                " values");
  }
  return omega;
}

Result<std::vector<int>> ParseSweptParameters(const std::string& which,
                                              int dims) {
  std::vector<int> parameters;
  if (which == "all") {
    for (int k = 0; k < dims; ++k) parameters.push_back(k);
  } else if (which.size() == 1 && which[0] >= '0' && which[0] < '0' + dims) {
    parameters.push_back(which[0] - '0');
  } else {
    return InvalidArgumentError("--parameter expects 0–" +
                                std::to_string(dims - 1) + " or all, got '" +
                                which + "'");
  }
  return parameters;
}

}  // namespace remps
