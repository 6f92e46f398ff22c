#include "deploy/cli/plot.h"

#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <climits>
#include <cstdint>
#include <cstdio>
#include <fstream>
#include <set>
#include <sstream>
#include <utility>

#include "common/base/number_list.h"
#include "common/cli/command_line.h"
#include "deploy/cli/aggregate.h"
#include "deploy/cli/csv_table.h"

namespace remps {
namespace {

constexpr const char* kColours[] = {"#1f77b4", "#d62728", "#2ca02c",
                                    "#ff7f0e", "#9467bd", "#8c564b"};

// The header of the first run's metrics.csv.
Result<std::vector<std::string>> Header(const std::filesystem::path& run) {
  REMPS_ASSIGN_OR_RETURN(CsvTable table, ReadCsvTable(run / "metrics.csv"));
  return std::move(table.names);
}

// Return, length, every ω, and for a distributed run the learner's ingest
// rate (status.csv): the run's throughput.
std::vector<std::string> DefaultColumns(const std::vector<std::string>& header,
                                        const std::filesystem::path& run) {
  std::vector<std::string> columns = {"return_mean", "length_mean"};
  for (const std::string& name : header) {
    if (name.rfind("omega_", 0) == 0) columns.push_back(name);
  }
  const auto status = ReadCsvTable(run / "status.csv");
  if (status && status->Column("ingest_per_second"))
    columns.push_back("status.csv:ingest_per_second");
  return columns;
}

// Axis labels, by column name (a FILE: prefix is dropped).
struct Label {
  const char* column;
  const char* text;
};
constexpr Label kLabels[] = {
    {"return_mean", "mean return per episode"},
    {"length_mean", "mean episode length (steps)"},
    {"reward_mean", "mean reward per transition"},
    {"j_exact", "exact expected return J(theta, omega)"},
    {"samples", "transitions per iteration"},
    {"episodes", "episodes"},
    {"primal", "projection objective"},
    {"eta", "dual variable eta"},
    {"kl", "KL divergence (nats)"},
    {"ess", "effective sample size (transitions)"},
    {"collection_s", "collection time per iteration (s)"},
    {"optimisation_s", "optimisation time per iteration (s)"},
    {"projection_s", "projection time per iteration (s)"},
    {"projection_evaluations", "objective evaluations per projection"},
    {"publication_s", "publication time per iteration (s)"},
    {"wall_s", "wall time per iteration (s)"},
    {"ingest_per_second", "learner ingest while collecting (transitions/s)"},
    {"live_actors", "live actors"},
    {"late_batches", "late batches (run total)"},
    {"rejected_batches", "rejected batches (run total)"},
    {"transitions", "transitions simulated (run total)"},
    {"transitions_per_second", "simulation rate while busy (transitions/s)"},
    {"idle_share", "idle share of the actors' time"},
    {"policy_version", "policy version held"},
    {"configuration_version", "configuration version held"},
    {"last_seen_s", "seconds since last heard of"},
};

// A file-name-safe version of a group name.
std::string Slug(const std::string& name) {
  std::string slug;
  for (char c : name)
    slug.push_back(std::isalnum(static_cast<unsigned char>(c)) ? c : '_');
  return slug;
}

// Quotes text for a gnuplot string literal.
std::string Quoted(const std::string& text) {
  std::string quoted = "\"";
  for (char c : text) {
    if (c == '"' || c == '\\') quoted.push_back('\\');
    quoted.push_back(c);
  }
  return quoted + "\"";
}

// One line of a figure: a group's mean over its runs (or, per actor, one
// actor's), drawn from its data file.
struct Line {
  std::string name;
  std::string column;     // what AggregateColumn reads
  std::string data_file;  // in the output directory
  size_t runs;
  const PlotGroup* group;
};

// The actor ids of a run's actors.csv, in order.
std::vector<uint32_t> ActorIds(const std::filesystem::path& run) {
  std::set<uint32_t> ids;
  const auto table = ReadCsvTable(run / "actors.csv");
  const auto column = table ? table->Column("actor_id") : std::nullopt;
  if (!column) return {};
  for (const auto& row : table->rows) {
    if (*column >= row.size()) continue;
    const auto id = ParseUnsigned(row[*column]);
    if (id && *id <= UINT32_MAX) ids.insert(static_cast<uint32_t>(*id));
  }
  return {ids.begin(), ids.end()};
}

std::vector<Line> LinesOf(const PlotRequest& r, const std::string& column,
                          const std::vector<uint32_t>& actors) {
  std::vector<Line> lines;
  const bool per_actor = r.per_actor && column.rfind("actors.csv:", 0) == 0 &&
                         column.find('@') == std::string::npos;
  for (const PlotGroup& group : r.groups) {
    const std::string stem = Slug(column) + "_" + Slug(group.name);
    if (!per_actor) {
      lines.push_back(
          {group.name, column, stem + ".csv", group.runs.size(), &group});
      continue;
    }
    for (uint32_t actor : actors) {
      const std::string k = std::to_string(actor);
      lines.push_back(
          {(r.groups.size() > 1 ? group.name + " " : "") + "actor " + k,
           column + "@" + k, stem + "_actor" + k + ".csv", group.runs.size(),
           &group});
    }
  }
  return lines;
}

// panel.png and panel.svg: the first six figures on one page, two a row —
// the run (or the comparison) at a glance.
std::string PanelScript(
    const PlotRequest& r,
    const std::vector<std::pair<std::string, std::string>>& panels) {
  const size_t shown = std::min<size_t>(panels.size(), 6);
  const size_t rows = (shown + 1) / 2;
  if (shown == 0) return "";
  std::string title = r.title;
  if (title.empty()) {
    for (const PlotGroup& group : r.groups)
      title += (title.empty() ? "" : " vs ") + group.name;
  }
  std::ostringstream gp;
  for (const char* kind : {"png", "svg"}) {
    const std::string size =
        "size 1400," + std::to_string(std::max<size_t>(rows, 1) * 420);
    gp << (std::string(kind) == "png" ? "set terminal pngcairo " + size
                                      : "set terminal svg " + size)
       << " noenhanced\nset output " << Quoted(std::string("panel.") + kind)
       << "\nset multiplot layout " << rows << ",2 title " << Quoted(title)
       << "\n";
    for (size_t k = 0; k < shown; ++k) {
      gp << "set ylabel " << Quoted(panels[k].first) << "\nset title "
         << Quoted(panels[k].first) << "\nplot " << panels[k].second << "\n";
    }
    gp << "unset multiplot\nunset output\n";
  }
  return gp.str();
}

std::string Script(const PlotRequest& r,
                   const std::vector<std::string>& columns,
                   const std::map<std::string, std::vector<Line>>& lines_of) {
  const OmegaNames omega_names = ReadOmegaNames(r.groups[0].runs[0]);
  std::vector<std::pair<std::string, std::string>> panels;  // label, plot
  std::ostringstream gp;
  gp << "set datafile separator \",\"\nset style fill transparent solid 0.25 "
        "noborder\nset xlabel "
     << Quoted(XAxisLabel(r.x))
     << "\nset key outside bottom center horizontal\n";
  for (const std::string& column : columns) {
    std::ostringstream plot;
    bool bands = false;
    const std::vector<Line>& lines = lines_of.at(column);
    for (size_t g = 0; g < lines.size(); ++g) {
      const size_t runs = lines[g].runs;
      const std::string data = Quoted(lines[g].data_file);
      const std::string colour = Quoted(kColours[g % std::size(kColours)]);
      plot << (g ? ", \\\n     " : "");
      // A band only where there is a spread to show: several runs.
      if (runs > 1) {
        bands = true;
        plot << data << " using 2:4:5 skip 1 with filledcurves lc rgb "
             << colour << " notitle, \\\n     ";
      }
      plot << data << " using 2:3 skip 1 with lines lw 2 lc rgb " << colour
           << " title "
           << Quoted(lines[g].name +
                     (runs == 1 ? " (1 run)"
                                : " (mean of " + std::to_string(runs) +
                                      " runs, 95% band)"));
    }
    const std::string label = ColumnLabel(column, omega_names);
    gp << "set ylabel " << Quoted(label) << "\nset title "
       << Quoted((r.title.empty() ? "" : r.title + ": ") + label +
                 (bands ? " (mean over runs, 95% band)" : ""))
       << "\n";
    for (const char* kind : {"png", "svg"}) {
      gp << (std::string(kind) == "png"
                 ? "set terminal pngcairo size 900,600 noenhanced\n"
                 : "set terminal svg size 900,600 noenhanced\n")
         << "set output " << Quoted(Slug(column) + "." + kind) << "\nplot "
         << plot.str() << "\nunset output\n";
    }
    panels.emplace_back(label, plot.str());
  }
  gp << PanelScript(r, panels);
  return gp.str();
}

// Runs gnuplot on `script` in `dir`.
Status RunGnuplot(const std::filesystem::path& dir) {
  const pid_t pid = fork();
  if (pid == 0) {
    if (chdir(dir.c_str()) != 0) _exit(126);
    execlp("gnuplot", "gnuplot", "plot.gp", static_cast<char*>(nullptr));
    _exit(127);
  }
  int status = 0;
  if (pid < 0 || waitpid(pid, &status, 0) != pid)
    return MakeError(ErrorCode::kInternal, "cannot start gnuplot");
  if (WIFEXITED(status) && WEXITSTATUS(status) == 127) {
    return NotFoundError(
        "gnuplot is not installed (deploy/install_deps.sh installs "
        "gnuplot-nox)");
  }
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) {
    return MakeError(ErrorCode::kInternal,
                     "gnuplot failed on '" + (dir / "plot.gp").string() + "'");
  }
  return OkStatus();
}

}  // namespace

OmegaNames ReadOmegaNames(const std::filesystem::path& run) {
  OmegaNames names;
  const auto table = ReadCsvTable(run / "configuration.csv");
  if (!table) return names;
  const auto column = table->Column("column");
  const auto name = table->Column("name");
  const auto unit = table->Column("unit");
  if (!column || !name) return names;
  for (const auto& row : table->rows) {
    if (row.size() <= std::max(*column, *name)) continue;
    names[row[*column]] = row[*name];
    if (unit && *unit < row.size() && !row[*unit].empty())
      names[row[*column]] += " [" + row[*unit] + "]";
  }
  return names;
}

std::string ColumnLabel(const std::string& column,
                        const OmegaNames& omega_names) {
  const size_t colon = column.find(':');
  const std::string file =
      colon == std::string::npos ? "metrics.csv" : column.substr(0, colon);
  const std::string name =
      colon == std::string::npos ? column : column.substr(colon + 1);
  std::string label = name;
  for (const Label& l : kLabels) {
    if (name == l.column) label = l.text;
  }
  if (name.rfind("omega_", 0) == 0) {
    const auto named = omega_names.find(name);
    label = named != omega_names.end() && named->second != name
                ? "configuration: " + named->second + " (" + name + ")"
                : "configuration omega_" + name.substr(6);
  }
  if (name.rfind("theta_", 0) == 0)
    label = "policy parameter theta_" + name.substr(6);
  if (file == "actors.csv")
    label += SummedOverActors(name) ? ", all actors" : ", mean over actors";
  return label;
}

std::string XAxisLabel(XAxis x) {
  switch (x) {
    case XAxis::kIteration:
      return "iteration";
    case XAxis::kSamples:
      return "transitions sampled";
    case XAxis::kWall:
      return "iteration wall time (s)";
  }
  return "iteration";
}

namespace {

// Which group each run directory belongs to: the one named by the last
// --group before it (CLI11 checked the flags; this reads only their order).
std::vector<PlotGroup> GroupRuns(const std::vector<std::string>& args) {
  std::vector<PlotGroup> groups;
  for (size_t i = 0; i < args.size(); ++i) {
    const std::string& arg = args[i];
    const std::string flag = arg.substr(0, arg.find('='));
    const bool inline_value = flag.size() < arg.size();
    if (flag == "--group") {
      groups.push_back(
          {.name = inline_value ? arg.substr(flag.size() + 1) : args[++i]});
    } else if (flag == "--out" || flag == "--columns" || flag == "--title" ||
               flag == "--x") {
      if (!inline_value) ++i;
    } else if (flag == "--per-actor") {
      continue;
    } else {
      if (groups.empty())
        groups.push_back(
            {.name = std::filesystem::path(arg).filename().string()});
      groups.back().runs.emplace_back(arg);
    }
  }
  return groups;
}

}  // namespace

Result<PlotRequest> ParsePlotRequest(const std::vector<std::string>& args) {
  CLI::App app(
      "Per-iteration mean and 95% band over runs, one colour per "
      "group, to PNG and SVG (gnuplot).",
      "remps plot");
  ConfigureApp(app);
  PlotRequest request;
  std::vector<std::string> runs, group_names, columns;
  std::string out;
  // Not required here: CLI11 may give a run directory that follows a --group
  // to the group's value list; which runs there are, and in which group, is
  // read from the arguments' order by GroupRuns.
  app.add_option("RUN_DIR", runs, "run directories (after their --group)");
  app.add_option("--group", group_names,
                 "start a group of runs with this name (repeatable)")
      ->expected(1)
      ->take_all();
  app.add_option("--out", out,
                 "directory of the figures, data and script (default: "
                 "figures/ in the first run's directory)");
  app.add_option("--columns", columns,
                 "columns: metrics.csv's, status.csv:NAME or actors.csv:NAME "
                 "(default return_mean, length_mean, omega_*)")
      ->delimiter(',')
      ->allow_extra_args(false);  // one comma-separated list; then a run
  std::string x = "iteration";
  app.add_option("--x", x, "the x-axis: iteration, samples or wall")
      ->check(CLI::IsMember({"iteration", "samples", "wall"}));
  app.add_option("--title", request.title, "the figures' title");
  app.add_flag("--per-actor", request.per_actor,
               "draw actors.csv columns with a line per actor instead of "
               "summed or averaged over the actors");
  REMPS_ASSIGN_OR_RETURN(const bool go_on, ParseArgs(app, args));
  if (!go_on) {
    request.help_shown = true;
    return request;
  }
  request.columns = columns;
  for (const std::string& column : columns) {
    REMPS_RETURN_IF_ERROR(ParseColumnSpec(column));
  }
  request.x = x == "samples" ? XAxis::kSamples
              : x == "wall"  ? XAxis::kWall
                             : XAxis::kIteration;
  request.groups = GroupRuns(args);
  if (request.groups.empty())
    return InvalidArgumentError("RUN_DIR is required (see --help)");
  for (const PlotGroup& group : request.groups) {
    if (group.runs.empty())
      return InvalidArgumentError("group '" + group.name + "' has no run");
  }
  request.out = !out.empty() ? std::filesystem::path(out)
                             : request.groups.at(0).runs.at(0) / "figures";
  return request;
}

Status Plot(const PlotRequest& request) {
  REMPS_ASSIGN_OR_RETURN(const std::vector<std::string> header,
                         Header(request.groups[0].runs[0]));
  const std::vector<std::string> columns =
      request.columns.empty()
          ? DefaultColumns(header, request.groups[0].runs[0])
          : request.columns;
  std::error_code error;
  std::filesystem::create_directories(request.out, error);
  if (error) {
    return IoError("cannot create '" + request.out.string() + "'");
  }
  const std::vector<uint32_t> actors = request.per_actor
                                           ? ActorIds(request.groups[0].runs[0])
                                           : std::vector<uint32_t>{};
  if (request.per_actor && actors.empty()) {
    return NotFoundError("--per-actor: '" +
                         (request.groups[0].runs[0] / "actors.csv").string() +
                         "' names no actor (a distributed run writes it)");
  }
  std::map<std::string, std::vector<Line>> lines_of;
  for (const std::string& column : columns) {
    lines_of[column] = LinesOf(request, column, actors);
    for (const Line& line : lines_of[column]) {
      REMPS_ASSIGN_OR_RETURN(
          const std::vector<AggregateRow> rows,
          AggregateColumn(line.group->runs, line.column, request.x));
      std::ofstream out(request.out / line.data_file);
      out << "iteration,x,mean,ci_low,ci_high,runs\n";
      for (const AggregateRow& row : rows) {
        out << row.iteration << "," << row.x << "," << row.mean << ","
            << row.ci_low << "," << row.ci_high << "," << row.runs << "\n";
      }
      if (!out) return IoError("cannot write the data of '" + column + "'");
    }
  }
  std::ofstream(request.out / "plot.gp") << Script(request, columns, lines_of);
  return RunGnuplot(request.out);
}

int PlotCommand(const std::vector<std::string>& args) {
  const auto request = ParsePlotRequest(args);
  if (!request) {
    std::fprintf(stderr, "remps plot: %s\n", request.error().message().c_str());
    return 2;
  }
  if (request->help_shown) return 0;
  const Status plotted = Plot(*request);
  if (!plotted) {
    std::fprintf(stderr, "remps plot: %s\n", plotted.error().message().c_str());
    return 1;
  }
  std::printf("remps plot: figures in %s\n", request->out.c_str());
  return 0;
}

}  // namespace remps
