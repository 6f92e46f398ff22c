#include "common/base/status.h"

#include <gtest/gtest.h>

namespace remps {
namespace {

Result<int> ParsePositive(int x) {
  if (x <= 0)
    return InvalidArgumentError("x must be positive, got " + std::to_string(x));
  return x;
}

Result<int> Doubled(int x) {
  REMPS_ASSIGN_OR_RETURN(int value, ParsePositive(x));
  return 2 * value;
}

Status CheckBoth(int a, int b) {
  REMPS_RETURN_IF_ERROR(ParsePositive(a));
  REMPS_RETURN_IF_ERROR(ParsePositive(b));
  return OkStatus();
}

TEST(StatusTest, AssignOrReturnPropagatesValueAndError) {
  ASSERT_TRUE(Doubled(4).has_value());
  EXPECT_EQ(*Doubled(4), 8);
  const auto failed = Doubled(-3);
  ASSERT_FALSE(failed.has_value());
  EXPECT_EQ(failed.error().code(), ErrorCode::kInvalidArgument);
  EXPECT_EQ(failed.error().message(), "x must be positive, got -3");
}

TEST(StatusTest, ReturnIfErrorStopsAtFirstFailure) {
  EXPECT_TRUE(CheckBoth(1, 2).has_value());
  const auto failed = CheckBoth(1, 0);
  ASSERT_FALSE(failed.has_value());
  EXPECT_NE(failed.error().message().find("got 0"), std::string::npos);
}

TEST(StatusTest, ContextIsPrefixedAndCodeKept) {
  const Error error = Error(ErrorCode::kIo, "cannot open").WithContext("a.txt");
  EXPECT_EQ(error.code(), ErrorCode::kIo);
  EXPECT_EQ(error.message(), "a.txt: cannot open");
  EXPECT_EQ(error.ToString(), "i/o error: a.txt: cannot open");
}

TEST(PrintableTest, BytesThatAreNoTextAreEscapedAndLongTextIsCut) {
  EXPECT_EQ(Printable("segment"), "segment");
  EXPECT_EQ(Printable(std::string("\x01\xff\x1b[31m", 7)),
            "\\x01\\xff\\x1b[31m");
  EXPECT_EQ(Printable(std::string(100, 'a'), 10), "aaaaaaaaaa\u2026");
  EXPECT_EQ(Printable(""), "");
}

}  // namespace
}  // namespace remps
