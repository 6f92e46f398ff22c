#include "learner/runner/in_process_sampler.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <mutex>

#include "common/base/parallel.h"

namespace remps {
namespace {

// One simulated episode inside a worker's buffer.
struct Segment {
  size_t worker, offset, length;
};

// Shared by the workers of one Collect(): hands out episode indices and tracks
// the completed prefix.
class EpisodeLedger {
 public:
  EpisodeLedger(size_t budget, uint64_t max_episodes)
      : budget_(budget), max_episodes_(max_episodes) {}

  // The next episode to simulate, or false once the completed prefix covers the
  // budget or every episode allowed was handed out.
  bool Next(uint64_t* episode) {
    std::lock_guard lock(mutex_);
    if (prefix_transitions_ >= budget_) return false;
    if (max_episodes_ != 0 && next_ >= max_episodes_) return false;
    *episode = next_++;
    return true;
  }

  void Complete(uint64_t episode, Segment segment) {
    std::lock_guard lock(mutex_);
    done_[episode] = segment;
    while (done_.count(prefix_end_))
      prefix_transitions_ += done_[prefix_end_++].length;
  }

  const std::map<uint64_t, Segment>& done() const { return done_; }

 private:
  std::mutex mutex_;
  size_t budget_;
  uint64_t max_episodes_;  // 0: none
  uint64_t next_ = 0;
  uint64_t prefix_end_ = 0;
  size_t prefix_transitions_ = 0;
  std::map<uint64_t, Segment> done_;
};

}  // namespace

SampleStats ComputeSampleStats(const TransitionBatch& batch) {
  SampleStats stats;
  stats.transitions = batch.size();
  double return_sum = 0, episode_return = 0, reward_sum = 0;
  size_t length_sum = 0, episode_length = 0;
  for (size_t i = 0; i < batch.size(); ++i) {
    reward_sum += batch.reward(i);
    episode_return += batch.reward(i);
    ++episode_length;
    const DoneFlag done = batch.done(i);
    const bool last =
        i + 1 == batch.size() || batch.episode_id(i + 1) != batch.episode_id(i);
    if (done == DoneFlag::kTerminal || done == DoneFlag::kTimeLimit) {
      ++stats.finished_episodes;
      return_sum += episode_return;
      length_sum += episode_length;
    }
    if (last) {
      ++stats.episodes;
      episode_return = 0;
      episode_length = 0;
    }
  }
  stats.reward_mean = batch.size() ? reward_sum / batch.size() : NAN;
  stats.return_mean =
      stats.finished_episodes ? return_sum / stats.finished_episodes : NAN;
  stats.length_mean =
      stats.finished_episodes
          ? static_cast<double>(length_sum) / stats.finished_episodes
          : NAN;
  return stats;
}

Result<std::unique_ptr<InProcessSampler>> InProcessSampler::Create(
    const ConfMdp& env, const Policy& policy, uint64_t run_seed,
    int num_threads, uint64_t max_episodes) {
  if (num_threads < 1 || num_threads > 1024) {
    return InvalidArgumentError("sampler threads must be in [1, 1024], got " +
                                std::to_string(num_threads));
  }
  // Fails here, not in the first Collect(), if the policy does not fit.
  REMPS_RETURN_IF_ERROR(RolloutWorker::Create(env.Clone(), policy.Clone()));
  return std::unique_ptr<InProcessSampler>(new InProcessSampler(
      env.Clone(), policy.Clone(), num_threads, run_seed, max_episodes));
}

InProcessSampler::InProcessSampler(std::unique_ptr<ConfMdp> env,
                                   std::unique_ptr<Policy> policy,
                                   int num_threads, uint64_t run_seed,
                                   uint64_t max_episodes)
    : env_(std::move(env)),
      policy_(std::move(policy)),
      lanes_(static_cast<size_t>(num_threads)),
      run_seed_(run_seed),
      max_episode_steps_(env_->spec().max_episode_steps),
      max_episodes_(max_episodes) {}

Result<InProcessSampler::Lane*> InProcessSampler::ReadyLane(size_t index,
                                                            int state_dim,
                                                            int action_dim,
                                                            size_t capacity) {
  std::unique_ptr<Lane>& lane = lanes_[index];
  if (lane == nullptr) {
    REMPS_ASSIGN_OR_RETURN(
        RolloutWorker worker,
        RolloutWorker::Create(env_->Clone(), policy_->Clone()));
    lane.reset(new Lane{std::move(worker),
                        TransitionBatch(state_dim, action_dim, capacity)});
  }
  if (lane->buffer.capacity() < capacity ||
      lane->buffer.state_dim() != state_dim ||
      lane->buffer.action_dim() != action_dim) {
    lane->buffer = TransitionBatch(state_dim, action_dim, capacity);
  }
  return lane.get();
}

Result<SampleStats> InProcessSampler::Collect(std::span<const double> theta,
                                              std::span<const double> omega,
                                              uint64_t iteration,
                                              TransitionBatch& out) {
  const size_t budget = out.capacity();
  // A worker may simulate every episode of the set plus one more.
  const size_t needed =
      budget + static_cast<size_t>(std::max(max_episode_steps_, 1));
  const uint64_t seed = IterationSeed(run_seed_, iteration);
  EpisodeLedger ledger(budget, max_episodes_);
  std::vector<Status> failures(lanes_.size());
  ParallelFor(
      static_cast<int>(lanes_.size()), lanes_.size(),
      [&](size_t chunk, size_t, size_t) {
        failures[chunk] = [&]() -> Status {
          REMPS_ASSIGN_OR_RETURN(
              Lane * lane,
              ReadyLane(chunk, out.state_dim(), out.action_dim(), needed));
          REMPS_RETURN_IF_ERROR(lane->worker.policy().SetParams(theta));
          REMPS_RETURN_IF_ERROR(lane->worker.env().Configure(omega));
          TransitionBatch& buffer = lane->buffer;
          buffer.Clear();
          uint64_t episode = 0;
          while (ledger.Next(&episode)) {
            const size_t offset = buffer.size();
            if (buffer.capacity() - offset <
                static_cast<size_t>(max_episode_steps_))
              break;
            REMPS_RETURN_IF_ERROR(lane->worker.RunEpisode(
                EpisodeSeed(seed, episode), episode, buffer));
            ledger.Complete(episode, {chunk, offset, buffer.size() - offset});
          }
          return OkStatus();
        }();
      });
  for (const Status& failure : failures) REMPS_RETURN_IF_ERROR(failure);
  out.Clear();
  for (const auto& [episode, segment] : ledger.done()) {
    if (out.full()) break;
    out.AppendRange(lanes_[segment.worker]->buffer, segment.offset,
                    std::min(segment.length, out.capacity() - out.size()));
    if (out.full() && out.done(out.size() - 1) == DoneFlag::kRunning) {
      out.MarkLastAsBudgetCut();
    }
  }
  const bool all_episodes =
      max_episodes_ != 0 && ledger.done().size() == max_episodes_;
  if (!out.full() && !all_episodes) {
    return MakeError(ErrorCode::kInternal,
                     "sampler assembled " + std::to_string(out.size()) +
                         " of " + std::to_string(budget) + " transitions");
  }
  return ComputeSampleStats(out);
}

}  // namespace remps
