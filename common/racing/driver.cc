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
constexpr double kTopSpeed = 100;     // m/s: the plan's cap on a straight
constexpr double kSpeedLead = 0.2;    // s: how far ahead the speed is read
// ABS eases the brake while the wheels turn slower than this share of the
// car's speed.
constexpr double kAbsRolling = 0.9;

double CornerSpeed(const TrackSegment& s, double grip) {
  if (s.kind == TrackSegment::Kind::kStraight) return 1e9;
  return std::sqrt(grip * kGravity * s.radius);
}

// Pure pursuit of the point (tx, ty): the normalised steer that puts the car
// on a circle through it, plus `countersteer` times the body's slip angle
// (steering into a slide, as a driver catches a car whose rear steps out).
double PursuitSteer(const Vehicle& car, double tx, double ty,
                    double countersteer) {
  const VehicleState& s = car.state();
  const double dx = tx - s.x, dy = ty - s.y;
  const double local_y = -dx * std::sin(s.yaw) + dy * std::cos(s.yaw);
  const double distance_sq = dx * dx + dy * dy;
  const VehicleConstants& c = car.constants();
  const double wheelbase = c.cg_to_front + c.cg_to_rear;
  double steer_angle = std::atan(2 * wheelbase * local_y / distance_sq);
  if (s.vx > 3) steer_angle += countersteer * std::atan(s.vy / s.vx);
  return std::clamp(steer_angle / c.max_steer, -1.0, 1.0);
}

// Towards `target` m/s, with traction control as a driver's right foot does
// it: ease off while the driven wheels spin faster than the peak slip ratio;
// with `abs`, also ease the brake while the wheels lock (kAbsRolling), as
// TORCS's robots filter their brake.
double Pedal(const Vehicle& car, double target, bool abs) {
  const VehicleState& s = car.state();
  const VehicleConstants& c = car.constants();
  double pedal = std::clamp((target - car.speed()) / 3.0, -1.0, 1.0);
  const double rear =
      0.5 * (s.wheel_speed[2] + s.wheel_speed[3]) * c.wheel_radius;
  const double slip = (rear - s.vx) / std::max(std::abs(s.vx), 3.0);
  if (pedal > 0 && slip > 0.6 * c.peak_slip_ratio) {
    pedal *=
        std::max(0.0, 1 - (slip - 0.6 * c.peak_slip_ratio) / c.peak_slip_ratio);
  }
  if (abs && pedal < 0 && s.vx > 3) {
    const double rolling = 0.25 *
                           (s.wheel_speed[0] + s.wheel_speed[1] +
                            s.wheel_speed[2] + s.wheel_speed[3]) *
                           c.wheel_radius / s.vx;
    if (rolling < kAbsRolling) pedal *= std::max(0.0, rolling);
  }
  return pedal;
}

}  // namespace

std::vector<double> DriverAction(const RacingCmdp& env,
                                 const DriverStyle& style) {
  const Track& track = env.track();
  const TrackPoint& here = env.track_point();
  const double speed = env.vehicle().speed();

  double tx, ty, heading;
  track.PoseAt(here.distance + 4 + style.lookahead * speed, &tx, &ty, &heading);
  // Speed: the lowest of the corner limits ahead, each raised by what braking
  // can shed before it.
  double target = 1e9;
  for (double ahead = 0; ahead <= kPlanHorizon; ahead += kPlanStep) {
    const double limit =
        CornerSpeed(track.SegmentAt(here.distance + ahead), style.grip);
    target =
        std::min(target, std::sqrt(limit * limit + 2 * style.braking * ahead));
  }
  return {Pedal(env.vehicle(), target, false),
          PursuitSteer(env.vehicle(), tx, ty, 0)};
}

RacingLineDriver::RacingLineDriver(const RacingLine& line, const Vehicle& car,
                                   const DriverStyle& style)
    : line_(line), style_(style), speed_(line.size()) {
  const int n = line.size();
  // Downforce per squared speed as an acceleration: C_A / m.
  const double aero = car.DownforcePerSpeedSquared() / car.constants().mass;
  const double mu = style.grip;
  for (int i = 0; i < n; ++i) {
    // Lateral grip mu·(g + aero·v²) equal to v²·|κ|.
    const double room = std::abs(line.curvature(i)) - mu * aero;
    const double v2 = room > mu * kGravity / (kTopSpeed * kTopSpeed)
                          ? mu * kGravity / room
                          : kTopSpeed * kTopSpeed;
    speed_[i] = std::sqrt(v2);
  }
  // Braking zones: backwards from every point, the speed from which the car
  // can still slow to the next point's with brake_share of the grip that
  // cornering there leaves (the friction circle: braking into a bend while
  // using all the grip the tyres have spins the car). Twice round the loop,
  // so that the braking before the start line is planned too.
  for (int pass = 0; pass < 2 * n; ++pass) {
    const int i = n - 1 - pass % n;
    const double next = speed_[(i + 1) % n];
    const double grip = mu * (kGravity + aero * next * next);
    const double lateral = next * next * std::abs(line.curvature(i));
    const double decel =
        style.brake_share *
        std::sqrt(std::max(0.0, grip * grip - lateral * lateral));
    speed_[i] = std::min(
        speed_[i], std::sqrt(next * next + 2 * decel * line.step_length(i)));
  }
}

std::vector<double> RacingLineDriver::Action(const RacingCmdp& env) const {
  const double distance = env.track_point().distance;
  const double speed = env.vehicle().speed();
  double tx, ty;
  line_.PointAt(distance + 4 + style_.lookahead * speed, &tx, &ty);
  const double target = speed_[line_.IndexAt(distance + kSpeedLead * speed)];
  return {Pedal(env.vehicle(), target, true),
          PursuitSteer(env.vehicle(), tx, ty, style_.countersteer)};
}

Result<LapResult> BestLap(const Track& track, std::span<const double> omega,
                          const LapSearch& search) {
  if (!(search.grip_step >= 0.001 && search.grip_step <= 1.8)) {
    return InvalidArgumentError("the grip step must be in [0.001, 1.8] g");
  }
  std::optional<RacingLine> line;
  if (search.line == DriverLine::kRacingLine) {
    REMPS_ASSIGN_OR_RETURN(line, RacingLine::Plan(track));
  }
  const auto shared_track = std::make_shared<const Track>(track);
  LapResult best;
  const int levels =
      static_cast<int>(std::floor(1.8 / search.grip_step + 1e-9)) + 1;
  for (int level = 0; level < levels; ++level) {
    const double grip = 0.6 + level * search.grip_step;
    REMPS_ASSIGN_OR_RETURN(
        auto env,
        RacingCmdp::Create(shared_track, {.max_steps = search.max_steps,
                                          .start_offset_std = 0,
                                          .start_heading_std = 0,
                                          .car = search.car,
                                          .ranges = search.ranges}));
    REMPS_RETURN_IF_ERROR(env->Configure(omega));
    Rng rng(1);
    std::vector<double> o(kRacingStateDim);
    env->Reset(rng, o);
    const DriverStyle style{.grip = grip};
    std::optional<RacingLineDriver> line_driver;
    if (line) line_driver.emplace(*line, env->vehicle(), style);
    while (env->episode_running() && env->progress() < track.length()) {
      env->Step(
          line_driver ? line_driver->Action(*env) : DriverAction(*env, style),
          rng, o);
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
