#include "learner/refit/model_in_force.h"

namespace remps {
namespace {

// Keeps the model a prepared set was bound to alive across a Replace().
class PinnedPrepared final : public PreparedTransitions {
 public:
  PinnedPrepared(std::shared_ptr<const GaussianMlpModel> model,
                 std::unique_ptr<PreparedTransitions> prepared)
      : model_(std::move(model)), prepared_(std::move(prepared)) {}

  double LogDensityGradient(size_t i, std::span<const double> a,
                            std::span<const double> omega,
                            std::span<double> grad_omega) const override {
    return prepared_->LogDensityGradient(i, a, omega, grad_omega);
  }
  void LogDensityGradientBlock(size_t first, const SampleColumns& actions,
                               std::span<const double> omega,
                               std::span<double> log_density,
                               std::span<double> grad_omega) const override {
    prepared_->LogDensityGradientBlock(first, actions, omega, log_density,
                                       grad_omega);
  }

 private:
  std::shared_ptr<const GaussianMlpModel> model_;
  std::unique_ptr<PreparedTransitions> prepared_;
};

}  // namespace

std::unique_ptr<PreparedTransitions> ModelInForce::Prepare(
    std::span<const double> states, std::span<const double> next_states,
    size_t n) const {
  return std::make_unique<PinnedPrepared>(
      current_, current_->Prepare(states, next_states, n));
}

}  // namespace remps
