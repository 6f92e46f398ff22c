#include "deploy/cli/aggregate.h"

#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>

#include "common/base/number_list.h"
#include "common/cli/command_line.h"
#include "common/cmdp/chain.h"
#include "deploy/cli/csv_table.h"

namespace remps {
namespace {

// Per iteration, the column's value (NaN where empty: skipped).
using Series = std::map<uint64_t, double>;

Result<Series> ReadSeries(const std::filesystem::path& dir,
                          const ColumnSpec& spec) {
  const std::filesystem::path path = dir / spec.file;
  if (!std::filesystem::exists(path))
    return IoError("cannot open '" + path.string() + "'");
  REMPS_ASSIGN_OR_RETURN(const CsvTable table, ReadCsvTable(path));
  if (!table.Column(spec.name) || !table.Column("iteration")) {
    return NotFoundError("'" + path.string() + "' has no column '" + spec.name +
                         "'");
  }
  // actors.csv has a row per actor and iteration.
  const bool summed = SummedOverActors(spec.name);
  if (spec.actor && !table.Column("actor_id")) {
    return NotFoundError("'" + path.string() + "' has no column 'actor_id'");
  }
  std::map<uint64_t, std::pair<double, size_t>> sums;
  for (size_t r = 0; r < table.rows.size(); ++r) {
    const auto malformed = [&] {
      return InvalidArgumentError("'" + path.string() + "' line " +
                                  std::to_string(r + 2) + ": malformed row");
    };
    const auto iteration =
        ParseUnsigned(table.rows[r][*table.Column("iteration")]);
    const auto value = table.Number(r, spec.name);
    if (!iteration || !value) return malformed();
    if (!*value) continue;
    if (spec.actor &&
        ParseUnsigned(table.rows[r][*table.Column("actor_id")]) != *spec.actor)
      continue;
    auto& [sum, n] = sums[*iteration];
    sum += **value;
    ++n;
  }
  Series series;
  for (const auto& [iteration, sum_n] : sums) {
    const auto& [sum, n] = sum_n;
    series[iteration] = summed || spec.file != "actors.csv" ? sum : sum / n;
  }
  return series;
}

// Per iteration, the x-axis value: the iteration, or the running total of
// metrics.csv's samples or wall_s up to and including it.
Result<Series> ReadXAxis(const std::filesystem::path& dir, XAxis x) {
  if (x == XAxis::kIteration) return Series{};
  REMPS_ASSIGN_OR_RETURN(
      const Series per_iteration,
      ReadSeries(dir, {.name = x == XAxis::kSamples ? "samples" : "wall_s"}));
  Series running;
  double total = 0;
  for (const auto& [iteration, value] : per_iteration)
    running[iteration] = total += value;
  return running;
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

bool SummedOverActors(const std::string& name) {
  return name == "transitions" || name == "episodes" ||
         name == "transitions_per_second";
}

Result<ColumnSpec> ParseColumnSpec(const std::string& text) {
  const size_t colon = text.find(':');
  ColumnSpec spec{.name = text};
  if (colon != std::string::npos) {
    spec = {.file = text.substr(0, colon), .name = text.substr(colon + 1)};
  }
  if (spec.file != "metrics.csv" && spec.file != "status.csv" &&
      spec.file != "actors.csv") {
    return InvalidArgumentError("'" + text +
                                "': columns are of metrics.csv, status.csv or "
                                "actors.csv (FILE:COLUMN)");
  }
  if (const size_t at = spec.name.find('@'); at != std::string::npos) {
    const auto actor = ParseUnsigned(spec.name.substr(at + 1));
    if (spec.file != "actors.csv" || !actor || *actor > UINT32_MAX) {
      return InvalidArgumentError(
          "'" + text + "': @K names actor K of actors.csv (actors.csv:NAME@K)");
    }
    spec.actor = static_cast<uint32_t>(*actor);
    spec.name.resize(at);
  }
  if (spec.name.empty())
    return InvalidArgumentError("'" + text + "' names no column");
  return spec;
}

Result<std::vector<AggregateRow>> AggregateColumn(
    const std::vector<std::filesystem::path>& run_dirs,
    const std::string& column, XAxis x) {
  if (run_dirs.empty())
    return InvalidArgumentError("aggregate: no run directories");
  REMPS_ASSIGN_OR_RETURN(const ColumnSpec spec, ParseColumnSpec(column));
  std::map<uint64_t, std::vector<double>> by_iteration;
  std::map<uint64_t, std::pair<double, size_t>> x_sums;
  for (const auto& dir : run_dirs) {
    REMPS_ASSIGN_OR_RETURN(const Series values, ReadSeries(dir, spec));
    REMPS_ASSIGN_OR_RETURN(const Series xs, ReadXAxis(dir, x));
    for (const auto& [iteration, value] : values) {
      by_iteration[iteration].push_back(value);
      const auto at = xs.find(iteration);
      auto& [sum, n] = x_sums[iteration];
      sum += x == XAxis::kIteration ? static_cast<double>(iteration)
             : at != xs.end()       ? at->second
                                    : NAN;
      ++n;
    }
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
    const auto& [x_sum, x_n] = x_sums[iteration];
    rows.push_back({iteration, x_sum / x_n, mean, mean - half, mean + half, n});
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
  app.add_option(
         "--column", column,
         "the column: metrics.csv's, or status.csv:NAME, actors.csv:NAME")
      ->required();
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
