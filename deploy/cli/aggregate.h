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
#include <string>
#include <vector>

#include "common/base/status.h"

namespace remps {

struct AggregateRow {
  uint64_t iteration = 0;
  double mean = 0, ci_low = 0, ci_high = 0;
  size_t runs = 0;
};

// Reads `column` of each run's metrics.csv. Fails if a file is missing or lacks
// the column, naming the file.
Result<std::vector<AggregateRow>> AggregateColumn(
    const std::vector<std::filesystem::path>& run_dirs,
    const std::string& column);

// The two-sided 95% quantile of Student's t with `dof` degrees of freedom.
double StudentT95(size_t dof);

// Entry points of the two commands; return the exit status.
int AggregateCommand(const std::vector<std::string>& args);
int ChainSurfaceCommand(const std::vector<std::string>& args);

}  // namespace remps

#endif  // REMPS_DEPLOY_CLI_AGGREGATE_H_
