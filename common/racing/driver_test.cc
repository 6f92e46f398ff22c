#include "common/racing/driver.h"

#include "common/base/status_matchers.h"

#include <gtest/gtest.h>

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

}  // namespace
}  // namespace remps
