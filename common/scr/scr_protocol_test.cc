#include "common/scr/scr_protocol.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>

#include "common/base/random.h"

namespace remps {
namespace {

TEST(ScrProtocolTest, SensorsSurviveTheTextRoundTripExactly) {
  Rng rng(3);
  ScrSensors sent{.gear = 4,
                  .current_lap_time = 12.34,
                  .distance_from_start = 101.5,
                  .distance_raced = -3.25};
  for (double& v : sent.observation) v = rng.Normal() * 1e3;
  sent.observation[1] = 1e-300;  // extremes keep their bits too
  sent.observation[2] = -std::numeric_limits<double>::max();
  const Result<ScrSensors> got = ParseSensors(FormatSensors(sent));
  ASSERT_TRUE(got.has_value()) << got.error().ToString();
  EXPECT_EQ(got->observation, sent.observation);
  EXPECT_EQ(got->gear, 4);
  EXPECT_EQ(got->current_lap_time, 12.34);
  EXPECT_EQ(got->distance_from_start, 101.5);
  EXPECT_EQ(got->distance_raced, -3.25);
}

TEST(ScrProtocolTest, ReadsTheSensorMessageTorcsSends) {
  // TORCS's layout: extra groups (fuel, opponents, focus), C string end.
  std::string message =
      "(angle 0.0123)(curLapTime -0.982)(damage 0)(distFromStart 2043.07)"
      "(distRaced 0)(fuel 94)(gear 0)(lastLapTime 0)(opponents";
  for (int i = 0; i < 36; ++i) message += " 200";
  message +=
      ")(racePos 1)(rpm 942.478)(speedX 0.000372)(speedY -0.0012)"
      "(speedZ -0.000149)(track";
  for (int i = 0; i < 19; ++i) message += " " + std::to_string(i + 1);
  message +=
      ")(trackPos -0.333)(wheelSpinVel 0 0 0 1.5)(z 0.336)"
      "(focus -1 -1 -1 -1 -1)";
  message.push_back('\0');
  const Result<ScrSensors> got = ParseSensors(message);
  ASSERT_TRUE(got.has_value()) << got.error().ToString();
  EXPECT_EQ(got->observation[0], 0.0123);
  EXPECT_EQ(got->observation[1], 942.478);
  EXPECT_EQ(got->observation[2], 0.000372);
  EXPECT_EQ(got->observation[kTrackIndex], 1);
  EXPECT_EQ(got->observation[kTrackIndex + 18], 19);
  EXPECT_EQ(got->observation[kTrackPosIndex], -0.333);
  EXPECT_EQ(got->observation[kRacingStateDim - 1], 1.5);
  EXPECT_EQ(got->gear, 0);
}

TEST(ScrProtocolTest, IdentificationCarriesTheSetupAndTheSeed) {
  ScrIdentification sent{
      .client_id = "SCR",
      .setup =
          std::array<double, kRacingSetupDim>{0, 0.125, 0.5, 1, 0.3, 0.7, 0.9},
      .seed = 18446744073709551615ULL};
  const std::string text = FormatIdentification(sent);
  EXPECT_TRUE(text.starts_with("SCR(init -90 -75 -60"));
  EXPECT_TRUE(LooksLikeIdentification(text));
  const Result<ScrIdentification> got = ParseIdentification(text);
  ASSERT_TRUE(got.has_value()) << got.error().ToString();
  EXPECT_EQ(got->client_id, "SCR");
  EXPECT_EQ(got->range_angles, kRangeFinderAngles);
  EXPECT_EQ(got->setup, sent.setup);
  EXPECT_EQ(got->seed, sent.seed);

  // A plain SCR client sends neither.
  const Result<ScrIdentification> plain = ParseIdentification(
      FormatIdentification({.client_id = "championship2011"}));
  ASSERT_TRUE(plain.has_value());
  EXPECT_FALSE(plain->setup.has_value());
  EXPECT_FALSE(plain->seed.has_value());
}

TEST(ScrProtocolTest, ActionsRoundTripAndRestartNeedsNoCommands) {
  const ScrAction sent{
      .accel = 0.75, .brake = 0, .steer = -0.3, .clutch = 0.1, .gear = 3};
  const Result<ScrAction> got = ParseAction(FormatAction(sent));
  ASSERT_TRUE(got.has_value()) << got.error().ToString();
  EXPECT_EQ(got->accel, 0.75);
  EXPECT_EQ(got->brake, 0);
  EXPECT_EQ(got->steer, -0.3);
  EXPECT_EQ(got->clutch, 0.1);
  EXPECT_EQ(got->gear, 3);
  EXPECT_FALSE(got->restart);
  EXPECT_FALSE(LooksLikeIdentification(FormatAction(sent)));

  const Result<ScrAction> restart = ParseAction("(meta 1)");
  ASSERT_TRUE(restart.has_value());
  EXPECT_TRUE(restart->restart);
}

// Each malformed message is rejected with a reason that names the problem.
void ExpectRejected(const Result<ScrAction>& parsed, const std::string& why) {
  ASSERT_FALSE(parsed.has_value()) << "accepted; expected: " << why;
  EXPECT_NE(parsed.error().message().find(why), std::string::npos)
      << parsed.error().message();
}

TEST(ScrProtocolTest, RejectsMalformedActionsNamingTheProblem) {
  ExpectRejected(ParseAction("(accel 1)(brake 0)"), "no group 'steer'");
  ExpectRejected(ParseAction("(accel 1 2)(brake 0)(steer 0)"),
                 "'accel' has 2 values");
  ExpectRejected(ParseAction("(accel nan)(brake 0)(steer 0)"),
                 "not a finite number");
  ExpectRejected(ParseAction("(accel inf)(brake 0)(steer 0)"),
                 "not a finite number");
  ExpectRejected(ParseAction("(accel 1x)(brake 0)(steer 0)"),
                 "not a finite number");
  ExpectRejected(ParseAction("(accel 1)(brake 0)(steer 0"), "unclosed group");
  ExpectRejected(ParseAction("(accel (1))(brake 0)(steer 0)"), "nested");
  ExpectRejected(ParseAction("(accel 1)(accel 1)(brake 0)(steer 0)"),
                 "appears twice");
  ExpectRejected(ParseAction("junk(accel 1)"), "expected '('");
  ExpectRejected(ParseAction("()"), "empty group");
  ExpectRejected(ParseAction("(accel 1)(brake 0)(steer 0)(gear 2.5)"),
                 "small integer");
  ExpectRejected(ParseAction(std::string(kScrMaxMessageBytes + 1, ' ')),
                 "the limit is");
}

TEST(ScrProtocolTest, RejectsBadIdentifications) {
  const std::string angles = FormatIdentification({}).substr(3);
  EXPECT_FALSE(ParseIdentification(angles).has_value());  // no client id
  EXPECT_FALSE(ParseIdentification("S-R" + angles).has_value());
  EXPECT_FALSE(ParseIdentification("SCR(init 1 2 3)").has_value());
  const auto out_of_box =
      ParseIdentification("SCR" + angles + "(setup 0 0 0 0 0 0 1.5)");
  ASSERT_FALSE(out_of_box.has_value());
  EXPECT_EQ(out_of_box.error().code(), ErrorCode::kOutOfRange);
  EXPECT_FALSE(
      ParseIdentification("SCR" + angles + "(setup 0 0 0)").has_value());
  EXPECT_FALSE(ParseIdentification("SCR" + angles + "(seed -1)").has_value());
  EXPECT_FALSE(ParseIdentification("SCR" + angles + "(seed 1.5)").has_value());
  EXPECT_FALSE(ParseIdentification("SCR" + angles + "(seed)").has_value());
}

TEST(ScrProtocolTest, RejectsSensorsWithMissingOrShortGroups) {
  ScrSensors s;
  std::string text = FormatSensors(s);
  EXPECT_TRUE(ParseSensors(text).has_value());
  const std::string without_rpm =
      text.substr(0, text.find("(rpm")) + text.substr(text.find("(speedX"));
  EXPECT_FALSE(ParseSensors(without_rpm).has_value());
  const size_t track = text.find("(track ");
  std::string short_track = text;
  short_track.erase(track + 7, 2);  // one range finder fewer
  EXPECT_FALSE(ParseSensors(short_track).has_value());
}

}  // namespace
}  // namespace remps
