#include "learner/sampling/in_process_sampler.h"

#include <algorithm>
#include <cmath>
#include <mutex>
#include <span>

#include "common/base/parallel.h"

namespace remps {
namespace {

// One simulated episode inside a lane's buffer.
struct Segment {
  size_t lane = 0, offset = 0, length = 0;
  bool done = false;
};

// Episodes claimed at a time: about kTransitionsPerClaim transitions' worth at
// the last iteration's mean episode length. Claims and completions take the
// ledger's lock; one per short cart-pole episode (23 steps) made two threads
// contend on it (futex calls, costly on a paravirtualised VM).
constexpr double kTransitionsPerClaim = 512;
constexpr uint64_t kMaxEpisodesPerClaim = 64;

// Shared by the lanes of one Collect(): hands out blocks of consecutive
// episode indices and tracks the completed prefix.
class EpisodeLedger {
 public:
  EpisodeLedger(size_t budget, uint64_t max_episodes, uint64_t per_claim)
      : budget_(budget), max_episodes_(max_episodes), per_claim_(per_claim) {}

  // The next block of episodes to simulate, [*first, *first + *count), or
  // false once the completed prefix covers the budget or every episode allowed
  // was handed out.
  bool Claim(uint64_t* first, uint64_t* count) {
    std::lock_guard lock(mutex_);
    if (prefix_transitions_ >= budget_) return false;
    if (max_episodes_ != 0 && next_ >= max_episodes_) return false;
    *first = next_;
    *count = max_episodes_ != 0 ? std::min(per_claim_, max_episodes_ - next_)
                                : per_claim_;
    next_ += *count;
    segments_.resize(next_);
    return true;
  }

  // Records the simulated episodes first, first + 1, … of a claim.
  void Complete(uint64_t first, std::span<const Segment> done) {
    if (done.empty()) return;
    std::lock_guard lock(mutex_);
    std::copy(done.begin(), done.end(), segments_.begin() + first);
    while (prefix_end_ < segments_.size() && segments_[prefix_end_].done)
      prefix_transitions_ += segments_[prefix_end_++].length;
  }

  // Episodes 0 … prefix_end() − 1 were all simulated.
  uint64_t prefix_end() const { return prefix_end_; }
  const Segment& segment(uint64_t episode) const { return segments_[episode]; }

 private:
  std::mutex mutex_;
  size_t budget_;
  uint64_t max_episodes_;  // 0: none
  uint64_t per_claim_;
  uint64_t next_ = 0;
  uint64_t prefix_end_ = 0;
  size_t prefix_transitions_ = 0;
  std::vector<Segment> segments_;  // by episode, claimed so far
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
    int num_threads, uint64_t max_episodes, StallBound stall) {
  if (num_threads < 1 || num_threads > 1024) {
    return InvalidArgumentError("sampler threads must be in [1, 1024], got " +
                                std::to_string(num_threads));
  }
  // Fails here, not in the first Collect(), if the policy does not fit.
  REMPS_RETURN_IF_ERROR(RolloutWorker::Create(env.Clone(), policy.Clone()));
  return std::unique_ptr<InProcessSampler>(
      new InProcessSampler(env.Clone(), policy.Clone(), num_threads, run_seed,
                           max_episodes, std::move(stall)));
}

InProcessSampler::InProcessSampler(std::unique_ptr<ConfMdp> env,
                                   std::unique_ptr<Policy> policy,
                                   int num_threads, uint64_t run_seed,
                                   uint64_t max_episodes, StallBound stall)
    : env_(std::move(env)),
      policy_(std::move(policy)),
      lanes_(static_cast<size_t>(num_threads)),
      run_seed_(run_seed),
      max_episode_steps_(env_->spec().max_episode_steps),
      max_episodes_(max_episodes),
      mean_episode_length_(std::max(env_->spec().max_episode_steps, 1)),
      watchdog_(static_cast<size_t>(num_threads), stall.limit,
                std::move(stall.on_stall)) {}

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
    lane->worker.CountStepsIn(watchdog_.counter(index));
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
  const uint64_t per_claim = static_cast<uint64_t>(
      std::clamp(std::round(kTransitionsPerClaim / mean_episode_length_), 1.0,
                 static_cast<double>(kMaxEpisodesPerClaim)));
  EpisodeLedger ledger(budget, max_episodes_, per_claim);
  std::vector<Status> failures(lanes_.size());
  watchdog_.Arm("iteration " + std::to_string(iteration));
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
          std::vector<Segment> done;  // of the current claim
          done.reserve(per_claim);
          uint64_t first = 0, count = 0;
          while (ledger.Claim(&first, &count)) {
            done.clear();
            for (uint64_t episode = first; episode < first + count; ++episode) {
              const size_t offset = buffer.size();
              // Full: what this lane simulated already covers the budget
              // once the episodes before it come in.
              if (buffer.capacity() - offset <
                  static_cast<size_t>(max_episode_steps_))
                break;
              const auto ran = lane->worker.RunEpisode(
                  EpisodeSeed(seed, episode), episode, buffer);
              if (!ran) {
                ledger.Complete(first, done);
                return std::unexpected(ran.error());
              }
              done.push_back({.lane = chunk,
                              .offset = offset,
                              .length = buffer.size() - offset,
                              .done = true});
            }
            ledger.Complete(first, done);
            if (done.size() < count) break;
          }
          return OkStatus();
        }();
      });
  watchdog_.Disarm();
  for (const Status& failure : failures) REMPS_RETURN_IF_ERROR(failure);
  out.Clear();
  for (uint64_t e = 0; e < ledger.prefix_end() && !out.full(); ++e) {
    const Segment& segment = ledger.segment(e);
    out.AppendRange(lanes_[segment.lane]->buffer, segment.offset,
                    std::min(segment.length, out.capacity() - out.size()));
    if (out.full() && out.done(out.size() - 1) == DoneFlag::kRunning) {
      out.MarkLastAsBudgetCut();
    }
  }
  const bool all_episodes =
      max_episodes_ != 0 && ledger.prefix_end() == max_episodes_;
  if (!out.full() && !all_episodes) {
    return MakeError(ErrorCode::kInternal,
                     "sampler assembled " + std::to_string(out.size()) +
                         " of " + std::to_string(budget) + " transitions");
  }
  SampleStats stats = ComputeSampleStats(out);
  // Of the episodes in the set (the prefix may hold more): sizes the next
  // collection's claims.
  mean_episode_length_ = std::max(
      1.0, static_cast<double>(out.size()) /
               static_cast<double>(std::max<size_t>(stats.episodes, 1)));
  return stats;
}

}  // namespace remps
