#include "actor/actor_core.h"

#include "common/registry/registry.h"

namespace remps {

Result<std::unique_ptr<ActorCore>> ActorCore::Create(
    const config::ExperimentConfig& config, std::string run_id,
    uint32_t actor_id) {
  REMPS_ASSIGN_OR_RETURN(auto env, MakeEnvironment(config.environment()));
  const uint64_t seed = config.has_seed() ? config.seed() : 1;
  REMPS_ASSIGN_OR_RETURN(auto policy,
                         MakePolicy(config.policy(), env->spec(), seed));
  const int max_steps = env->spec().max_episode_steps;
  REMPS_ASSIGN_OR_RETURN(
      RolloutWorker worker,
      RolloutWorker::Create(std::move(env), std::move(policy)));
  return std::unique_ptr<ActorCore>(new ActorCore(
      std::move(worker), std::move(run_id), actor_id, seed, max_steps));
}

ActorCore::ActorCore(RolloutWorker worker, std::string run_id,
                     uint32_t actor_id, uint64_t seed, int max_episode_steps)
    : worker_(std::move(worker)),
      run_id_(std::move(run_id)),
      actor_id_(actor_id),
      seed_(seed),
      max_episode_steps_(max_episode_steps) {
  worker_.CountStepsIn(&steps_);
}

Status ActorCore::SetParameters(const ParameterMessage& parameters) {
  if (parameters.run_id != run_id_)
    return InvalidArgumentError("parameters of another run");
  if (policy_version_ && parameters.version < *policy_version_) {
    return FailedPreconditionError(
        "parameters version " + std::to_string(parameters.version) +
        " is older than the version held, " + std::to_string(*policy_version_));
  }
  REMPS_RETURN_IF_ERROR(worker_.policy().SetParams(parameters.theta));
  policy_version_ = parameters.version;
  return OkStatus();
}

Status ActorCore::SetConfiguration(const ConfigurationMessage& configuration) {
  if (configuration.run_id != run_id_) {
    return InvalidArgumentError("configuration of another run");
  }
  if (configuration.outcome == ConfigurationMessage::Outcome::kProposed) {
    return InvalidArgumentError(
        "actors apply only configurations the configurator applied");
  }
  if (configuration_version_ &&
      configuration.version < *configuration_version_) {
    return FailedPreconditionError("configuration version " +
                                   std::to_string(configuration.version) +
                                   " is older than the version held, " +
                                   std::to_string(*configuration_version_));
  }
  REMPS_RETURN_IF_ERROR(worker_.env().Configure(configuration.omega));
  configuration_version_ = configuration.version;
  return OkStatus();
}

bool ActorCore::Ready(const AssignmentMessage& a) const {
  return policy_version_ == a.policy_version &&
         configuration_version_ == a.configuration_version;
}

Status ActorCore::Run(const AssignmentMessage& a, BatchMessage& out) {
  if (!Ready(a))
    return FailedPreconditionError("assignment versions are not the ones held");
  const size_t capacity =
      a.episode_ids.size() * static_cast<size_t>(max_episode_steps_);
  const int state_dim = worker_.env().spec().observation_space.dim(),
            action_dim = worker_.env().spec().action_space.dim();
  if (out.batch.capacity() < capacity || out.batch.state_dim() != state_dim ||
      out.batch.action_dim() != action_dim) {
    out.batch = TransitionBatch(state_dim, action_dim, capacity);
  }
  out.batch.Clear();
  out.run_id = run_id_;
  out.actor_id = actor_id_;
  out.policy_version = a.policy_version;
  out.configuration_version = a.configuration_version;
  out.sequence_number = next_sequence_++;
  const uint64_t seed = IterationSeed(seed_, a.iteration);
  for (uint64_t episode : a.episode_ids) {
    REMPS_RETURN_IF_ERROR(
        worker_.RunEpisode(EpisodeSeed(seed, episode), episode, out.batch));
  }
  return OkStatus();
}

}  // namespace remps
