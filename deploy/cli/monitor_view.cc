#include "deploy/cli/monitor_view.h"

#include <fmt/format.h>

namespace remps {
namespace {

double Seconds(MonitorView::Clock::duration d) {
  return std::chrono::duration<double>(d).count();
}

// 12.3 M, 456 k, 789: rates and counts at a glance.
std::string Human(double value) {
  if (value >= 1e9) return fmt::format("{:.2f} G", value / 1e9);
  if (value >= 1e6) return fmt::format("{:.2f} M", value / 1e6);
  if (value >= 1e3) return fmt::format("{:.1f} k", value / 1e3);
  return fmt::format("{:.0f}", value);
}

std::string Milliseconds(double seconds) {
  return fmt::format("{:.1f} ms", seconds * 1e3);
}

}  // namespace

void MonitorView::Update(const ProcessReport& report, Clock::time_point now) {
  if (run_id_.empty()) run_id_ = report.run_id;
  if (report.run_id != run_id_) return;
  const Seen seen{report, now};
  switch (report.role) {
    case ProcessReport::Role::kLearner:
      learner_ = seen;
      break;
    case ProcessReport::Role::kConfigurator:
      configurator_ = seen;
      break;
    case ProcessReport::Role::kActor:
      actors_[report.process_id] = seen;
      break;
  }
}

std::string MonitorView::Render(Clock::time_point now,
                                std::chrono::milliseconds stale_after) const {
  const auto age = [&](const Seen& s) {
    const double seconds = Seconds(now - s.at);
    return fmt::format("{:.1f} s ago{}", seconds,
                       now - s.at > stale_after ? " (SILENT)" : "");
  };
  std::string out = fmt::format("run {}\n", run_id_.empty() ? "?" : run_id_);
  if (learner_) {
    const ProcessReport& l = learner_->report;
    out += fmt::format(
        "learner       iteration {}  {}  seen {}\n"
        "  last iteration: collection {} (publication {})  optimisation {}  "
        "projection {}\n"
        "  ingest {}/s  ingested {}  live actors {}  late batches {}  "
        "rejected batches {}\n",
        l.iteration, l.message, age(*learner_), Milliseconds(l.collection_s),
        Milliseconds(l.publication_s), Milliseconds(l.optimisation_s),
        Milliseconds(l.projection_s), Human(l.transitions_per_second),
        Human(static_cast<double>(l.transitions)), l.live_actors,
        l.late_batches, l.rejected_batches);
  } else {
    out += "learner       not heard of\n";
  }
  if (configurator_) {
    const ProcessReport& c = configurator_->report;
    out += fmt::format("configurator  version {}  {}  seen {}\n",
                       c.configuration_version, c.message, age(*configurator_));
  } else {
    out += "configurator  not heard of\n";
  }
  out += fmt::format("{:>6} {:>14} {:>10} {:>9} {:>9} {:>6}  {}\n", "actor",
                     "transitions/s", "episodes", "policy v", "config v",
                     "idle", "last seen");
  for (const auto& [id, seen] : actors_) {
    const ProcessReport& a = seen.report;
    out += fmt::format("{:>6} {:>14} {:>10} {:>9} {:>9} {:>5.0f}%  {}\n", id,
                       Human(a.transitions_per_second), a.episodes,
                       a.policy_version, a.configuration_version,
                       100 * a.idle_share, age(seen));
  }
  if (actors_.empty()) out += "  no actor heard of\n";
  return out;
}

}  // namespace remps
