#include "common/racing/vehicle.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace remps {
namespace {

constexpr double kGravity = 9.81;
// Below this wheel-frame speed the slips are computed as if at this speed: the
// usual low-speed regularisation that keeps a standing start well-posed.
constexpr double kMinSlipSpeed = 3.0;

// Full-throttle engine torque (N·m) at the table's rpm points, interpolated.
constexpr std::array<double, 7> kTorqueRpm = {0,    1000, 3000, 5000,
                                              6500, 7500, 8000};
constexpr std::array<double, 7> kTorque = {200, 200, 330, 400, 390, 330, 0};

}  // namespace

Vehicle::Vehicle(const VehicleConstants& constants, const VehicleSetup& setup)
    : constants_(constants), setup_(setup) {
  Reset(0, 0, 0, 0);
}

double Vehicle::EngineTorque(double rpm) const {
  if (rpm >= kTorqueRpm.back()) return 0;
  rpm = std::max(rpm, 0.0);
  size_t i = 1;
  while (kTorqueRpm[i] < rpm) ++i;
  const double t =
      (rpm - kTorqueRpm[i - 1]) / (kTorqueRpm[i] - kTorqueRpm[i - 1]);
  return kTorque[i - 1] + t * (kTorque[i] - kTorque[i - 1]);
}

double Vehicle::speed() const { return std::hypot(state_.vx, state_.vy); }

void Vehicle::Reset(double x, double y, double yaw, double speed) {
  state_ = VehicleState{};
  state_.x = x;
  state_.y = y;
  state_.yaw = yaw;
  state_.vx = speed;
  state_.wheel_speed.fill(speed / constants_.wheel_radius);
  const double static_front = constants_.mass * kGravity *
                              constants_.cg_to_rear /
                              (constants_.cg_to_front + constants_.cg_to_rear);
  const double static_rear = constants_.mass * kGravity - static_front;
  state_.load = {static_front / 2, static_front / 2, static_rear / 2,
                 static_rear / 2};
  state_.gear = 1;
  ChooseGear();
  forces_ = TyreForces{};
}

void Vehicle::ChooseGear() {
  const auto& c = constants_;
  const double wheel = 0.5 * (state_.wheel_speed[2] + state_.wheel_speed[3]);
  const auto rpm_in = [&](int gear) {
    return std::abs(wheel) * c.gears[gear - 1] * c.final_drive * 60 /
           (2 * std::numbers::pi);
  };
  while (state_.gear < static_cast<int>(c.gears.size()) &&
         rpm_in(state_.gear) > c.upshift_rpm) {
    ++state_.gear;
  }
  while (state_.gear > 1 && rpm_in(state_.gear) < c.downshift_rpm) {
    // Down only if the lower gear stays below the upshift point.
    if (rpm_in(state_.gear - 1) > c.upshift_rpm) break;
    --state_.gear;
  }
  state_.rpm = std::max(c.idle_rpm, rpm_in(state_.gear));
}

void Vehicle::Advance(double pedal, double steer, double dt, double substep) {
  const double throttle = std::max(pedal, 0.0), brake = std::max(-pedal, 0.0);
  const double steer_angle = steer * constants_.max_steer;
  const int n = std::max(1, static_cast<int>(std::ceil(dt / substep - 1e-9)));
  const double h = dt / n;
  for (int i = 0; i < n; ++i) Substep(throttle, brake, steer_angle, h);
}

void Vehicle::Substep(double throttle, double brake, double steer_angle,
                      double h) {
  const double v2 = state_.vx * state_.vx + state_.vy * state_.vy;
  UpdateAerodynamics(v2);
  UpdateLoads();
  const Torques torques = WheelTorques(throttle, brake);
  const double cos_steer = std::cos(steer_angle),
               sin_steer = std::sin(steer_angle);
  BodyForces body;
  for (int i = 0; i < 4; ++i)
    StepTyre(i, cos_steer, sin_steer, torques, h, body);
  IntegrateBody(body, v2, h);
  ChooseGear();
}

double Vehicle::DownforcePerSpeedSquared() const {
  const VehicleConstants& c = constants_;
  // The body's share is added last, so that the task's car (no body
  // downforce) gets exactly the wings' figures.
  const double q_per_v2 = 0.5 * c.air_density * c.frontal_area;
  return q_per_v2 * (c.lift_per_front_deg * setup_.front_wing_deg +
                     c.lift_per_rear_deg * setup_.rear_wing_deg) +
         q_per_v2 * (c.body_lift_front + c.body_lift_rear);
}

void Vehicle::UpdateAerodynamics(double v2) {
  const VehicleConstants& c = constants_;
  const double q = 0.5 * c.air_density * c.frontal_area * v2;
  const double cd = c.base_drag + c.drag_per_front_deg * setup_.front_wing_deg +
                    c.drag_per_rear_deg * setup_.rear_wing_deg;
  forces_.drag = q * cd;
  // The body's share last, as above.
  forces_.downforce_front =
      q * c.lift_per_front_deg * setup_.front_wing_deg + q * c.body_lift_front;
  forces_.downforce_rear =
      q * c.lift_per_rear_deg * setup_.rear_wing_deg + q * c.body_lift_rear;
}

VehicleConstants TorcsAeroConstants() {
  // car2-trb1.xml: Cx, front area, front/rear Clift, the wings' areas;
  // berniw 4's setup: ride heights. simuv2 (aero.cpp, wing.cpp): body drag
  // 0.645·Cx·A·v², body downforce Clift·hm·v² with
  // hm = 2·exp(−3·(1.5·Σ ride heights)⁴), wing drag 1.23·area·sin(angle)·v²
  // and wing downforce four times that.
  constexpr double kCx = 0.347, kFrontArea = 1.97;
  constexpr double kFrontClift = 0.7, kRearClift = 0.68;
  constexpr double kFrontWingArea = 0.23, kRearWingArea = 0.68;
  constexpr double kRideHeightsSum = 0.100 + 0.100 + 0.105 + 0.105;  // m
  constexpr double kWingDragPerArea = 1.23, kWingLiftPerDrag = 4;
  constexpr double kRadiansPerDegree = std::numbers::pi / 180;
  VehicleConstants c;
  // The simulator's coefficients multiply q = ½·ρ·A·v² of its own car.
  const double q_per_v2 = 0.5 * c.air_density * c.frontal_area;
  const double hm = 2 * std::exp(-3 * std::pow(1.5 * kRideHeightsSum, 4));
  c.base_drag = 0.645 * kCx * kFrontArea / q_per_v2;
  c.body_lift_front = kFrontClift * hm / q_per_v2;
  c.body_lift_rear = kRearClift * hm / q_per_v2;
  c.drag_per_front_deg =
      kWingDragPerArea * kFrontWingArea * kRadiansPerDegree / q_per_v2;
  c.drag_per_rear_deg =
      kWingDragPerArea * kRearWingArea * kRadiansPerDegree / q_per_v2;
  c.lift_per_front_deg = kWingLiftPerDrag * c.drag_per_front_deg;
  c.lift_per_rear_deg = kWingLiftPerDrag * c.drag_per_rear_deg;
  return c;
}

// Loads: static split, longitudinal and lateral transfer, downforce.
void Vehicle::UpdateLoads() {
  const VehicleConstants& c = constants_;
  VehicleState& s = state_;
  const double wheelbase = c.cg_to_front + c.cg_to_rear;
  const double weight = c.mass * kGravity;
  const double longitudinal = c.mass * s.ax * c.cg_height / wheelbase;
  const double front = weight * c.cg_to_rear / wheelbase - longitudinal +
                       forces_.downforce_front;
  const double rear = weight * c.cg_to_front / wheelbase + longitudinal +
                      forces_.downforce_rear;
  const double roll_front = c.spring_roll_stiffness + setup_.front_antiroll;
  const double roll_rear = c.spring_roll_stiffness + setup_.rear_antiroll;
  const double lateral = c.mass * s.ay * c.cg_height / c.track_width;
  const double lateral_front = lateral * roll_front / (roll_front + roll_rear);
  const double lateral_rear = lateral - lateral_front;
  // ay > 0 (to the left) loads the right wheels.
  s.load = {std::max(0.0, front / 2 - lateral_front),
            std::max(0.0, front / 2 + lateral_front),
            std::max(0.0, rear / 2 - lateral_rear),
            std::max(0.0, rear / 2 + lateral_rear)};
}

// Engine, driveline, brakes.
Vehicle::Torques Vehicle::WheelTorques(double throttle, double brake) const {
  const VehicleConstants& c = constants_;
  const double ratio = c.gears[state_.gear - 1] * c.final_drive;
  const double engine = throttle * EngineTorque(state_.rpm);
  return {.drive_per_rear_wheel = 0.5 * engine * ratio * c.driveline_efficiency,
          .brake_front = brake * setup_.brake_front_share *
                         c.brake_pressure_torque * setup_.front_disk_m / 2,
          .brake_rear = brake * (1 - setup_.brake_front_share) *
                        c.brake_pressure_torque * setup_.rear_disk_m / 2};
}

void Vehicle::StepTyre(int i, double cos_steer, double sin_steer,
                       const Torques& torques, double h, BodyForces& body) {
  const VehicleConstants& c = constants_;
  VehicleState& s = state_;
  const double half_track = c.track_width / 2;
  const std::array<double, 4> px = {c.cg_to_front, c.cg_to_front, -c.cg_to_rear,
                                    -c.cg_to_rear};
  const std::array<double, 4> py = {half_track, -half_track, half_track,
                                    -half_track};
  const double b_norm = std::tan(std::numbers::pi / (2 * c.shape));
  const double fz = s.load[i];
  const bool steered = i < 2;
  const double vxw = s.vx - s.yaw_rate * py[i];
  const double vyw = s.vy + s.yaw_rate * px[i];
  const double u = steered ? vxw * cos_steer + vyw * sin_steer : vxw;
  const double w = steered ? -vxw * sin_steer + vyw * cos_steer : vyw;
  const double reference = std::max(std::abs(u), kMinSlipSpeed);
  const double slip_ratio = (s.wheel_speed[i] * c.wheel_radius - u) / reference;
  const double sx = slip_ratio / c.peak_slip_ratio;
  const double sy = (w / reference) / c.peak_slip_angle;
  const double slip = std::sqrt(sx * sx + sy * sy);
  const double mu = c.friction * std::max(0.2, 1 - c.load_sensitivity *
                                                       (fz - c.nominal_load) /
                                                       c.nominal_load);
  const double peak = mu * fz;
  double fx = 0, fy = 0;
  // ∂F_x/∂s_x: the local slope of the curve along the slip direction plus
  // the secant across it; the initial slope at zero slip.
  double slope = peak * c.shape * b_norm;
  if (slip > 1e-12) {
    const double angle = c.shape * std::atan(b_norm * slip);
    const double force = peak * std::sin(angle);
    fx = force * sx / slip;
    fy = -force * sy / slip;
    const double along = sx / slip, across = sy / slip;
    const double local = peak * c.shape * b_norm * std::cos(angle) /
                         (1 + b_norm * b_norm * slip * slip);
    slope =
        std::max(0.0, local) * along * along + force / slip * across * across;
  }
  // Rolling resistance, faded in from rest so that it never reverses the car.
  fx -= c.rolling_resistance * fz * std::clamp(u / 0.5, -1.0, 1.0);
  forces_.fx[i] = fx;
  forces_.fy[i] = fy;
  forces_.fz[i] = fz;
  const double bx = steered ? fx * cos_steer - fy * sin_steer : fx;
  const double by = steered ? fx * sin_steer + fy * cos_steer : fy;
  body.fx += bx;
  body.fy += by;
  body.yaw_moment += px[i] * by - py[i] * bx;

  // Wheel spin, linearly implicit in the tyre's slip stiffness.
  const double stiffness =
      c.wheel_radius * c.wheel_radius * slope / (c.peak_slip_ratio * reference);
  const double inertia = c.wheel_inertia + h * stiffness;
  const double drive = i >= 2 ? torques.drive_per_rear_wheel : 0.0;
  double omega = s.wheel_speed[i] + h * (drive - fx * c.wheel_radius) / inertia;
  const double brake_step =
      h * (steered ? torques.brake_front : torques.brake_rear) / inertia;
  omega = std::abs(omega) <= brake_step
              ? 0.0
              : omega - std::copysign(brake_step, omega);
  s.wheel_speed[i] = omega;
}

// Semi-implicit Euler: velocities first, then the pose with them.
void Vehicle::IntegrateBody(const BodyForces& body, double v2, double h) {
  const VehicleConstants& c = constants_;
  VehicleState& s = state_;
  const double speed = std::sqrt(v2);
  const double drag_x = speed > 1e-9 ? forces_.drag * s.vx / speed : 0.0;
  const double drag_y = speed > 1e-9 ? forces_.drag * s.vy / speed : 0.0;
  s.ax = (body.fx - drag_x) / c.mass;
  s.ay = (body.fy - drag_y) / c.mass;
  const double vx = s.vx, vy = s.vy;
  s.vx += h * (s.ax + s.yaw_rate * vy);
  s.vy += h * (s.ay - s.yaw_rate * vx);
  s.yaw_rate += h * body.yaw_moment / c.yaw_inertia;
  s.yaw += h * s.yaw_rate;
  const double cos_yaw = std::cos(s.yaw), sin_yaw = std::sin(s.yaw);
  s.x += h * (s.vx * cos_yaw - s.vy * sin_yaw);
  s.y += h * (s.vx * sin_yaw + s.vy * cos_yaw);
}

}  // namespace remps
