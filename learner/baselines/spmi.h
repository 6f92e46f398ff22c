// Safe Policy Model Iteration and its variants (thesis §3.1.4–3.1.5, Metelli et
// al. 2018) for finite CMDPs with known models whose policy and model are
// affine in (θ, ω) over their boxes — every policy a convex combination of the
// box-corner policies, every model one of the corner models (the chain). Each
// step picks target corners π̄ and P̄ with the largest relative advantages and
// moves
//     θ' = α θ̄ + (1 − α) θ,   ω' = β ω̄ + (1 − β) ω
// with (α, β) maximising the lower bound on the discounted performance
// improvement
//     B(α, β) = (α 𝔸_π̄ + β 𝔸_P̄)/(1 − γ) − γ Δq D(α, β) / (2 (1 − γ)²),
//     D(α, β) = α² D∞π DEπ + αβ (D∞π DEP + D∞P DEπ) + γ β² D∞P DEP.
// This D reduces to the step sizes of the thesis's SPI and SMI (Algorithms 3–4)
// when β = 0 or α = 0, and to the dissimilarity of SPMI-sup (eq. 3.22) when D_E
// is bounded by D∞; it is the decoupled bound (eq. 3.19) written for these
// mixtures.
//
// Variants: SPMI (joint α, β), SPMI-sup (D_E replaced by D∞), SPMI-alt (policy
// and model steps alternate), SPI-SMI (policy steps until they stop moving θ,
// then model steps), SMI-SPI (model first). A step whose best bound is not
// positive changes nothing.

#ifndef REMPS_LEARNER_BASELINES_SPMI_H_
#define REMPS_LEARNER_BASELINES_SPMI_H_

#include <memory>

#include "common/cmdp/conf_mdp.h"
#include "common/cmdp/finite_cmdp.h"
#include "common/policy/policy.h"
#include "learner/algorithm/algorithm.h"

namespace remps {

enum class SpmiVariant { kSpmi, kSpmiSup, kSpmiAlt, kSpiSmi, kSmiSpi };

struct SpmiOptions {
  SpmiVariant variant = SpmiVariant::kSpmi;
  double discount = 0.99;
};

// The bound terms of one step, for tests and diagnostics.
struct SpmiStep {
  double alpha = 0, beta = 0;
  double bound =
      0;  // B(α, β): guaranteed improvement of the discounted performance
  std::vector<double> theta, omega;
};

class SpmiAlgorithm final : public Algorithm {
 public:
  // Fails unless θ and ω are one-dimensional boxes with finite bounds and the
  // policy and the model are affine in them (checked at the midpoints).
  static Result<std::unique_ptr<SpmiAlgorithm>> Create(
      const SpmiOptions& options, std::unique_ptr<Policy> policy,
      FiniteCmdpFamily family, EnvSpec spec);

  std::string name() const override;
  bool uses_samples() const override { return false; }
  Result<IterationResult> Step(const IterationContext& context) override;
  void SaveState(state::Checkpoint& checkpoint) const override;
  Status RestoreState(const state::Checkpoint& checkpoint) override;

  // The step from (θ, ω) with the policy (P) or the model (M) update allowed.
  Result<SpmiStep> BoundStep(double theta, double omega, bool allow_policy,
                             bool allow_model);

 private:
  SpmiAlgorithm(const SpmiOptions& options, std::unique_ptr<Policy> policy,
                FiniteCmdpFamily family, EnvSpec spec);

  SpmiOptions options_;
  std::unique_ptr<Policy> policy_;
  FiniteCmdpFamily family_;
  EnvSpec spec_;
  bool second_phase_ =
      false;  // SPI-SMI / SMI-SPI: the first phase has converged
};

// Discounted performance J_μ = μ₀ᵀ v of a finite CMDP under a tabular policy.
Result<double> DiscountedPerformance(const FiniteCmdp& cmdp,
                                     const TabularPolicy& policy, double gamma);

}  // namespace remps

#endif  // REMPS_LEARNER_BASELINES_SPMI_H_
