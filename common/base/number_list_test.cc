#include "common/base/number_list.h"

#include "common/base/status_matchers.h"

#include <gtest/gtest.h>

namespace remps {
namespace {

TEST(NumberListTest, ParsesItemsAndQuotesTheBadOne) {
  EXPECT_EQ(*ParseNumberList("0.5,1,2e1"), (std::vector<double>{0.5, 1, 20}));
  EXPECT_EQ(*ParseNumberList("3;4", ';'), (std::vector<double>{3, 4}));
  const auto bad = ParseNumberList("1,x,3");
  ASSERT_FALSE(bad.has_value());
  EXPECT_NE(bad.error().message().find("'x'"), std::string::npos);
  EXPECT_THAT(ParseNumberList(""),
              HasError(ErrorCode::kInvalidArgument));
  EXPECT_THAT(ParseNumberList("1,,2"),
              HasError(ErrorCode::kInvalidArgument));
  EXPECT_THAT(ParseNumberList("1,2,"),
              HasError(ErrorCode::kInvalidArgument));
  EXPECT_THAT(ParseNumberList("nan"),
              HasError(ErrorCode::kInvalidArgument));
  EXPECT_THAT(ParseNumberList("1.5abc"),
              HasError(ErrorCode::kInvalidArgument));
}

}  // namespace
}  // namespace remps
