// Builds the configured algorithm (idl/experiment.proto's AlgorithmConfig) for
// an environment, with the documented defaults. The projection model is the
// environment's exact model, or — for the thesis's published chain combination
// — the "k only in s1" variant (`mis_specified_chain_model`), or the learned
// model of model.learned_model_path.

#ifndef REMPS_LEARNER_RUNNER_ALGORITHM_FACTORY_H_
#define REMPS_LEARNER_RUNNER_ALGORITHM_FACTORY_H_

#include <memory>

#include "common/cmdp/conf_mdp.h"
#include "common/model/gaussian_mlp_model.h"
#include "common/policy/policy.h"
#include "experiment.pb.h"
#include "learner/algorithm/algorithm.h"

namespace remps {

// `learned`, when given, stands for the model of model.learned_model_path (a
// run that refits it passes the model in force).
Result<std::unique_ptr<Algorithm>> MakeAlgorithm(
    const config::ExperimentConfig& config, const EnvSpec& spec,
    const Policy& policy,
    std::shared_ptr<const TransitionModel> learned = nullptr);

// The model of model.learned_model_path; fails, naming the path, if it cannot
// be read or its dims differ from the environment's.
Result<GaussianMlpModel> LoadLearnedModel(
    const config::ExperimentConfig& config, const EnvSpec& spec);

}  // namespace remps

#endif  // REMPS_LEARNER_RUNNER_ALGORITHM_FACTORY_H_
