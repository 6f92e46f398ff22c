// The REMPS optimisation step (thesis §4.2.1, eq. 4.7; spec §3): the
// KL-constrained reweighting of a sample set.
//
// Given rewards r_i with base probabilities p_i (uniform 1/N for samples; the
// exact d^{P,π} for exact REMPS), it minimises the dual
//     g(η) = η ε + η log Σ_i p_i exp(r_i / η)    (+ λ (η² + η⁻²) if
//     regularised)
// over x = 1/η, in log-sum-exp form with the maximum reward factored out and
// rewards scaled by their range, so that the result does not depend on the
// reward scale. The reweighted distribution is q_i ∝ p_i exp(r_i / η); its KL
// to p equals ε at the optimum unless ε exceeds the largest KL a reweighting
// can reach.
//
// Degenerate input has a defined answer: constant rewards (or a single sample)
// leave the weights at p with KL 0 and η = +inf; ε at or above the largest
// reachable KL puts all weight on the best samples. Non-finite rewards or ε ≤ 0
// are errors.

#ifndef REMPS_LEARNER_REMPS_DUAL_H_
#define REMPS_LEARNER_REMPS_DUAL_H_

#include <span>
#include <string>
#include <vector>

#include "common/base/status.h"

namespace remps {

struct DualOptions {
  double epsilon = 1e-3;
  double regularisation = 0.0;  // λ of λ (η² + η⁻²)
  // Warm start for x = 1/η; non-positive means x = 1/range(r).
  double initial_x = 0.0;
  double min_x = 1e-12;  // spec §3: x = 1/η ≥ 1e-12
};

struct DualSolution {
  double eta = 0;                    // +inf when no reweighting is possible
  double x = 0;                      // 1/η (0 when η = +inf)
  std::vector<double> weights;       // normalised: Σ weights = 1
  double primal = 0;                 // Σ q_i r_i: the reweighted mean reward
  double baseline_mean = 0;          // Σ p_i r_i: the unweighted mean reward
  double kl = 0;                     // Σ q_i log(q_i / p_i)
  double effective_sample_size = 0;  // 1 / Σ q_i²
  double dual_value = 0;
  int evaluations = 0;
  std::string description;
};

// `base_probabilities` may be empty (uniform). Fails on empty or non-finite
// input, on a size mismatch, on probabilities that are negative or do not sum
// to one, or on an ε that is not finite and positive.
Result<DualSolution> SolveDual(std::span<const double> rewards,
                               std::span<const double> base_probabilities,
                               const DualOptions& options);

}  // namespace remps

#endif  // REMPS_LEARNER_REMPS_DUAL_H_
