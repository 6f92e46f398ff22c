#include "common/rollout/rollout.h"

#include <utility>

namespace remps {

Result<RolloutWorker> RolloutWorker::Create(std::unique_ptr<ConfMdp> env,
                                            std::unique_ptr<Policy> policy) {
  if (env == nullptr || policy == nullptr) {
    return InvalidArgumentError(
        "rollout worker needs an environment and a policy");
  }
  const EnvSpec& spec = env->spec();
  if (policy->state_dim() != spec.observation_space.dim()) {
    return InvalidArgumentError(
        "policy '" + policy->name() + "' reads " +
        std::to_string(policy->state_dim()) + "-dimensional states but " +
        spec.name + " observations have " +
        std::to_string(spec.observation_space.dim()) + " dimensions");
  }
  if (policy->action_dim() != spec.action_space.dim()) {
    return InvalidArgumentError(
        "policy '" + policy->name() + "' writes " +
        std::to_string(policy->action_dim()) + "-dimensional actions but " +
        spec.name + " actions have " + std::to_string(spec.action_space.dim()) +
        " dimensions");
  }
  return RolloutWorker(std::move(env), std::move(policy));
}

RolloutWorker::RolloutWorker(std::unique_ptr<ConfMdp> env,
                             std::unique_ptr<Policy> policy)
    : env_(std::move(env)),
      policy_(std::move(policy)),
      observation_(env_->spec().observation_space.dim()),
      next_observation_(env_->spec().observation_space.dim()),
      action_(env_->spec().action_space.dim()) {}

Result<EpisodeResult> RolloutWorker::RunEpisode(uint64_t episode_seed,
                                                uint64_t episode_id,
                                                TransitionBatch& batch) {
  REMPS_DCHECK(!batch.full());
  const size_t start = batch.size();
  // Only an environment in another process fails, and it then ends the
  // episode: checking at the episode's ends keeps the step loop free of it.
  const auto failed = [&]() -> std::unexpected<Error> {
    batch.Truncate(start);
    return std::unexpected(env_->status().error().WithContext(
        "episode " + std::to_string(episode_id)));
  };
  Rng rng(episode_seed);
  EpisodeResult result;
  env_->Reset(rng, observation_);
  if (!env_->episode_running() && !env_->status()) return failed();
  while (!batch.full()) {
    const double log_prob = policy_->Sample(observation_, rng, action_);
    const StepOutcome outcome = env_->Step(action_, rng, next_observation_);
    if (outcome.kind != StepKind::kRunning && !env_->status()) return failed();
    batch.Append(observation_, action_, next_observation_, outcome.reward,
                 static_cast<DoneFlag>(outcome.kind), episode_id, log_prob);
    ++result.steps;
    if (steps_ != nullptr) {  // one writer: no locked add on the hot path
      steps_->store(steps_->load(std::memory_order_relaxed) + 1,
                    std::memory_order_relaxed);
    }
    result.total_reward += outcome.reward;
    if (outcome.kind != StepKind::kRunning) {
      result.finished = true;
      return result;
    }
    std::swap(observation_, next_observation_);
  }
  batch.MarkLastAsBudgetCut();
  return result;
}

Result<RolloutStats> RolloutWorker::FillBatch(uint64_t seed,
                                              uint64_t first_episode,
                                              TransitionBatch& batch) {
  RolloutStats stats;
  const size_t start = batch.size();
  for (uint64_t episode = first_episode; !batch.full(); ++episode) {
    REMPS_ASSIGN_OR_RETURN(
        const EpisodeResult result,
        RunEpisode(EpisodeSeed(seed, episode), episode, batch));
    ++stats.episodes_started;
    if (result.finished) {
      ++stats.episodes_finished;
      stats.finished_return_sum += result.total_reward;
      stats.finished_length_sum += result.steps;
    }
  }
  stats.transitions = batch.size() - start;
  for (size_t i = start; i < batch.size(); ++i)
    stats.reward_sum += batch.reward(i);
  return stats;
}

}  // namespace remps
