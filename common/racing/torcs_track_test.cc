#include "common/racing/torcs_track.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <fstream>
#include <sstream>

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

TEST_F(TorcsTrackTest, ASpiralIsBuiltInPiecesAsTorcsBuildsIt) {
  // Three pieces (profil steps): radii 20, 30, 40 of one length, turning by
  // the 45° in all.
  const auto text =
      TorcsTrackText(Write(Turn("lft", "20", "45",
                                "<attnum name=\"end radius\" val=\"40\"/>"
                                "<attnum name=\"profil steps\" val=\"3\"/>")));
  ASSERT_TRUE(text) << text.error().message();
  // Length (20 + 40) / 2 · π/4 in 3 pieces of one length L, with L/20 +
  // L/30 + L/40 = π/4.
  const double piece = (M_PI / 4) / (1.0 / 20 + 1.0 / 30 + 1.0 / 40);
  std::ostringstream expected;
  expected.precision(12);
  for (const double r : {20.0, 30.0, 40.0}) {
    expected << "arc " << r << " " << piece / r * 180 / M_PI << " left\n";
  }
  EXPECT_THAT(*text, HasSubstr(expected.str()));
  // In one piece TORCS turns by the mean radius's length over the start
  // radius: 30 · π/4 / 20 = 67.5°.
  const auto one = TorcsTrackText(Write(
      Turn("rgt", "20", "45", "<attnum name=\"end radius\" val=\"40\"/>")));
  ASSERT_TRUE(one) << one.error().message();
  EXPECT_THAT(*one, HasSubstr("arc 20 67.5 right"));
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

TEST_F(TorcsTrackTest, InstalledTracksAreAsLongAsTorcsDrivesThem) {
  // The lap distance TORCS 1.3.7 (Debian's torcs) prints after one lap of
  // each ("Leader Distance: … [km]", three decimals), spirals included.
  const std::vector<std::pair<const char*, double>> torcs_km = {
      {"forza", 5.784},      {"alpine-1", 6.356}, {"ruudskogen", 3.274},
      {"brondehach", 3.919}, {"wheel-2", 6.205},  {"e-track-1", 3.244},
      {"e-track-6", 4.441},  {"alpine-2", 3.774}, {"ole-road-1", 6.283}};
  for (const auto& [name, km] : torcs_km) {
    const auto track = LoadTrack(std::string("torcs:") + name);
    ASSERT_TRUE(track) << name << ": " << track.error().message();
    EXPECT_NEAR(track->length() / 1000, km, 0.0005) << name;
  }
  EXPECT_FALSE(LoadTrack("torcs:no-such-track"));
}

}  // namespace
}  // namespace remps
