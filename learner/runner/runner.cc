#include "learner/runner/runner.h"

#include <google/protobuf/text_format.h>
#include <spdlog/fmt/fmt.h>
#include <spdlog/spdlog.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <fstream>
#include <optional>
#include <sstream>

#include "checkpoint.pb.h"
#include "common/base/build_info.h"
#include "common/base/file_io.h"
#include "common/base/number_list.h"
#include "common/base/run_dir_lock.h"
#include "common/config/experiment_config.h"
#include "common/model/model_fitting.h"
#include "common/registry/registry.h"
#include "learner/refit/online_refit.h"
#include "learner/runner/algorithm_factory.h"
#include "learner/runner/checkpoint_io.h"
#include "learner/runner/memory_estimate.h"
#include "learner/runner/metrics_writer.h"
#include "learner/runner/summary_text.h"
#include "learner/runner/transport_stats_writer.h"
#include "learner/sampling/in_process_sampler.h"

namespace remps {
namespace {

using Clock = std::chrono::steady_clock;

double Since(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

std::string Seconds(double s) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.2f", s);
  return buffer;
}

std::string Vector(const std::vector<double>& v) {
  std::string out = "[";
  char buffer[32];
  for (size_t i = 0; i < v.size() && i < 4; ++i) {
    std::snprintf(buffer, sizeof buffer, "%s%.4g", i ? ", " : "", v[i]);
    out += buffer;
  }
  return out + (v.size() > 4 ? ", …]" : "]");
}

// "-" for quantities an algorithm does not have (NaN), the number otherwise.
std::string Number(double value, const char* format) {
  if (std::isnan(value)) return "-";
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, format, value);
  return buffer;
}

// ω by name where the environment names its coordinates ("[friction=0.1]"),
// as a plain vector where it does not (omega_0, ...).
std::string Omega(const std::vector<double>& omega,
                  const std::vector<std::string>& names) {
  const bool named = names.size() == omega.size() && !omega.empty() &&
                     names[0].rfind("omega_", 0) != 0;
  if (!named || omega.size() > 4) return Vector(omega);
  std::string out = "[";
  char buffer[32];
  for (size_t i = 0; i < omega.size(); ++i) {
    std::snprintf(buffer, sizeof buffer, "%.4g", omega[i]);
    out += (i ? ", " : "") + names[i] + "=" + buffer;
  }
  return out + "]";
}

std::string ProgressLine(const MetricsRow& row, uint64_t total,
                         const std::vector<std::string>& omega_names) {
  char line[512];
  std::snprintf(
      line, sizeof line,
      "iteration %4llu (%llu/%llu)  return %9s  reward %8s  J %s  eta %9s  "
      "kl %8s  theta %s  omega %s  %.2fs",
      static_cast<unsigned long long>(row.iteration),
      static_cast<unsigned long long>(row.iteration + 1),
      static_cast<unsigned long long>(total),
      Number(row.return_mean, "%.3f").c_str(),
      Number(row.reward_mean, "%.4f").c_str(),
      row.j_exact ? Number(*row.j_exact, "%.6f").c_str() : "-",
      Number(row.eta, "%.3g").c_str(), Number(row.kl, "%.2g").c_str(),
      Vector(row.theta).c_str(), Omega(row.omega, omega_names).c_str(),
      row.wall_s);
  return line;
}

// Rewrites a per-iteration CSV of the run (metrics.csv, status.csv,
// actors.csv: the iteration first) without the rows of iterations >= first: a
// stop between a row and its checkpoint leaves rows the resumed run writes
// again. A missing file is an error only when `required`.
Status KeepRowsBefore(const std::filesystem::path& path, uint64_t first,
                      bool required) {
  if (!required && !std::filesystem::exists(path)) return OkStatus();
  std::ifstream in(path);
  if (!in) return NotFoundError("no '" + path.string() + "' to resume");
  std::string kept, line;
  std::getline(in, line);
  kept = line + "\n";
  while (std::getline(in, line)) {
    // A torn last row (no number before its first comma) is dropped.
    const auto iteration = ParseUnsigned(line.substr(0, line.find(',')));
    if (iteration && *iteration < first) kept += line + "\n";
  }
  return WriteFileAtomically(path, kept);
}

// The per-iteration records of summary.pb.txt for the rows metrics.csv kept: a
// resumed run's summary describes the whole run, not only its last part.
Status SummaryFromMetrics(const std::filesystem::path& path,
                          state::RunSummary& summary) {
  std::ifstream in(path);
  std::string line;
  if (!std::getline(in, line))
    return NotFoundError("no '" + path.string() + "' to resume");
  std::vector<std::string> names;
  std::stringstream header(line);
  for (std::string name; std::getline(header, name, ',');)
    names.push_back(name);
  const auto column = [&](const std::string& name) {
    return std::find(names.begin(), names.end(), name) - names.begin();
  };
  const size_t iteration = column("iteration"), samples = column("samples"),
               returns = column("return_mean"), j = column("j_exact");
  while (std::getline(in, line)) {
    std::vector<std::string> cells;
    std::stringstream row(line);
    for (std::string cell; std::getline(row, cell, ',');) cells.push_back(cell);
    if (cells.size() != names.size()) continue;  // KeepRowsBefore's rule
    auto* record = summary.add_iterations();
    record->set_iteration(ParseUnsigned(cells[iteration]).value_or(0));
    record->set_samples(ParseUnsigned(cells[samples]).value_or(0));
    record->set_return_mean(ParseNumber(cells[returns]).value_or(NAN));
    if (j < cells.size() && !cells[j].empty()) {
      if (const auto value = ParseNumber(cells[j])) record->set_j_exact(*value);
    }
  }
  return OkStatus();
}

// One paragraph of provenance.txt: what made (or resumed) the run.
std::string Provenance(const config::ExperimentConfig& config,
                       const RunOptions& options, const char* what) {
  const BuildInfo& build = GetBuildInfo();
  const std::time_t now = std::time(nullptr);
  char when[32];
  std::strftime(when, sizeof when, "%Y-%m-%dT%H:%M:%SZ", std::gmtime(&now));
  const std::string sampler =
      !options.sampler_note.empty()
          ? options.sampler_note
          : "in-process, " +
                std::to_string(config.has_sampler_threads()
                                   ? config.sampler_threads()
                                   : 1) +
                " sampler thread(s)";
  return fmt::format(
      "{} {}\nremps {}, commit {}{}\nbuild {}, {}, -march {}\nhost {}\n"
      "sampler {}\nseed {}\n",
      what, when, build.version, build.commit,
      build.dirty ? " with changed tracked files" : "", build.compiler,
      build.build_type, build.arch, HostCpu(), sampler,
      config.has_seed() ? config.seed() : 1);
}

Status PrepareRunDir(const config::ExperimentConfig& config,
                     const std::filesystem::path& dir) {
  std::error_code error;
  std::filesystem::create_directories(dir, error);
  if (error)
    return IoError("cannot create run directory '" + dir.string() +
                   "': " + error.message());
  if (std::filesystem::exists(dir / "metrics.csv")) {
    return FailedPreconditionError(
        "run directory '" + dir.string() +
        "' already holds a run (metrics.csv); choose another "
        "--out or remove it");
  }
  std::string text;
  google::protobuf::TextFormat::PrintToString(config, &text);
  return WriteFileAtomically(dir / "config.txt", text);
}

// provenance.txt: a fresh run's first paragraph, or a resume's next one.
Status RecordProvenance(const config::ExperimentConfig& config,
                        const RunOptions& options, bool resumed) {
  const std::filesystem::path path = options.run_dir / "provenance.txt";
  std::string text;
  if (resumed && std::filesystem::exists(path)) {
    REMPS_ASSIGN_OR_RETURN(text,
                           ReadRegularFile(path, 1 << 20, "provenance file"));
    text += "\n";
  }
  text += Provenance(config, options, resumed ? "resumed" : "started");
  return WriteFileAtomically(path, text);
}

// One run of an experiment, in the steps RunExperiment takes: build the
// parts, restore or prepare the run directory, then per iteration collect,
// step the algorithm, record and checkpoint, and finally write the summary.
class ExperimentRun {
 public:
  ExperimentRun(const config::ExperimentConfig& config,
                const RunOptions& options)
      : config_(config),
        options_(options),
        iterations_(config.has_iterations() ? config.iterations() : 100),
        seed_(config.has_seed() ? config.seed() : 1) {
    summary_.set_run_id(config.name());
    *summary_.mutable_config() = config;
  }

  Status Build();
  Status RestoreOrPrepare();
  Status RunIterations();
  Result<RunOutcome> Finish();

 private:
  // "iteration k (of N)": iterations are numbered from 0 everywhere — the
  // console, metrics.csv, status.csv, the monitor and the plots.
  std::string Where(uint64_t k) const {
    return "iteration " + std::to_string(k) + " (of " +
           std::to_string(iterations_) + ")";
  }
  Status RunIteration(uint64_t k);
  Result<SampleStats> CollectSamples(uint64_t k, MetricsRow& row);
  Status RecordIteration(const MetricsRow& row, const SampleStats& stats);
  Status WriteCheckpoint(uint64_t completed);
  void CheckModelBias(uint64_t k);

  const config::ExperimentConfig& config_;
  const RunOptions& options_;
  const uint64_t iterations_, seed_;
  std::unique_ptr<ConfMdp> env_;
  std::unique_ptr<Policy> policy_;
  std::unique_ptr<OnlineRefit> refit_;  // runs with model.refit
  // A learned model that is not refitted, kept to check it (CheckModelBias);
  // the refits that were checked.
  std::optional<GaussianMlpModel> learned_model_;
  std::optional<uint32_t> refits_checked_;
  std::unique_ptr<Algorithm> algorithm_;
  std::unique_ptr<Sampler> sampler_;
  std::optional<state::Checkpoint> resumed_;
  std::optional<MetricsWriter> metrics_;
  std::optional<TransportStatsWriter>
      transport_log_;  // opened by the first stats
  std::optional<TransitionBatch> batch_;
  state::RunSummary summary_;
  std::vector<double> theta_, omega_;
  uint64_t first_ = 0, total_transitions_ = 0;
  double earlier_s_ = 0;  // wall time of the parts before a resume
  Clock::time_point start_ = Clock::now();
};

Status ExperimentRun::Build() {
  REMPS_ASSIGN_OR_RETURN(env_, MakeEnvironment(config_.environment()));
  REMPS_RETURN_IF_ERROR(CheckRunFitsInMemory(config_, env_->spec()));
  REMPS_ASSIGN_OR_RETURN(policy_,
                         MakePolicy(config_.policy(), env_->spec(), seed_));
  if (config_.model().has_refit()) {
    REMPS_ASSIGN_OR_RETURN(GaussianMlpModel model,
                           LoadLearnedModel(config_, env_->spec()));
    REMPS_ASSIGN_OR_RETURN(
        refit_, OnlineRefit::Create(config_, std::move(model),
                                    env_->spec().name, options_.run_dir));
  } else if (!config_.model().learned_model_path().empty()) {
    REMPS_ASSIGN_OR_RETURN(learned_model_,
                           LoadLearnedModel(config_, env_->spec()));
  }
  REMPS_ASSIGN_OR_RETURN(algorithm_,
                         MakeAlgorithm(config_, env_->spec(), *policy_,
                                       refit_ ? refit_->model() : nullptr));
  if (options_.make_sampler) {
    REMPS_ASSIGN_OR_RETURN(sampler_,
                           options_.make_sampler(*env_, *policy_, seed_));
  } else {
    const int threads =
        config_.has_sampler_threads() ? config_.sampler_threads() : 1;
    REMPS_ASSIGN_OR_RETURN(
        sampler_, InProcessSampler::Create(*env_, *policy_, seed_, threads,
                                           EpisodeLimit(config_)));
  }
  return OkStatus();
}

Status ExperimentRun::RestoreOrPrepare() {
  if (!options_.resume) {
    REMPS_RETURN_IF_ERROR(PrepareRunDir(config_, options_.run_dir));
    return RecordProvenance(config_, options_, /*resumed=*/false);
  }
  REMPS_RETURN_IF_ERROR(RecordProvenance(config_, options_, /*resumed=*/true));
  REMPS_ASSIGN_OR_RETURN(resumed_,
                         ReadCheckpoint(options_.run_dir / "checkpoint.pb"));
  REMPS_RETURN_IF_ERROR(CheckResumable(resumed_->config(), config_));
  REMPS_RETURN_IF_ERROR(policy_->SetParams(
      std::vector<double>(resumed_->theta().begin(), resumed_->theta().end())));
  REMPS_RETURN_IF_ERROR(env_->Configure(
      std::vector<double>(resumed_->omega().begin(), resumed_->omega().end())));
  REMPS_RETURN_IF_ERROR(algorithm_->RestoreState(*resumed_));
  first_ = resumed_->completed_iterations();
  if (refit_) {
    REMPS_RETURN_IF_ERROR(refit_->Restore(*resumed_));
    // A refit running or due when the run stopped runs again, from the
    // same data.
    REMPS_RETURN_IF_ERROR(refit_->AfterCheckpoint(first_, iterations_));
  }
  if (first_ >= iterations_) {
    return FailedPreconditionError("the run in '" + options_.run_dir.string() +
                                   "' has " + std::to_string(first_) +
                                   " iterations already; resume it with more "
                                   "(--set iterations=N, N > " +
                                   std::to_string(first_) + ")");
  }
  total_transitions_ = resumed_->total_transitions();
  earlier_s_ = resumed_->elapsed_s();
  REMPS_RETURN_IF_ERROR(KeepRowsBefore(options_.run_dir / "metrics.csv", first_,
                                       /*required=*/true));
  for (const char* file : {"status.csv", "actors.csv"}) {
    REMPS_RETURN_IF_ERROR(
        KeepRowsBefore(options_.run_dir / file, first_, /*required=*/false));
  }
  return SummaryFromMetrics(options_.run_dir / "metrics.csv", summary_);
}

Status ExperimentRun::RunIterations() {
  theta_.assign(policy_->params().begin(), policy_->params().end());
  omega_.assign(env_->configuration().begin(), env_->configuration().end());
  REMPS_ASSIGN_OR_RETURN(metrics_,
                         MetricsWriter::Open(options_.run_dir / "metrics.csv",
                                             static_cast<int>(theta_.size()),
                                             static_cast<int>(omega_.size()),
                                             resumed_.has_value()));
  REMPS_RETURN_IF_ERROR(WriteConfigurationColumns(
      options_.run_dir, env_->spec().configuration_space));
  const uint64_t budget =
      TransitionBudget(config_, env_->spec().max_episode_steps);
  batch_.emplace(env_->spec().observation_space.dim(),
                 env_->spec().action_space.dim(),
                 algorithm_->uses_samples() ? budget : 1);
  start_ = Clock::now();
  for (uint64_t k = first_; k < iterations_; ++k)
    REMPS_RETURN_IF_ERROR(RunIteration(k));
  return OkStatus();
}

Status ExperimentRun::RunIteration(uint64_t k) {
  const auto iteration_start = Clock::now();
  MetricsRow row{.iteration = k, .theta = theta_, .omega = omega_};
  SampleStats stats;
  if (algorithm_->uses_samples()) {
    Result<SampleStats> collected = CollectSamples(k, row);
    if (!collected) return std::unexpected(collected.error());
    stats = std::move(*collected);
  }
  row.collection_s = Since(iteration_start);
  if (refit_) REMPS_RETURN_IF_ERROR(refit_->BeforeStep(k));
  if (algorithm_->uses_samples()) CheckModelBias(k);
  row.j_exact = ExactAverageReward(config_.environment(), theta_, omega_);
  const Result<IterationResult> step = algorithm_->Step(
      {.samples = algorithm_->uses_samples() ? &*batch_ : nullptr,
       .theta = theta_,
       .omega = omega_,
       .iteration = k});
  if (!step) return std::unexpected(step.error().WithContext(Where(k)));
  row.primal = step->primal;
  row.eta = step->eta;
  row.kl = step->kl;
  row.ess = step->ess;
  row.optimisation_s = step->optimisation_s;
  row.projection_s = step->projection_s;
  row.projection_evaluations = step->projection_evaluations;
  row.wall_s = Since(iteration_start);
  REMPS_RETURN_IF_ERROR(RecordIteration(row, stats));
  if (refit_) REMPS_RETURN_IF_ERROR(refit_->AddIteration(k, omega_, *batch_));
  theta_ = step->theta;
  omega_ = step->omega;
  total_transitions_ += row.samples;
  REMPS_RETURN_IF_ERROR(WriteCheckpoint(k + 1));
  if (refit_) {
    REMPS_RETURN_IF_ERROR(refit_->AfterCheckpoint(k + 1, iterations_));
  }
  return OkStatus();
}

// The learned model in force, against this iteration's samples — drawn from
// the environment itself and never trained on: at the first iteration this
// process runs and after each refit put in force. A model biased in ω would
// steer ω the wrong way without a sign in the returns until it is too late.
void ExperimentRun::CheckModelBias(uint64_t k) {
  const TransitionModel* model = nullptr;
  if (refit_) {
    if (refits_checked_ == refit_->refits()) return;
    refits_checked_ = refit_->refits();
    model = refit_->model().get();
  } else if (learned_model_ && k == first_) {
    model = &*learned_model_;
  }
  if (model == nullptr || batch_->size() == 0) return;
  const TransitionBatch& b = *batch_;
  ModelDataset data{.state_dim = b.state_dim(),
                    .action_dim = b.action_dim(),
                    .configuration_dim = static_cast<int>(omega_.size())};
  std::vector<double> s, a, s_next;
  for (size_t i = 0; i < b.size(); ++i) {
    s.assign(b.state(i).begin(), b.state(i).end());
    a.assign(b.action(i).begin(), b.action(i).end());
    s_next.assign(b.next_state(i).begin(), b.next_state(i).end());
    data.Append(s, a, s_next, omega_);
  }
  const auto score = SummariseOmegaScore(*model, data);
  if (!score) return;  // samples the model cannot score give no verdict
  if (const auto warning =
          OmegaBiasWarning(*score, env_->spec().configuration_space.names)) {
    spdlog::warn("{}: on this iteration's samples {}", Where(k), *warning);
  }
}

Result<SampleStats> ExperimentRun::CollectSamples(uint64_t k, MetricsRow& row) {
  Result<SampleStats> collected = sampler_->Collect(theta_, omega_, k, *batch_);
  if (!collected)
    return std::unexpected(collected.error().WithContext(Where(k)));
  // The configurator may have clipped ω: the iteration continues from the ω
  // the samples were drawn under.
  if (collected->applied_omega) {
    omega_ = *collected->applied_omega;
    row.omega = omega_;
  }
  row.samples = collected->transitions;
  row.episodes = collected->episodes;
  row.return_mean = collected->return_mean;
  row.length_mean = collected->length_mean;
  row.reward_mean = collected->reward_mean;
  return collected;
}

Status ExperimentRun::RecordIteration(const MetricsRow& row,
                                      const SampleStats& stats) {
  REMPS_RETURN_IF_ERROR(metrics_->Write(row));
  const IterationStats times{
      .iteration = row.iteration,
      .collection_s = row.collection_s,
      .optimisation_s = row.optimisation_s,
      .projection_s = row.projection_s,
      .wall_s = row.wall_s,
      .projection_evaluations = row.projection_evaluations,
      .return_mean = row.return_mean,
      .reward_mean = row.reward_mean,
      .j_exact = row.j_exact.value_or(NAN),
      .eta = row.eta,
      .kl = row.kl,
      .ess = row.ess,
      .primal = row.primal};
  if (stats.transport) {
    if (!transport_log_) {
      REMPS_ASSIGN_OR_RETURN(
          transport_log_,
          TransportStatsWriter::Open(options_.run_dir, resumed_.has_value()));
    }
    REMPS_RETURN_IF_ERROR(transport_log_->Write(times, *stats.transport));
  }
  sampler_->ReportIteration(times, stats);
  if (options_.progress) {
    options_.progress(
        ProgressLine(row, iterations_, env_->spec().configuration_space.names));
  }
  auto* summary_row = summary_.add_iterations();
  summary_row->set_iteration(row.iteration);
  summary_row->set_samples(row.samples);
  summary_row->set_return_mean(row.return_mean);
  if (row.j_exact) summary_row->set_j_exact(*row.j_exact);
  return OkStatus();
}

Status ExperimentRun::WriteCheckpoint(uint64_t completed) {
  state::Checkpoint checkpoint;
  checkpoint.set_run_id(config_.name());
  *checkpoint.mutable_config() = config_;
  checkpoint.set_completed_iterations(completed);
  for (double t : theta_) checkpoint.add_theta(t);
  for (double w : omega_) checkpoint.add_omega(w);
  checkpoint.set_policy_version(completed);
  checkpoint.set_configuration_version(completed);
  checkpoint.set_total_transitions(total_transitions_);
  checkpoint.set_elapsed_s(earlier_s_ + Since(start_));
  algorithm_->SaveState(checkpoint);
  if (refit_) refit_->SaveState(checkpoint);
  return remps::WriteCheckpoint(options_.run_dir / "checkpoint.pb", checkpoint);
}

Result<RunOutcome> ExperimentRun::Finish() {
  const double part_s = Since(start_);
  RunOutcome outcome{.theta = theta_,
                     .omega = omega_,
                     .iterations = iterations_,
                     .wall_s = earlier_s_ + part_s};
  summary_.set_status("completed");
  std::string text;
  google::protobuf::TextFormat::PrintToString(summary_, &text);
  REMPS_RETURN_IF_ERROR(
      WriteFileAtomically(options_.run_dir / "summary.pb.txt", text));
  // Last: its presence says the run has ended (finished_run_view.h).
  REMPS_RETURN_IF_ERROR(WriteFileAtomically(
      options_.run_dir / "summary.txt",
      ReadableSummary(summary_, theta_, omega_, outcome.wall_s)));
  if (options_.progress) {
    // A resumed run reports the whole run, then the part this process ran.
    const std::string part =
        resumed_ ? " (resumed at iteration " + std::to_string(first_) + ": " +
                       std::to_string(iterations_ - first_) +
                       " iterations in " + Seconds(part_s) + " s)"
                 : "";
    options_.progress("done: " + std::to_string(iterations_) +
                      " iterations in " + Seconds(outcome.wall_s) + " s" +
                      part + "; final theta " + Vector(theta_) + " omega " +
                      Vector(omega_) + "; run directory " +
                      options_.run_dir.string());
  }
  return outcome;
}

}  // namespace

Result<RunOutcome> RunExperiment(const config::ExperimentConfig& config,
                                 const RunOptions& options) {
  REMPS_RETURN_IF_ERROR(ValidateExperimentConfig(config));
  // Held until the run's last file is written: one run per directory.
  std::optional<RunDirLock> lock;
  if (!options.run_dir_locked) {
    REMPS_ASSIGN_OR_RETURN(lock, RunDirLock::Acquire(options.run_dir));
  }
  ExperimentRun run(config, options);
  REMPS_RETURN_IF_ERROR(run.Build());
  REMPS_RETURN_IF_ERROR(run.RestoreOrPrepare());
  REMPS_RETURN_IF_ERROR(run.RunIterations());
  return run.Finish();
}

}  // namespace remps
