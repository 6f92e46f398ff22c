// `remps aggregate --column NAME RUN_DIR...`: the per-iteration mean of one
// metrics.csv column over several runs (seeds), with a 95% confidence interval
// from Student's t, as CSV on stdout: iteration,mean,ci_low,ci_high,runs. Runs
// of different lengths are aggregated over the iterations they have; empty
// cells are skipped.
//
// `remps chain-surface [--grid N]`: the chain's exact average reward J(θ, ω) on
// an N × N grid of [0, 1]², as CSV theta,omega,j (thesis Fig. 5.2).

#ifndef REMPS_DEPLOY_CLI_AGGREGATE_H_
#define REMPS_DEPLOY_CLI_AGGREGATE_H_

#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "common/base/status.h"

namespace remps {

struct AggregateRow {
  uint64_t iteration = 0;
  double x = 0;  // the mean over the runs of the x-axis value (XAxis)
  double mean = 0, ci_low = 0, ci_high = 0;
  size_t runs = 0;
};

// What a figure's x-axis counts: iterations, transitions sampled so far
// (metrics.csv's samples, summed), or iteration wall time so far (wall_s,
// summed) — so that methods with different batch sizes compare fairly.
enum class XAxis { kIteration, kSamples, kWall };

// A column of a run directory's files: "name" is metrics.csv's,
// "status.csv:name" the learner's per-iteration status, "actors.csv:name" the
// actors' — summed over the actors for transitions, episodes and
// transitions_per_second, their mean for the others.
// FILE:NAME, or actors.csv:NAME@K for actor K's rows alone (per-actor
// figures) instead of all actors' summed or averaged.
struct ColumnSpec {
  std::string file = "metrics.csv";
  std::string name;
  std::optional<uint32_t> actor;
};
Result<ColumnSpec> ParseColumnSpec(const std::string& text);

// Whether an actors.csv column adds up over the actors (their transitions,
// episodes and rates) rather than being averaged (shares, versions, ages).
bool SummedOverActors(const std::string& name);

// Reads `column` of each run and aggregates it per iteration. Fails if a file
// is missing, lacks the column or has a malformed row, naming the file (and
// the line).
Result<std::vector<AggregateRow>> AggregateColumn(
    const std::vector<std::filesystem::path>& run_dirs,
    const std::string& column, XAxis x = XAxis::kIteration);

// The two-sided 95% quantile of Student's t with `dof` degrees of freedom.
double StudentT95(size_t dof);

// Entry points of the two commands; return the exit status.
int AggregateCommand(const std::vector<std::string>& args);
int ChainSurfaceCommand(const std::vector<std::string>& args);

}  // namespace remps

#endif  // REMPS_DEPLOY_CLI_AGGREGATE_H_
