#include "configurator/configuration_policy.h"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace remps {

ConfigurationMessage Decide(const ConfigurationPolicy& policy,
                            const ConfigurationMessage& proposal,
                            const std::vector<double>& current) {
  ConfigurationMessage applied{
      .run_id = proposal.run_id,
      .version = proposal.version,
      .omega = current,
      .outcome = ConfigurationMessage::Outcome::kRejected};
  const int dim = policy.space.dim();
  if (static_cast<int>(proposal.omega.size()) != dim) {
    applied.reason = "proposal has " + std::to_string(proposal.omega.size()) +
                     " values; the configuration space has " +
                     std::to_string(dim);
    return applied;
  }
  for (int i = 0; i < dim; ++i) {
    if (!std::isfinite(proposal.omega[i])) {
      applied.reason = "omega[" + std::to_string(i) + "] is not finite";
      return applied;
    }
  }
  std::ostringstream why;
  applied.omega = proposal.omega;
  for (int i = 0; i < dim; ++i) {
    double& w = applied.omega[i];
    const std::string& name = policy.space.names[i];
    if (i < static_cast<int>(policy.frozen.size()) && policy.frozen[i]) {
      if (w != current[i]) why << name << " is frozen; ";
      w = current[i];
      continue;
    }
    if (i < static_cast<int>(policy.max_change.size()) &&
        policy.max_change[i] > 0) {
      const double limited = std::clamp(w, current[i] - policy.max_change[i],
                                        current[i] + policy.max_change[i]);
      if (limited != w)
        why << name << " limited to a change of " << policy.max_change[i]
            << "; ";
      w = limited;
    }
    const double bounded =
        std::clamp(w, policy.space.low[i], policy.space.high[i]);
    if (bounded != w) why << name << " clipped to its bounds; ";
    w = bounded;
  }
  applied.reason = why.str();
  applied.outcome = applied.reason.empty()
                        ? ConfigurationMessage::Outcome::kApplied
                        : ConfigurationMessage::Outcome::kClipped;
  if (applied.reason.empty()) applied.reason = "applied as proposed";
  return applied;
}

Result<ConfigurationPolicy> MakeConfigurationPolicy(
    const config::ConfiguratorConfig& config, const ConfigurationSpace& space) {
  const int dim = space.dim();
  ConfigurationPolicy policy{.space = space};
  if (config.max_change_size() > 0) {
    if (config.max_change_size() != dim) {
      return InvalidArgumentError("configurator.max_change has " +
                                  std::to_string(config.max_change_size()) +
                                  " values; the configuration has " +
                                  std::to_string(dim));
    }
    policy.max_change.assign(config.max_change().begin(),
                             config.max_change().end());
  }
  if (config.frozen_size() > 0) policy.frozen.assign(dim, false);
  for (const uint32_t i : config.frozen()) {
    if (i >= static_cast<uint32_t>(dim)) {
      return OutOfRangeError("configurator.frozen names dimension " +
                             std::to_string(i) + "; the configuration has " +
                             std::to_string(dim));
    }
    policy.frozen[i] = true;
  }
  return policy;
}

}  // namespace remps
