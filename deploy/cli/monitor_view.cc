#include "deploy/cli/monitor_view.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "common/base/clock.h"
#include "deploy/cli/human_number.h"
#include "deploy/cli/throughput_verdict.h"

namespace remps {
namespace {

std::string Milliseconds(double seconds) {
  return fmt::format("{:.1f} ms", seconds * 1e3);
}

}  // namespace

void MonitorView::Remember(Seen& seen, const ProcessReport& report,
                           Clock::time_point now) {
  seen.report = report;
  seen.at = now;
  seen.history.emplace_back(now, report.transitions);
  while (seen.history.size() > 2 &&
         now - seen.history.front().first > kRateWindow)
    seen.history.pop_front();
}

double MonitorView::EndToEndRate(const Seen& seen) {
  if (seen.history.size() < 2) return NAN;
  const auto& [t0, n0] = seen.history.front();
  const auto& [t1, n1] = seen.history.back();
  const double span = Seconds(t1 - t0);
  if (span < 0.1 || n1 < n0) return NAN;
  return static_cast<double>(n1 - n0) / span;
}

void MonitorView::Update(const ProcessReport& report, Clock::time_point now) {
  if (run_id_.empty()) run_id_ = report.run_id;
  if (report.run_id != run_id_) return;
  switch (report.role) {
    case ProcessReport::Role::kLearner:
      if (!learner_) {
        learner_.emplace();
      } else if (report.run_ended) {
        // The last word carries no figures: the last frame shows the run's
        // final ones, with how it ended.
        ProcessReport last = learner_->report;
        last.run_ended = true;
        last.message = report.message;
        Remember(*learner_, last, now);
        break;
      }
      Remember(*learner_, report, now);
      version_published_at_.try_emplace(report.completed_iterations, now);
      break;
    case ProcessReport::Role::kConfigurator:
      if (!configurator_) configurator_.emplace();
      Remember(*configurator_, report, now);
      break;
    case ProcessReport::Role::kActor:
      Remember(actors_[report.process_id], report, now);
      break;
  }
}

std::string MonitorView::PolicyLag(const ProcessReport& actor,
                                   Clock::time_point now) const {
  if (!learner_) return "";
  const uint64_t latest = learner_->report.completed_iterations;
  if (actor.policy_version >= latest) return "(0)";
  // Version held + 1 has been due since it was published.
  const auto due = version_published_at_.lower_bound(actor.policy_version + 1);
  if (due == version_published_at_.end()) {
    return fmt::format("({})", latest - actor.policy_version);
  }
  return fmt::format("({}, {:.1f} s)", latest - actor.policy_version,
                     Seconds(now - due->second));
}

std::string MonitorView::RenderLearner(
    Clock::time_point now, std::chrono::milliseconds stale_after) const {
  if (!learner_) return "learner       not heard of\n";
  const ProcessReport& l = learner_->report;
  double busy_sum = 0;
  for (const auto& [id, seen] : actors_)
    busy_sum += seen.report.transitions_per_second;
  const IterationSplit split{
      .collection_s = l.collection_s,
      .publication_s = l.publication_s,
      .optimisation_s = l.optimisation_s,
      .projection_s = l.projection_s,
      .simulating_share =
          busy_sum > 0 ? l.transitions_per_second / busy_sum : NAN,
      .waiting_for_configurator_s = l.waiting_for_configurator_s};
  const double age = Seconds(now - learner_->at);
  const double run_rate = EndToEndRate(*learner_);
  return fmt::format(
      "learner       iteration {}  {}  seen {:.1f} s ago{}\n"
      "  last iteration: collection {} (publication {})  optimisation {}  "
      "projection {}\n"
      "  share of wall: {}\n"
      "  ingest {}/s while collecting, end to end {}/s  ingested {}  live "
      "actors {}  late batches {}  rejected batches {}\n"
      "  {}\n",
      l.iteration, l.message, age,
      now - learner_->at > stale_after ? " (SILENT)" : "",
      Milliseconds(l.collection_s), Milliseconds(l.publication_s),
      Milliseconds(l.optimisation_s), Milliseconds(l.projection_s),
      StageShares(split), Human(l.transitions_per_second),
      std::isnan(run_rate) ? std::string("?") : Human(run_rate),
      Human(static_cast<double>(l.transitions)), l.live_actors, l.late_batches,
      l.rejected_batches, ThroughputVerdict(split));
}

std::string MonitorView::RenderActorRow(
    uint32_t id, const Seen& seen, Clock::time_point now,
    std::chrono::milliseconds stale_after) const {
  const ProcessReport& a = seen.report;
  const double e2e = EndToEndRate(seen);
  std::string row = fmt::format(
      "{:>6} {:>12} {:>12} {:>10} {:>18} {:>9} {:>5.0f}%  {:.1f} s ago{}\n", id,
      Human(a.transitions_per_second),
      std::isnan(e2e) ? std::string("?") : Human(e2e), a.episodes,
      fmt::format("{} {}", a.policy_version, PolicyLag(a, now)),
      a.configuration_version, 100 * a.idle_share, Seconds(now - seen.at),
      now - seen.at > stale_after ? " (SILENT)" : "");
  // An actor whose last assignment failed says why (until one succeeds).
  if (a.message.starts_with(kActorFailurePrefix))
    row += fmt::format("{:>6} {}\n", "", a.message);
  return row;
}

std::string MonitorView::RenderActorSummary(
    Clock::time_point now, std::chrono::milliseconds stale_after) const {
  size_t live = 0, silent = 0, failing = 0, simulating = 0;
  uint64_t workers = 0;
  std::vector<double> rates;
  for (const auto& [id, seen] : actors_) {
    const ProcessReport& a = seen.report;
    const bool quiet = now - seen.at > stale_after;
    silent += quiet;
    live += !quiet;
    failing += a.message.starts_with(kActorFailurePrefix);
    simulating += !quiet && a.message == "simulating";
    workers += std::max<uint32_t>(a.workers, 1);
    rates.push_back(a.transitions_per_second);
  }
  std::sort(rates.begin(), rates.end());
  const auto at = [&](double q) {
    return Human(rates[static_cast<size_t>(q * (rates.size() - 1))]);
  };
  return fmt::format(
      "actors        {} ({} rollout workers): {} live ({} simulating), {} "
      "silent, {} failing\n"
      "  busy rate/s: slowest {}, median {}, fastest {}; the {} slowest and "
      "the {} fastest:\n",
      actors_.size(), workers, live, simulating, silent, failing, at(0),
      at(0.5), at(1), kExtremeActorsShown, kExtremeActorsShown);
}

std::string MonitorView::Render(Clock::time_point now,
                                std::chrono::milliseconds stale_after) const {
  std::string out = fmt::format("run {}\n", run_id_.empty() ? "?" : run_id_);
  out += RenderLearner(now, stale_after);
  if (configurator_) {
    const ProcessReport& c = configurator_->report;
    out += fmt::format(
        "configurator  version {}  {}  seen {:.1f} s ago{}\n",
        c.configuration_version, c.message, Seconds(now - configurator_->at),
        now - configurator_->at > stale_after ? " (SILENT)" : "");
  } else {
    out += "configurator  not heard of\n";
  }
  if (actors_.empty()) return out + "  no actor heard of\n";
  // Every actor, or the slowest and the fastest of many, slowest first.
  std::vector<std::pair<uint32_t, const Seen*>> shown;
  for (const auto& [id, seen] : actors_) shown.emplace_back(id, &seen);
  if (actors_.size() > kActorRowsShown) {
    out += RenderActorSummary(now, stale_after);
    std::stable_sort(shown.begin(), shown.end(), [](auto& a, auto& b) {
      return a.second->report.transitions_per_second <
             b.second->report.transitions_per_second;
    });
    shown.erase(shown.begin() + kExtremeActorsShown,
                shown.end() - kExtremeActorsShown);
  }
  out += fmt::format("{:>6} {:>12} {:>12} {:>10} {:>18} {:>9} {:>6}  {}\n",
                     "actor", "busy rate/s", "end to end/s", "episodes",
                     "policy v (lag)", "config v", "idle", "last seen");
  for (const auto& [id, seen] : shown)
    out += RenderActorRow(id, *seen, now, stale_after);
  return out;
}

}  // namespace remps
