#include "common/environments/latency/latency_cmdp.h"

#include <time.h>

#include <cmath>
#include <numbers>
#include <thread>

namespace remps {
namespace {

std::chrono::nanoseconds FromMilliseconds(double ms) {
  return std::chrono::nanoseconds(static_cast<int64_t>(std::llround(ms * 1e6)));
}

std::chrono::nanoseconds ThreadCpuTime() {
  timespec now{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &now);
  return std::chrono::seconds(now.tv_sec) +
         std::chrono::nanoseconds(now.tv_nsec);
}

double Push(double action) { return action == 1 ? 1.0 : -1.0; }

}  // namespace

Status LatencyParams::Validate() const {
  if (!(step_wait_ms >= 0 && step_wait_ms <= 60'000 && step_cpu_ms >= 0 &&
        step_cpu_ms <= 60'000)) {
    return InvalidArgumentError(
        "latency: step_wait_ms and step_cpu_ms must be in [0, 60000]");
  }
  if (!(noise_std > 0 && std::isfinite(noise_std) && start_std >= 0 &&
        std::isfinite(start_std))) {
    return InvalidArgumentError(
        "latency: noise_std must be positive and start_std non-negative");
  }
  if (!(min_gain > 0 && min_gain < max_gain && std::isfinite(max_gain) &&
        initial_gain >= min_gain && initial_gain <= max_gain)) {
    return InvalidArgumentError(
        "latency: the gains must satisfy 0 < min_gain <= initial_gain <= "
        "max_gain, min_gain < max_gain");
  }
  if (episode_length < 1)
    return InvalidArgumentError("latency: episode_length must be positive");
  return OkStatus();
}

LatencyCmdp::LatencyCmdp(const LatencyParams& params)
    : params_(params),
      spec_{.name = "latency",
            .observation_space =
                Space::Box({-kLatencyStateBound}, {kLatencyStateBound}),
            .action_space = Space::Discrete(2),
            .configuration_space = {.names = {"gain"},
                                    .low = {params.min_gain},
                                    .high = {params.max_gain},
                                    .default_value = {params.initial_gain}},
            .max_episode_steps = params.episode_length},
      wait_(FromMilliseconds(params.step_wait_ms)),
      cpu_(FromMilliseconds(params.step_cpu_ms)),
      gain_(params.initial_gain) {}

Result<std::unique_ptr<LatencyCmdp>> LatencyCmdp::Create(
    const LatencyParams& params) {
  REMPS_RETURN_IF_ERROR(params.Validate());
  return std::unique_ptr<LatencyCmdp>(new LatencyCmdp(params));
}

Status LatencyCmdp::Configure(std::span<const double> omega) {
  REMPS_RETURN_IF_ERROR(spec_.configuration_space.Validate(omega));
  gain_ = omega[0];
  return OkStatus();
}

void LatencyCmdp::Reset(Rng& rng, std::span<double> observation) {
  x_ = params_.start_std * rng.Normal();
  steps_ = 0;
  running_ = true;
  observation[0] = x_;
}

StepOutcome LatencyCmdp::Step(std::span<const double> action, Rng& rng,
                              std::span<double> observation) {
  SpendStepTime();
  x_ += Push(action[0]) * gain_ + params_.noise_std * rng.Normal();
  observation[0] = x_;
  ++steps_;
  const double reward = -x_ * x_;
  if (steps_ >= params_.episode_length) {
    running_ = false;
    return {.reward = reward, .kind = StepKind::kTimeLimit};
  }
  return {.reward = reward, .kind = StepKind::kRunning};
}

void LatencyCmdp::SpendStepTime() const {
  if (wait_.count() > 0) std::this_thread::sleep_for(wait_);
  if (cpu_.count() > 0) {
    const auto until = ThreadCpuTime() + cpu_;
    while (ThreadCpuTime() < until) {
    }
  }
}

std::unique_ptr<ConfMdp> LatencyCmdp::Clone() const {
  return std::unique_ptr<ConfMdp>(new LatencyCmdp(*this));
}

Result<std::unique_ptr<LatencyTransitionModel>> LatencyTransitionModel::Create(
    const LatencyParams& params) {
  REMPS_RETURN_IF_ERROR(params.Validate());
  return std::unique_ptr<LatencyTransitionModel>(
      new LatencyTransitionModel(params.noise_std));
}

double LatencyTransitionModel::LogDensity(std::span<const double> s,
                                          std::span<const double> a,
                                          std::span<const double> s_next,
                                          std::span<const double> omega) const {
  const double z = (s_next[0] - s[0] - Push(a[0]) * omega[0]) / noise_std_;
  return -0.5 * z * z - std::log(noise_std_) -
         0.5 * std::log(2 * std::numbers::pi);
}

double LatencyTransitionModel::LogDensityGradient(
    std::span<const double> s, std::span<const double> a,
    std::span<const double> s_next, std::span<const double> omega,
    std::span<double> grad_omega) const {
  const double residual = s_next[0] - s[0] - Push(a[0]) * omega[0];
  grad_omega[0] = Push(a[0]) * residual / (noise_std_ * noise_std_);
  return LogDensity(s, a, s_next, omega);
}

}  // namespace remps
