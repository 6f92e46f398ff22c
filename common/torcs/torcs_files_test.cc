#include "common/torcs/torcs_files.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <tinyxml2.h>
#include <unistd.h>

#include <fstream>

namespace remps {
namespace {

using ::testing::HasSubstr;
namespace fs = std::filesystem;

const fs::path kData = "/usr/share/games/torcs";
const fs::path kBerniw = kData / "drivers/berniw/4/default.xml";

class TorcsFilesTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("remps_torcs_files_test_" + std::to_string(getpid()));
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  fs::path dir_;
};

TEST_F(TorcsFilesTest, ReadsTheRangesTheRobotsSetupDeclares) {
  const auto ranges = ReadTorcsRanges(kBerniw);
  ASSERT_TRUE(ranges) << ranges.error().message();
  const auto& r = *ranges;
  EXPECT_EQ(r[0].min, 0);  // rear wing, deg
  EXPECT_EQ(r[0].max, 18);
  EXPECT_EQ(r[0].value, 13);
  EXPECT_EQ(r[0].unit, "deg");
  EXPECT_EQ(r[1].max, 12);   // front wing
  EXPECT_EQ(r[2].min, 0.3);  // brake repartition
  EXPECT_EQ(r[2].max, 0.7);
  EXPECT_EQ(r[3].max, 5000);  // anti-roll bars, lbs/in
  EXPECT_EQ(r[4].max, 5000);
  EXPECT_EQ(r[5].min, 100);  // brake disks, mm
  EXPECT_EQ(r[6].max, 380);
}

TEST_F(TorcsFilesTest, WritesEachParameterAtItsPlaceInTheRange) {
  const std::vector<double> omega = {0, 1, 0.5, 0.25, 0.75, 0, 1};
  const auto written = WriteTorcsSetup(kBerniw, omega, dir_ / "setup.xml");
  ASSERT_TRUE(written) << written.error().message();
  EXPECT_EQ((*written)[0], 0);
  EXPECT_EQ((*written)[1], 12);
  EXPECT_DOUBLE_EQ((*written)[2], 0.5);
  EXPECT_EQ((*written)[3], 1250);
  EXPECT_EQ((*written)[4], 3750);
  const auto again = ReadTorcsRanges(dir_ / "setup.xml");
  ASSERT_TRUE(again) << again.error().message();
  for (int k = 0; k < kTorcsSetupDim; ++k) {
    EXPECT_DOUBLE_EQ((*again)[k].value, (*written)[k]) << k;
  }
  // Both wheels of an axle get the brake disk.
  tinyxml2::XMLDocument doc;
  ASSERT_EQ(doc.LoadFile((dir_ / "setup.xml").c_str()), tinyxml2::XML_SUCCESS);
  std::ifstream in(dir_ / "setup.xml");
  const std::string text((std::istreambuf_iterator<char>(in)), {});
  size_t at = text.find("<section name=\"Front Left Brake\">");
  ASSERT_NE(at, std::string::npos);
  EXPECT_NE(text.find("val=\"100\"", at), std::string::npos);
  at = text.find("<section name=\"Rear Left Brake\">");
  EXPECT_NE(text.find("val=\"380\"", at), std::string::npos);
  // What is not a setup parameter is left as it was.
  EXPECT_NE(text.find("<attnum name=\"initial fuel\" unit=\"l\" min=\"1.0\" "
                      "max=\"85.0\" val=\"85.0\"/>"),
            std::string::npos);
}

TEST_F(TorcsFilesTest, RefusesASetupOutsideTheUnitBox) {
  const auto short_omega =
      WriteTorcsSetup(kBerniw, std::vector<double>(6, 0.5), dir_ / "x.xml");
  ASSERT_FALSE(short_omega);
  EXPECT_THAT(short_omega.error().message(), HasSubstr("7 parameters, got 6"));
  std::vector<double> omega(7, 0.5);
  omega[3] = 1.5;
  const auto outside = WriteTorcsSetup(kBerniw, omega, dir_ / "x.xml");
  ASSERT_FALSE(outside);
  EXPECT_THAT(outside.error().message(),
              HasSubstr("front_antiroll_bar must be in [0, 1], got 1.5"));
  EXPECT_FALSE(fs::exists(dir_ / "x.xml"));
  const auto missing = ReadTorcsRanges(dir_ / "absent.xml");
  ASSERT_FALSE(missing);
  EXPECT_THAT(missing.error().message(), HasSubstr("absent.xml"));
}

TEST_F(TorcsFilesTest, TheRaceHasOneDriverTheTrackAndTheLaps) {
  ASSERT_TRUE(WriteTorcsRace(kData / "config/raceman/quickrace.xml",
                             {.track = "alpine-1", .laps = 2},
                             dir_ / "race.xml"));
  std::ifstream in(dir_ / "race.xml");
  const std::string text((std::istreambuf_iterator<char>(in)), {});
  EXPECT_NE(text.find("<attstr name=\"name\" val=\"alpine-1\"/>"),
            std::string::npos);
  EXPECT_NE(text.find("<attnum name=\"laps\" val=\"2\"/>"), std::string::npos);
  EXPECT_NE(text.find("<attstr name=\"focused module\" val=\"berniw\"/>"),
            std::string::npos);
  EXPECT_EQ(text.find("olethros"), std::string::npos);  // the others are gone
  EXPECT_FALSE(WriteTorcsRace(kData / "config/raceman/quickrace.xml",
                              {.laps = 0}, dir_ / "race.xml"));
}

TEST_F(TorcsFilesTest, ReadsTheWinnerOfARecordedRace) {
  const auto result =
      ReadTorcsResult(fs::path(REMPS_TORCS_TESTDATA) / "forza_results.xml");
  ASSERT_TRUE(result) << result.error().message();
  EXPECT_EQ(result->laps, 1);
  EXPECT_GT(result->time_s, 0);
  EXPECT_GT(result->top_speed_mps, 0);
  std::ofstream(dir_ / "empty.xml") << "<params name=\"Results\"/>";
  const auto empty = ReadTorcsResult(dir_ / "empty.xml");
  ASSERT_FALSE(empty);
  EXPECT_THAT(empty.error().message(), HasSubstr("ranks no driver"));
  std::ofstream(dir_ / "bad.xml") << "<params><section";
  EXPECT_FALSE(ReadTorcsResult(dir_ / "bad.xml"));
}

}  // namespace
}  // namespace remps
