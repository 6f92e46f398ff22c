#include "common/racing/vehicle.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "common/base/random.h"

namespace remps {
namespace {

constexpr double kStep = 0.02;  // 50 Hz control

double KineticEnergy(const Vehicle& car) {
  const auto& s = car.state();
  const auto& c = car.constants();
  double energy = 0.5 * c.mass * (s.vx * s.vx + s.vy * s.vy) +
                  0.5 * c.yaw_inertia * s.yaw_rate * s.yaw_rate;
  for (double w : s.wheel_speed) energy += 0.5 * c.wheel_inertia * w * w;
  return energy;
}

double TopSpeed(const VehicleSetup& setup) {
  Vehicle car({}, setup);
  car.Reset(0, 0, 0, 5);
  for (int k = 0; k < 50 * 90; ++k) car.Advance(1, 0, kStep);
  return car.speed();
}

TEST(VehicleTest, FullThrottleReachesAPlausibleTopSpeedThatTheWingsLower) {
  VehicleSetup flat;
  flat.rear_wing_deg = 0;
  flat.front_wing_deg = 0;
  VehicleSetup loaded;
  loaded.rear_wing_deg = 18;
  loaded.front_wing_deg = 12;
  const double fast = TopSpeed(flat), slow = TopSpeed(loaded);
  EXPECT_GT(fast, 60);  // m/s
  EXPECT_LT(fast, 100);
  EXPECT_LT(slow, fast - 5);
  // Downforce grows with the wings.
  Vehicle a({}, flat), b({}, loaded);
  a.Reset(0, 0, 0, 50);
  b.Reset(0, 0, 0, 50);
  a.Advance(0, 0, kStep);
  b.Advance(0, 0, kStep);
  EXPECT_EQ(a.forces().downforce_rear, 0);
  EXPECT_GT(b.forces().downforce_rear, 1000);
  EXPECT_GT(b.forces().drag, a.forces().drag);
}

TEST(VehicleTest, CoastingAndBrakingNeverGainEnergyAndBrakingStops) {
  Vehicle car({}, {});
  car.Reset(0, 0, 0, 40);
  Rng rng(3);
  double energy = KineticEnergy(car);
  for (int k = 0; k < 200; ++k) {
    const double pedal = -rng.Uniform();  // no throttle
    const double steer = 0.3 * (rng.Uniform() - 0.5);
    car.Advance(pedal, steer, kStep);
    const double now = KineticEnergy(car);
    EXPECT_LE(now, energy * (1 + 1e-9) + 1e-6) << "step " << k;
    energy = now;
  }
  // Full braking in a straight line from 40 m/s: a stop, with a deceleration
  // between 0.8 g and 2 g on average.
  car.Reset(0, 0, 0, 40);
  int steps = 0;
  while (car.speed() > 0.1 && steps < 1000) {
    car.Advance(-1, 0, kStep);
    ++steps;
  }
  ASSERT_LT(steps, 1000);
  const double distance = car.state().x;
  EXPECT_GT(distance, 40.0 * 40 / (2 * 2.0 * 9.81));
  EXPECT_LT(distance, 40.0 * 40 / (2 * 0.8 * 9.81));
}

TEST(VehicleTest, TyreForcesStayInsideTheirFrictionCircle) {
  Vehicle car({}, {});
  car.Reset(0, 0, 0, 30);
  Rng rng(7);
  const auto& c = car.constants();
  for (int k = 0; k < 2000; ++k) {
    car.Advance(2 * rng.Uniform() - 1, 2 * rng.Uniform() - 1, kStep);
    const auto& f = car.forces();
    for (int i = 0; i < 4; ++i) {
      const double mu =
          c.friction *
          std::max(0.2, 1 - c.load_sensitivity * (f.fz[i] - c.nominal_load) /
                                c.nominal_load);
      const double rolling = c.rolling_resistance * f.fz[i];
      EXPECT_LE(std::hypot(f.fx[i], f.fy[i]), mu * f.fz[i] + rolling + 1e-6)
          << "step " << k << " wheel " << i;
      EXPECT_GE(f.fz[i], 0);
    }
    ASSERT_TRUE(std::isfinite(car.state().x) && std::isfinite(car.state().vy));
  }
}

TEST(VehicleTest, SteeringLeftTurnsLeftWithinTheGripLimit) {
  Vehicle car({}, {});
  car.Reset(0, 0, 0, 20);
  for (int k = 0; k < 150; ++k) car.Advance(0.15, 0.3, kStep);
  const auto& s = car.state();
  EXPECT_GT(s.yaw_rate, 0.1);
  EXPECT_GT(s.yaw, 1.0);
  // Lateral acceleration of the steady turn: v·r, at most μ g plus a margin
  // for the downforce at this speed.
  EXPECT_LT(car.speed() * s.yaw_rate, 1.5 * 9.81 * 1.2);
  EXPECT_GT(s.load[1] + s.load[3],
            s.load[0] + s.load[2]);  // loads on the right
}

TEST(VehicleTest, TheBrakeRepartitionDecidesWhichAxleLocks) {
  const auto locked_wheels = [](double front_share) {
    VehicleSetup setup;
    setup.brake_front_share = front_share;
    setup.front_disk_m = 0.38;
    setup.rear_disk_m = 0.36;
    Vehicle car({}, setup);
    car.Reset(0, 0, 0, 30);
    for (int k = 0; k < 25; ++k) car.Advance(-1, 0, kStep);
    // Locked: the wheel turns at under a fifth of the road speed.
    const auto& w = car.state().wheel_speed;
    const auto locked = [&](int i) {
      return w[i] * car.constants().wheel_radius < 0.2 * car.speed() ? 1 : 0;
    };
    return std::make_pair(locked(0) + locked(1), locked(2) + locked(3));
  };
  const auto front_heavy = locked_wheels(0.8);
  const auto rear_heavy = locked_wheels(0.3);
  EXPECT_EQ(front_heavy.first, 2);
  EXPECT_EQ(front_heavy.second, 0);
  EXPECT_EQ(rear_heavy.second, 2);
}

TEST(VehicleTest,
     TorcsAerodynamicsHaveABodyDownforceAndWingsOfFourTimesTheirDrag) {
  VehicleSetup flat;
  flat.front_wing_deg = flat.rear_wing_deg = 0;
  // The task's car has no downforce with flat wings; TORCS's car2-trb1 has
  // (0.7 + 0.68)·hm, hm = 2·exp(−3·(1.5·0.41 m)⁴) with berniw's ride heights.
  EXPECT_EQ(Vehicle({}, flat).DownforcePerSpeedSquared(), 0);
  const double hm = 2 * std::exp(-3 * std::pow(1.5 * 0.41, 4));
  const VehicleConstants torcs = TorcsAeroConstants();
  EXPECT_NEAR(Vehicle(torcs, flat).DownforcePerSpeedSquared(), 1.38 * hm, 1e-9);
  // 12° of front wing: 1.23·0.23 m²·sin(12°) of drag (linearised), four
  // times that of downforce, on the front axle.
  VehicleSetup front = flat;
  front.front_wing_deg = 12;
  Vehicle flat_car(torcs, flat), winged(torcs, front);
  flat_car.Reset(0, 0, 0, 40);
  winged.Reset(0, 0, 0, 40);
  flat_car.Advance(0, 0, 0.01);
  winged.Advance(0, 0, 0.01);
  const double drag = winged.forces().drag - flat_car.forces().drag;
  const double v2 = 40.0 * 40.0;
  // (The two cars' speeds differ by the substep's extra drag: 1% bounds.)
  const double expected = 1.23 * 0.23 * 12 * std::numbers::pi / 180;
  EXPECT_NEAR(drag / v2, expected, 0.01 * expected);
  EXPECT_NEAR(
      winged.forces().downforce_front - flat_car.forces().downforce_front,
      4 * drag, 0.01 * 4 * drag);
  EXPECT_NEAR(winged.forces().downforce_rear, flat_car.forces().downforce_rear,
              0.01 * flat_car.forces().downforce_rear);
}

TEST(VehicleTest, TheSameInputsGiveTheSameTrajectory) {
  Vehicle a({}, {}), b({}, {});
  a.Reset(1, 2, 0.3, 10);
  b.Reset(1, 2, 0.3, 10);
  Rng rng(1);
  for (int k = 0; k < 500; ++k) {
    const double pedal = 2 * rng.Uniform() - 1, steer = 2 * rng.Uniform() - 1;
    a.Advance(pedal, steer, kStep);
    b.Advance(pedal, steer, kStep);
  }
  EXPECT_EQ(a.state().x, b.state().x);
  EXPECT_EQ(a.state().yaw, b.state().yaw);
  EXPECT_EQ(a.state().wheel_speed, b.state().wheel_speed);
}

}  // namespace
}  // namespace remps
