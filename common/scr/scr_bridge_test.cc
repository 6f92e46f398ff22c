// The SCR bridge end to end on the loopback interface: ScrEnvironment against
// the project's simulator served by ScrServer in a thread of the test.

#include <gtest/gtest.h>

#include <atomic>
#include <thread>

#include "common/policy/gaussian_policy.h"

#include "common/base/status_matchers.h"
#include "common/racing/racing_cmdp.h"
#include "common/racing/track.h"
#include "common/rollout/rollout.h"
#include "common/scr/scr_environment.h"
#include "common/scr/scr_protocol.h"
#include "common/scr/scr_server.h"

namespace remps {
namespace {

std::shared_ptr<const Track> TechnicalTrack() {
  return std::make_shared<const Track>(*LoadTrack("technical"));
}

// A server on a free loopback port, served by a thread until destroyed.
class ServedSimulator {
 public:
  ServedSimulator()
      : server_(*ScrServer::Create({.port = 0, .track = TechnicalTrack()})) {
    Start();
  }
  ~ServedSimulator() { Stop(); }

  void Start() {
    stop_ = false;
    thread_ = std::thread([this] {
      ASSERT_TRUE(server_.Serve([this] { return stop_.load(); }).has_value());
    });
  }
  // Stops serving; the socket stays bound, so clients time out.
  void Stop() {
    stop_ = true;
    if (thread_.joinable()) thread_.join();
  }

  ScrServer& server() { return server_; }
  uint16_t port() const { return server_.port(); }

 private:
  ScrServer server_;
  std::atomic<bool> stop_{false};
  std::thread thread_;
};

ScrOptions ClientOptions(uint16_t port) {
  // Generous: the bound matters only when a test expects a timeout.
  return {.port = port, .timeout = std::chrono::milliseconds(5000)};
}

// A deterministic driver: full throttle, a weave of the steering.
std::array<double, 2> Controls(int t) {
  return {t < 150 ? 1.0 : -0.4, 0.3 * std::sin(0.05 * t)};
}

TEST(ScrBridgeTest, AnEpisodeOverTheBridgeIsTheSimulatorsBitForBit) {
  ServedSimulator served;
  auto bridge = *ScrEnvironment::Create(ClientOptions(served.port()));
  auto direct = *RacingCmdp::Create(TechnicalTrack(), {});
  const std::vector<double> omega = {0.9, 0.1, 0.8, 0.2, 0.7, 0.3, 0.6};
  ASSERT_TRUE(bridge->Configure(omega).has_value());
  ASSERT_TRUE(direct->Configure(omega).has_value());

  Rng bridge_rng(77);
  // The bridge sends the first draw of the episode's Rng as the start's seed.
  Rng seed_rng(77), direct_rng(seed_rng());
  std::vector<double> got(kRacingStateDim), want(kRacingStateDim);
  bridge->Reset(bridge_rng, got);
  ASSERT_TRUE(bridge->status().has_value())
      << bridge->status().error().ToString();
  direct->Reset(direct_rng, want);
  ASSERT_EQ(got, want);
  int steps = 0;
  for (int t = 0; t < 300 && direct->episode_running(); ++t, ++steps) {
    const auto controls = Controls(t);
    const StepOutcome a = bridge->Step(controls, bridge_rng, got);
    const StepOutcome b = direct->Step(controls, direct_rng, want);
    ASSERT_TRUE(bridge->status().has_value())
        << bridge->status().error().ToString();
    ASSERT_EQ(got, want) << "step " << t;
    ASSERT_EQ(a.reward, b.reward) << "step " << t;
    ASSERT_EQ(a.kind, b.kind) << "step " << t;
    ASSERT_EQ(bridge->episode_running(), direct->episode_running());
  }
  EXPECT_GT(steps, 100);  // it drove, so the comparison means something
  served.Stop();          // joined: the server's counters are safe to read
  EXPECT_EQ(served.server().stats().steps, static_cast<uint64_t>(steps));
}

TEST(ScrBridgeTest, TheSetupReachesTheServer) {
  ServedSimulator served;
  // Same seed and actions, two setups: the trajectories must part.
  std::vector<std::vector<double>> finals;
  for (double wing : {0.0, 1.0}) {
    auto bridge = *ScrEnvironment::Create(ClientOptions(served.port()));
    ASSERT_TRUE(bridge
                    ->Configure(std::vector<double>{wing, wing, 0.5, 0.5, 0.5,
                                                    0.5, 0.5})
                    .has_value());
    Rng rng(5);
    std::vector<double> o(kRacingStateDim);
    bridge->Reset(rng, o);
    for (int t = 0; t < 200 && bridge->episode_running(); ++t)
      bridge->Step(Controls(t), rng, o);
    ASSERT_TRUE(bridge->status().has_value());
    finals.push_back(o);
  }
  EXPECT_NE(finals[0][2], finals[1][2]);  // speedX differs with the wings
}

TEST(ScrBridgeTest, RolloutsRunEpisodeAfterEpisodeThroughRestarts) {
  ServedSimulator served;
  auto bridge = *ScrEnvironment::Create(ClientOptions(served.port()));
  auto policy = *GaussianPolicy::Create(
      kRacingStateDim, kRacingActionDim,
      {.hidden_widths = {8}, .initial_weight_scale = 0.3, .init_seed = 1});
  RolloutWorker worker =
      *RolloutWorker::Create(std::move(bridge), std::move(policy));
  TransitionBatch batch(kRacingStateDim, kRacingActionDim, 1500);
  const Result<RolloutStats> stats = worker.FillBatch(3, 0, batch);
  ASSERT_TRUE(stats.has_value()) << stats.error().ToString();
  EXPECT_EQ(batch.size(), 1500u);
  EXPECT_GE(stats->episodes_finished, 2u);  // a random policy ends early
  served.Stop();
  EXPECT_EQ(served.server().stats().identifications, stats->episodes_started);
  EXPECT_EQ(served.server().stats().restarts, stats->episodes_started - 1);
  EXPECT_EQ(served.server().stats().rejected, 0u);
}

TEST(ScrBridgeTest, NoServerIsAnErrorAndNoTransitions) {
  uint16_t unused_port;
  {
    auto probe = *UdpSocket::Bind(*LoopbackEndpoint("127.0.0.1", 0));
    unused_port = probe.local().port;
  }  // closed: nothing listens there now
  ScrOptions options = ClientOptions(unused_port);
  options.timeout = std::chrono::milliseconds(20);
  options.identification_attempts = 3;
  auto bridge = *ScrEnvironment::Create(options);
  auto policy = *GaussianPolicy::Create(kRacingStateDim, kRacingActionDim, {});
  RolloutWorker worker =
      *RolloutWorker::Create(std::move(bridge), std::move(policy));
  TransitionBatch batch(kRacingStateDim, kRacingActionDim, 100);
  const Result<EpisodeResult> ran = worker.RunEpisode(1, 0, batch);
  ASSERT_FALSE(ran.has_value());
  EXPECT_EQ(ran.error().code(), ErrorCode::kUnavailable);
  EXPECT_NE(ran.error().message().find("did not answer 3 identifications"),
            std::string::npos)
      << ran.error().message();
  EXPECT_EQ(batch.size(), 0u);
}

TEST(ScrBridgeTest, AServerThatStopsAnsweringFailsTheEpisodeAndDropsIt) {
  ServedSimulator served;
  ScrOptions options = ClientOptions(served.port());
  options.timeout = std::chrono::milliseconds(200);
  auto bridge = *ScrEnvironment::Create(options);
  Rng rng(2);
  std::vector<double> o(kRacingStateDim);
  bridge->Reset(rng, o);
  ASSERT_TRUE(bridge->episode_running());
  bridge->Step(Controls(0), rng, o);
  ASSERT_TRUE(bridge->status().has_value());
  served.Stop();
  const StepOutcome outcome = bridge->Step(Controls(1), rng, o);
  EXPECT_NE(outcome.kind, StepKind::kRunning);
  EXPECT_FALSE(bridge->episode_running());
  ASSERT_FALSE(bridge->status().has_value());
  EXPECT_EQ(bridge->status().error().code(), ErrorCode::kDeadlineExceeded);

  // Serving again, the next episode starts afresh.
  served.Start();
  bridge->Reset(rng, o);
  EXPECT_TRUE(bridge->status().has_value());
  EXPECT_TRUE(bridge->episode_running());
}

TEST(ScrBridgeTest, ShutdownReachesTheClient) {
  ServedSimulator served;
  auto bridge = *ScrEnvironment::Create(ClientOptions(served.port()));
  Rng rng(4);
  std::vector<double> o(kRacingStateDim);
  bridge->Reset(rng, o);
  ASSERT_TRUE(bridge->episode_running());
  served.Stop();
  served.server().Shutdown();
  bridge->Step(Controls(0), rng, o);
  ASSERT_FALSE(bridge->status().has_value());
  EXPECT_EQ(bridge->status().error().code(), ErrorCode::kUnavailable);
  EXPECT_NE(bridge->status().error().message().find("shut down"),
            std::string::npos);
}

TEST(ScrBridgeTest, RogueDatagramsAreCountedAndDoNotStopTheServer) {
  ServedSimulator served;
  auto rogue = *UdpSocket::Bind(*LoopbackEndpoint("127.0.0.1", 0));
  const UdpEndpoint server = *LoopbackEndpoint("127.0.0.1", served.port());
  const std::vector<std::string> bad = {
      "garbage",
      "(accel 1)(brake 0)(steer 0)",  // not identified
      "SCR(init 1 2 3)",              // 3 angles
      "SCR(init -90 -75 -60 -45 -30 -20 -15 -10 -5 0 5 10 15 20 30 45 60 75 "
      "80)",  // other angles
      "SCR(init -90)(setup 2 0 0 0 0 0 0)",
      std::string(kScrMaxMessageBytes + 100, 'x'),
  };
  for (const std::string& message : bad)
    ASSERT_TRUE(rogue.SendTo(server, message).has_value());
  // A real client is served after them (datagrams on one socket are handled
  // in order, so the rogue ones were handled first).
  auto bridge = *ScrEnvironment::Create(ClientOptions(served.port()));
  Rng rng(6);
  std::vector<double> o(kRacingStateDim);
  bridge->Reset(rng, o);
  ASSERT_TRUE(bridge->status().has_value())
      << bridge->status().error().ToString();
  bridge->Step(Controls(0), rng, o);
  EXPECT_TRUE(bridge->status().has_value());
  served.Stop();
  EXPECT_EQ(served.server().stats().rejected, bad.size());
  EXPECT_EQ(served.server().stats().identifications, 1u);
}

TEST(ScrBridgeTest, RefusesHostsOffThisMachine) {
  for (const char* host : {"10.0.0.1", "192.168.1.2", "example.org", ""}) {
    ScrOptions options;
    options.host = host;
    const auto made = ScrEnvironment::Create(options);
    ASSERT_FALSE(made.has_value()) << host;
    EXPECT_NE(made.error().message().find("loopback"), std::string::npos);
    EXPECT_THAT(ScrServer::Create({.host = host, .track = TechnicalTrack()}),
                HasError(ErrorCode::kInvalidArgument));
  }
  EXPECT_TRUE(LoopbackEndpoint("localhost", 1).has_value());
}

}  // namespace
}  // namespace remps
