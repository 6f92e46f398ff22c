#include "learner/remps/adaptive_epsilon.h"

#include <algorithm>
#include <cmath>
#include <string>

namespace remps {
namespace {

bool Finite(double x) { return std::isfinite(x); }

}  // namespace

Status ValidateAdaptiveEpsilon(const AdaptiveEpsilonOptions& o) {
  const auto bad = [](const std::string& field, const std::string& rule,
                      double value) {
    return InvalidArgumentError("algorithm.*.adaptive_epsilon." + field +
                                " must be " + rule + ", got " +
                                std::to_string(value));
  };
  if (!(Finite(o.min) && o.min > 0)) return bad("min", "> 0", o.min);
  if (!(Finite(o.max) && o.max >= o.min)) return bad("max", ">= min", o.max);
  if (!(o.shrink > 0 && o.shrink < 1))
    return bad("shrink", "in (0, 1)", o.shrink);
  if (!(Finite(o.grow) && o.grow > 1)) return bad("grow", "> 1", o.grow);
  if (!Finite(o.low_ratio)) return bad("low_ratio", "finite", o.low_ratio);
  if (!(Finite(o.high_ratio) && o.high_ratio >= o.low_ratio))
    return bad("high_ratio", ">= low_ratio", o.high_ratio);
  return OkStatus();
}

AdaptiveEpsilon::AdaptiveEpsilon(const AdaptiveEpsilonOptions& options,
                                 double epsilon)
    : options_(options),
      epsilon_(std::clamp(epsilon, options.min, options.max)) {}

double AdaptiveEpsilon::Before(double reward_mean) {
  if (last_primal_ && last_reward_mean_ && Finite(reward_mean)) {
    const double predicted = *last_primal_ - *last_reward_mean_;
    const double realised = reward_mean - *last_reward_mean_;
    if (Finite(predicted) && predicted > 0) {
      const double ratio = realised / predicted;
      if (ratio < options_.low_ratio) {
        epsilon_ = std::max(options_.min, options_.shrink * epsilon_);
      } else if (ratio > options_.high_ratio) {
        epsilon_ = std::min(options_.max, options_.grow * epsilon_);
      }
    }
  }
  return epsilon_;
}

void AdaptiveEpsilon::After(double promise, double reward_mean) {
  last_primal_ = promise;
  last_reward_mean_ = reward_mean;
}

AdaptiveEpsilon::State AdaptiveEpsilon::state() const {
  return {.epsilon = epsilon_,
          .last_primal = last_primal_,
          .last_reward_mean = last_reward_mean_};
}

Status AdaptiveEpsilon::Restore(const State& state) {
  if (!(Finite(state.epsilon) && state.epsilon >= options_.min &&
        state.epsilon <= options_.max)) {
    return InvalidArgumentError(
        "checkpoint: the adaptive KL bound " + std::to_string(state.epsilon) +
        " is outside the config's [" + std::to_string(options_.min) + ", " +
        std::to_string(options_.max) + "]");
  }
  epsilon_ = state.epsilon;
  last_primal_ = state.last_primal;
  last_reward_mean_ = state.last_reward_mean;
  return OkStatus();
}

}  // namespace remps
