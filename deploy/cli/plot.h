// `remps plot [--out DIR] [--columns a,b,...] [--x iteration|samples|wall]
//             [--title TEXT] [--per-actor] [--group NAME] RUN_DIR...
//             [--group NAME RUN_DIR...]...`
// Figures of runs: for each column (default return_mean, length_mean, every
// omega_* column of metrics.csv and, for a distributed run, the learner's
// ingest rate; status.csv:NAME and actors.csv:NAME for the runtime's figures —
// throughput, ingest, the time split; actors.csv:NAME@K for actor K alone),
// the per-iteration
// mean over the runs of each group (seeds), with a 95% band where a group has
// several runs (deploy/aggregate.h), against iterations, transitions sampled
// or wall time, drawn by gnuplot to DIR/<column>.png and .svg with axes named
// in words and units. DIR (default: figures/ in the first run's directory,
// never the current directory unasked) also receives the data
// (<column>_<group>.csv) and the script (plot.gp), so that a figure can be
// restyled without rerunning anything. Without --group, all runs form one
// group named after the first run's directory. ω is labelled by the names of
// the run's configuration.csv (configuration: friction (omega_0)). panel.png
// and panel.svg put the first six figures on one page. --per-actor draws an
// actors.csv column with one line per actor.

#ifndef REMPS_DEPLOY_CLI_PLOT_H_
#define REMPS_DEPLOY_CLI_PLOT_H_

#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "common/base/status.h"
#include "deploy/cli/aggregate.h"

namespace remps {

struct PlotGroup {
  std::string name;
  std::vector<std::filesystem::path> runs;
};

struct PlotRequest {
  std::vector<PlotGroup> groups;
  std::vector<std::string> columns;  // empty: the defaults above
  XAxis x = XAxis::kIteration;
  std::filesystem::path out;  // empty: figures/ in the first run's directory
  std::string title;
  bool per_actor = false;   // actors.csv columns: a line per actor
  bool help_shown = false;  // --help or --version: nothing to plot
};

// What the run called each coordinate of ω (omega_k -> its name, with its
// unit where it has one: "force_magnitude [N]"), from the run directory's
// configuration.csv (learner/runner/metrics_writer.h); empty
// where the run has none (runs of older builds).
using OmegaNames = std::map<std::string, std::string>;
OmegaNames ReadOmegaNames(const std::filesystem::path& run);

// The axis label of a column ("mean return per episode", "learner ingest
// (transitions/s)", "configuration: friction (omega_0)"), and of an x-axis.
std::string ColumnLabel(const std::string& column,
                        const OmegaNames& omega_names = {});
std::string XAxisLabel(XAxis x);

// Errors name the flag or argument that is wrong.
Result<PlotRequest> ParsePlotRequest(const std::vector<std::string>& args);

// Writes the data and the script, then runs gnuplot. Fails naming the run, the
// column or gnuplot's exit status.
Status Plot(const PlotRequest& request);

// The command's entry point; returns the exit status.
int PlotCommand(const std::vector<std::string>& args);

}  // namespace remps

#endif  // REMPS_DEPLOY_CLI_PLOT_H_
