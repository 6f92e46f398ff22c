// The clock seam: role cores read time through a Clock so that tests can
// drive liveness, deadlines and heartbeats with a ManualClock instead of
// waiting for them. Production code uses SteadyClock().
//
// Thread safety: both clocks may be read from any thread; a ManualClock is
// advanced by one thread (the test's).

#ifndef REMPS_COMMON_BASE_CLOCK_H_
#define REMPS_COMMON_BASE_CLOCK_H_

#include <atomic>
#include <chrono>

namespace remps {

class Clock {
 public:
  using TimePoint = std::chrono::steady_clock::time_point;
  using Duration = std::chrono::steady_clock::duration;
  virtual ~Clock() = default;
  virtual TimePoint Now() const = 0;
};

// std::chrono::steady_clock; one instance serves the whole process.
const Clock& SteadyClock();

// A clock that moves only when told to (tests).
class ManualClock final : public Clock {
 public:
  TimePoint Now() const override { return TimePoint(Duration(ticks_.load())); }
  void Advance(Duration by) { ticks_ += by.count(); }

 private:
  // Starts an hour after the epoch, so that "a while ago" is representable.
  std::atomic<Duration::rep> ticks_{
      std::chrono::duration_cast<Duration>(std::chrono::hours(1)).count()};
};

inline double Seconds(Clock::Duration d) {
  return std::chrono::duration<double>(d).count();
}

}  // namespace remps

#endif  // REMPS_COMMON_BASE_CLOCK_H_
