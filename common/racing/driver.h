// A reference driver for the racing task: it reads the track (not the
// sensors), so it is a yardstick for setups, not a policy to learn from. Two
// ways to drive, both steering by pure pursuit and easing the throttle while
// the rear wheels spin (traction control):
//
// - On the centreline: the fastest speed profile that can still slow to
//   sqrt(grip·g·R) before each corner of radius R ahead, braking at `braking`
//   m/s². `grip` is a lateral acceleration, the same at every speed.
// - On a racing line (racing_line.h), the way TORCS's robot berniw drives:
//   the speed each point of the line allows with friction coefficient `grip`
//   and the car's own downforce, v² = grip·g / (κ − grip·C_A/m) for a line of
//   curvature κ and downforce C_A·v², and braking zones planned from the same
//   grip (a share `brake_share` of what cornering leaves of it). A setup with
//   more wing corners faster in the plan itself, as it does for berniw. It
//   also brakes with ABS and steers into a slide (`countersteer`).
//
// `grip` is the driver's aggression: with too much the car leaves the track,
// with too little it is slow; BestLap() searches it.
//
// Used by `remps racing-sweep` to show how the setup changes lap times.

#ifndef REMPS_COMMON_RACING_DRIVER_H_
#define REMPS_COMMON_RACING_DRIVER_H_

#include <optional>
#include <span>
#include <vector>

#include "common/racing/racing_cmdp.h"
#include "common/racing/racing_line.h"

namespace remps {

enum class DriverLine { kCentreline, kRacingLine };

struct DriverStyle {
  double grip = 1.2;          // centreline: lateral g; racing line: friction
  double braking = 9.0;       // centreline: m/s² planned for braking
  double brake_share = 0.8;   // racing line: of the grip planned for braking
  double lookahead = 0.3;     // pure-pursuit distance, s of travel (+ 4 m)
  double countersteer = 0.5;  // racing line: steer per rad of body slip
};

// The (pedal, steer) the centreline driver applies in the environment's
// current state.
std::vector<double> DriverAction(const RacingCmdp& env,
                                 const DriverStyle& style);

// The racing-line driver for one track, car setup and style: its speed plan
// is made once here, for the setup's downforce.
class RacingLineDriver {
 public:
  // `line` must belong to the track the driver will race on and outlive the
  // driver.
  RacingLineDriver(const RacingLine& line, const Vehicle& car,
                   const DriverStyle& style);

  std::vector<double> Action(const RacingCmdp& env) const;
  // The planned speed at line point i, m/s.
  double planned_speed(int i) const { return speed_[i]; }

 private:
  const RacingLine& line_;
  DriverStyle style_;
  std::vector<double> speed_;
};

struct LapResult {
  bool completed = false;  // a full lap without leaving the track
  double lap_time_s = 0;   // from a standing start
  double grip = 0;         // the style that gave it
};

struct LapSearch {
  int max_steps = 20000;  // of 20 ms: the longest lap, 400 s
  // The levels tried are 0.6, 0.6 + grip_step, … up to 2.4; a finer step
  // finds the best level more closely (and costs proportionally more laps).
  double grip_step = 0.1;
  DriverLine line = DriverLine::kRacingLine;
  VehicleConstants car;                   // the task's car by default
  SetupRanges ranges = kTaskSetupRanges;  // how ω maps onto the setup
};

// The best standing-start lap of the driver over a range of aggression levels
// under configuration `omega`; not completed if no level finishes a lap within
// the step limit. Deterministic (no start noise).
Result<LapResult> BestLap(const Track& track, std::span<const double> omega,
                          const LapSearch& search = {});

}  // namespace remps

#endif  // REMPS_COMMON_RACING_DRIVER_H_
