#include "common/racing/driver.h"

#include <gtest/gtest.h>

#include <cmath>

#include "common/base/status_matchers.h"

namespace remps {
namespace {

TEST(DriverTest, TheReferenceDriverLapsBothTracksInAPlausibleTime) {
  const std::vector<double> mid(kRacingSetupDim, 0.5);
  for (const char* name : {"technical", "fast"}) {
    const Track track = *ShippedTrack(name);
    const auto lap = BestLap(track, mid);
    ASSERT_TRUE(lap.has_value()) << lap.error().message();
    ASSERT_TRUE(lap->completed) << name;
    // Average speed between 50 and 250 km/h.
    const double kmh = track.length() / lap->lap_time_s * 3.6;
    EXPECT_GT(kmh, 50) << name;
    EXPECT_LT(kmh, 250) << name;
  }
}

TEST(DriverTest, ABrakeBalanceFarToTheRearSpinsTheCentrelineDriver) {
  // Brakes almost all on the rear axle lock the rear wheels into the first
  // corner of the technical track at any aggression level the centreline
  // driver tries (it brakes at 9 m/s² whatever the car).
  const Track track = *ShippedTrack("technical");
  std::vector<double> omega(kRacingSetupDim, 0.5);
  omega[2] = 0.0;
  const auto rear_biased =
      BestLap(track, omega, {.line = DriverLine::kCentreline});
  ASSERT_TRUE(rear_biased.has_value());
  EXPECT_FALSE(rear_biased->completed);
  EXPECT_THAT(BestLap(track, std::vector<double>(3, 0.5)),
              HasError(ErrorCode::kInvalidArgument));
}

TEST(DriverTest, TheGripStepSetsTheLevelsTried) {
  const Track track = *ShippedTrack("technical");
  const std::vector<double> mid(kRacingSetupDim, 0.5);
  // A step of 1.8 g tries only the two ends, 0.6 g and 2.4 g.
  const auto two = BestLap(track, mid, {.grip_step = 1.8});
  ASSERT_TRUE(two.has_value()) << two.error().message();
  ASSERT_TRUE(two->completed);
  EXPECT_TRUE(two->grip == 0.6 || two->grip == 2.4) << two->grip;
  // A finer step finds a level between the coarse ones.
  const auto fine = BestLap(track, mid, {.grip_step = 0.05});
  ASSERT_TRUE(fine.has_value() && fine->completed);
  EXPECT_LE(fine->lap_time_s, two->lap_time_s);
  EXPECT_THAT(BestLap(track, mid, {.grip_step = 0}),
              HasError(ErrorCode::kInvalidArgument));
}

TEST(DriverTest, TheRacingLineIsFasterThanTheCentreline) {
  const std::vector<double> mid(kRacingSetupDim, 0.5);
  for (const char* name : {"technical", "fast"}) {
    const Track track = *ShippedTrack(name);
    const auto centre = BestLap(track, mid, {.line = DriverLine::kCentreline});
    const auto racing = BestLap(track, mid, {.line = DriverLine::kRacingLine});
    ASSERT_TRUE(centre.has_value() && racing.has_value());
    ASSERT_TRUE(centre->completed && racing->completed) << name;
    EXPECT_LT(racing->lap_time_s, centre->lap_time_s) << name;
  }
}

TEST(DriverTest, MoreWingPlansFasterCornersOnTheRacingLine) {
  // The plan counts the setup's downforce: with the wings at their maximum the
  // planned speed in the tightest corner is higher than with them flat, at
  // the same grip.
  const Track track = *ShippedTrack("fast");
  const auto line = RacingLine::Plan(track);
  ASSERT_TRUE(line.has_value());
  int tightest = 0;
  for (int i = 0; i < line->size(); ++i) {
    if (std::abs(line->curvature(i)) > std::abs(line->curvature(tightest))) {
      tightest = i;
    }
  }
  std::vector<double> flat(kRacingSetupDim, 0.5), winged(kRacingSetupDim, 0.5);
  flat[0] = flat[1] = 0;
  winged[0] = winged[1] = 1;
  const Vehicle flat_car({}, SetupFromConfiguration(flat));
  const Vehicle winged_car({}, SetupFromConfiguration(winged));
  const RacingLineDriver flat_driver(*line, flat_car, {.grip = 1.3});
  const RacingLineDriver winged_driver(*line, winged_car, {.grip = 1.3});
  EXPECT_GT(winged_driver.planned_speed(tightest),
            flat_driver.planned_speed(tightest) * 1.01);
  // Without downforce the plan is the friction circle's v = sqrt(μ·g/κ).
  EXPECT_NEAR(flat_driver.planned_speed(tightest),
              std::sqrt(1.3 * 9.81 / std::abs(line->curvature(tightest))),
              1e-6);
}

}  // namespace
}  // namespace remps
