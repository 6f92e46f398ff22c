#include "common/model/transition_model.h"

#include <vector>

namespace remps {

void PreparedTransitions::LogDensityGradientBlock(
    size_t first, const SampleColumns& actions, std::span<const double> omega,
    std::span<double> log_density, std::span<double> grad_omega) const {
  const size_t n = log_density.size();
  if (n == 0) return;
  const size_t dw = grad_omega.size() / n;
  std::vector<double> one(dw), action(actions.dim);
  for (size_t j = 0; j < n; ++j) {
    for (int k = 0; k < actions.dim; ++k) action[k] = actions(j, k);
    log_density[j] = LogDensityGradient(first + j, action, omega, one);
    for (size_t k = 0; k < dw; ++k) grad_omega[k * n + j] = one[k];
  }
}

namespace {

// No precomputation: each evaluation calls the model with the sample's spans.
class UnpreparedTransitions final : public PreparedTransitions {
 public:
  UnpreparedTransitions(const TransitionModel& model,
                        std::span<const double> states,
                        std::span<const double> next_states)
      : model_(model), states_(states), next_states_(next_states) {}

  double LogDensityGradient(size_t i, std::span<const double> a,
                            std::span<const double> omega,
                            std::span<double> grad_omega) const override {
    const size_t d = static_cast<size_t>(model_.state_dim());
    return model_.LogDensityGradient(states_.subspan(i * d, d), a,
                                     next_states_.subspan(i * d, d), omega,
                                     grad_omega);
  }

 private:
  const TransitionModel& model_;
  std::span<const double> states_, next_states_;
};

}  // namespace

std::unique_ptr<PreparedTransitions> TransitionModel::Prepare(
    std::span<const double> states, std::span<const double> next_states,
    size_t) const {
  return std::make_unique<UnpreparedTransitions>(*this, states, next_states);
}

}  // namespace remps
