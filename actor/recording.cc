#include "actor/recording.h"

#include <cmath>
#include <sstream>
#include <string>

#include "common/base/number_list.h"
#include "common/base/random.h"
#include "common/record/transition_record.h"
#include "common/registry/registry.h"
#include "common/rollout/rollout.h"

namespace remps {
namespace {

// Completes and checks the configuration box against the space.
Status ResolveBounds(const ConfigurationSpace& space, std::vector<double>& low,
                     std::vector<double>& high) {
  const size_t dim = static_cast<size_t>(space.dim());
  if (low.empty() && high.empty()) {
    low = space.low;
    high = space.high;
  }
  if (low.size() == 1 && dim > 1) low.assign(dim, low[0]);
  if (high.size() == 1 && dim > 1) high.assign(dim, high[0]);
  if (low.size() != dim || high.size() != dim) {
    return InvalidArgumentError("the configuration range needs " +
                                std::to_string(dim) + " values per bound");
  }
  for (size_t k = 0; k < dim; ++k) {
    if (!(low[k] <= high[k]) || low[k] < space.low[k] ||
        high[k] > space.high[k]) {
      return OutOfRangeError("configuration range [" + std::to_string(low[k]) +
                             ", " + std::to_string(high[k]) + "] of " +
                             space.names[k] + " is not inside [" +
                             std::to_string(space.low[k]) + ", " +
                             std::to_string(space.high[k]) + "]");
    }
  }
  return OkStatus();
}

// A recording that could not be written whole (a full disk) is removed: it
// would only take the space, and no reader takes a file without its footer.
std::unexpected<Error> WriteFailure(const Error& error,
                                    const std::filesystem::path& out) {
  std::error_code ignored;
  std::filesystem::remove(out, ignored);
  return MakeError(
      error.code(),
      error.message() +
          (error.code() == ErrorCode::kIo ? " (disk full?)" : std::string()) +
          "; the partial recording " + out.string() + " was removed");
}

}  // namespace

Status ParseOmegaRange(const std::string& text, std::vector<double>& low,
                       std::vector<double>& high) {
  const size_t colon = text.find(':');
  if (colon == std::string::npos) {
    return InvalidArgumentError("configuration range '" + text +
                                "' is not LO:HI");
  }
  auto lo = ParseNumberList(std::string_view(text).substr(0, colon));
  auto hi = ParseNumberList(std::string_view(text).substr(colon + 1));
  if (!lo || !hi) {
    return InvalidArgumentError("configuration range '" + text +
                                "': " + (!lo ? lo : hi).error().message());
  }
  low = std::move(*lo);
  high = std::move(*hi);
  return OkStatus();
}

Result<RecordingStats> RecordTransitions(const config::ExperimentConfig& config,
                                         const RecordingOptions& options) {
  if (options.transitions == 0) {
    return InvalidArgumentError("recording: transitions must be positive");
  }
  REMPS_ASSIGN_OR_RETURN(auto env, MakeEnvironment(config.environment()));
  const EnvSpec spec = env->spec();
  std::vector<double> low = options.omega_low, high = options.omega_high;
  REMPS_RETURN_IF_ERROR(ResolveBounds(spec.configuration_space, low, high));
  const uint64_t config_seed = config.has_seed() ? config.seed() : 1;
  REMPS_ASSIGN_OR_RETURN(auto policy,
                         MakePolicy(config.policy(), spec, config_seed));
  REMPS_ASSIGN_OR_RETURN(
      RolloutWorker worker,
      RolloutWorker::Create(std::move(env), std::move(policy)));

  record::RecordHeader header;
  header.set_environment(spec.name);
  header.set_state_dim(spec.observation_space.dim());
  header.set_action_dim(spec.action_space.dim());
  header.set_configuration_dim(spec.configuration_space.dim());
  header.set_description("actor " + std::to_string(options.actor_id) +
                         ", seed " + std::to_string(options.seed) +
                         ", policy at its initial parameters, omega uniform");
  REMPS_ASSIGN_OR_RETURN(TransitionRecordWriter writer,
                         TransitionRecordWriter::Create(options.out, header));

  const uint64_t stream = DeriveSeed(options.seed, {options.actor_id});
  Rng omega_rng(DeriveSeed(stream, {1}));
  const int max_steps = std::max(spec.max_episode_steps, 1);
  TransitionBatch episode(spec.observation_space.dim(), spec.action_space.dim(),
                          static_cast<size_t>(max_steps));
  std::vector<double> omega(low.size());
  RecordingStats summary;
  uint64_t next_report = options.transitions / 10;
  while (summary.transitions < options.transitions) {
    if (options.cancelled && options.cancelled()) {
      return MakeError(ErrorCode::kUnavailable,
                       "recording stopped after " +
                           std::to_string(summary.episodes) + " episodes; " +
                           options.out.string() + " is incomplete");
    }
    for (size_t k = 0; k < omega.size(); ++k)
      omega[k] = low[k] + (high[k] - low[k]) * omega_rng.Uniform();
    REMPS_RETURN_IF_ERROR(worker.env().Configure(omega));
    episode.Clear();
    REMPS_RETURN_IF_ERROR(worker.RunEpisode(
        EpisodeSeed(stream, summary.episodes), summary.episodes, episode));
    if (Status appended = writer.Append(omega, episode); !appended)
      return WriteFailure(appended.error(), options.out);
    summary.transitions += episode.size();
    ++summary.episodes;
    if (options.progress && summary.transitions >= next_report) {
      options.progress(summary.transitions, summary.episodes);
      next_report += std::max<uint64_t>(options.transitions / 10, 1);
    }
  }
  if (Status closed = writer.Close(); !closed)
    return WriteFailure(closed.error(), options.out);
  return summary;
}

}  // namespace remps
