#include "common/racing/driver.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace remps {
namespace {

constexpr double kGravity = 9.81;
constexpr double kStepSeconds = 0.02;
constexpr double kPlanHorizon = 250;  // m ahead considered for braking
constexpr double kPlanStep = 5;       // m between planning points

double CornerSpeed(const TrackSegment& s, double grip) {
  if (s.kind == TrackSegment::Kind::kStraight) return 1e9;
  return std::sqrt(grip * kGravity * s.radius);
}

}  // namespace

std::vector<double> DriverAction(const RacingCmdp& env,
                                 const DriverStyle& style) {
  const Track& track = env.track();
  const VehicleState& s = env.vehicle().state();
  const TrackPoint& here = env.track_point();
  const double speed = env.vehicle().speed();

  // Steering: pure pursuit of the centreline point `lookahead` ahead.
  double tx, ty, heading;
  track.PoseAt(here.distance + 4 + style.lookahead * speed, &tx, &ty, &heading);
  const double dx = tx - s.x, dy = ty - s.y;
  const double local_y = -dx * std::sin(s.yaw) + dy * std::cos(s.yaw);
  const double distance_sq = dx * dx + dy * dy;
  const double wheelbase = env.vehicle().constants().cg_to_front +
                           env.vehicle().constants().cg_to_rear;
  const double steer_angle = std::atan(2 * wheelbase * local_y / distance_sq);
  const double steer =
      std::clamp(steer_angle / env.vehicle().constants().max_steer, -1.0, 1.0);

  // Speed: the lowest of the corner limits ahead, each raised by what braking
  // can shed before it.
  double target = 1e9;
  for (double ahead = 0; ahead <= kPlanHorizon; ahead += kPlanStep) {
    const double limit =
        CornerSpeed(track.SegmentAt(here.distance + ahead), style.grip);
    target =
        std::min(target, std::sqrt(limit * limit + 2 * style.braking * ahead));
  }
  double pedal = std::clamp((target - speed) / 3.0, -1.0, 1.0);
  // Traction control, as a driver's right foot does it: ease off while the
  // driven wheels spin faster than the peak slip ratio.
  const VehicleConstants& c = env.vehicle().constants();
  const double rear =
      0.5 * (s.wheel_speed[2] + s.wheel_speed[3]) * c.wheel_radius;
  const double slip = (rear - s.vx) / std::max(std::abs(s.vx), 3.0);
  if (pedal > 0 && slip > 0.6 * c.peak_slip_ratio) {
    pedal *=
        std::max(0.0, 1 - (slip - 0.6 * c.peak_slip_ratio) / c.peak_slip_ratio);
  }
  return {pedal, steer};
}

Result<LapResult> BestLap(const Track& track, std::span<const double> omega,
                          int max_steps, double grip_step) {
  if (!(grip_step >= 0.001 && grip_step <= 1.8)) {
    return InvalidArgumentError("the grip step must be in [0.001, 1.8] g");
  }
  LapResult best;
  const int levels = static_cast<int>(std::floor(1.8 / grip_step + 1e-9)) + 1;
  for (int level = 0; level < levels; ++level) {
    const double grip = 0.6 + level * grip_step;
    REMPS_ASSIGN_OR_RETURN(
        auto env, RacingCmdp::Create(std::make_shared<const Track>(track),
                                     {.max_steps = max_steps,
                                      .start_offset_std = 0,
                                      .start_heading_std = 0}));
    REMPS_RETURN_IF_ERROR(env->Configure(omega));
    Rng rng(1);
    std::vector<double> o(kRacingStateDim);
    env->Reset(rng, o);
    const DriverStyle style{.grip = grip};
    while (env->episode_running() && env->progress() < track.length()) {
      env->Step(DriverAction(*env, style), rng, o);
    }
    if (env->progress() >= track.length()) {
      const double time = env->steps() * kStepSeconds;
      if (!best.completed || time < best.lap_time_s) {
        best = {.completed = true, .lap_time_s = time, .grip = grip};
      }
    }
  }
  return best;
}

}  // namespace remps
