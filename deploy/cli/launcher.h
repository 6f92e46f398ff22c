// `remps run CONFIG --actors N`: the distributed run on this machine. Starts
// remps-configurator, N remps-actor processes and remps-learner (from the
// directory of the running `remps` executable) on one DDS domain with the
// shared-memory profile, relays the learner's progress, and when the learner
// ends — or on SIGINT/SIGTERM — stops every process it started (SIGTERM, then
// SIGKILL after 10 s) and reaps them. Then it removes the Fast DDS port files
// of its domain in /dev/shm that no process has mapped
// (common/transport/dds/shared_memory_files.h).

#ifndef REMPS_DEPLOY_CLI_LAUNCHER_H_
#define REMPS_DEPLOY_CLI_LAUNCHER_H_

#include <sys/types.h>

#include <filesystem>
#include <string>
#include <vector>

#include "common/base/run_dir_lock.h"
#include "experiment.pb.h"

namespace remps {

struct LaunchOptions {
  config::ExperimentConfig config;  // overrides applied, validated
  std::filesystem::path run_dir;
  int actors = 1;
  int workers_per_actor = 1;  // rollout workers (threads) of each actor
  uint32_t domain_id = 0;
  std::filesystem::path profiles;
  std::string participant_profile = "remps_shm";
  bool resume = false;  // continue the run in run_dir from its checkpoint
  // Non-empty: `remps monitor RUN_DIR --prometheus ADDR:PORT` runs with the
  // run and exports its metrics.
  std::string prometheus;
  // Non-empty: DDS Security with the material `remps security init` made
  // there; every process takes its role's identity.
  std::filesystem::path security_dir;
};

// The most actor processes one launch starts (a bound on what one command
// line may ask, not a recommendation: DefaultActorLayout()).
inline constexpr int kMaxActorProcesses = 1024;

// Returns the process exit status: the learner's, or 130 when interrupted.
int LaunchDistributedRun(const LaunchOptions& options);

// Starts argv[0] (a path) with `argv`; returns its pid. With `lock`, the
// child holds the run directory's lock too (RunDirLock::HandToChild).
pid_t Spawn(const std::vector<std::string>& argv,
            const RunDirLock* lock = nullptr);

// SIGTERM, a bounded wait (10 s), then SIGKILL for what is left; reaps
// everything and clears `children`.
void StopAll(std::vector<pid_t>& children);

}  // namespace remps

#endif  // REMPS_DEPLOY_CLI_LAUNCHER_H_
