#include "deploy/cli/setup_sweep_options.h"

#include <gtest/gtest.h>

#include "common/base/status_matchers.h"

namespace remps {
namespace {

TEST(SetupSweepOptionsTest, TheBaseSetupIsTheMiddleUnlessGiven) {
  EXPECT_EQ(*ParseBaseSetup("", 3), std::vector<double>({0.5, 0.5, 0.5}));
  EXPECT_EQ(*ParseBaseSetup("0,1,0.25", 3), std::vector<double>({0, 1, 0.25}));
  EXPECT_THAT(ParseBaseSetup("0.5,0.5", 3),
              HasError(ErrorCode::kInvalidArgument, "--omega needs 3 values"));
  EXPECT_THAT(ParseBaseSetup("0.5,2,0.5", 3),
              HasError(ErrorCode::kInvalidArgument, "--omega"));
}

TEST(SetupSweepOptionsTest, OneParameterOrAll) {
  EXPECT_EQ(*ParseSweptParameters("all", 3), std::vector<int>({0, 1, 2}));
  EXPECT_EQ(*ParseSweptParameters("2", 3), std::vector<int>({2}));
  for (const char* bad : {"3", "x", "12", "", "-1"}) {
    EXPECT_THAT(
        ParseSweptParameters(bad, 3),
        HasError(ErrorCode::kInvalidArgument, "--parameter expects 0–2 or all"))
        << bad;
  }
}

}  // namespace
}  // namespace remps
