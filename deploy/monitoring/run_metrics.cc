#include "deploy/monitoring/run_metrics.h"

#include <cmath>

#include "common/base/clock.h"
#include "common/transport/batch_validation.h"

namespace remps {
namespace {

using prometheus::BuildCounter;
using prometheus::BuildGauge;
using prometheus::BuildHistogram;

std::string RoleName(ProcessReport::Role role) {
  switch (role) {
    case ProcessReport::Role::kActor:
      return "actor";
    case ProcessReport::Role::kLearner:
      return "learner";
    case ProcessReport::Role::kConfigurator:
      return "configurator";
  }
  return "unknown";
}

// "return_mean" → the gauge remps_learner_return, …: the learning curve as
// metrics.csv has it.
struct CurveQuantity {
  const char* name;
  const char* help;
  double ProcessReport::*value;
};
constexpr CurveQuantity kCurve[] = {
    {"remps_learner_return",
     "mean return of the episodes finished in the last iteration's sample set",
     &ProcessReport::return_mean},
    {"remps_learner_reward",
     "mean reward per transition in the last iteration's sample set",
     &ProcessReport::reward_mean},
    {"remps_learner_exact_j",
     "exact expected return J(theta, omega) after the last iteration (where an "
     "exact model is known)",
     &ProcessReport::j_exact},
    {"remps_learner_eta",
     "the dual variable eta of the last REMPS optimisation",
     &ProcessReport::eta},
    {"remps_learner_kl",
     "KL divergence of the last iteration's reweighted distribution from the "
     "sampling one",
     &ProcessReport::kl},
    {"remps_learner_ess",
     "effective sample size of the last iteration's weights",
     &ProcessReport::ess},
    {"remps_learner_primal", "the last projection's objective",
     &ProcessReport::primal},
};

constexpr const char* kStages[] = {"collection", "publication", "optimisation",
                                   "projection"};

}  // namespace

void RunMetrics::TotalCounter::Set(double total) {
  // A total below the last one comes from a restarted process counting from
  // zero: all of it is new.
  counter->Increment(total >= last_total ? total - last_total : total);
  last_total = total;
}

RunMetrics::RunMetrics()
    : registry_(std::make_shared<prometheus::Registry>()),
      actor_transitions_(BuildCounter()
                             .Name("remps_actor_transitions_total")
                             .Help("transitions the actor simulated and sent")
                             .Register(*registry_)),
      actor_episodes_(BuildCounter()
                          .Name("remps_actor_episodes_total")
                          .Help("episodes the actor simulated")
                          .Register(*registry_)),
      actor_busy_rate_(BuildGauge()
                           .Name("remps_actor_busy_transitions_per_second")
                           .Help("the actor's simulation rate while busy")
                           .Register(*registry_)),
      actor_idle_(BuildGauge()
                      .Name("remps_actor_idle_ratio")
                      .Help("share of the actor's life spent waiting for work")
                      .Register(*registry_)),
      actor_policy_version_(BuildGauge()
                                .Name("remps_actor_policy_version")
                                .Help("version of the policy parameters the "
                                      "actor holds")
                                .Register(*registry_)),
      actor_configuration_version_(
          BuildGauge()
              .Name("remps_actor_configuration_version")
              .Help("version of the configuration the actor simulates")
              .Register(*registry_)),
      actor_last_report_age_(BuildGauge()
                                 .Name("remps_actor_last_report_age_seconds")
                                 .Help("seconds since the actor's last report")
                                 .Register(*registry_)),
      actor_up_(BuildGauge()
                    .Name("remps_actor_up")
                    .Help("1 while the actor reports, 0 once it has been "
                          "silent for 2 s")
                    .Register(*registry_)),
      learner_iteration_(BuildGauge()
                             .Name("remps_learner_iteration")
                             .Help("the last iteration the learner completed "
                                   "(0-based, as in metrics.csv)")
                             .Register(*registry_)),
      learner_stage_seconds_(BuildGauge()
                                 .Name("remps_learner_stage_seconds")
                                 .Help("time the last iteration spent in each "
                                       "stage")
                                 .Register(*registry_)),
      learner_stage_histogram_(
          BuildHistogram()
              .Name("remps_learner_stage_duration_seconds")
              .Help("time each iteration spent in each stage")
              .Register(*registry_)),
      learner_ingest_rate_(
          BuildGauge()
              .Name("remps_learner_ingest_transitions_per_second")
              .Help("accepted transitions per second while collecting, last "
                    "iteration")
              .Register(*registry_)),
      learner_ingested_(BuildCounter()
                            .Name("remps_learner_ingested_transitions_total")
                            .Help("transitions the learner accepted")
                            .Register(*registry_)),
      learner_live_actors_(BuildGauge()
                               .Name("remps_learner_live_actors")
                               .Help("actors the learner counts as live")
                               .Register(*registry_)),
      learner_late_batches_(
          BuildCounter()
              .Name("remps_learner_late_batches_total")
              .Help("batches finished after their iteration closed (expected, "
                    "unused)")
              .Register(*registry_)),
      learner_rejected_batches_(
          BuildCounter()
              .Name("remps_learner_rejected_batches_total")
              .Help("batches the learner rejected, by "
                    "kind")
              .Register(*registry_)),
      learner_waiting_(
          BuildGauge()
              .Name("remps_learner_waiting_for_configurator_seconds")
              .Help("how long the learner has been waiting for the "
                    "configurator's decision (0 when not waiting)")
              .Register(*registry_)),
      learner_last_report_age_(
          BuildGauge()
              .Name("remps_learner_last_report_age_seconds")
              .Help("seconds since the learner's last "
                    "report")
              .Register(*registry_)),
      run_ended_(BuildGauge()
                     .Name("remps_run_ended")
                     .Help("1 once the learner announced the end of the run")
                     .Register(*registry_)),
      configurator_decisions_(
          BuildCounter()
              .Name("remps_configurator_decisions_total")
              .Help("the configurator's decisions, by outcome (applied, "
                    "clipped, rejected)")
              .Register(*registry_)),
      configurator_awaiting_approval_(
          BuildGauge()
              .Name("remps_configurator_awaiting_approval")
              .Help("1 while a decision waits for an operator's verdict")
              .Register(*registry_)),
      configurator_version_(BuildGauge()
                                .Name("remps_configurator_version")
                                .Help("version of the last configuration "
                                      "decided")
                                .Register(*registry_)),
      configurator_omega_(BuildGauge()
                              .Name("remps_configurator_omega")
                              .Help("the configuration in force, per "
                                    "dimension")
                              .Register(*registry_)),
      configurator_last_report_age_(
          BuildGauge()
              .Name("remps_configurator_last_report_age_seconds")
              .Help("seconds since the configurator's last report")
              .Register(*registry_)) {
  for (const CurveQuantity& q : kCurve) {
    learner_curve_[q.name] =
        &BuildGauge().Name(q.name).Help(q.help).Register(*registry_);
  }
}

prometheus::Labels RunMetrics::Labels(const ProcessReport& report) const {
  prometheus::Labels labels = {{"run_id", report.run_id},
                               {"role", RoleName(report.role)}};
  if (report.role == ProcessReport::Role::kActor)
    labels["actor"] = std::to_string(report.process_id);
  return labels;
}

void RunMetrics::SetGauge(prometheus::Family<prometheus::Gauge>& family,
                          const prometheus::Labels& labels, double value) {
  family.Add(labels).Set(value);
}

RunMetrics::TotalCounter& RunMetrics::CounterOf(
    prometheus::Family<prometheus::Counter>& family,
    const prometheus::Labels& labels) {
  prometheus::Labels key = labels;
  key["__family"] = family.GetName();
  TotalCounter& total = counters_[key];
  if (total.counter == nullptr) total.counter = &family.Add(labels);
  return total;
}

void RunMetrics::Update(const ProcessReport& report, Clock::time_point now) {
  switch (report.role) {
    case ProcessReport::Role::kActor:
      UpdateActor(report, now);
      break;
    case ProcessReport::Role::kLearner:
      UpdateLearner(report, now);
      break;
    case ProcessReport::Role::kConfigurator:
      UpdateConfigurator(report, now);
      break;
  }
}

RunMetrics::ActorSeries& RunMetrics::ActorOf(const ProcessReport& report) {
  const auto key = std::make_pair(report.run_id, report.process_id);
  auto found = actors_.find(key);
  if (found != actors_.end()) return found->second;
  const prometheus::Labels labels = Labels(report);
  ActorSeries series{
      .transitions = {.counter = &actor_transitions_.Add(labels)},
      .episodes = {.counter = &actor_episodes_.Add(labels)},
      .busy_rate = &actor_busy_rate_.Add(labels),
      .idle = &actor_idle_.Add(labels),
      .policy_version = &actor_policy_version_.Add(labels),
      .configuration_version = &actor_configuration_version_.Add(labels),
      .last_report_age = &actor_last_report_age_.Add(labels),
      .up = &actor_up_.Add(labels)};
  return actors_.emplace(key, series).first->second;
}

void RunMetrics::UpdateActor(const ProcessReport& report,
                             Clock::time_point now) {
  ActorSeries& a = ActorOf(report);
  a.transitions.Set(static_cast<double>(report.transitions));
  a.episodes.Set(static_cast<double>(report.episodes));
  a.busy_rate->Set(report.transitions_per_second);
  a.idle->Set(report.idle_share);
  a.policy_version->Set(static_cast<double>(report.policy_version));
  a.configuration_version->Set(
      static_cast<double>(report.configuration_version));
  // Just heard: the rest of the ages move on in Refresh.
  a.last_report = now;
  a.last_report_age->Set(0);
  a.up->Set(1);
}

void RunMetrics::UpdateLearner(const ProcessReport& report,
                               Clock::time_point now) {
  const prometheus::Labels labels = Labels(report);
  learner_seen_[report.run_id] = now;
  SetGauge(learner_last_report_age_, labels, 0);
  SetGauge(run_ended_, labels, report.run_ended ? 1 : 0);
  SetGauge(learner_waiting_, labels, report.waiting_for_configurator_s);
  CounterOf(learner_ingested_, labels)
      .Set(static_cast<double>(report.transitions));
  // Reports before the first iteration carry no iteration figures.
  if (report.completed_iterations == 0) return;
  SetGauge(learner_iteration_, labels, static_cast<double>(report.iteration));
  SetGauge(learner_ingest_rate_, labels, report.transitions_per_second);
  SetGauge(learner_live_actors_, labels, report.live_actors);
  CounterOf(learner_late_batches_, labels)
      .Set(static_cast<double>(report.late_batches));
  for (size_t k = 0;
       k < report.rejected_by_kind.size() && k < std::size(kAllBatchRejections);
       ++k) {
    prometheus::Labels kind = labels;
    kind["kind"] = std::string(BatchRejectionName(kAllBatchRejections[k]));
    CounterOf(learner_rejected_batches_, kind)
        .Set(static_cast<double>(report.rejected_by_kind[k]));
  }
  const double stages[] = {report.collection_s - report.publication_s,
                           report.publication_s, report.optimisation_s,
                           report.projection_s};
  const auto seen = observed_iteration_.find(report.run_id);
  const bool new_iteration =
      seen == observed_iteration_.end() || seen->second != report.iteration;
  for (size_t s = 0; s < std::size(kStages); ++s) {
    prometheus::Labels stage = labels;
    stage["stage"] = kStages[s];
    SetGauge(learner_stage_seconds_, stage, stages[s]);
    if (new_iteration) {
      learner_stage_histogram_
          .Add(stage,
               prometheus::Histogram::BucketBoundaries{
                   0.001, 0.0025, 0.005, 0.01, 0.025, 0.05, 0.1, 0.25, 0.5, 1,
                   2.5, 5, 10, 25, 60})
          .Observe(stages[s]);
    }
  }
  observed_iteration_[report.run_id] = report.iteration;
  for (const CurveQuantity& q : kCurve) {
    const double value = report.*(q.value);
    // Only what is known: no series for J without an exact model.
    if (!std::isnan(value)) SetGauge(*learner_curve_[q.name], labels, value);
  }
}

void RunMetrics::UpdateConfigurator(const ProcessReport& report,
                                    Clock::time_point now) {
  const prometheus::Labels labels = Labels(report);
  configurator_seen_[report.run_id] = now;
  SetGauge(configurator_last_report_age_, labels, 0);
  const std::pair<const char*, uint64_t> outcomes[] = {
      {"applied", report.applied},
      {"clipped", report.clipped},
      {"rejected", report.rejected}};
  for (const auto& [outcome, total] : outcomes) {
    prometheus::Labels with = labels;
    with["outcome"] = outcome;
    CounterOf(configurator_decisions_, with).Set(static_cast<double>(total));
  }
  SetGauge(configurator_awaiting_approval_, labels,
           report.awaiting_approval ? 1 : 0);
  SetGauge(configurator_version_, labels,
           static_cast<double>(report.configuration_version));
  for (size_t d = 0; d < report.omega.size(); ++d) {
    prometheus::Labels dimension = labels;
    dimension["dimension"] = std::to_string(d);
    SetGauge(configurator_omega_, dimension, report.omega[d]);
  }
}

void RunMetrics::Refresh(Clock::time_point now) {
  for (auto& [key, a] : actors_) {
    const auto age = now - a.last_report;
    a.last_report_age->Set(Seconds(age));
    a.up->Set(age <= kSilentAfter ? 1 : 0);
  }
  for (const auto& [run, seen] : learner_seen_) {
    SetGauge(learner_last_report_age_, {{"run_id", run}, {"role", "learner"}},
             Seconds(now - seen));
  }
  for (const auto& [run, seen] : configurator_seen_) {
    SetGauge(configurator_last_report_age_,
             {{"run_id", run}, {"role", "configurator"}}, Seconds(now - seen));
  }
}

}  // namespace remps
