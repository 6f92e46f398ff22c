#include "common/model/chain_model.h"

#include <cmath>
#include <limits>

namespace remps {
namespace {

int StateIndex(std::span<const double> one_hot) {
  return one_hot[1] > 0.5 ? 1 : 0;
}

}  // namespace

double ChainTransitionModel::LogDensity(std::span<const double> s,
                                        std::span<const double> a,
                                        std::span<const double> s_next,
                                        std::span<const double> omega) const {
  return std::log(ChainTransitionProbability(params_, StateIndex(s),
                                             static_cast<int>(a[0]),
                                             StateIndex(s_next), omega[0]));
}

double ChainTransitionModel::LogDensityGradient(
    std::span<const double> s, std::span<const double> a,
    std::span<const double> s_next, std::span<const double> omega,
    std::span<double> grad_omega) const {
  const int state = StateIndex(s), action = static_cast<int>(a[0]);
  const int next = StateIndex(s_next);
  const double p =
      ChainTransitionProbability(params_, state, action, next, omega[0]);
  if (p <= 0.0) {
    grad_omega[0] = 0.0;
    return -std::numeric_limits<double>::infinity();
  }
  // P = 1 − slip for the intended successor and slip for the other one.
  const double dslip = ChainSlipProbabilityDerivative(params_, state, action);
  const bool intended = (action == 1 ? 0 : 1) == next;
  grad_omega[0] = (intended ? -dslip : dslip) / p;
  return std::log(p);
}

}  // namespace remps
