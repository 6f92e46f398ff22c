// What a run will need in memory, estimated from its config before anything
// is allocated, against its limit: memory_limit_mib, or by default half of
// what this process may use (the machine's memory, or its cgroup's limit:
// Slurm's --mem, a container). A run that would be killed for memory is
// refused up front instead, naming the part that does not fit.

#ifndef REMPS_LEARNER_RUNNER_MEMORY_ESTIMATE_H_
#define REMPS_LEARNER_RUNNER_MEMORY_ESTIMATE_H_

#include "common/base/status.h"
#include "common/cmdp/conf_mdp.h"
#include "experiment.pb.h"

namespace remps {

// The parts, in bytes (long double: a hostile config's figures overflow any
// integer).
struct MemoryEstimate {
  // The sample set's columns, the batches or lanes that fill it, the
  // learner's per-sample work and an MLP policy's per-sample activations.
  long double sample_set = 0;
  long double policy_parameters = 0;  // how many θ has
  // θ, its gradients, the projection's L-BFGS history, a copy per sampler
  // thread.
  long double policy = 0;
  long double model = 0;  // a learned model with its refit's state
  long double total() const { return sample_set + policy + model; }
};

MemoryEstimate EstimateRunMemory(const config::ExperimentConfig& config,
                                 const EnvSpec& spec);

// Fails with kOutOfRange naming the need, its largest part and the limit
// (and where the limit comes from) when the estimate exceeds it.
Status CheckRunFitsInMemory(const config::ExperimentConfig& config,
                            const EnvSpec& spec);

}  // namespace remps

#endif  // REMPS_LEARNER_RUNNER_MEMORY_ESTIMATE_H_
