#include "deploy/python/vector_env.h"

#include <algorithm>
#include <atomic>

#include "common/base/parallel.h"

namespace remps {

Result<std::unique_ptr<VectorEnv>> VectorEnv::Create(const ConfMdp& prototype,
                                                     int num_envs,
                                                     uint64_t seed,
                                                     int threads) {
  if (num_envs < 1) {
    return InvalidArgumentError("num_envs must be at least 1, got " +
                                std::to_string(num_envs));
  }
  if (threads < 1) {
    return InvalidArgumentError("threads must be at least 1, got " +
                                std::to_string(threads));
  }
  std::vector<std::unique_ptr<ConfMdp>> envs;
  envs.reserve(num_envs);
  for (int k = 0; k < num_envs; ++k) envs.push_back(prototype.Clone());
  return std::unique_ptr<VectorEnv>(
      new VectorEnv(std::move(envs), seed, threads));
}

VectorEnv::VectorEnv(std::vector<std::unique_ptr<ConfMdp>> envs, uint64_t seed,
                     int threads)
    : envs_(std::move(envs)),
      rngs_(envs_.size(), Rng(0)),
      episodes_(envs_.size(), 0),
      seed_(seed),
      threads_(threads) {}

void VectorEnv::StartEpisode(size_t k, std::span<double> observation) {
  rngs_[k].Seed(DeriveSeed(seed_, {k, episodes_[k]}));
  envs_[k]->Reset(rngs_[k], observation);
}

void VectorEnv::Reset(std::span<double> observations,
                      std::optional<uint64_t> seed) {
  const size_t dim = spec().observation_space.dim();
  if (seed) seed_ = *seed;
  for (size_t k = 0; k < envs_.size(); ++k) {
    if (seed || !started_) {
      episodes_[k] = 0;
    } else {
      ++episodes_[k];
    }
    StartEpisode(k, observations.subspan(k * dim, dim));
  }
  started_ = true;
}

Status VectorEnv::Configure(std::span<const double> omega) {
  for (auto& env : envs_) REMPS_RETURN_IF_ERROR(env->Configure(omega));
  return OkStatus();
}

Status VectorEnv::Step(std::span<const double> actions,
                       const VectorStepOutput& out) {
  if (!started_) {
    return FailedPreconditionError("step() before reset()");
  }
  const size_t n = envs_.size();
  const size_t action_dim = spec().action_space.dim();
  const size_t dim = spec().observation_space.dim();
  for (size_t k = 0; k < n; ++k) {
    const Status valid = spec().action_space.Validate(
        actions.subspan(k * action_dim, action_dim), "action");
    if (!valid)
      return std::unexpected(
          valid.error().WithContext("row " + std::to_string(k)));
  }
  std::atomic<bool> failed{false};
  ParallelFor(threads_, n, [&](size_t, size_t begin, size_t end) {
    for (size_t k = begin; k < end; ++k) {
      ConfMdp& env = *envs_[k];
      std::span<double> observation = out.observations.subspan(k * dim, dim);
      const StepOutcome outcome = env.Step(
          actions.subspan(k * action_dim, action_dim), rngs_[k], observation);
      out.rewards[k] = outcome.reward;
      out.terminated[k] = outcome.kind == StepKind::kTerminal;
      out.truncated[k] = outcome.kind == StepKind::kTimeLimit;
      if (outcome.kind != StepKind::kRunning) {
        if (!env.status()) failed = true;
        std::copy(observation.begin(), observation.end(),
                  out.final_observations.begin() + k * dim);
        ++episodes_[k];
        StartEpisode(k, observation);
      }
    }
  });
  if (failed) {
    for (const auto& env : envs_) REMPS_RETURN_IF_ERROR(env->status());
  }
  return OkStatus();
}

}  // namespace remps
