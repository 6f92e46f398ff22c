#include "common/cli/command_line.h"

#include <gtest/gtest.h>

namespace remps {
namespace {

TEST(ClosestNameTest, SuggestsTheNameATypoMeant) {
  const std::vector<std::string> commands{"run", "monitor", "plot", "demo"};
  EXPECT_EQ(ClosestName("rn", commands), "run");
  EXPECT_EQ(ClosestName("moniter", commands), "monitor");
  EXPECT_EQ(ClosestName("--profile", {"--profiles", "--domain"}), "--profiles");
}

TEST(ClosestNameTest, SuggestsNothingForAnUnrelatedName) {
  EXPECT_EQ(ClosestName("frobnicate", {"run", "plot"}), std::nullopt);
  EXPECT_EQ(ClosestName("x", {}), std::nullopt);
}

struct Flags {
  uint64_t count = 3;
  std::string name;
};

void AddFlags(CLI::App& app, Flags& flags) {
  ConfigureApp(app);
  app.add_option("--count", flags.count, "how many")
      ->check(CLI::Range(uint64_t{1}, uint64_t{10}));
  app.add_option("--name", flags.name, "who")->required();
}

TEST(ParseTest, ReadsFlagsAndKeepsDefaults) {
  CLI::App app("test", "tool");
  Flags flags;
  AddFlags(app, flags);
  EXPECT_EQ(Parse(app, {"--name", "x"}), std::nullopt);
  EXPECT_EQ(flags.name, "x");
  EXPECT_EQ(flags.count, 3u);
  EXPECT_EQ(Parse(app, {"--name=y", "--count", "7"}), std::nullopt);
  EXPECT_EQ(flags.count, 7u);
}

TEST(ParseTest, RefusesBadUsageWithExitCodeTwo) {
  Flags flags;
  for (const std::vector<std::string>& args :
       std::vector<std::vector<std::string>>{{"--name", "x", "--cuont", "2"},
                                             {"--count", "2"},
                                             {"--name", "x", "--count", "11"},
                                             {"--name", "x", "--count", "2x"}}) {
    CLI::App app("test", "tool");
    AddFlags(app, flags);
    EXPECT_EQ(Parse(app, args), kExitUsage) << args[0] << " " << args[1];
  }
}

TEST(ParseTest, HelpAndVersionExitZero) {
  Flags flags;
  CLI::App help_app("test", "tool");
  AddFlags(help_app, flags);
  testing::internal::CaptureStdout();
  EXPECT_EQ(Parse(help_app, {"--help"}), kExitOk);
  const std::string help = testing::internal::GetCapturedStdout();
  EXPECT_NE(help.find("--count"), std::string::npos);
  EXPECT_NE(help.find("3"), std::string::npos);  // the default
  CLI::App version_app("test", "tool");
  AddFlags(version_app, flags);
  testing::internal::CaptureStdout();
  EXPECT_EQ(Parse(version_app, {"--version"}), kExitOk);
  EXPECT_NE(testing::internal::GetCapturedStdout().find(RempsVersion()),
            std::string::npos);
}

}  // namespace
}  // namespace remps
