// The projections' log-likelihood terms over blocks of samples: the batched
// counterparts of the per-sample terms in projection.cc, which stay as the
// reference (ProjectionInput::evaluation). A block term evaluates ℓ_j for the
// samples of one block with one call into the policy and, per action, one
// into the model, on structure-of-arrays buffers, so there is no virtual call
// and no libm call per sample.
//
//   kernel  ℓ_j = log Σ_a π_θ(a|s_j) P_ω(s'_j|s_j, a)   (finite actions)
//   policy  ℓ_j = log π_θ(a_j|s_j)
//   model   ℓ_j = log P_ω(s'_j|s_j, a_j)
//
// Each writes ℓ_j into `values` and adds Σ_j coefficients[j] ∇ℓ_j into
// `accumulator` (θ first, then ω, as the projection lays z out). A sample
// with coefficient 0 adds nothing to the gradient; a kernel term that is not
// finite adds nothing either (its ℓ is still written), as in the per-sample
// terms.

#ifndef REMPS_LEARNER_REMPS_BATCHED_TERMS_H_
#define REMPS_LEARNER_REMPS_BATCHED_TERMS_H_

#include <Eigen/Core>
#include <cstddef>
#include <span>
#include <vector>

#include "common/model/transition_model.h"
#include "common/policy/policy.h"
#include "learner/remps/sample_set.h"

namespace remps {

// Samples per block: large enough that the MLPs' matrix products amortise
// their packing (2048 ran the racing projection 2.1× faster than 256), small
// enough that a block's buffers stay in the L2 cache.
inline constexpr size_t kProjectionBlockSize = 2048;

// Scratch of one thread's blocks.
struct BlockWorkspace {
  AlignedVector log_pi;          // num_actions × block (action-major)
  AlignedVector log_p;           // num_actions × block
  AlignedVector grad_omega;      // num_actions × dω × block
  AlignedVector actions;         // num_actions × block: action a
  AlignedVector responsibility;  // num_actions × block
};

BlockWorkspace MakeBlockWorkspace(int num_actions, int num_omega);

struct BlockRange {
  size_t first = 0, n = 0;
};

void KernelBlock(const WeightedSamples& samples,
                 const PreparedTransitions& model, const Policy& policy,
                 int num_actions, BlockRange block,
                 std::span<const double> omega,
                 std::span<const double> coefficients, BlockWorkspace& w,
                 std::span<double> values, std::span<double> accumulator);

// Per-sample gradients of one block, for the identifiability test's
// information matrices: row j of `kernel` (n × (θ, ω)) is ∇ℓ_j of the kernel
// term, row j of `joint` is (∇θ log π(a_j|s_j), ∇ω log P(s'_j|s_j, a_j)).
// A kernel term that is not finite has a zero row, as in the per-sample
// terms.
void KernelGradientRows(const WeightedSamples& samples,
                        const PreparedTransitions& model, const Policy& policy,
                        int num_actions, BlockRange block,
                        std::span<const double> omega, BlockWorkspace& w,
                        Eigen::MatrixXd& kernel, Eigen::MatrixXd& joint);

void PolicyBlock(const WeightedSamples& samples, const Policy& policy,
                 BlockRange block, std::span<const double> coefficients,
                 std::span<double> values, std::span<double> accumulator);

void ModelBlock(const WeightedSamples& samples,
                const PreparedTransitions& model, BlockRange block,
                std::span<const double> omega,
                std::span<const double> coefficients, BlockWorkspace& w,
                std::span<double> values, std::span<double> accumulator);

}  // namespace remps

#endif  // REMPS_LEARNER_REMPS_BATCHED_TERMS_H_
