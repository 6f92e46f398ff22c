#include "deploy/cli/finished_run_view.h"

#include <fmt/format.h>

#include <cmath>
#include <map>

#include "deploy/cli/csv_table.h"
#include "deploy/cli/human_number.h"
#include "deploy/cli/throughput_verdict.h"

namespace remps {
namespace {

// The sum of a column of durations or counts over every row: each one
// finite and not negative.
Result<double> Sum(const CsvTable& table, const std::string& column) {
  double sum = 0;
  for (size_t r = 0; r < table.rows.size(); ++r) {
    REMPS_ASSIGN_OR_RETURN(const auto value, table.Number(r, column));
    if (value && !(*value >= 0 && std::isfinite(*value))) {
      return InvalidArgumentError(
          "'" + table.path.string() + "' line " + std::to_string(r + 2) + ": " +
          column + " of " + table.rows[r][*table.Column(column)] +
          " cannot be (it is never negative)");
    }
    sum += value.value_or(0);
  }
  return sum;
}

struct ActorTotals {
  double transitions = 0, episodes = 0, busy_rate = 0, idle = 0;
};

// Each actor's last row of actors.csv.
Result<std::map<int64_t, ActorTotals>> LastActorRows(const CsvTable& actors) {
  std::map<int64_t, ActorTotals> last;
  for (size_t r = 0; r < actors.rows.size(); ++r) {
    REMPS_ASSIGN_OR_RETURN(const auto id, actors.Number(r, "actor_id"));
    REMPS_ASSIGN_OR_RETURN(const auto transitions,
                           actors.Number(r, "transitions"));
    REMPS_ASSIGN_OR_RETURN(const auto episodes, actors.Number(r, "episodes"));
    REMPS_ASSIGN_OR_RETURN(const auto rate,
                           actors.Number(r, "transitions_per_second"));
    REMPS_ASSIGN_OR_RETURN(const auto idle, actors.Number(r, "idle_share"));
    if (!id) continue;
    if (!(*id >= 0 && *id <= 4294967295.0 && *id == std::floor(*id))) {
      return InvalidArgumentError("'" + actors.path.string() + "' line " +
                                  std::to_string(r + 2) + ": '" +
                                  actors.rows[r][*actors.Column("actor_id")] +
                                  "' is not an actor id");
    }
    last[static_cast<int64_t>(*id)] = {transitions.value_or(0),
                                       episodes.value_or(0), rate.value_or(0),
                                       idle.value_or(NAN)};
  }
  return last;
}

}  // namespace

bool RunHasEnded(const std::filesystem::path& run_dir) {
  std::error_code error;
  return std::filesystem::exists(run_dir / "summary.txt", error);
}

Result<std::string> RenderFinishedRun(const std::filesystem::path& run_dir) {
  REMPS_ASSIGN_OR_RETURN(const CsvTable metrics,
                         ReadCsvTable(run_dir / "metrics.csv"));
  REMPS_ASSIGN_OR_RETURN(const CsvTable status,
                         ReadCsvTable(run_dir / "status.csv"));
  REMPS_ASSIGN_OR_RETURN(const CsvTable actors,
                         ReadCsvTable(run_dir / "actors.csv"));
  REMPS_ASSIGN_OR_RETURN(const double samples, Sum(metrics, "samples"));
  REMPS_ASSIGN_OR_RETURN(const double wall, Sum(status, "wall_s"));
  REMPS_ASSIGN_OR_RETURN(const double collection, Sum(status, "collection_s"));
  REMPS_ASSIGN_OR_RETURN(const double publication,
                         Sum(status, "publication_s"));
  REMPS_ASSIGN_OR_RETURN(const double optimisation,
                         Sum(status, "optimisation_s"));
  REMPS_ASSIGN_OR_RETURN(const double projection, Sum(status, "projection_s"));
  REMPS_ASSIGN_OR_RETURN(const auto last_actors, LastActorRows(actors));
  double busy_sum = 0;
  for (const auto& [id, a] : last_actors) busy_sum += a.busy_rate;
  const double gathering = collection - publication;
  const IterationSplit split{
      .collection_s = collection,
      .publication_s = publication,
      .optimisation_s = optimisation,
      .projection_s = projection,
      .simulating_share =
          busy_sum > 0 && gathering > 0 ? samples / gathering / busy_sum : NAN};
  std::string out = fmt::format(
      "run {} ended: {} iterations in {:.1f} s of iteration wall time\n"
      "  {} transitions, end to end {}/s\n"
      "  share of wall over the run: {}\n"
      "  {}\n",
      run_dir.string(), metrics.rows.size(), wall, Human(samples),
      Human(wall > 0 ? samples / wall : 0), StageShares(split),
      ThroughputVerdict(split));
  if (!metrics.rows.empty()) {
    const size_t last = metrics.rows.size() - 1;
    REMPS_ASSIGN_OR_RETURN(const auto ret, metrics.Number(last, "return_mean"));
    REMPS_ASSIGN_OR_RETURN(const auto j, metrics.Number(last, "j_exact"));
    out += fmt::format("  last iteration: return {}{}\n",
                       ret ? fmt::format("{:.4g}", *ret) : "?",
                       j ? fmt::format(", exact J {:.6g}", *j) : "");
  }
  out += fmt::format("{:>6} {:>12} {:>10} {:>12} {:>12} {:>6}\n", "actor",
                     "transitions", "episodes", "busy rate/s", "end to end/s",
                     "idle");
  for (const auto& [id, a] : last_actors) {
    out +=
        fmt::format("{:>6} {:>12} {:>10} {:>12} {:>12} {:>5.0f}%\n", id,
                    Human(a.transitions), Human(a.episodes), Human(a.busy_rate),
                    Human(wall > 0 ? a.transitions / wall : 0), 100 * a.idle);
  }
  return out;
}

}  // namespace remps
