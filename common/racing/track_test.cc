#include "common/racing/track.h"

#include <gtest/gtest.h>

#include <cmath>

#include "common/base/random.h"
#include "common/base/status_matchers.h"

namespace remps {
namespace {

TEST(TrackTest, ShippedTracksCloseWithTheirDesignedLength) {
  const auto fast = ShippedTrack("fast");
  ASSERT_TRUE(fast.has_value()) << fast.error().message();
  EXPECT_NEAR(fast->length(),
              800 + 150 + 624.264 + 574.264 + 3 * 200 * M_PI / 2 +
                  2 * 300 * M_PI / 4 + 200 * M_PI / 2,
              1e-6);
  EXPECT_EQ(fast->width(), 15);
  const auto technical = ShippedTrack("technical");
  ASSERT_TRUE(technical.has_value()) << technical.error().message();
  EXPECT_EQ(technical->name(), "technical");
  EXPECT_EQ(technical->segments().size(), 14u);
  EXPECT_THAT(ShippedTrack("monza"), HasError(ErrorCode::kNotFound));
}

TEST(TrackTest, ProjectionInvertsThePoseAtAnyDistanceAndOffset) {
  for (const char* name : {"fast", "technical"}) {
    const Track track = *ShippedTrack(name);
    Rng rng(5);
    for (int k = 0; k < 500; ++k) {
      const double distance = rng.Uniform() * track.length();
      const double offset = (rng.Uniform() - 0.5) * track.width();
      double x, y, heading;
      track.PoseAt(distance, &x, &y, &heading);
      x -= offset * std::sin(heading);
      y += offset * std::cos(heading);
      const TrackPoint point = track.Project(x, y, k % 3);
      const double along_error =
          std::remainder(point.distance - distance, track.length());
      EXPECT_NEAR(along_error, 0, 1e-7) << name << " at " << distance;
      EXPECT_NEAR(point.offset, offset, 1e-7) << name << " at " << distance;
      EXPECT_NEAR(std::remainder(point.heading - heading, 2 * M_PI), 0, 1e-9);
    }
  }
}

TEST(TrackTest, RangeFindersMatchHandComputedGeometry) {
  const Track track = *ShippedTrack("technical");  // width 12
  const TrackPoint start = track.Project(250, 0);
  EXPECT_NEAR(track.RayToEdge(250, 0, M_PI / 2, 200, start), 6, 1e-9);
  EXPECT_NEAR(track.RayToEdge(250, 0, -M_PI / 2, 200, start), 6, 1e-9);
  // Straight ahead into the first corner (a left arc of radius 30 from
  // (300, 0), centre (300, 30)): the outer edge, radius 36, crosses y = 0 at
  // x = 300 + √(36² − 30²).
  EXPECT_NEAR(track.RayToEdge(250, 0, 0, 200, start),
              50 + std::sqrt(36.0 * 36 - 30 * 30), 1e-9);
  // From further back the corner is out of range.
  EXPECT_EQ(track.RayToEdge(50, 0, 0, 200, track.Project(50, 0)), 200);
  // 2 m left of the axis, 45° to the left: the left edge, 4 m away laterally.
  EXPECT_NEAR(track.RayToEdge(100, 2, M_PI / 4, 200, track.Project(100, 2)),
              4 * std::sqrt(2.0), 1e-9);
}

TEST(TrackTest, RangeFindersAgreeWithMarchingToTheEdge) {
  for (const char* name : {"fast", "technical"}) {
    const Track track = *ShippedTrack(name);
    Rng rng(11);
    for (int k = 0; k < 200; ++k) {
      const double distance = rng.Uniform() * track.length();
      const double offset = (rng.Uniform() - 0.5) * 0.9 * track.width();
      double x, y, heading;
      track.PoseAt(distance, &x, &y, &heading);
      x -= offset * std::sin(heading);
      y += offset * std::cos(heading);
      const TrackPoint point = track.Project(x, y);
      const double angle = heading + (rng.Uniform() - 0.5) * M_PI;
      const double ray = track.RayToEdge(x, y, angle, 200, point);
      // March until the projection says the edge is crossed.
      double marched = 200;
      TrackPoint at = point;
      for (double r = 0; r < 200; r += 0.005) {
        at = track.Project(x + r * std::cos(angle), y + r * std::sin(angle),
                           at.segment);
        if (std::abs(at.offset) > track.width() / 2) {
          marched = r;
          break;
        }
      }
      EXPECT_NEAR(ray, marched, 0.01) << name << " at " << distance;
    }
  }
}

TEST(TrackTest, BadTrackFilesAreRejectedWithTheLine) {
  const auto message = [](const char* text) {
    const auto track = Track::Parse(text, "t.txt");
    return track ? std::string() : track.error().message();
  };
  EXPECT_NE(message("width 10\nbend 5\n").find("t.txt:2: unknown item 'bend'"),
            std::string::npos);
  // A damaged file's bytes reach the terminal escaped, not raw.
  EXPECT_NE(message("width 10\n\x01\xff\x1b[31m 5\n")
                .find("unknown item '\\x01\\xff\\x1b[31m'"),
            std::string::npos)
      << message("width 10\n\x01\xff\x1b[31m 5\n");
  EXPECT_NE(message("width 10\narc 50 90\n").find("t.txt:2: arc needs left"),
            std::string::npos);
  EXPECT_NE(message("width 10\nstraight -4\n").find("positive length"),
            std::string::npos);
  EXPECT_NE(message("width 10\nstraight 100\n").find("do not close"),
            std::string::npos);
  EXPECT_NE(message("straight 100\n").find("no width"), std::string::npos);
  EXPECT_NE(message("width 10\narc 4 360 left\n").find("half the width"),
            std::string::npos);
  EXPECT_NE(message("width 10\nstraight 1 2\n").find("unexpected '2'"),
            std::string::npos);
  // A circle is a valid track.
  const auto circle = Track::Parse("width 10\narc 50 360 left\n", "circle");
  ASSERT_TRUE(circle.has_value()) << circle.error().message();
  EXPECT_NEAR(circle->length(), 100 * M_PI, 1e-9);
  EXPECT_NEAR(circle->Project(0, 0).offset, 0, 1e-12);
  EXPECT_NEAR(circle->Project(0, 10).offset, 10, 1e-12);
}

}  // namespace
}  // namespace remps
