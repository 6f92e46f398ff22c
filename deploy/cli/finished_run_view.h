// `remps monitor RUN_DIR --once` on a run that has ended: its final figures
// from the run directory's files — iterations, wall time, transitions and the
// end-to-end rate, the share of wall time each stage took over the whole run
// and what bounded throughput (throughput_verdict.h), the last learning-curve
// figures, and per actor its transitions, episodes, busy and end-to-end rates
// and idle share. Reads metrics.csv, status.csv and actors.csv.

#ifndef REMPS_DEPLOY_CLI_FINISHED_RUN_VIEW_H_
#define REMPS_DEPLOY_CLI_FINISHED_RUN_VIEW_H_

#include <filesystem>
#include <string>

#include "common/base/status.h"

namespace remps {

// Whether the run in `run_dir` has ended (its summary.txt is written).
bool RunHasEnded(const std::filesystem::path& run_dir);

// Fails naming the file that is missing or malformed.
Result<std::string> RenderFinishedRun(const std::filesystem::path& run_dir);

}  // namespace remps

#endif  // REMPS_DEPLOY_CLI_FINISHED_RUN_VIEW_H_
