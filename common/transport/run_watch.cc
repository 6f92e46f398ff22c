#include "common/transport/run_watch.h"

namespace remps {

Result<std::unique_ptr<RunWatch>> RunWatch::Create(
    Bus& bus, std::string run_id, std::chrono::milliseconds silence_limit,
    const Clock& clock, bool reports) {
  auto watch = std::unique_ptr<RunWatch>(
      new RunWatch(std::move(run_id), silence_limit, clock));
  if (reports) {
    REMPS_ASSIGN_OR_RETURN(watch->reports_, bus.SubscribeReports());
  }
  return watch;
}

void RunWatch::Poll() {
  if (!reports_) return;
  while (auto delivery = reports_->Take()) {
    if (!delivery->message) continue;
    const ProcessReport& report = *delivery->message;
    if (report.run_id != run_id_ ||
        report.role != ProcessReport::Role::kLearner)
      continue;
    learner_seen_ = true;
    last_heard_ = clock_.Now();
    if (report.run_ended) ended_ = report.message;
  }
}

std::optional<std::string> RunWatch::StopReason() const {
  if (ended_) {
    return "the run ended" +
           (ended_->empty() ? std::string() : " (learner: " + *ended_ + ")");
  }
  const auto silent = clock_.Now() - last_heard_;
  // Without reports a heard learner can be quiet for long (an operator
  // deciding on a manual approval): only its absence from the start counts.
  if (silent > silence_limit_ && (reports_ || !learner_seen_)) {
    const std::string seconds = std::to_string(
        std::chrono::duration_cast<std::chrono::seconds>(silent).count());
    return learner_seen_
               ? "the learner of run " + run_id_ + " has been silent for " +
                     seconds + " s"
               : "no learner of run " + run_id_ + " was heard of in " +
                     seconds + " s (is the run id right? is the learner up?)";
  }
  return std::nullopt;
}

}  // namespace remps
