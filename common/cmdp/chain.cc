#include "common/cmdp/chain.h"

#include <cmath>

#include "common/base/check.h"

namespace remps {
namespace {

constexpr int kForward = 0;
constexpr int kBackward = 1;

void WriteOneHot(int state, std::span<double> observation) {
  observation[0] = state == 0 ? 1.0 : 0.0;
  observation[1] = state == 1 ? 1.0 : 0.0;
}

bool SlipUsesK(const ChainParams& params, int state, int action) {
  return action == kBackward && (!params.k_only_in_s1 || state == 1);
}

// The state reached and reward paid when `effective` is executed after
// `chosen`.
int NextState(int effective) { return effective == kBackward ? 0 : 1; }

}  // namespace

Status ChainParams::Validate() const {
  if (!(slip_ratio_k >= 0.0 && slip_ratio_k <= 1.0)) {
    return OutOfRangeError("chain.slip_ratio_k must be in [0, 1], got " +
                           std::to_string(slip_ratio_k));
  }
  if (episode_length <= 0) {
    return OutOfRangeError("chain.episode_length must be positive, got " +
                           std::to_string(episode_length));
  }
  return OkStatus();
}

double ChainSlipProbability(const ChainParams& params, int state, int action,
                            double omega) {
  return SlipUsesK(params, state, action) ? params.slip_ratio_k * omega : omega;
}

double ChainSlipProbabilityDerivative(const ChainParams& params, int state,
                                      int action) {
  return SlipUsesK(params, state, action) ? params.slip_ratio_k : 1.0;
}

double ChainTransitionProbability(const ChainParams& params, int state,
                                  int action, int next_state, double omega) {
  const double slip = ChainSlipProbability(params, state, action, omega);
  const double p_intended = NextState(action) == next_state ? 1.0 - slip : 0.0;
  const double p_slipped = NextState(1 - action) == next_state ? slip : 0.0;
  return p_intended + p_slipped;
}

double ChainReward(int state, int action, int next_state) {
  if (next_state == 0) return 2.0;         // an effective backward move
  if (state == 0) return 0.0;              // s0 → s1
  return action == kForward ? 10.0 : 8.0;  // staying in s1
}

FiniteCmdp ChainFiniteCmdp(const ChainParams& params, double omega) {
  FiniteCmdp cmdp;
  cmdp.num_states = kChainStates;
  cmdp.num_actions = kChainActions;
  cmdp.initial = Eigen::Vector2d(1.0, 0.0);
  for (int a = 0; a < kChainActions; ++a) {
    Eigen::MatrixXd p(kChainStates, kChainStates),
        r(kChainStates, kChainStates);
    for (int s = 0; s < kChainStates; ++s) {
      for (int next = 0; next < kChainStates; ++next) {
        p(s, next) = ChainTransitionProbability(params, s, a, next, omega);
        r(s, next) = ChainReward(s, a, next);
      }
    }
    cmdp.transition.push_back(p);
    cmdp.reward.push_back(r);
  }
  return cmdp;
}

TabularPolicy ChainPolicyTable(double theta) {
  TabularPolicy policy(kChainStates, kChainActions);
  policy << theta, 1.0 - theta, theta, 1.0 - theta;
  return policy;
}

double ChainAverageRewardClosedForm(double theta, double omega, double k) {
  const double a = theta * (1.0 - omega);
  const double b = (1.0 - theta) * k * omega;
  const double q = a + b;
  return 2.0 * (1.0 - q) + q * (10.0 * a + 8.0 * b);
}

Result<std::unique_ptr<ChainCmdp>> ChainCmdp::Create(
    const ChainParams& params) {
  REMPS_RETURN_IF_ERROR(params.Validate());
  return std::unique_ptr<ChainCmdp>(new ChainCmdp(params));
}

ChainCmdp::ChainCmdp(const ChainParams& params)
    : params_(params),
      spec_{.name = params.k_only_in_s1 ? "chain-k-only-in-s1" : "chain",
            .observation_space = Space::OneHot(kChainStates),
            .action_space = Space::Discrete(kChainActions),
            .configuration_space = {.names = {"slip_probability"},
                                    .low = {0.0},
                                    .high = {1.0},
                                    .default_value = {0.8}},
            .max_episode_steps = params.episode_length} {}

Status ChainCmdp::Configure(std::span<const double> omega) {
  REMPS_RETURN_IF_ERROR(spec_.configuration_space.Validate(omega));
  omega_ = omega[0];
  return OkStatus();
}

void ChainCmdp::Reset(Rng& /*rng*/, std::span<double> observation) {
  REMPS_DCHECK(observation.size() == kChainStates);
  state_ = 0;
  steps_ = 0;
  running_ = true;
  WriteOneHot(state_, observation);
}

StepOutcome ChainCmdp::Step(std::span<const double> action, Rng& rng,
                            std::span<double> observation) {
  REMPS_DCHECK(running_);
  const int chosen = static_cast<int>(action[0]);
  const bool slipped =
      rng.Uniform() < ChainSlipProbability(params_, state_, chosen, omega_);
  const int effective = slipped ? 1 - chosen : chosen;
  const int next = NextState(effective);
  StepOutcome outcome{.reward = ChainReward(state_, chosen, next)};
  state_ = next;
  ++steps_;
  if (steps_ >= params_.episode_length) {
    outcome.kind = StepKind::kTimeLimit;
    running_ = false;
  }
  WriteOneHot(state_, observation);
  return outcome;
}

std::unique_ptr<ConfMdp> ChainCmdp::Clone() const {
  return std::unique_ptr<ConfMdp>(new ChainCmdp(*this));
}

}  // namespace remps
