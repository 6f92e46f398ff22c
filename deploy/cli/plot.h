// `remps plot [--out DIR] [--columns a,b,...] [--title TEXT]
//             [--group NAME] RUN_DIR... [--group NAME RUN_DIR...]...`
// Figures of runs: for each column of metrics.csv (default return_mean,
// length_mean and every omega_* column), the per-iteration mean over the runs
// of each group (seeds) with a 95% band (deploy/aggregate.h), drawn by gnuplot
// to DIR/<column>.png and DIR/<column>.svg. DIR (default figures/) also
// receives the data (<column>_<group>.csv) and the script (plot.gp), so that a
// figure can be restyled without rerunning anything. Without --group, all runs
// form one group named after the first run's directory.

#ifndef REMPS_DEPLOY_CLI_PLOT_H_
#define REMPS_DEPLOY_CLI_PLOT_H_

#include <filesystem>
#include <string>
#include <vector>

#include "common/base/status.h"

namespace remps {

struct PlotGroup {
  std::string name;
  std::vector<std::filesystem::path> runs;
};

struct PlotRequest {
  std::vector<PlotGroup> groups;
  std::vector<std::string> columns;  // empty: the defaults above
  std::filesystem::path out = "figures";
  std::string title;
  bool help_shown = false;  // --help or --version: nothing to plot
};

// Errors name the flag or argument that is wrong.
Result<PlotRequest> ParsePlotRequest(const std::vector<std::string>& args);

// Writes the data and the script, then runs gnuplot. Fails naming the run, the
// column or gnuplot's exit status.
Status Plot(const PlotRequest& request);

// The command's entry point; returns the exit status.
int PlotCommand(const std::vector<std::string>& args);

}  // namespace remps

#endif  // REMPS_DEPLOY_CLI_PLOT_H_
