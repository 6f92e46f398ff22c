// One run per run directory: an exclusive lock (flock) on DIR/run.lock, taken
// before anything else of the run is written and held for the run's life, so
// that a second run or a resume of the same directory is refused — naming
// the process that holds it — instead of mixing two runs' files.
//
// A launcher takes the lock and hands it to the learner it starts
// (HandToChild before exec): the lock then lasts as long as either lives,
// and the learner's Acquire adopts it instead of waiting on itself. The lock
// goes with the process (a crash or SIGKILL releases it); a stale run.lock
// file holds nothing.
//
// Thread safety: an object is used by one thread.

#ifndef REMPS_COMMON_BASE_RUN_DIR_LOCK_H_
#define REMPS_COMMON_BASE_RUN_DIR_LOCK_H_

#include <filesystem>

#include "common/base/status.h"

namespace remps {

class RunDirLock {
 public:
  // Creates `dir` if needed and takes its lock, or adopts the one a parent
  // handed down for this directory. kFailedPrecondition naming the holder's
  // pid when another process holds it; kIo when the directory or the lock file
  // cannot be made.
  static Result<RunDirLock> Acquire(const std::filesystem::path& dir);

  // Whether a run of `dir` is going on, for tools that act on a live run
  // (`remps approve`): kHeld, a process holds the lock; kFree, a run.lock is
  // there and nobody holds it (the run has stopped); kNoLockFile, no run
  // started here (or this is the directory of a role whose learner runs on
  // another machine). Holds nothing afterwards.
  enum class Holding { kNoLockFile, kFree, kHeld };
  static Holding Probe(const std::filesystem::path& dir);

  RunDirLock(RunDirLock&& other) noexcept;
  RunDirLock& operator=(RunDirLock&& other) noexcept;
  RunDirLock(const RunDirLock&) = delete;
  RunDirLock& operator=(const RunDirLock&) = delete;
  ~RunDirLock();  // releases the lock (unless a child still holds it)

  // In a child between fork and exec: keeps the lock's descriptor open across
  // exec and tells the program which it is (REMPS_RUN_DIR_LOCK_FD).
  // Async-signal-safe apart from setenv, as a fork of a one-thread launcher
  // allows.
  void HandToChild() const;

  const std::filesystem::path& path() const { return path_; }

 private:
  RunDirLock(int fd, std::filesystem::path path) : fd_(fd), path_(path) {}
  int fd_ = -1;
  std::filesystem::path path_;  // DIR/run.lock
};

}  // namespace remps

#endif  // REMPS_COMMON_BASE_RUN_DIR_LOCK_H_
