// The in-process experiment loop behind `remps run`: builds the environment,
// policy, sampler and algorithm from a validated config, then for each
// iteration collects the sample set at (θ_k, ω_k), steps the algorithm to
// (θ_{k+1}, ω_{k+1}), writes a row of metrics.csv and a progress line. The run
// directory holds config.txt (the config as run, overrides applied),
// metrics.csv and, at the end, summary.txt.

#ifndef REMPS_LEARNER_RUNNER_RUNNER_H_
#define REMPS_LEARNER_RUNNER_RUNNER_H_

#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "common/base/status.h"
#include "common/cmdp/conf_mdp.h"
#include "common/policy/policy.h"
#include "experiment.pb.h"
#include "learner/sampling/sampler.h"

namespace remps {

// Makes the sampler of a run from the environment and policy prototypes and the
// run's seed; the default is the in-process sampler with config.sampler_threads
// threads.
using SamplerFactory = std::function<Result<std::unique_ptr<Sampler>>(
    const ConfMdp& env, const Policy& policy, uint64_t seed)>;

struct RunOptions {
  std::filesystem::path run_dir;
  SamplerFactory make_sampler;  // empty: in-process
  // Continue the run in run_dir from its checkpoint.pb instead of starting
  // afresh.
  bool resume = false;
  // The caller holds run_dir's lock (RunDirLock) already; otherwise the run
  // takes it, and fails when another process holds it.
  bool run_dir_locked = false;
  // Called with one progress line per iteration (and a last summary line).
  std::function<void(const std::string&)> progress;
  // How the samples are collected, for provenance.txt ("distributed: 2
  // actors"); empty: in-process, with the config's sampler threads.
  std::string sampler_note;
};

struct RunOutcome {
  std::vector<double> theta, omega;  // after the last iteration
  uint64_t iterations = 0;
  double wall_s = 0;
};

// The run directory gets provenance.txt: what made the run (the build's
// commit and whether its tracked files were changed, compiler, build type,
// -march level, the host's CPU, how samples were collected, the start time),
// one more paragraph per resume.
//
// Fails on an invalid config, a run directory another process holds (a run or
// a resume of it going on), an existing metrics.csv in run_dir (a finished run
// is never overwritten), or an error inside an iteration (the
// message names the iteration; the rows written so far stay).
Result<RunOutcome> RunExperiment(const config::ExperimentConfig& config,
                                 const RunOptions& options);

}  // namespace remps

#endif  // REMPS_LEARNER_RUNNER_RUNNER_H_
