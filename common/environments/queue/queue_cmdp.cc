#include "common/environments/queue/queue_cmdp.h"

#include <algorithm>
#include <cmath>

namespace remps {

Status QueueParams::Validate() const {
  if (!(min_service_rate > 0 && min_service_rate < max_service_rate &&
        std::isfinite(max_service_rate))) {
    return InvalidArgumentError(
        "queue: the service rate range must satisfy 0 < min < max");
  }
  if (!(capacity > 0 && std::isfinite(capacity))) {
    return InvalidArgumentError("queue: capacity must be positive");
  }
  if (episode_length < 1) {
    return InvalidArgumentError("queue: episode_length must be positive");
  }
  return OkStatus();
}

QueueCmdp::QueueCmdp(const QueueParams& params)
    : params_(params),
      spec_{.name = "queue",
            .observation_space = Space::Box({0.0}, {params.capacity}),
            .action_space = Space::Discrete(2),
            .configuration_space = {.names = {"service_rate"},
                                    .low = {params.min_service_rate},
                                    .high = {params.max_service_rate},
                                    .default_value = {std::clamp(
                                        0.5, params.min_service_rate,
                                        params.max_service_rate)}},
            .max_episode_steps = params.episode_length},
      service_rate_(spec_.configuration_space.default_value[0]) {}

Result<std::unique_ptr<QueueCmdp>> QueueCmdp::Create(
    const QueueParams& params) {
  REMPS_RETURN_IF_ERROR(params.Validate());
  return std::unique_ptr<QueueCmdp>(new QueueCmdp(params));
}

Status QueueCmdp::Configure(std::span<const double> omega) {
  REMPS_RETURN_IF_ERROR(spec_.configuration_space.Validate(omega));
  service_rate_ = omega[0];
  return OkStatus();
}

void QueueCmdp::Reset(Rng& /*rng*/, std::span<double> observation) {
  queue_ = 0;
  steps_ = 0;
  running_ = true;
  observation[0] = queue_;
}

StepOutcome QueueCmdp::Step(std::span<const double> action, Rng& rng,
                            std::span<double> observation) {
  const double admitted = action[0] == 1 ? params_.arrival_rate : 0.0;
  const double served =
      service_rate_ + params_.service_noise_std * rng.Normal();
  queue_ = std::clamp(queue_ + admitted - served, 0.0, params_.capacity);
  observation[0] = queue_;
  ++steps_;
  const double reward = (action[0] == 1 ? params_.admission_reward : 0.0) -
                        params_.holding_cost * queue_;
  if (steps_ >= params_.episode_length) {
    running_ = false;
    return {.reward = reward, .kind = StepKind::kTimeLimit};
  }
  return {.reward = reward, .kind = StepKind::kRunning};
}

std::unique_ptr<ConfMdp> QueueCmdp::Clone() const {
  return std::unique_ptr<ConfMdp>(new QueueCmdp(*this));
}

}  // namespace remps
