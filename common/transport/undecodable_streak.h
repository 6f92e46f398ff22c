// A streak of rises of Bus::undecodable_messages(): the count rising with no
// pause longer than `gap`. A secured handshake under way leaves a short burst;
// a handshake that lost an endpoint's key material leaves a streak that never
// ends (docs/security.md, "Known limitations"), which is how a role tells a
// join that stalled that way (actor/join_health.h, the configurator).
//
// Transport-free: the role feeds it the count and the time. Not thread-safe.
#ifndef REMPS_COMMON_TRANSPORT_UNDECODABLE_STREAK_H_
#define REMPS_COMMON_TRANSPORT_UNDECODABLE_STREAK_H_

#include <chrono>
#include <cstdint>
#include <optional>

#include "common/base/clock.h"

namespace remps {

// The bounds of the roles' join watches: a stream dark for kJoinWindow is a
// stalled join; a pause of kUndecodableGap ends a streak.
inline constexpr std::chrono::seconds kJoinWindow{5};
inline constexpr std::chrono::seconds kUndecodableGap{3};

class UndecodableStreak {
 public:
  explicit UndecodableStreak(Clock::Duration gap) : gap_(gap) {}

  // The count `total` as seen at `now`.
  void Saw(uint64_t total, Clock::TimePoint now) {
    if (total <= total_) return;
    total_ = total;
    if (!last_ || now - *last_ > gap_) since_ = now;
    last_ = now;
  }

  // How long the current streak has lasted (first to last rise), while it
  // lasts (its last rise at most `gap` before `now`); nothing otherwise.
  std::optional<Clock::Duration> Lasting(Clock::TimePoint now) const {
    if (!last_ || now - *last_ > gap_) return std::nullopt;
    return *last_ - *since_;
  }

 private:
  Clock::Duration gap_;
  uint64_t total_ = 0;
  std::optional<Clock::TimePoint> since_, last_;
};

}  // namespace remps

#endif  // REMPS_COMMON_TRANSPORT_UNDECODABLE_STREAK_H_
