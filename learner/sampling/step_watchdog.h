// A bound on a collection that has stopped stepping. While armed, a thread
// of the watchdog's own looks every `period` at the sum of the step counters
// it hands out; when the sum has not moved for `limit`, it calls `on_stall`
// once (per arming) with a message naming what was collecting and for how
// long nothing stepped.
//
// Why a process-ending default: an in-process run cannot abandon a step that
// hangs (an environment's call into Python that never returns holds its
// thread, and the GIL, for good), so the bound a distributed learner applies
// to silent actors — 60 s without a batch or a step, then the run stops with
// a message — can only be kept here by ending the process: ExitOnStall prints
// the message and leaves with kExitStalled. Checkpoints and metrics written
// before stay; `remps run --resume` goes on from the last checkpoint.
//
// Thread safety: counters are written by one thread each; Arm/Disarm by the
// collecting thread.

#ifndef REMPS_LEARNER_SAMPLING_STEP_WATCHDOG_H_
#define REMPS_LEARNER_SAMPLING_STEP_WATCHDOG_H_

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <functional>
#include <memory>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

namespace remps {

// The exit status of a process ended by ExitOnStall.
inline constexpr int kExitStalled = 3;

class StepWatchdog {
 public:
  using OnStall = std::function<void(const std::string& message)>;

  // Prints "remps: MESSAGE" to stderr and ends the process (kExitStalled).
  static void ExitOnStall(const std::string& message);

  // `counters` step counters, each on a cache line of its own.
  StepWatchdog(size_t counters, std::chrono::milliseconds limit,
               OnStall on_stall = ExitOnStall,
               std::chrono::milliseconds period = std::chrono::seconds(1));
  ~StepWatchdog();  // stops the thread
  StepWatchdog(const StepWatchdog&) = delete;
  StepWatchdog& operator=(const StepWatchdog&) = delete;

  // Counter `index` (< counters), for RolloutWorker::CountStepsIn.
  std::atomic<uint64_t>* counter(size_t index) {
    return &counters_[index].steps;
  }

  // Watches from now until Disarm(); `what` names the collection in the
  // message ("iteration 12").
  void Arm(std::string what);
  void Disarm();

 private:
  struct alignas(64) Counter {
    std::atomic<uint64_t> steps{0};
  };

  uint64_t StepsSoFar() const;
  void Watch();

  std::unique_ptr<Counter[]> counters_;
  size_t count_;
  std::chrono::milliseconds limit_, period_;
  OnStall on_stall_;

  std::mutex mutex_;  // guards what_, armed_, stopping_
  std::condition_variable wake_;
  std::string what_;
  bool armed_ = false;
  uint64_t arming_ = 0;  // bumped by each Arm(): a new collection to watch
  bool stopping_ = false;
  std::thread thread_;
};

}  // namespace remps

#endif  // REMPS_LEARNER_SAMPLING_STEP_WATCHDOG_H_
