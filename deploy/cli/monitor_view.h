// The text of `remps monitor`: the latest report of every process of a run
// (common/transport/messages.h ProcessReport), rendered as a table — per actor
// its rate while busy and end to end (transitions over wall time, the last
// 10 s), episodes, versions and how far its policy lags the learner's (in
// versions and seconds), idle share and last seen; for the learner the
// iteration, its time split (collection / optimisation / projection /
// publication) and the share of wall time each stage takes, the ingest rate
// and the run's end-to-end rate, live actors, stale and rejected batches, and
// a verdict on what bounds throughput (throughput_verdict.h); for the
// configurator its last decision. A run of more than kActorRowsShown actors
// gets a summary instead of one row each — counts by state, rollout workers,
// the spread of busy rates — and the rows of its slowest and fastest actors,
// so that the frame stays one screen at 256 actors. Transport-free: the command
// feeds it what it reads from the report topic.

#ifndef REMPS_DEPLOY_CLI_MONITOR_VIEW_H_
#define REMPS_DEPLOY_CLI_MONITOR_VIEW_H_

#include <chrono>
#include <deque>
#include <map>
#include <optional>
#include <string>

#include "common/transport/messages.h"

namespace remps {

class MonitorView {
 public:
  using Clock = std::chrono::steady_clock;

  // Only messages of `run_id` are kept; empty: the first run heard of.
  explicit MonitorView(std::string run_id = "") : run_id_(std::move(run_id)) {}

  void Update(const ProcessReport& report, Clock::time_point now);

  bool has_learner() const { return learner_.has_value(); }
  // True once the learner, the configurator and as many actors as the learner
  // counts live were heard of.
  bool complete() const {
    return learner_ && configurator_ && !actors_.empty() &&
           actors_.size() >= learner_->report.live_actors;
  }
  size_t actor_count() const { return actors_.size(); }
  // Whether the learner announced the end of the run, and its last word.
  bool ended() const { return learner_ && learner_->report.run_ended; }
  std::string learner_message() const {
    return learner_ ? learner_->report.message : "";
  }
  const std::string& run_id() const { return run_id_; }

  // The table; processes silent for longer than `stale_after` are marked.
  std::string Render(Clock::time_point now,
                     std::chrono::milliseconds stale_after =
                         std::chrono::milliseconds(2000)) const;

  // Above this many actors the table shows a summary and the extremes.
  static constexpr size_t kActorRowsShown = 16;
  // The slowest and the fastest actors shown then, each.
  static constexpr size_t kExtremeActorsShown = 4;

 private:
  struct Seen {
    ProcessReport report;
    Clock::time_point at;
    // (time, transitions) of the reports of the last kRateWindow, for the
    // end-to-end rate.
    std::deque<std::pair<Clock::time_point, uint64_t>> history;
  };
  static constexpr std::chrono::seconds kRateWindow{10};

  static void Remember(Seen& seen, const ProcessReport& report,
                       Clock::time_point now);
  // Transitions per second of wall time over the window; NaN before two
  // reports a moment apart.
  static double EndToEndRate(const Seen& seen);
  // The actor's policy lag: versions behind the learner's, and for how long
  // the next one has been due.
  std::string PolicyLag(const ProcessReport& actor,
                        Clock::time_point now) const;
  std::string RenderLearner(Clock::time_point now,
                            std::chrono::milliseconds stale_after) const;
  std::string RenderActorRow(uint32_t id, const Seen& seen,
                             Clock::time_point now,
                             std::chrono::milliseconds stale_after) const;
  // Counts by state and the spread of rates, for a run of many actors.
  std::string RenderActorSummary(Clock::time_point now,
                                 std::chrono::milliseconds stale_after) const;

  std::string run_id_;
  std::optional<Seen> learner_, configurator_;
  std::map<uint32_t, Seen> actors_;
  // When each policy version was first known to be published: version v once
  // the learner reported v completed iterations.
  std::map<uint64_t, Clock::time_point> version_published_at_;
};

}  // namespace remps

#endif  // REMPS_DEPLOY_CLI_MONITOR_VIEW_H_
