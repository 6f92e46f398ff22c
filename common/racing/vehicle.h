// The planar vehicle model of the car-setup driving task: a four-wheel model
// that a vehicle-dynamics engineer would recognise, simple enough for 10⁵–10⁶
// steps per second.
//
// - Body: planar rigid body (x, y, yaw; longitudinal and lateral velocity, yaw
//   rate) driven by the four tyre forces and aerodynamic drag.
// - Loads: static axle split, plus longitudinal load transfer m·aₓ·h/L and
//   lateral load transfer m·a_y·h/t per axle, shared between the axles in
//   proportion to their roll stiffness (springs plus anti-roll bar), from the
//   previous substep's accelerations; aerodynamic downforce on each axle.
// - Tyres: a simplified magic formula F = μ(F_z)·F_z·sin(C·atan(B·s)) in the
//   normalised combined slip s = |(κ/κ_peak, tan α/α_peak)|, split along the
//   slip direction (a friction ellipse), with load-sensitive friction
//   μ(F_z) = μ₀·(1 − k·(F_z − F_z0)/F_z0): the axle that carries more of the
//   load transfer has less grip, which is how the anti-roll bars set the
//   balance.
// - Aerodynamics: drag and front/rear downforce grow with the wing angles
//   (and, in TorcsAeroConstants(), a body downforce the wings do not change).
// - Engine and gearbox: a torque curve over rpm, six gears, automatic shifts,
//   rear-wheel drive through an open differential.
// - Brakes: a pressure command split front/rear by the repartition; a disk's
//   torque grows with its diameter. Wheels lock when the brake torque exceeds
//   what the tyre can transmit.
// - Integration: semi-implicit Euler at `substep` seconds; the wheel spin is
//   integrated linearly-implicitly in the tyre's slip stiffness, so stiff tyres
//   stay stable at a 10 ms substep.
//
// Deterministic; no allocation; not thread-safe (one instance per episode).

#ifndef REMPS_COMMON_RACING_VEHICLE_H_
#define REMPS_COMMON_RACING_VEHICLE_H_

#include <array>

namespace remps {

// The adjustable setup, in physical units (racing_cmdp.h maps the normalised
// configuration onto these).
struct VehicleSetup {
  double rear_wing_deg = 9;         // [0, 18]
  double front_wing_deg = 6;        // [0, 12]
  double brake_front_share = 0.55;  // [0.3, 0.8] of the brake pressure
  double front_antiroll = 15000;    // [0, 30000] N·m/rad
  double rear_antiroll = 15000;     // [0, 30000] N·m/rad
  double front_disk_m = 0.32;       // [0.26, 0.38] m diameter
  double rear_disk_m = 0.30;        // [0.24, 0.36] m diameter
};

// Fixed properties of the car.
struct VehicleConstants {
  double mass = 1100;                    // kg
  double yaw_inertia = 1800;             // kg·m²
  double cg_to_front = 1.2;              // m
  double cg_to_rear = 1.4;               // m
  double track_width = 1.55;             // m
  double cg_height = 0.40;               // m
  double wheel_radius = 0.32;            // m
  double wheel_inertia = 1.0;            // kg·m² per wheel
  double spring_roll_stiffness = 40000;  // N·m/rad per axle, without bars
  double frontal_area = 1.9;             // m²
  double air_density = 1.2;              // kg/m³
  double base_drag = 0.32;               // Cd with flat wings
  double drag_per_front_deg = 0.010;
  double drag_per_rear_deg = 0.012;
  double lift_per_front_deg = 0.060;  // downforce coefficient on the front axle
  double lift_per_rear_deg = 0.080;   // … on the rear axle
  double body_lift_front = 0;         // downforce coefficients with flat wings
  double body_lift_rear = 0;
  double friction = 1.5;           // μ₀ at the nominal load
  double load_sensitivity = 0.12;  // k
  double nominal_load = 3000;      // N, F_z0
  double peak_slip_ratio = 0.10;   // κ_peak
  double peak_slip_angle = 0.12;   // rad, α_peak
  double shape = 1.6;              // C
  double max_steer = 0.35;         // rad at steer = ±1
  double brake_pressure_torque =
      14000;  // N·m per m of disk diameter at full pressure
  double final_drive = 3.9;
  double driveline_efficiency = 0.9;
  double idle_rpm = 1000, upshift_rpm = 7200, downshift_rpm = 3500;
  double rev_limit_rpm = 8000;
  std::array<double, 6> gears = {3.2, 2.2, 1.65, 1.3, 1.05, 0.88};
  double rolling_resistance = 0.015;  // × F_z
};

// The default car with the aerodynamics of the car TORCS's berniw 4 drives
// (car2-trb1 in TORCS 1.3's simuv2), for comparisons with TORCS: a body drag
// 0.645·Cx·A and a body downforce Clift·hm per axle (hm from berniw's ride
// heights) that the wings do not change, and wings of 1.23·area·sin(angle) of
// drag and four times that of downforce — linearised in the angle (1.6% high
// at 18°), on the axles rather than at the wings' positions. The task's own
// car (VehicleConstants{}) is unchanged.
VehicleConstants TorcsAeroConstants();

struct VehicleState {
  double x = 0, y = 0, yaw = 0;         // world frame
  double vx = 0, vy = 0;                // body frame, m/s
  double yaw_rate = 0;                  // rad/s
  std::array<double, 4> wheel_speed{};  // rad/s: FL, FR, RL, RR
  int gear = 1;                         // 1 … 6
  double rpm = 1000;
  double ax = 0, ay = 0;         // body-frame accelerations of the last substep
  std::array<double, 4> load{};  // N, of the last substep
};

// Forces of the last substep, for tests and diagnostics.
struct TyreForces {
  std::array<double, 4> fx{}, fy{}, fz{};  // wheel frame, N
  double drag = 0, downforce_front = 0, downforce_rear = 0;
};

class Vehicle {
 public:
  Vehicle(const VehicleConstants& constants, const VehicleSetup& setup);

  void set_setup(const VehicleSetup& setup) { setup_ = setup; }
  const VehicleSetup& setup() const { return setup_; }
  const VehicleConstants& constants() const { return constants_; }

  // Places the car at rest-free pose with forward speed `speed` (wheels
  // rolling, gear chosen for it).
  void Reset(double x, double y, double yaw, double speed);

  // Advances by `dt` seconds under throttle/brake `pedal` ∈ [−1, 1] (> 0:
  // throttle, < 0: brake) and `steer` ∈ [−1, 1] (> 0: left), in substeps of at
  // most `substep` seconds. Preconditions: finite inputs inside their ranges.
  void Advance(double pedal, double steer, double dt, double substep = 0.01);

  const VehicleState& state() const { return state_; }
  const TyreForces& forces() const { return forces_; }
  double speed() const;  // |v|, m/s
  // Engine torque at full throttle, N·m, at `rpm`.
  double EngineTorque(double rpm) const;
  // The setup's total downforce per squared speed, N/(m/s)².
  double DownforcePerSpeedSquared() const;

 private:
  // Wheel torques of one substep, N·m.
  struct Torques {
    double drive_per_rear_wheel = 0, brake_front = 0, brake_rear = 0;
  };
  // Forces and moment on the body, body frame.
  struct BodyForces {
    double fx = 0, fy = 0, yaw_moment = 0;
  };

  // One substep of `h` seconds, in the order the physics needs: aerodynamics,
  // wheel loads, torques, then each tyre (and its wheel's spin), then the body.
  void Substep(double throttle, double brake, double steer_angle, double h);
  void UpdateAerodynamics(double v2);
  void UpdateLoads();
  Torques WheelTorques(double throttle, double brake) const;
  // Tyre i's forces (into forces_) and its wheel's new spin; adds its share
  // to `body`.
  void StepTyre(int i, double cos_steer, double sin_steer,
                const Torques& torques, double h, BodyForces& body);
  void IntegrateBody(const BodyForces& body, double v2, double h);
  void ChooseGear();

  VehicleConstants constants_;
  VehicleSetup setup_;
  VehicleState state_;
  TyreForces forces_;
};

}  // namespace remps

#endif  // REMPS_COMMON_RACING_VEHICLE_H_
