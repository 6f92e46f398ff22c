#include "deploy/cli/aggregate.h"

#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>

#include "common/base/number_list.h"
#include "common/cli/command_line.h"
#include "common/cmdp/chain.h"

namespace remps {
namespace {

std::vector<std::string> SplitCsv(const std::string& line) {
  std::vector<std::string> cells;
  std::stringstream in(line);
  for (std::string cell; std::getline(in, cell, ',');) cells.push_back(cell);
  if (!line.empty() && line.back() == ',') cells.emplace_back();
  return cells;
}

Result<std::map<uint64_t, double>> ReadColumn(const std::filesystem::path& dir,
                                              const std::string& column) {
  const std::filesystem::path path = dir / "metrics.csv";
  std::ifstream in(path);
  if (!in) return IoError("cannot open '" + path.string() + "'");
  std::string header;
  std::getline(in, header);
  const std::vector<std::string> names = SplitCsv(header);
  size_t index = names.size(), iteration_index = names.size();
  for (size_t i = 0; i < names.size(); ++i) {
    if (names[i] == column) index = i;
    if (names[i] == "iteration") iteration_index = i;
  }
  if (index == names.size() || iteration_index == names.size()) {
    return NotFoundError("'" + path.string() + "' has no column '" + column +
                         "'");
  }
  std::map<uint64_t, double> values;
  size_t line_number = 1;
  for (std::string line; std::getline(in, line);) {
    ++line_number;
    const std::vector<std::string> cells = SplitCsv(line);
    const auto malformed = [&] {
      return InvalidArgumentError("'" + path.string() + "' line " +
                                  std::to_string(line_number) +
                                  ": malformed row '" + line + "'");
    };
    // Every row has the header's columns (an empty cell is a missing value).
    if (cells.size() != names.size()) return malformed();
    if (index >= cells.size() || cells[index].empty()) continue;
    const auto iteration = ParseUnsigned(cells[iteration_index]);
    const auto value = ParseNumber(cells[index]);
    if (!iteration || !value) return malformed();
    values[*iteration] = *value;
  }
  return values;
}

}  // namespace

double StudentT95(size_t dof) {
  static const double kTable[] = {
      0,     12.706, 4.303, 3.182, 2.776, 2.571, 2.447, 2.365,
      2.306, 2.262,  2.228, 2.201, 2.179, 2.160, 2.145, 2.131,
      2.120, 2.110,  2.101, 2.093, 2.086, 2.080, 2.074, 2.069,
      2.064, 2.060,  2.056, 2.052, 2.048, 2.045, 2.042};
  if (dof == 0) return NAN;
  return dof < std::size(kTable) ? kTable[dof] : 1.96;
}

Result<std::vector<AggregateRow>> AggregateColumn(
    const std::vector<std::filesystem::path>& run_dirs,
    const std::string& column) {
  if (run_dirs.empty())
    return InvalidArgumentError("aggregate: no run directories");
  std::map<uint64_t, std::vector<double>> by_iteration;
  for (const auto& dir : run_dirs) {
    REMPS_ASSIGN_OR_RETURN(const auto values, ReadColumn(dir, column));
    for (const auto& [iteration, value] : values)
      by_iteration[iteration].push_back(value);
  }
  std::vector<AggregateRow> rows;
  for (const auto& [iteration, values] : by_iteration) {
    double mean = 0;
    for (double v : values) mean += v;
    mean /= values.size();
    double var = 0;
    for (double v : values) var += (v - mean) * (v - mean);
    const size_t n = values.size();
    const double half =
        n > 1 ? StudentT95(n - 1) * std::sqrt(var / (n - 1) / n) : 0.0;
    rows.push_back({iteration, mean, mean - half, mean + half, n});
  }
  return rows;
}

int AggregateCommand(const std::vector<std::string>& args) {
  CLI::App app(
      "Per-iteration mean and 95% interval of a metrics.csv column "
      "over runs (CSV).",
      "remps aggregate");
  ConfigureApp(app);
  std::string column;
  std::vector<std::filesystem::path> dirs;
  app.add_option("RUN_DIR", dirs, "run directories")->required();
  app.add_option("--column", column, "the metrics.csv column")->required();
  if (const auto exit = Parse(app, args)) return *exit;
  const auto rows = AggregateColumn(dirs, column);
  if (!rows) {
    std::fprintf(stderr, "remps aggregate: %s\n",
                 rows.error().message().c_str());
    return 2;
  }
  std::printf("iteration,mean,ci_low,ci_high,runs\n");
  for (const AggregateRow& r : *rows) {
    std::printf("%llu,%.10g,%.10g,%.10g,%zu\n",
                static_cast<unsigned long long>(r.iteration), r.mean, r.ci_low,
                r.ci_high, r.runs);
  }
  return 0;
}

int ChainSurfaceCommand(const std::vector<std::string>& args) {
  CLI::App app(
      "The chain's exact average reward J(theta, omega) on a grid "
      "(CSV).",
      "remps chain-surface");
  ConfigureApp(app);
  int grid = 41;
  app.add_option("--grid", grid, "points per axis")->check(CLI::Range(2, 1001));
  if (const auto exit = Parse(app, args)) return *exit;
  const ChainParams params;
  std::printf("theta,omega,j\n");
  for (int i = 0; i < grid; ++i) {
    for (int k = 0; k < grid; ++k) {
      const double theta = i / (grid - 1.0), omega = k / (grid - 1.0);
      std::printf(
          "%.6g,%.6g,%.10g\n", theta, omega,
          ChainAverageRewardClosedForm(theta, omega, params.slip_ratio_k));
    }
    std::printf("\n");  // gnuplot's blank line between scan lines
  }
  return 0;
}

}  // namespace remps
