#include "common/racing/torcs_track.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <fstream>

namespace remps {
namespace {

using ::testing::HasSubstr;
namespace fs = std::filesystem;

class TorcsTrackTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("remps_torcs_track_test_" + std::to_string(getpid()));
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  // A TORCS track file with `segments` (XML sections) in its main track.
  fs::path Write(const std::string& segments, const std::string& width = "12") {
    const fs::path file = dir_ / "square.xml";
    std::ofstream(file) << R"(<?xml version="1.0" encoding="UTF-8"?>
<!DOCTYPE params SYSTEM "../../../src/libs/tgf/params.dtd" [
<!-- a comment > with a bracket -->
<!ENTITY default-surfaces SYSTEM "../../../data/tracks/surfaces.xml">
]>
<params name="square" type="trackdef" mode="mw">
  <section name="Surfaces">&default-surfaces;</section>
  <section name="Header"><attstr name="name" val="Square"/></section>
  <section name="Main Track">
    <attnum name="width" unit="m" val=")" +
                               width + R"("/>
    <section name="Track Segments">)" +
                               segments + R"(</section>
  </section>
</params>)";
    return file;
  }

  static std::string Straight(const std::string& length,
                              const std::string& unit = "m") {
    return "<section name=\"s\"><attstr name=\"type\" val=\"str\"/>"
           "<attnum name=\"lg\" unit=\"" +
           unit + "\" val=\"" + length + "\"/></section>";
  }
  static std::string Turn(const std::string& side, const std::string& radius,
                          const std::string& arc,
                          const std::string& extra = "") {
    return "<section name=\"t\"><attstr name=\"type\" val=\"" + side +
           "\"/><attnum name=\"radius\" unit=\"m\" val=\"" + radius +
           "\"/><attnum name=\"arc\" unit=\"deg\" val=\"" + arc + "\"/>" +
           extra + "</section>";
  }

  fs::path dir_;
};

TEST_F(TorcsTrackTest, StraightsAndTurnsBecomeTheSimulatorsSegments) {
  std::string square;
  for (int k = 0; k < 4; ++k)
    square += Straight("100") + Turn("lft", "20", "90");
  const auto text = TorcsTrackText(Write(square));
  ASSERT_TRUE(text) << text.error().message();
  EXPECT_THAT(*text, HasSubstr("name Square\nwidth 12\nstraight 100\narc 20 90 "
                               "left\n"));
  const auto track = LoadTorcsTrack(Write(square));
  ASSERT_TRUE(track) << track.error().message();
  EXPECT_EQ(track->segments().size(), 8u);
  EXPECT_NEAR(track->length(), 400 + 2 * M_PI * 20, 1e-9);
}

TEST_F(TorcsTrackTest, UnitsAreTorcsOwn) {
  // Feet for a length; an arc without a unit is in radians, as TORCS reads it.
  const std::string segments =
      Straight("100", "ft") +
      "<section name=\"t\"><attstr name=\"type\" val=\"rgt\"/>"
      "<attnum name=\"radius\" val=\"30\"/><attnum name=\"arc\" "
      "val=\"1.5707963267948966\"/></section>";
  const auto text = TorcsTrackText(Write(segments));
  ASSERT_TRUE(text) << text.error().message();
  EXPECT_THAT(*text, HasSubstr("straight 30.48\narc 30 90 right\n"));
}

TEST_F(TorcsTrackTest, ASpiralBecomesAnArcOfItsMeanRadius) {
  const auto text = TorcsTrackText(Write(
      Turn("lft", "20", "45", "<attnum name=\"end radius\" val=\"40\"/>")));
  ASSERT_TRUE(text) << text.error().message();
  EXPECT_THAT(*text, HasSubstr("arc 30 45 left"));
}

TEST_F(TorcsTrackTest, WhatCannotBeReadIsNamed) {
  const auto unknown = TorcsTrackText(Write(
      "<section name=\"x\"><attstr name=\"type\" val=\"hop\"/></section>"));
  ASSERT_FALSE(unknown);
  EXPECT_THAT(unknown.error().message(),
              HasSubstr("segment 'x': unknown segment type 'hop'"));
  const auto no_arc = TorcsTrackText(Write(Turn("lft", "20", "0")));
  ASSERT_FALSE(no_arc);
  EXPECT_THAT(no_arc.error().message(), HasSubstr("needs a radius and an arc"));
  const auto unit = TorcsTrackText(Write(Straight("3", "furlong")));
  ASSERT_FALSE(unit);
  EXPECT_THAT(unit.error().message(), HasSubstr("the unit 'furlong'"));
  EXPECT_FALSE(TorcsTrackText(Write("")));
  EXPECT_FALSE(TorcsTrackText(dir_ / "absent.xml"));
  // An open loop is refused by the simulator's own check.
  const auto open =
      LoadTorcsTrack(Write(Straight("100") + Turn("lft", "20", "90")));
  ASSERT_FALSE(open);
  EXPECT_THAT(open.error().message(), HasSubstr("do not close the loop"));
}

TEST_F(TorcsTrackTest, InstalledTracksWithoutSpiralsLoad) {
  for (const char* name :
       {"e-track-1", "e-track-6", "alpine-2", "ole-road-1"}) {
    const auto track = LoadTrack(std::string("torcs:") + name);
    ASSERT_TRUE(track) << name << ": " << track.error().message();
    EXPECT_GT(track->length(), 1000) << name;
  }
  // Forza's spirals, as arcs, miss the start by tens of metres.
  const auto forza = LoadTrack("torcs:forza");
  ASSERT_FALSE(forza);
  EXPECT_THAT(forza.error().message(), HasSubstr("do not close the loop"));
}

}  // namespace
}  // namespace remps
