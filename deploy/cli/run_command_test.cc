#include "deploy/cli/run_command.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <thread>

#include "common/base/status_matchers.h"

namespace remps {
namespace {

class RunCommandTest : public ::testing::Test {
 protected:
  void SetUp() override {
    path_ = std::filesystem::temp_directory_path() /
            ("remps_run_command_test_" + std::to_string(::getpid()) + ".txt");
    std::ofstream(path_) << R"pb(
      name: "cli"
      environment {
        chain {}
        initial_omega: 0.8
      }
      policy { chain { initial_theta: 0.2 } }
      algorithm { remps { projection: PROJECTION_STATIONARY } }
    )pb";
  }
  void TearDown() override { std::filesystem::remove(path_); }
  std::filesystem::path path_;
};

TEST_F(RunCommandTest, OverridesApplyInOrderAndOutDefaultsToRunsName) {
  const auto command =
      ParseRunCommand({path_.string(), "--set", "seed=4", "--set",
                       "algorithm.remps.epsilon=0.2", "--set=seed=5"});
  ASSERT_TRUE(command.has_value()) << command.error().message();
  EXPECT_EQ(command->config.seed(), 5u);
  EXPECT_EQ(command->config.algorithm().remps().epsilon(), 0.2);
  EXPECT_EQ(command->run_dir, std::filesystem::path("runs") / "cli");
  const auto with_out = ParseRunCommand({path_.string(), "--out", "/tmp/x"});
  ASSERT_TRUE(with_out.has_value());
  EXPECT_EQ(with_out->run_dir, std::filesystem::path("/tmp/x"));
}

TEST_F(RunCommandTest, BadInputIsRejectedWithTheReason) {
  EXPECT_THAT(ParseRunCommand({}), HasError(ErrorCode::kInvalidArgument));
  // A missing config names where it was looked for and where configs are.
  EXPECT_THAT(ParseRunCommand({"/nonexistent.txt"}),
              HasError(ErrorCode::kNotFound, "the shipped configs are in"));
  EXPECT_THAT(ParseRunCommand({"/dev/zero"}),
              HasError(ErrorCode::kInvalidArgument, "is a device"));
  EXPECT_THAT(ParseRunCommand({path_.string(), "--bogus"}),
              HasError(ErrorCode::kInvalidArgument));
  EXPECT_THAT(ParseRunCommand({path_.string(), "--set"}),
              HasError(ErrorCode::kInvalidArgument));
  const auto invalid =
      ParseRunCommand({path_.string(), "--set", "algorithm.remps.epsilon=-1"});
  ASSERT_FALSE(invalid.has_value());
  EXPECT_NE(invalid.error().message().find("algorithm.remps.epsilon"),
            std::string::npos);
  EXPECT_THAT(ParseRunCommand({path_.string(), "extra.txt"}),
              HasError(ErrorCode::kInvalidArgument));
  EXPECT_THAT(
      ParseRunCommand(
          {path_.string(), "--actors", "1", "--prometheus", "999.1.1.1:19555"}),
      HasError(ErrorCode::kInvalidArgument, "--prometheus: '999.1.1.1:19555'"));
}

// `remps run --resume DIR` needs no CONFIG: the run directory recorded its
// own, and --set still applies on top of it.
TEST_F(RunCommandTest, AResumeWithoutAConfigTakesTheRunDirectorysOwn) {
  const std::filesystem::path run =
      path_.parent_path() / ("remps_resume_" + std::to_string(::getpid()));
  std::filesystem::create_directories(run);
  std::filesystem::copy_file(path_, run / "config.txt");
  const auto command =
      ParseRunCommand({"--resume", run.string(), "--set", "iterations=7"});
  ASSERT_TRUE(command.has_value()) << command.error().message();
  EXPECT_EQ(command->config.name(), "cli");
  EXPECT_EQ(command->config.iterations(), 7u);
  EXPECT_TRUE(command->resume);
  EXPECT_EQ(command->run_dir, run);
  std::filesystem::remove(run / "config.txt");
  EXPECT_THAT(ParseRunCommand({"--resume", run.string()}),
              HasError(ErrorCode::kNotFound, "config.txt"));
  std::filesystem::remove_all(run);
  EXPECT_THAT(ParseRunCommand({"--set", "seed=2"}),
              HasError(ErrorCode::kInvalidArgument, "CONFIG is required"));
}

TEST_F(RunCommandTest, ActorsDefaultToTheCoresAndZeroMeansInProcess) {
  const auto by_default = ParseRunCommand({path_.string()});
  ASSERT_TRUE(by_default.has_value());
  EXPECT_EQ(by_default->actors, static_cast<int>(std::max(
                                    1u, std::thread::hardware_concurrency())));
  EXPECT_EQ(by_default->participant_profile, "remps_shm");
  const auto in_process =
      ParseRunCommand({path_.string(), "--actors", "0", "--profile", "x"});
  ASSERT_TRUE(in_process.has_value());
  EXPECT_EQ(in_process->actors, 0);
  EXPECT_EQ(in_process->participant_profile, "x");
  EXPECT_THAT(ParseRunCommand({path_.string(), "--actors", "-1"}),
              HasError(ErrorCode::kInvalidArgument));
  EXPECT_THAT(ParseRunCommand({path_.string(), "--profile="}),
              HasError(ErrorCode::kInvalidArgument));
}

TEST_F(RunCommandTest, TheConfiguratorsRulesAreCheckedInEveryMode) {
  // Before any process starts, and with --actors 0 too.
  for (const char* actors : {"0", "2"}) {
    EXPECT_THAT(ParseRunCommand({path_.string(), "--actors", actors, "--set",
                                 "configurator.frozen=5"}),
                HasError(ErrorCode::kOutOfRange, "configurator.frozen"))
        << actors;
  }
}

TEST_F(RunCommandTest, ADirectoryGivenAsTheConfigIsNamedAsSuch) {
  EXPECT_THAT(ParseRunCommand({path_.parent_path().string(), "--actors", "0"}),
              HasError(ErrorCode::kInvalidArgument, "is a directory"));
}

}  // namespace
}  // namespace remps
