// A reference driver for the racing task: it reads the track (not the
// sensors), so it is a yardstick for setups, not a policy to learn from. Pure
// pursuit on the centreline for steering; for speed, the fastest profile that
// can still slow to sqrt(grip·g·R) before each corner of radius R ahead, with
// braking at `braking` m/s², and a traction control that eases the throttle
// while the rear wheels spin. `grip` is the driver's aggression: with too much
// the car leaves the track, with too little it is slow; LapTime() searches it.
//
// Used by `remps racing-sweep` to show how the setup changes lap times.

#ifndef REMPS_COMMON_RACING_DRIVER_H_
#define REMPS_COMMON_RACING_DRIVER_H_

#include <optional>
#include <span>
#include <vector>

#include "common/racing/racing_cmdp.h"

namespace remps {

struct DriverStyle {
  double grip = 1.2;       // lateral acceleration aimed for in corners, g
  double braking = 9.0;    // m/s² assumed when planning where to brake
  double lookahead = 0.3;  // pure-pursuit distance, s of travel (+ 4 m)
};

// The (pedal, steer) the driver applies in the environment's current state.
std::vector<double> DriverAction(const RacingCmdp& env,
                                 const DriverStyle& style);

struct LapResult {
  bool completed = false;  // a full lap without leaving the track
  double lap_time_s = 0;   // from a standing start
  double grip = 0;         // the style that gave it
};

// The best standing-start lap of the driver over a range of aggression levels
// under configuration `omega`; not completed if no level finishes a lap within
// the episode's step limit. Deterministic (no start noise).
// The levels tried are 0.6 g, 0.6 g + grip_step, … up to 2.4 g; a finer step
// finds the best level more closely (and costs proportionally more laps).
Result<LapResult> BestLap(const Track& track, std::span<const double> omega,
                          int max_steps = 20000, double grip_step = 0.1);

}  // namespace remps

#endif  // REMPS_COMMON_RACING_DRIVER_H_
