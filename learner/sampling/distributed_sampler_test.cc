#include "learner/sampling/distributed_sampler.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <vector>

namespace remps {
namespace {

using ::testing::HasSubstr;

EnvSpec SpecWithDims(int observation, int action) {
  return {
      .name = "wide",
      .observation_space = Space::Box(std::vector<double>(observation, -1.0),
                                      std::vector<double>(observation, 1.0)),
      .action_space = Space::Box(std::vector<double>(action, -1.0),
                                 std::vector<double>(action, 1.0))};
}

TEST(DistributedSamplerTest, TransitionsWiderThanTheWireAreRefusedByName) {
  EXPECT_TRUE(CheckTransitionsFitTheWire(SpecWithDims(kMaxWireDim, 1)));
  const Status wide = CheckTransitionsFitTheWire(SpecWithDims(10000, 1));
  ASSERT_FALSE(wide);
  EXPECT_EQ(wide.error().code(), ErrorCode::kInvalidArgument);
  EXPECT_THAT(wide.error().message(),
              HasSubstr("'wide' has 10000-dimensional observations"));
  EXPECT_THAT(wide.error().message(), HasSubstr("--actors 0"));
  EXPECT_FALSE(CheckTransitionsFitTheWire(SpecWithDims(2, kMaxWireDim + 1)));
}

}  // namespace
}  // namespace remps
