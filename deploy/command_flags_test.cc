#include "deploy/command_flags.h"

#include <gtest/gtest.h>

namespace remps {
namespace {

TEST(CommandFlagsTest, ValuedRepeatedAndPositionalArgumentsAreSeparated) {
  const auto flags =
      ParseCommandFlags({"a.rec", "--out", "m.pb", "--set", "x=1", "dir",
                         "--epochs=5", "--set=y=2"},
                        {"--out", "--epochs"}, {"--set"});
  ASSERT_TRUE(flags.has_value());
  EXPECT_EQ(flags->positional, (std::vector<std::string>{"a.rec", "dir"}));
  EXPECT_EQ(flags->values.at("--out"), "m.pb");
  EXPECT_EQ(flags->repeated.at("--set"),
            (std::vector<std::string>{"x=1", "y=2"}));
  EXPECT_EQ(*flags->Count("--epochs", 40, 1, 100), 5u);
  EXPECT_EQ(*flags->Count("--missing", 40, 1, 100), 40u);
}

TEST(CommandFlagsTest, BadFlagsAndValuesNameTheFlag) {
  const auto unknown = ParseCommandFlags({"--epoch", "5"}, {"--epochs"});
  ASSERT_FALSE(unknown.has_value());
  EXPECT_NE(unknown.error().message().find("unknown flag '--epoch'"),
            std::string::npos);
  EXPECT_FALSE(ParseCommandFlags({"--epochs"}, {"--epochs"}).has_value());
  const auto flags =
      ParseCommandFlags({"--epochs", "-3", "--rate", "1e9", "--n", "7x"},
                        {"--epochs", "--rate", "--n"});
  ASSERT_TRUE(flags.has_value());
  EXPECT_FALSE(flags->Count("--epochs", 1, 1, 100).has_value());
  EXPECT_FALSE(flags->Count("--n", 1, 1, 100).has_value());
  const auto rate = flags->Number("--rate", 0.1, 0, 10);
  ASSERT_FALSE(rate.has_value());
  EXPECT_NE(rate.error().message().find("--rate"), std::string::npos);
}

}  // namespace
}  // namespace remps
