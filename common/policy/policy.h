// The policy interface π_θ(a|s): sampling, log-probabilities and their gradient
// in θ, with θ one flat vector (so that NLopt, Adam and the wire all see the
// same thing).
//
// A policy may keep scratch buffers (an MLP's activations), so an instance is
// not thread-safe: give each thread its own Clone(). Sample(), LogProb() and
// LogProbGradient() trust their input (sizes, finiteness): the rollout
// validates once; SetParams() validates what it is given.

#ifndef REMPS_COMMON_POLICY_POLICY_H_
#define REMPS_COMMON_POLICY_POLICY_H_

#include <memory>
#include <span>
#include <string>
#include <vector>

#include "common/base/random.h"
#include "common/base/status.h"
#include "common/cmdp/space.h"
#include "common/math/sample_columns.h"

namespace remps {

// Box constraints on θ (±inf where unconstrained), for projections that must
// keep θ in its domain (the chain policy's θ ∈ [0, 1]).
struct ParameterBounds {
  std::vector<double> low, high;
};

class Policy {
 public:
  virtual ~Policy() = default;

  virtual std::string name() const = 0;
  virtual int state_dim() const = 0;
  virtual int action_dim() const = 0;
  virtual int num_params() const = 0;
  virtual std::span<const double> params() const = 0;
  virtual ParameterBounds bounds() const = 0;

  // Fails (leaving θ unchanged) if θ has the wrong size, is not finite or is
  // outside its bounds.
  virtual Status SetParams(std::span<const double> theta) = 0;

  // Draws a ~ π(·|s) into `action`; returns log π(a|s).
  virtual double Sample(std::span<const double> state, Rng& rng,
                        std::span<double> action) const = 0;

  virtual double LogProb(std::span<const double> state,
                         std::span<const double> action) const = 0;

  // Returns log π(a|s) and writes ∇θ log π(a|s) into grad (num_params values).
  virtual double LogProbGradient(std::span<const double> state,
                                 std::span<const double> action,
                                 std::span<double> grad) const = 0;

  // For discrete actions {0, …, num_actions − 1}, the two halves of a mixture
  // over actions (the state-kernel projection): log π(a|s) for every a, and
  // grad += Σ_a coefficients[a] ∇θ log π(a|s) given those log_probs. The
  // defaults call LogProb() / LogProbGradient() per action; families that share
  // work across actions (a softmax) override them.
  virtual void AllActionLogProbs(std::span<const double> state,
                                 std::span<double> log_probs) const;
  virtual void AccumulateScore(std::span<const double> state,
                               std::span<const double> log_probs,
                               std::span<const double> coefficients,
                               std::span<double> grad) const;

  // ---- Batched evaluation over a block of n samples, for the projections.
  // States and actions come as columns (common/math/sample_columns.h).
  // Per-action values are action-major: entry a·n + j belongs to action a of
  // sample j, so that a loop over samples is contiguous. The defaults call the
  // per-sample methods above; families with a vectorised form override them,
  // and their results equal the per-sample ones to rounding.

  // log π(a_j|s_j) into log_probs[j] (n values), and
  // grad += Σ_j coefficients[j] ∇θ log π(a_j|s_j). Samples whose coefficient
  // is 0 add nothing to grad.
  virtual void LogProbGradientBlock(const SampleColumns& states,
                                    const SampleColumns& actions,
                                    std::span<const double> coefficients,
                                    std::span<double> log_probs,
                                    std::span<double> grad) const;
  // For discrete actions: log π(a|s_j) for every a into log_probs[a·n + j].
  virtual void AllActionLogProbsBlock(const SampleColumns& states,
                                      std::span<double> log_probs) const;
  // grad += Σ_j Σ_a coefficients[a·n + j] ∇θ log π(a|s_j), given the
  // log_probs of AllActionLogProbsBlock() on the same states.
  virtual void AccumulateScoreBlock(const SampleColumns& states,
                                    std::span<const double> log_probs,
                                    std::span<const double> coefficients,
                                    std::span<double> grad) const;
  // The same mixture scores sample by sample, unsummed: row j of `scores`
  // (n × num_params, column-major: entry k·n + j) is
  // Σ_a coefficients[a·n + j] ∇θ log π(a|s_j). For information matrices.
  virtual void ScoreRowsBlock(const SampleColumns& states,
                              std::span<const double> log_probs,
                              std::span<const double> coefficients,
                              std::span<double> scores) const;

  virtual std::unique_ptr<Policy> Clone() const = 0;
};

// The shared part of SetParams(): size, finiteness and bounds, naming θ's
// index.
Status ValidateParams(std::span<const double> theta,
                      const ParameterBounds& bounds);

}  // namespace remps

#endif  // REMPS_COMMON_POLICY_POLICY_H_
