// Parametric transition models P_ω(s'|s, a): what the REMPS projections
// maximise a weighted likelihood of. An exact model (the environment's own
// density) and a learned one implement the same interface, so the projection
// code cannot tell them apart.
//
// States and actions are flat spans in the environment's representation
// (one-hot states and integer-valued discrete actions are plain doubles). For
// discrete states the "density" is a probability. Methods are const and keep no
// scratch state, so one model may be shared by several threads.

#ifndef REMPS_COMMON_MODEL_TRANSITION_MODEL_H_
#define REMPS_COMMON_MODEL_TRANSITION_MODEL_H_

#include <cstddef>
#include <memory>
#include <span>

#include "common/math/sample_columns.h"

namespace remps {

// A sample set bound to a model, with the per-sample quantities that do not
// depend on ω computed once, for callers that evaluate the same samples many
// times (a projection runs tens of evaluations over 10⁵ samples). Sample i may
// be evaluated under any action, which the state-kernel projection needs. Const
// and thread-compatible.
class PreparedTransitions {
 public:
  virtual ~PreparedTransitions() = default;

  // log P_ω(s'_i|s_i, a), with ∂/∂ω written into grad_omega.
  virtual double LogDensityGradient(size_t i, std::span<const double> a,
                                    std::span<const double> omega,
                                    std::span<double> grad_omega) const = 0;

  // A block: samples first … first + n − 1 with n = log_density.size(),
  // sample first + j under action j of `actions` (common/math/
  // sample_columns.h). Writes log P_ω into log_density[j] and ∂/∂ω_k into
  // grad_omega[k·n + j] (component-major, so that a loop over samples is
  // contiguous). The default calls LogDensityGradient() per sample; models
  // with a vectorised form override it, and their results equal the
  // per-sample ones to rounding.
  virtual void LogDensityGradientBlock(size_t first,
                                       const SampleColumns& actions,
                                       std::span<const double> omega,
                                       std::span<double> log_density,
                                       std::span<double> grad_omega) const;
};

class TransitionModel {
 public:
  virtual ~TransitionModel() = default;

  virtual int state_dim() const = 0;
  virtual int action_dim() const = 0;
  virtual int configuration_dim() const = 0;

  // log P_ω(s'|s, a). May be -inf where the transition is impossible under ω.
  // Preconditions: sizes match the dims above; ω is inside the configuration
  // space.
  virtual double LogDensity(std::span<const double> s,
                            std::span<const double> a,
                            std::span<const double> s_next,
                            std::span<const double> omega) const = 0;

  // Returns log P_ω(s'|s, a) and writes ∂/∂ω of it into grad_omega
  // (configuration_dim values). Where the log-density is -inf the gradient is
  // set to zero.
  virtual double LogDensityGradient(std::span<const double> s,
                                    std::span<const double> a,
                                    std::span<const double> s_next,
                                    std::span<const double> omega,
                                    std::span<double> grad_omega) const = 0;

  // Binds n samples, given as row-major n × state_dim arrays that must outlive
  // the result. The default precomputes nothing and calls LogDensityGradient().
  virtual std::unique_ptr<PreparedTransitions> Prepare(
      std::span<const double> states, std::span<const double> next_states,
      size_t n) const;
};

}  // namespace remps

#endif  // REMPS_COMMON_MODEL_TRANSITION_MODEL_H_
