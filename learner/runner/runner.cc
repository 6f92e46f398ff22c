#include "learner/runner/runner.h"

#include "common/base/number_list.h"

#include <google/protobuf/text_format.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <optional>

#include "checkpoint.pb.h"
#include "common/base/file_io.h"
#include "common/config/experiment_config.h"
#include "common/registry/registry.h"
#include "learner/runner/algorithm_factory.h"
#include "learner/runner/checkpoint_io.h"
#include "learner/sampling/in_process_sampler.h"
#include "learner/runner/metrics_writer.h"
#include "learner/runner/transport_stats_writer.h"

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

std::string ProgressLine(const MetricsRow& row, uint64_t total) {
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
      Vector(row.theta).c_str(), Vector(row.omega).c_str(), row.wall_s);
  return line;
}

// Rewrites metrics.csv without the rows of iterations >= first: a crash between
// a row and its checkpoint leaves a row the resumed run will write again.
Status KeepMetricsBefore(const std::filesystem::path& path, uint64_t first) {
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

}  // namespace

Result<RunOutcome> RunExperiment(const config::ExperimentConfig& config,
                                 const RunOptions& options) {
  REMPS_RETURN_IF_ERROR(ValidateExperimentConfig(config));
  REMPS_ASSIGN_OR_RETURN(std::unique_ptr<ConfMdp> env,
                         MakeEnvironment(config.environment()));
  const uint64_t seed = config.has_seed() ? config.seed() : 1;
  REMPS_ASSIGN_OR_RETURN(std::unique_ptr<Policy> policy,
                         MakePolicy(config.policy(), env->spec(), seed));
  REMPS_ASSIGN_OR_RETURN(std::unique_ptr<Algorithm> algorithm,
                         MakeAlgorithm(config, env->spec(), *policy));
  const int threads =
      config.has_sampler_threads() ? config.sampler_threads() : 1;
  std::unique_ptr<Sampler> sampler;
  if (options.make_sampler) {
    REMPS_ASSIGN_OR_RETURN(sampler, options.make_sampler(*env, *policy, seed));
  } else {
    REMPS_ASSIGN_OR_RETURN(
        sampler, InProcessSampler::Create(*env, *policy, seed, threads,
                                          EpisodeLimit(config)));
  }
  uint64_t first = 0;
  std::optional<state::Checkpoint> resumed;
  if (options.resume) {
    REMPS_ASSIGN_OR_RETURN(resumed,
                           ReadCheckpoint(options.run_dir / "checkpoint.pb"));
    REMPS_RETURN_IF_ERROR(CheckResumable(resumed->config(), config));
    REMPS_RETURN_IF_ERROR(policy->SetParams(
        std::vector<double>(resumed->theta().begin(), resumed->theta().end())));
    REMPS_RETURN_IF_ERROR(env->Configure(
        std::vector<double>(resumed->omega().begin(), resumed->omega().end())));
    REMPS_RETURN_IF_ERROR(algorithm->RestoreState(*resumed));
    first = resumed->completed_iterations();
    REMPS_RETURN_IF_ERROR(
        KeepMetricsBefore(options.run_dir / "metrics.csv", first));
  } else {
    REMPS_RETURN_IF_ERROR(PrepareRunDir(config, options.run_dir));
  }

  const uint64_t iterations =
      config.has_iterations() ? config.iterations() : 100;
  const uint64_t budget =
      TransitionBudget(config, env->spec().max_episode_steps);
  std::vector<double> theta(policy->params().begin(), policy->params().end());
  std::vector<double> omega(env->configuration().begin(),
                            env->configuration().end());
  REMPS_ASSIGN_OR_RETURN(
      MetricsWriter metrics,
      MetricsWriter::Open(options.run_dir / "metrics.csv",
                          static_cast<int>(theta.size()),
                          static_cast<int>(omega.size()), resumed.has_value()));
  TransitionBatch batch(env->spec().observation_space.dim(),
                        env->spec().action_space.dim(),
                        algorithm->uses_samples() ? budget : 1);
  state::RunSummary summary;
  summary.set_run_id(config.name());
  *summary.mutable_config() = config;
  // Iterations are numbered from 0 everywhere: the console, metrics.csv,
  // status.csv, the monitor and the plots.
  const auto where = [iterations](uint64_t k) {
    return "iteration " + std::to_string(k) + " (of " +
           std::to_string(iterations) + ")";
  };
  const auto run_start = Clock::now();
  const double earlier_s = resumed ? resumed->elapsed_s() : 0;
  uint64_t total_transitions = resumed ? resumed->total_transitions() : 0;
  std::optional<TransportStatsWriter> transport_log;  // opened by the first stats
  for (uint64_t k = first; k < iterations; ++k) {
    const auto iteration_start = Clock::now();
    MetricsRow row{.iteration = k, .theta = theta, .omega = omega};
    SampleStats stats;
    if (algorithm->uses_samples()) {
      Result<SampleStats> collected = sampler->Collect(theta, omega, k, batch);
      if (!collected)
        return std::unexpected(collected.error().WithContext(where(k)));
      stats = std::move(*collected);
      if (stats.applied_omega) {
        omega = *stats.applied_omega;
        row.omega = omega;
      }
      row.samples = stats.transitions;
      row.episodes = stats.episodes;
      row.return_mean = stats.return_mean;
      row.length_mean = stats.length_mean;
      row.reward_mean = stats.reward_mean;
    }
    row.collection_s = Since(iteration_start);
    row.j_exact = ExactAverageReward(config.environment(), theta, omega);
    const Result<IterationResult> step = algorithm->Step(
        {.samples = algorithm->uses_samples() ? &batch : nullptr,
         .theta = theta,
         .omega = omega,
         .iteration = k});
    if (!step) return std::unexpected(step.error().WithContext(where(k)));
    row.primal = step->primal;
    row.eta = step->eta;
    row.kl = step->kl;
    row.ess = step->ess;
    row.optimisation_s = step->optimisation_s;
    row.projection_s = step->projection_s;
    row.wall_s = Since(iteration_start);
    REMPS_RETURN_IF_ERROR(metrics.Write(row));
    const IterationStats times{.iteration = k,
                               .collection_s = row.collection_s,
                               .optimisation_s = row.optimisation_s,
                               .projection_s = row.projection_s,
                               .wall_s = row.wall_s};
    if (stats.transport) {
      if (!transport_log) {
        REMPS_ASSIGN_OR_RETURN(
            transport_log,
            TransportStatsWriter::Open(options.run_dir, resumed.has_value()));
      }
      REMPS_RETURN_IF_ERROR(transport_log->Write(times, *stats.transport));
    }
    if (sampler) sampler->ReportIteration(times, stats);
    if (options.progress) options.progress(ProgressLine(row, iterations));
    auto* summary_row = summary.add_iterations();
    summary_row->set_iteration(k);
    summary_row->set_samples(row.samples);
    summary_row->set_return_mean(row.return_mean);
    if (row.j_exact) summary_row->set_j_exact(*row.j_exact);
    theta = step->theta;
    omega = step->omega;
    total_transitions += row.samples;
    state::Checkpoint checkpoint;
    checkpoint.set_run_id(config.name());
    *checkpoint.mutable_config() = config;
    checkpoint.set_completed_iterations(k + 1);
    for (double t : theta) checkpoint.add_theta(t);
    for (double w : omega) checkpoint.add_omega(w);
    checkpoint.set_policy_version(k + 1);
    checkpoint.set_configuration_version(k + 1);
    checkpoint.set_total_transitions(total_transitions);
    checkpoint.set_elapsed_s(earlier_s + Since(run_start));
    algorithm->SaveState(checkpoint);
    REMPS_RETURN_IF_ERROR(
        WriteCheckpoint(options.run_dir / "checkpoint.pb", checkpoint));
  }
  const double part_s = Since(run_start);
  RunOutcome outcome{.theta = theta,
                     .omega = omega,
                     .iterations = iterations,
                     .wall_s = earlier_s + part_s};
  summary.set_status("completed");
  std::string text;
  google::protobuf::TextFormat::PrintToString(summary, &text);
  REMPS_RETURN_IF_ERROR(
      WriteFileAtomically(options.run_dir / "summary.txt", text));
  if (options.progress) {
    // A resumed run reports the whole run, then the part this process ran.
    const std::string part =
        resumed ? " (resumed at iteration " + std::to_string(first) + ": " +
                      std::to_string(iterations - first) + " iterations in " +
                      Seconds(part_s) + " s)"
                : "";
    options.progress("done: " + std::to_string(iterations) + " iterations in " +
                     Seconds(outcome.wall_s) + " s" + part + "; final theta " +
                     Vector(theta) + " omega " + Vector(omega) +
                     "; run directory " + options.run_dir.string());
  }
  return outcome;
}

}  // namespace remps
