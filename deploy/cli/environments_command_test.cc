#include "deploy/cli/environments_command.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

namespace remps {
namespace {

using ::testing::HasSubstr;

TEST(EnvironmentsCommandTest, ListsEachEnvironmentWithItsParameters) {
  const std::string listing = DescribeEnvironments();
  EXPECT_THAT(listing, HasSubstr("cartpole: "));
  EXPECT_THAT(listing, HasSubstr("chain: "));
  EXPECT_THAT(listing, HasSubstr("queue: a service queue"));
  EXPECT_THAT(listing,
              HasSubstr("  param episode_length = 100  in [1, 1e+06], whole"));
  // The queue has no exact model, the cart-pole has one.
  EXPECT_THAT(listing.substr(listing.find("queue:")),
              HasSubstr("exact model: no"));
  EXPECT_THAT(listing.substr(listing.find("cartpole:")),
              HasSubstr("exact model: yes"));
}

}  // namespace
}  // namespace remps
