// Builds the configured algorithm (idl/experiment.proto's AlgorithmConfig) for
// an environment, with the documented defaults. The projection model is the
// environment's exact model, or — for the thesis's published chain combination
// — the "k only in s1" variant (`mis_specified_chain_model`).

#ifndef REMPS_LEARNER_RUNNER_ALGORITHM_FACTORY_H_
#define REMPS_LEARNER_RUNNER_ALGORITHM_FACTORY_H_

#include <memory>

#include "common/cmdp/conf_mdp.h"
#include "common/policy/policy.h"
#include "experiment.pb.h"
#include "learner/algorithm/algorithm.h"

namespace remps {

Result<std::unique_ptr<Algorithm>> MakeAlgorithm(
    const config::ExperimentConfig& config, const EnvSpec& spec,
    const Policy& policy);

}  // namespace remps

#endif  // REMPS_LEARNER_RUNNER_ALGORITHM_FACTORY_H_
