// The learned model a run with online refitting projects with: a
// TransitionModel that forwards to the model in force and takes a refitted one
// between iterations, so the algorithms hold it as they hold any model.
//
// Thread contract: Replace() only while no other thread uses the model (the
// runner calls it between sampling and the algorithm's step);
// PreparedTransitions bound before a Replace() keep the model they were
// prepared with alive.

#ifndef REMPS_LEARNER_REFIT_MODEL_IN_FORCE_H_
#define REMPS_LEARNER_REFIT_MODEL_IN_FORCE_H_

#include <memory>

#include "common/model/gaussian_mlp_model.h"

namespace remps {

class ModelInForce final : public TransitionModel {
 public:
  explicit ModelInForce(GaussianMlpModel model)
      : current_(std::make_shared<const GaussianMlpModel>(std::move(model))) {}

  const GaussianMlpModel& current() const { return *current_; }
  void Replace(GaussianMlpModel model) {
    current_ = std::make_shared<const GaussianMlpModel>(std::move(model));
  }

  int state_dim() const override { return current_->state_dim(); }
  int action_dim() const override { return current_->action_dim(); }
  int configuration_dim() const override {
    return current_->configuration_dim();
  }
  double LogDensity(std::span<const double> s, std::span<const double> a,
                    std::span<const double> s_next,
                    std::span<const double> omega) const override {
    return current_->LogDensity(s, a, s_next, omega);
  }
  double LogDensityGradient(std::span<const double> s,
                            std::span<const double> a,
                            std::span<const double> s_next,
                            std::span<const double> omega,
                            std::span<double> grad_omega) const override {
    return current_->LogDensityGradient(s, a, s_next, omega, grad_omega);
  }
  std::unique_ptr<PreparedTransitions> Prepare(
      std::span<const double> states, std::span<const double> next_states,
      size_t n) const override;

 private:
  std::shared_ptr<const GaussianMlpModel> current_;
};

}  // namespace remps

#endif  // REMPS_LEARNER_REFIT_MODEL_IN_FORCE_H_
