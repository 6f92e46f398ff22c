// The exact transition model of the chain (common/cmdp/chain.h) as a
// TransitionModel: log P_ω(s'|s, a) from the chain's table, with its derivative
// in ω. Built from a ChainParams, so the consistent model and the "k only in
// s1" variant are both available (projecting with the variant while sampling
// from the default chain is the thesis's mis-specified combination).

#ifndef REMPS_COMMON_MODEL_CHAIN_MODEL_H_
#define REMPS_COMMON_MODEL_CHAIN_MODEL_H_

#include "common/cmdp/chain.h"
#include "common/model/transition_model.h"

namespace remps {

class ChainTransitionModel final : public TransitionModel {
 public:
  // Precondition: params.Validate() succeeded.
  explicit ChainTransitionModel(const ChainParams& params) : params_(params) {}

  int state_dim() const override { return kChainStates; }
  int action_dim() const override { return 1; }
  int configuration_dim() const override { return 1; }

  double LogDensity(std::span<const double> s, std::span<const double> a,
                    std::span<const double> s_next,
                    std::span<const double> omega) const override;
  double LogDensityGradient(std::span<const double> s,
                            std::span<const double> a,
                            std::span<const double> s_next,
                            std::span<const double> omega,
                            std::span<double> grad_omega) const override;

 private:
  ChainParams params_;
};

}  // namespace remps

#endif  // REMPS_COMMON_MODEL_CHAIN_MODEL_H_
