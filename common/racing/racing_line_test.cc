#include "common/racing/racing_line.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>

#include "common/base/status_matchers.h"

namespace remps {
namespace {

// A 90° corner of radius 30 m between straights, closed by a rectangle of
// the same corners: a lap of four equal corners.
Track FourCorners(double width) {
  const std::string text =
      "name square\nwidth " + std::to_string(width) +
      "\nstraight 200\narc 30 90 left\nstraight 200\narc 30 90 left\n"
      "straight 200\narc 30 90 left\nstraight 200\narc 30 90 left\n";
  return *Track::Parse(text, "square");
}

TEST(RacingLineTest, StaysOnTheRoadAndOpensEveryCorner) {
  const Track track = FourCorners(12);
  const auto line = RacingLine::Plan(track, 1.5, 2.0);
  ASSERT_TRUE(line.has_value()) << line.error().message();
  double tightest = 0;
  for (int i = 0; i < line->size(); ++i) {
    EXPECT_LE(std::abs(line->offset(i)), 12.0 / 2 - 1.5 + 1e-9) << i;
    tightest = std::max(tightest, std::abs(line->curvature(i)));
  }
  // The centreline's corners have a radius of 30 m; the line's tightest bend
  // is wider, since it uses the road from outside to apex to outside.
  EXPECT_LT(tightest, 1.0 / 30 * 0.8);
  // It enters a left-hand corner from the right (offset < 0) and passes its
  // apex on the left: the corner runs from 200 to 247 m of centreline.
  const double apex = 200 + 30 * std::numbers::pi / 4;
  EXPECT_LT(line->offset(line->IndexAt(150)), -3);
  EXPECT_GT(line->offset(line->IndexAt(apex)), 3);
  EXPECT_LT(line->length(), track.length());
}

TEST(RacingLineTest, AWiderRoadGivesAStraighterLine) {
  double previous = 1e9;
  for (const double width : {8.0, 12.0, 20.0}) {
    const auto line = RacingLine::Plan(FourCorners(width));
    ASSERT_TRUE(line.has_value());
    double tightest = 0;
    for (int i = 0; i < line->size(); ++i) {
      tightest = std::max(tightest, std::abs(line->curvature(i)));
    }
    EXPECT_LT(tightest, previous) << width;
    previous = tightest;
  }
}

TEST(RacingLineTest, PointsBetweenSamplesLieOnTheLine) {
  const auto line = RacingLine::Plan(FourCorners(12), 1.5, 2.0);
  ASSERT_TRUE(line.has_value());
  for (const int i : {0, 17, line->size() - 1}) {
    double x, y;
    line->PointAt(i * line->spacing(), &x, &y);
    EXPECT_NEAR(x, line->x(i), 1e-9);
    EXPECT_NEAR(y, line->y(i), 1e-9);
    // Halfway to the next sample, and the same a lap later.
    double hx, hy, lx, ly;
    line->PointAt((i + 0.5) * line->spacing(), &hx, &hy);
    line->PointAt((i + 0.5) * line->spacing() + FourCorners(12).length(), &lx,
                  &ly);
    EXPECT_NEAR(hx, 0.5 * (line->x(i) + line->x(i + 1)), 1e-9);
    EXPECT_NEAR(hy, 0.5 * (line->y(i) + line->y(i + 1)), 1e-9);
    EXPECT_NEAR(lx, hx, 1e-6);
    EXPECT_NEAR(ly, hy, 1e-6);
  }
}

TEST(RacingLineTest, ARoadNarrowerThanItsMarginsIsRefused) {
  EXPECT_THAT(RacingLine::Plan(FourCorners(3), 1.5),
              HasError(ErrorCode::kInvalidArgument, "wider than twice"));
  EXPECT_THAT(RacingLine::Plan(FourCorners(12), 1.5, 0.1),
              HasError(ErrorCode::kInvalidArgument, "spacing"));
}

}  // namespace
}  // namespace remps
