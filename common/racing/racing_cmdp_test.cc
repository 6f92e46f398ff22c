#include "common/racing/racing_cmdp.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "common/base/status_matchers.h"

namespace remps {
namespace {

std::unique_ptr<RacingCmdp> Make(const char* track_name,
                                 RacingParams params = {}) {
  auto track = ShippedTrack(track_name);
  EXPECT_TRUE(track.has_value());
  return *RacingCmdp::Create(std::make_shared<const Track>(std::move(*track)),
                             params);
}

// A driver that keeps to the axis: steer against the angle and the offset,
// throttle toward a target speed.
std::vector<double> Drive(const std::vector<double>& o, double target_kmh) {
  const double steer = 1.5 * o[0] - 0.5 * o[kTrackPosIndex];
  const double pedal = std::clamp((target_kmh - o[2]) / 20.0, -1.0, 1.0);
  return {pedal, std::clamp(steer, -1.0, 1.0)};
}

TEST(RacingCmdpTest, SpecFollowsTheTorcsInterfaceAndThesisTable) {
  auto env = Make("technical");
  const EnvSpec& spec = env->spec();
  EXPECT_EQ(spec.observation_space.dim(), kRacingStateDim);
  EXPECT_EQ(spec.action_space.dim(), kRacingActionDim);
  EXPECT_EQ(spec.configuration_space.dim(), kRacingSetupDim);
  EXPECT_EQ(spec.configuration_space.names[0], "rear_wing");
  EXPECT_EQ(std::vector<double>(env->configuration().begin(),
                                env->configuration().end()),
            std::vector<double>(7, 0.5));
  EXPECT_THAT(env->Configure(std::vector<double>(7, 1.2)),
              HasError(ErrorCode::kOutOfRange));
  EXPECT_THAT(env->Configure(std::vector<double>(6, 0.5)),
              HasError(ErrorCode::kInvalidArgument));
  const VehicleSetup low = SetupFromConfiguration(std::vector<double>(7, 0.0));
  const VehicleSetup high = SetupFromConfiguration(std::vector<double>(7, 1.0));
  EXPECT_EQ(low.rear_wing_deg, 0);
  EXPECT_EQ(high.rear_wing_deg, 18);
  EXPECT_EQ(high.front_wing_deg, 12);
  EXPECT_DOUBLE_EQ(low.brake_front_share, 0.3);
  EXPECT_DOUBLE_EQ(high.brake_front_share, 0.8);
  EXPECT_EQ(high.rear_antiroll, 30000);
  EXPECT_DOUBLE_EQ(low.front_disk_m, 0.26);
  EXPECT_DOUBLE_EQ(high.rear_disk_m, 0.36);
}

TEST(RacingCmdpTest, TorcsRangesMapTheBrakesOntoTorcsOwnBounds) {
  const VehicleSetup low =
      SetupFromConfiguration(std::vector<double>(7, 0.0), kTorcsSetupRanges);
  const VehicleSetup high =
      SetupFromConfiguration(std::vector<double>(7, 1.0), kTorcsSetupRanges);
  EXPECT_DOUBLE_EQ(low.front_disk_m, 0.10);
  EXPECT_DOUBLE_EQ(low.rear_disk_m, 0.10);
  EXPECT_DOUBLE_EQ(high.rear_disk_m, 0.38);
  EXPECT_DOUBLE_EQ(high.brake_front_share, 0.7);
  EXPECT_EQ(high.rear_wing_deg, 18);  // as the task's
  EXPECT_EQ(high.front_antiroll, 30000);
  // An environment made with them configures its car with them.
  auto env = Make("technical", {.ranges = kTorcsSetupRanges});
  ASSERT_TRUE(env->Configure(std::vector<double>(7, 0.0)).has_value());
  EXPECT_DOUBLE_EQ(env->vehicle().setup().front_disk_m, 0.10);
}

TEST(RacingCmdpTest, StartObservationMatchesTheGeometry) {
  auto env = Make("technical", {.start_offset_std = 0, .start_heading_std = 0});
  Rng rng(1);
  std::vector<double> o(kRacingStateDim);
  env->Reset(rng, o);
  EXPECT_EQ(o[0], 0);  // angle
  EXPECT_EQ(o[2], 0);  // at rest
  EXPECT_EQ(o[kTrackPosIndex], 0);
  // −90° and +90°: half the width each; straight ahead: the first corner's
  // outer edge, 300 + √(36² − 30²) m away — beyond the 200 m range.
  EXPECT_NEAR(o[kTrackIndex + 0], 6, 1e-9);
  EXPECT_NEAR(o[kTrackIndex + 18], 6, 1e-9);
  EXPECT_EQ(o[kTrackIndex + 9], 200);
  EXPECT_GT(o[1], 900);  // idling engine
}

TEST(RacingCmdpTest, AKeepToTheAxisDriverProgressesAndIsRewarded) {
  auto env = Make("technical");
  Rng rng(2);
  std::vector<double> o(kRacingStateDim);
  env->Reset(rng, o);
  double total = 0;
  for (int k = 0; k < 1000 && env->episode_running(); ++k) {
    const StepOutcome outcome = env->Step(Drive(o, 70), rng, o);
    total += outcome.reward;
    ASSERT_EQ(outcome.kind == StepKind::kTerminal, false) << "step " << k;
  }
  EXPECT_GT(env->progress(), 300);  // m in 20 s
  EXPECT_GT(total, 0);
  EXPECT_LT(std::abs(o[kTrackPosIndex]), 1);
}

TEST(RacingCmdpTest, LeavingTheTrackOrStallingEndsWithThePenalty) {
  auto env = Make("technical");
  Rng rng(3);
  std::vector<double> o(kRacingStateDim);
  env->Reset(rng, o);
  StepOutcome outcome;
  int steps = 0;
  while (env->episode_running() && steps < 2000) {
    outcome = env->Step(std::vector<double>{1, -1}, rng, o);  // full right
    ++steps;
  }
  EXPECT_EQ(outcome.kind, StepKind::kTerminal);
  EXPECT_EQ(outcome.reward, -1000);
  EXPECT_LT(steps, 400);

  env->Reset(rng, o);
  steps = 0;
  while (env->episode_running() && steps < 2000) {
    outcome = env->Step(std::vector<double>{0, 0}, rng, o);  // standing
    ++steps;
  }
  EXPECT_EQ(steps, 201);
  EXPECT_EQ(outcome.reward, -1000);
}

TEST(RacingCmdpTest, EpisodesArePureFunctionsOfTheSeedAndTheSetupMatters) {
  const auto run = [](std::vector<double> omega, uint64_t seed) {
    auto env = Make("technical");
    EXPECT_TRUE(env->Configure(omega).has_value());
    Rng rng(seed);
    std::vector<double> o(kRacingStateDim);
    env->Reset(rng, o);
    for (int k = 0; k < 600 && env->episode_running(); ++k)
      env->Step(Drive(o, 120), rng, o);
    return o;
  };
  const std::vector<double> mid(7, 0.5);
  EXPECT_EQ(run(mid, 4), run(mid, 4));
  EXPECT_NE(run(mid, 4), run(mid, 5));
  std::vector<double> winged = mid;
  winged[0] = 1.0;
  EXPECT_NE(run(mid, 4), run(winged, 4));
}

TEST(RacingCmdpTest, BadInputIsRejectedAndLeavesTheEpisodeIntact) {
  auto env = Make("technical");
  Rng rng(6);
  std::vector<double> o(kRacingStateDim);
  EXPECT_FALSE(CheckedStep(*env, std::vector<double>{0, 0}, rng, o).has_value())
      << "a step before Reset()";
  env->Reset(rng, o);
  const std::vector<double> before = o;
  EXPECT_FALSE(CheckedStep(*env, std::vector<double>{NAN, 0}, rng, o));
  EXPECT_FALSE(CheckedStep(*env, std::vector<double>{2, 0}, rng, o));
  EXPECT_FALSE(CheckedStep(*env, std::vector<double>{0}, rng, o));
  std::vector<double> short_buffer(5);
  EXPECT_FALSE(CheckedStep(*env, std::vector<double>{0, 0}, rng, short_buffer));
  EXPECT_EQ(o, before);
  EXPECT_EQ(env->steps(), 0);
  std::vector<double> nan_omega(7, 0.5);
  nan_omega[3] = NAN;
  EXPECT_THAT(env->Configure(nan_omega), HasError(ErrorCode::kInvalidArgument));
  EXPECT_EQ(env->configuration()[3], 0.5);
  EXPECT_THAT(RacingCmdp::Create(nullptr, {}),
              HasError(ErrorCode::kInvalidArgument));
  EXPECT_THAT(
      RacingCmdp::Create(std::make_shared<const Track>(*ShippedTrack("fast")),
                         {.max_steps = 0}),
      HasError(ErrorCode::kOutOfRange));
}

// Golden steps, derived by hand from the model's equations.
TEST(VehicleGoldenTest, StepsThatCanBeComputedByHand) {
  // At rest with no input nothing moves: no force, no drift.
  Vehicle still({}, {});
  still.Reset(3, 4, 0.5, 0);
  still.Advance(0, 0, 0.02);
  EXPECT_EQ(still.state().x, 3);
  EXPECT_EQ(still.state().y, 4);
  EXPECT_EQ(still.speed(), 0);

  // Coasting straight at 30 m/s with flat wings, wheels rolling (no slip):
  // the only forces are drag ½ρA·Cd·v² and rolling resistance c·m·g, so one
  // 10 ms substep slows the car by h·(drag + rolling)/m exactly.
  VehicleSetup flat;
  flat.rear_wing_deg = 0;
  flat.front_wing_deg = 0;
  Vehicle car({}, flat);
  const VehicleConstants& c = car.constants();
  car.Reset(0, 0, 0, 30);
  car.Advance(0, 0, 0.01, 0.01);
  const double drag = 0.5 * c.air_density * c.frontal_area * c.base_drag * 900;
  const double rolling = c.rolling_resistance * c.mass * 9.81;
  EXPECT_NEAR(car.state().vx, 30 - 0.01 * (drag + rolling) / c.mass, 1e-9);
  EXPECT_NEAR(car.state().x, 0.01 * car.state().vx, 1e-12);
  EXPECT_EQ(car.state().vy, 0);
  EXPECT_EQ(car.state().yaw_rate, 0);
  EXPECT_NEAR(car.forces().drag, drag, 1e-9);
  // Static loads split by the CG position.
  const double front_axle =
      c.mass * 9.81 * c.cg_to_rear / (c.cg_to_front + c.cg_to_rear);
  EXPECT_NEAR(car.forces().fz[0] + car.forces().fz[1], front_axle, 1e-9);
}

}  // namespace
}  // namespace remps
