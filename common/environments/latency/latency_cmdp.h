// A Conf-MDP whose step waits: the stand-in for a remote simulator, a race in
// TORCS or a robot, for measuring the runtime at scale. Hundreds of actor
// processes of it share two cores, since each spends its step waiting
// (`step_wait_ms`) rather than computing; `step_cpu_ms` adds computation
// (a busy loop on the thread's CPU clock) where a test wants both.
//
// The dynamics are a one-dimensional pursuit of the origin with an actuator
// gain ω, the configuration:
//
//   x₀ ~ N(0, start_std²),   x' = x + (2a − 1)·ω + σ·ε,   r = −x'²
//
// with a ∈ {0, 1} (push down or up). The policy has to learn to push towards
// the origin, and the best gain depends on the policy: a small one is slow to
// get there, a large one overshoots. The transition density is Gaussian and
// exact (LatencyTransitionModel), so REMPS runs without a learned model.
//
// What is simulated depends on the seed only: the wait and the busy loop draw
// no random numbers and read no clock into the state, so a slow or a loaded
// machine changes the time a run takes, never its metrics.

#ifndef REMPS_COMMON_ENVIRONMENTS_LATENCY_LATENCY_CMDP_H_
#define REMPS_COMMON_ENVIRONMENTS_LATENCY_LATENCY_CMDP_H_

#include <chrono>

#include "common/cmdp/conf_mdp.h"
#include "common/model/transition_model.h"

namespace remps {

struct LatencyParams {
  double step_wait_ms = 1.0;  // waited per step (sleep)
  double step_cpu_ms = 0.0;   // computed per step (busy loop)
  double noise_std = 0.1;     // σ
  double start_std = 1.0;
  int episode_length = 50;
  double min_gain = 0.05, max_gain = 1.0;  // ω's range
  double initial_gain = 0.2;

  Status Validate() const;
};

// Observations are bounded by this; the state cannot leave it within an
// episode of the longest length allowed with the widest gains, unless the
// noise is absurd, and then the rollout's space check says so.
inline constexpr double kLatencyStateBound = 1e6;

class LatencyCmdp final : public ConfMdp {
 public:
  static Result<std::unique_ptr<LatencyCmdp>> Create(
      const LatencyParams& params);

  const EnvSpec& spec() const override { return spec_; }
  Status Configure(std::span<const double> omega) override;
  std::span<const double> configuration() const override { return {&gain_, 1}; }
  void Reset(Rng& rng, std::span<double> observation) override;
  StepOutcome Step(std::span<const double> action, Rng& rng,
                   std::span<double> observation) override;
  bool episode_running() const override { return running_; }
  std::unique_ptr<ConfMdp> Clone() const override;

 private:
  explicit LatencyCmdp(const LatencyParams& params);
  // The step's cost in time: the wait, then the computation.
  void SpendStepTime() const;

  LatencyParams params_;
  EnvSpec spec_;
  std::chrono::nanoseconds wait_, cpu_;
  double gain_;
  double x_ = 0;
  int steps_ = 0;
  bool running_ = false;
};

// The exact density of the step: x' | x, a ~ N(x + (2a − 1)ω, σ²).
class LatencyTransitionModel final : public TransitionModel {
 public:
  static Result<std::unique_ptr<LatencyTransitionModel>> Create(
      const LatencyParams& params);

  int state_dim() const override { return 1; }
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
  explicit LatencyTransitionModel(double noise_std) : noise_std_(noise_std) {}
  double noise_std_;
};

}  // namespace remps

#endif  // REMPS_COMMON_ENVIRONMENTS_LATENCY_LATENCY_CMDP_H_
