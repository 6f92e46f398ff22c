// The configurator's rules: the only place where a proposed configuration ω
// becomes an applied one. A proposal is checked against the configuration space
// — its size and finiteness (else rejected), its bounds and an optional maximum
// change per iteration (else clipped), frozen dimensions (kept) — and the
// decision says what was applied and why. Transport-free; the configurator
// process publishes the decisions.

#ifndef REMPS_CONFIGURATOR_CONFIGURATION_POLICY_H_
#define REMPS_CONFIGURATOR_CONFIGURATION_POLICY_H_

#include <vector>

#include "common/base/status.h"
#include "common/cmdp/space.h"
#include "common/transport/messages.h"
#include "experiment.pb.h"

namespace remps {

struct ConfigurationPolicy {
  ConfigurationSpace space;
  std::vector<double> max_change;  // per dimension; empty or ≤ 0: unlimited
  std::vector<bool> frozen;        // per dimension; empty: none
};

// The policy of `config` over `space`; fails naming the field if max_change
// has the wrong length or a frozen index is outside the space.
Result<ConfigurationPolicy> MakeConfigurationPolicy(
    const config::ConfiguratorConfig& config, const ConfigurationSpace& space);

// The applied configuration for `proposal`, given the configuration now in
// force.
ConfigurationMessage Decide(const ConfigurationPolicy& policy,
                            const ConfigurationMessage& proposal,
                            const std::vector<double>& current);

}  // namespace remps

#endif  // REMPS_CONFIGURATOR_CONFIGURATION_POLICY_H_
