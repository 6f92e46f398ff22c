#include "common/racing/driver.h"

#include <gtest/gtest.h>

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

TEST(DriverTest, ABrakeBalanceFarToTheRearSpinsTheCar) {
  // Brakes almost all on the rear axle lock the rear wheels into the first
  // corner of the technical track at any aggression level the driver tries.
  const Track track = *ShippedTrack("technical");
  std::vector<double> omega(kRacingSetupDim, 0.5);
  omega[2] = 0.0;
  const auto rear_biased = BestLap(track, omega);
  ASSERT_TRUE(rear_biased.has_value());
  EXPECT_FALSE(rear_biased->completed);
  EXPECT_THAT(BestLap(track, std::vector<double>(3, 0.5)),
              HasError(ErrorCode::kInvalidArgument));
}

TEST(DriverTest, TheGripStepSetsTheLevelsTried) {
  const Track track = *ShippedTrack("technical");
  const std::vector<double> mid(kRacingSetupDim, 0.5);
  // A step of 1.8 g tries only the two ends, 0.6 g and 2.4 g.
  const auto two = BestLap(track, mid, 20000, 1.8);
  ASSERT_TRUE(two.has_value()) << two.error().message();
  ASSERT_TRUE(two->completed);
  EXPECT_TRUE(two->grip == 0.6 || two->grip == 2.4) << two->grip;
  // A finer step finds a level between the coarse ones.
  const auto fine = BestLap(track, mid, 20000, 0.05);
  ASSERT_TRUE(fine.has_value() && fine->completed);
  EXPECT_LE(fine->lap_time_s, two->lap_time_s);
  EXPECT_THAT(BestLap(track, mid, 20000, 0),
              HasError(ErrorCode::kInvalidArgument));
}

}  // namespace
}  // namespace remps
