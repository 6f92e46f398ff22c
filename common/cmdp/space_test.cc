#include "common/cmdp/space.h"

#include "common/base/status_matchers.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

namespace remps {
namespace {

bool HasText(const Status& s, const std::string& text) {
  return !s && s.error().message().find(text) != std::string::npos;
}

TEST(SpaceTest, DiscreteAcceptsOnlyIntegersInRange) {
  const Space space = Space::Discrete(3);
  EXPECT_TRUE(space.Validate(std::vector<double>{2.0}, "action").has_value());
  EXPECT_TRUE(HasText(space.Validate(std::vector<double>{3.0}, "action"),
                      "action 3 is not one of the 3 values"));
  EXPECT_THAT(space.Validate(std::vector<double>{0.5}, "action"),
              HasError(ErrorCode::kOutOfRange));
  EXPECT_TRUE(HasText(space.Validate(std::vector<double>{0.0, 1.0}, "action"),
                      "action has 2 values; expected 1"));
  EXPECT_TRUE(HasText(space.Validate(std::vector<double>{NAN}, "action"),
                      "not finite"));
}

TEST(SpaceTest, OneHotNeedsExactlyOneOne) {
  const Space space = Space::OneHot(2);
  EXPECT_TRUE(space.Validate(std::vector<double>{0, 1}, "state").has_value());
  EXPECT_EQ(space.IndexOf(std::vector<double>{0, 1}), 1);
  EXPECT_THAT(space.Validate(std::vector<double>{1, 1}, "state"),
              HasError(ErrorCode::kOutOfRange));
  EXPECT_THAT(space.Validate(std::vector<double>{0.5, 0.5}, "state"),
              HasError(ErrorCode::kOutOfRange));
  std::vector<double> element(2);
  space.ElementAt(0, element);
  EXPECT_EQ(element, (std::vector<double>{1, 0}));
}

TEST(SpaceTest, BoxChecksEachCoordinate) {
  const Space space = Space::Box({-1, 0}, {1, 2});
  EXPECT_TRUE(space.Validate(std::vector<double>{0.5, 2.0}, "a").has_value());
  EXPECT_TRUE(HasText(space.Validate(std::vector<double>{0.5, 2.5}, "a"),
                      "a[1] = 2.5 is outside [0, 2]"));
}

TEST(ConfigurationSpaceTest, ErrorsNameTheCoordinate) {
  const ConfigurationSpace omega{
      .names = {"force"}, .low = {0}, .high = {30}, .default_value = {8}};
  EXPECT_TRUE(omega.Validate(std::vector<double>{30.0}).has_value());
  EXPECT_TRUE(HasText(omega.Validate(std::vector<double>{31.0}),
                      "omega[0] (force) = 31 is outside [0, 30]"));
  EXPECT_TRUE(
      HasText(omega.Validate(std::vector<double>{INFINITY}), "not finite"));
  EXPECT_TRUE(
      HasText(omega.Validate(std::vector<double>{}), "1 configuration"));
}

}  // namespace
}  // namespace remps

namespace remps {
namespace {

// Spaces are built by code, from validated specs: a malformed one is a bug.
TEST(SpaceDeathTest, MalformedSpacesDie) {
  EXPECT_DEATH(Space::Discrete(0), "num_values > 0");
  EXPECT_DEATH(Space::OneHot(-1), "num_values > 0");
  EXPECT_DEATH(Space::Box({0.0, 1.0}, {1.0}), "low.size\\(\\) == high.size\\(\\)");
  EXPECT_DEATH(Space::Box({2.0}, {1.0}), "low\\[i\\] <= high\\[i\\]");
}

}  // namespace
}  // namespace remps
