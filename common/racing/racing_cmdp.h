// The car-setup driving task (thesis §5.3, spec §5) as a Conf-MDP: the TORCS
// sensor and action interface over the project's own track and vehicle models
// (track.h, vehicle.h), with the 7 setup parameters of thesis Table 5.5 as the
// configuration, each normalised to [0, 1].
//
// Observation (29, TORCS units): angle of the track axis relative to the car
// (rad, > 0: the axis points to the car's left), engine rpm, speedX, speedY,
// speedZ (km/h, car frame; Z is 0 on this planar model), 19 range finders at
// −90, −75, −60, −45, −30, −20, −15, −10, −5, 0, 5, …, 90 degrees from the
// car's heading (m to the track edge, at most 200), trackPos (0 on the axis, +1
// on the left edge, −1 on the right), the 4 wheel spin velocities (rad/s; FL,
// FR, RL, RR). Action: (accelerate/brake, steer) ∈ [−1, 1]², clipped as TORCS
// clips them; > 0 accelerates / steers left. Control at 50 Hz. Reward:
// speedX'·cos(angle'); the step that leaves the track (|trackPos| > 1), turns
// backward (cos angle' < 0) or makes too little progress (speedX' < 5 km/h
// after step 200) pays −1000 and ends the episode (a terminal). Episodes start
// on the start line, at rest, with a small random lateral offset and heading
// error.
//
// Configuration ω ∈ [0, 1]^7 → setup (linear maps, documented in
// docs/environments.md): rear wing 0–18°, front wing 0–12°, front brake share
// 0.3–0.8, front and rear anti-roll bars 0–30 000 N·m/rad, front disk
// 0.26–0.38 m, rear disk 0.24–0.36 m. Default ω: 0.5 everywhere.

#ifndef REMPS_COMMON_RACING_RACING_CMDP_H_
#define REMPS_COMMON_RACING_RACING_CMDP_H_

#include <array>
#include <memory>

#include "common/cmdp/conf_mdp.h"
#include "common/racing/track.h"
#include "common/racing/vehicle.h"

namespace remps {

inline constexpr int kRacingStateDim = 29;
inline constexpr int kRacingActionDim = 2;
inline constexpr int kRacingSetupDim = 7;
inline constexpr int kRangeFinders = 19;
// Observation layout: angle, rpm, speedX, speedY, speedZ, track[19], trackPos,
// wheelSpinVel[4].
inline constexpr int kTrackIndex = 5;
inline constexpr int kTrackPosIndex = kTrackIndex + kRangeFinders;  // 24

// (low, high) of each setup parameter in physical units, in the order of
// thesis Table 5.5: ω_k = 0 is low, 1 is high.
using SetupRanges = std::array<std::array<double, 2>, kRacingSetupDim>;

// The task's ranges (above).
inline constexpr SetupRanges kTaskSetupRanges = {{
    {0, 18},       // rear wing, degrees
    {0, 12},       // front wing, degrees
    {0.3, 0.8},    // front share of the brake pressure
    {0, 30000},    // front anti-roll bar, N·m/rad
    {0, 30000},    // rear anti-roll bar, N·m/rad
    {0.26, 0.38},  // front brake disk diameter, m
    {0.24, 0.36},  // rear brake disk diameter, m
}};

// The ranges of TORCS's berniw 4 setup (car2-trb1) where the simulator's
// parameter means the same thing: the wings, the brake repartition, the disk
// diameters. The anti-roll bars keep the task's ranges: TORCS's are spring
// rates of another suspension model. For comparisons with TORCS.
inline constexpr SetupRanges kTorcsSetupRanges = {{
    {0, 18},
    {0, 12},
    {0.3, 0.7},
    {0, 30000},
    {0, 30000},
    {0.10, 0.38},
    {0.10, 0.38},
}};

struct RacingParams {
  int max_steps = 2500;             // 50 s at 50 Hz
  double start_offset_std = 0.3;    // m, lateral
  double start_heading_std = 0.02;  // rad
  VehicleConstants car;             // the task's car by default
  SetupRanges ranges = kTaskSetupRanges;
  Status Validate() const;
};

// ω (normalised) → physical setup. Precondition: 7 values in [0, 1].
VehicleSetup SetupFromConfiguration(
    std::span<const double> omega,
    const SetupRanges& ranges = kTaskSetupRanges);

// The range finders' directions, degrees from the car's heading (> 0: left).
inline constexpr std::array<double, kRangeFinders> kRangeFinderAngles = {
    -90, -75, -60, -45, -30, -20, -15, -10, -5, 0,
    5,   10,  15,  20,  30,  45,  60,  75,  90};

// The reward and the end of an episode, from the observation after step
// number `steps` (1 for the first step): what RacingCmdp::Step() returns, and
// what an environment that only sees the sensors (common/scr) computes.
StepOutcome RacingOutcome(std::span<const double> observation, int steps,
                          int max_steps);

// The task's spaces: 29-D observations, 2-D actions in [−1, 1]², the 7 setup
// parameters in [0, 1] (default 0.5).
EnvSpec RacingSpec(int max_steps);

class RacingCmdp final : public ConfMdp {
 public:
  static Result<std::unique_ptr<RacingCmdp>> Create(
      std::shared_ptr<const Track> track, const RacingParams& params);

  const EnvSpec& spec() const override { return spec_; }
  Status Configure(std::span<const double> omega) override;
  std::span<const double> configuration() const override { return omega_; }
  void Reset(Rng& rng, std::span<double> observation) override;
  StepOutcome Step(std::span<const double> action, Rng& rng,
                   std::span<double> observation) override;
  bool episode_running() const override { return running_; }
  std::unique_ptr<ConfMdp> Clone() const override;

  // Diagnostics of the current episode.
  const Vehicle& vehicle() const { return vehicle_; }
  const Track& track() const { return *track_; }
  // Where the car is relative to the track, as of the last Reset() or Step().
  const TrackPoint& track_point() const { return point_; }
  // Distance driven along the track since the start, m (negative if backward).
  double progress() const { return progress_; }
  int steps() const { return steps_; }

 private:
  RacingCmdp(std::shared_ptr<const Track> track, const RacingParams& params);
  void Observe(std::span<double> observation);

  std::shared_ptr<const Track> track_;
  RacingParams params_;
  EnvSpec spec_;
  std::array<double, kRacingSetupDim> omega_{};
  Vehicle vehicle_;
  TrackPoint point_;
  double progress_ = 0;
  int steps_ = 0;
  bool running_ = false;
};

}  // namespace remps

#endif  // REMPS_COMMON_RACING_RACING_CMDP_H_
