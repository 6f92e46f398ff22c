#include "learner/sampling/step_watchdog.h"

#include <cstdio>
#include <cstdlib>

namespace remps {

void StepWatchdog::ExitOnStall(const std::string& message) {
  std::fprintf(stderr, "remps: %s\n", message.c_str());
  std::fflush(nullptr);
  // Not exit(): the stalled thread may hold locks (the GIL) that exit's
  // handlers would wait on.
  std::_Exit(kExitStalled);
}

StepWatchdog::StepWatchdog(size_t counters, std::chrono::milliseconds limit,
                           OnStall on_stall, std::chrono::milliseconds period)
    : counters_(new Counter[counters]),
      count_(counters),
      limit_(limit),
      period_(period),
      on_stall_(std::move(on_stall)),
      thread_([this] { Watch(); }) {}

StepWatchdog::~StepWatchdog() {
  {
    std::lock_guard lock(mutex_);
    stopping_ = true;
  }
  wake_.notify_all();
  thread_.join();
}

void StepWatchdog::Arm(std::string what) {
  {
    std::lock_guard lock(mutex_);
    what_ = std::move(what);
    armed_ = true;
    ++arming_;
  }
  wake_.notify_all();
}

void StepWatchdog::Disarm() {
  std::lock_guard lock(mutex_);
  armed_ = false;
}

uint64_t StepWatchdog::StepsSoFar() const {
  uint64_t sum = 0;
  for (size_t i = 0; i < count_; ++i)
    sum += counters_[i].steps.load(std::memory_order_relaxed);
  return sum;
}

void StepWatchdog::Watch() {
  using Clock = std::chrono::steady_clock;
  std::unique_lock lock(mutex_);
  uint64_t watched = 0, last_steps = 0;
  bool fired = false;
  Clock::time_point last_change = Clock::now();
  while (!stopping_) {
    wake_.wait_for(lock, period_);
    if (stopping_) break;
    if (!armed_) continue;
    const Clock::time_point now = Clock::now();
    const uint64_t steps = StepsSoFar();
    if (arming_ != watched || steps != last_steps) {
      watched = arming_;
      last_steps = steps;
      last_change = now;
      fired = false;
      continue;
    }
    if (fired || now - last_change < limit_) continue;
    fired = true;
    const std::string message =
        "no environment step completed for " +
        std::to_string(
            std::chrono::duration_cast<std::chrono::seconds>(now - last_change)
                .count()) +
        " s in " + what_ + " (a step that hangs? in-process runs stop after " +
        std::to_string(limit_.count()) +
        " ms without a step, as distributed ones do without a batch or a "
        "step); --resume goes on from the last checkpoint, if one was written";
    lock.unlock();
    on_stall_(message);
    lock.lock();
  }
}

}  // namespace remps
