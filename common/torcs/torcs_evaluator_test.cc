// Against the installed TORCS. testdata/forza_results.xml is the results file
// TORCS wrote for one lap of forza by berniw 4 with every setup parameter at
// the middle of its range (ω = 0.5), recorded with Debian's torcs
// 1.3.7+dfsg-5+b2; the evaluator must reproduce it to the millisecond.

#include "common/torcs/torcs_evaluator.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <unistd.h>

namespace remps {
namespace {

using ::testing::HasSubstr;
namespace fs = std::filesystem;

class TorcsEvaluatorTest : public ::testing::Test {
 protected:
  void SetUp() override {
    auto found = TorcsInstallation::Find();
    ASSERT_TRUE(found) << found.error().message();
    torcs_ = *found;
    root_ = fs::temp_directory_path() /
            ("remps_torcs_evaluator_test_" + std::to_string(getpid()));
    fs::create_directories(root_);
    options_.work_root = root_;
  }
  void TearDown() override { fs::remove_all(root_); }

  TorcsInstallation torcs_;
  TorcsOptions options_;
  fs::path root_;
  const std::vector<double> half_ = std::vector<double>(kTorcsSetupDim, 0.5);
};

TEST_F(TorcsEvaluatorTest, ALapOfAFixedSetupIsTheRecordedOneEveryTime) {
  const auto recorded =
      ReadTorcsResult(fs::path(REMPS_TORCS_TESTDATA) / "forza_results.xml");
  ASSERT_TRUE(recorded) << recorded.error().message();
  for (int run = 0; run < 2; ++run) {
    const auto lap = EvaluateTorcsSetup(torcs_, {}, half_, options_);
    ASSERT_TRUE(lap) << lap.error().message();
    EXPECT_TRUE(lap->completed);
    EXPECT_EQ(lap->result.laps, 1);
    EXPECT_EQ(lap->result.time_s, recorded->time_s) << "run " << run;
    EXPECT_EQ(lap->result.best_lap_s, recorded->best_lap_s);
    EXPECT_EQ(lap->result.top_speed_mps, recorded->top_speed_mps);
    EXPECT_EQ(lap->result.damage, recorded->damage);
    EXPECT_EQ(lap->setup[0], 9);  // the rear wing at the middle of 0–18°
  }
  // Each evaluation cleaned up its private directory.
  EXPECT_TRUE(fs::is_empty(root_));
}

TEST_F(TorcsEvaluatorTest, TheSetupChangesTheLap) {
  std::vector<double> no_wings = half_;
  no_wings[0] = no_wings[1] = 0;
  const auto half = EvaluateTorcsSetup(torcs_, {}, half_, options_);
  const auto bare = EvaluateTorcsSetup(torcs_, {}, no_wings, options_);
  ASSERT_TRUE(half && bare);
  EXPECT_NE(half->result.time_s, bare->result.time_s);
}

TEST_F(TorcsEvaluatorTest, ARaceThatRunsTooLongIsAnErrorNotATime) {
  // 50 laps take TORCS several seconds of wall time: stopped at 1.5 s, as a
  // race whose car is stuck would be.
  options_.timeout = std::chrono::milliseconds(1500);
  const auto lap = EvaluateTorcsSetup(torcs_, {.laps = 50}, half_, options_);
  ASSERT_FALSE(lap);
  EXPECT_EQ(lap.error().code(), ErrorCode::kDeadlineExceeded);
  EXPECT_THAT(lap.error().message(),
              HasSubstr("TORCS (forza, berniw 4) did not finish within 1500 "
                        "ms and was stopped"));
  EXPECT_TRUE(fs::is_empty(root_));
}

TEST_F(TorcsEvaluatorTest, BadInputIsNamed) {
  const auto track =
      EvaluateTorcsSetup(torcs_, {.track = "nowhere"}, half_, options_);
  ASSERT_FALSE(track);
  EXPECT_THAT(track.error().message(), HasSubstr("no road track 'nowhere'"));
  const auto robot =
      EvaluateTorcsSetup(torcs_, {.robot = "nobody"}, half_, options_);
  ASSERT_FALSE(robot);
  EXPECT_THAT(robot.error().message(), HasSubstr("no robot nobody 4"));
  std::vector<double> omega = half_;
  omega[6] = -0.1;
  const auto setup = EvaluateTorcsSetup(torcs_, {}, omega, options_);
  ASSERT_FALSE(setup);
  EXPECT_THAT(setup.error().message(), HasSubstr("rear_brake_disk"));
  const auto absent = TorcsInstallation::Find({.lib_dir = root_ / "none"});
  ASSERT_FALSE(absent);
  EXPECT_THAT(absent.error().message(), HasSubstr("apt-get install torcs"));
}

}  // namespace
}  // namespace remps
