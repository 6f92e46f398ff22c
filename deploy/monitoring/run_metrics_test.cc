#include "deploy/monitoring/run_metrics.h"

#include <arpa/inet.h>
#include <gtest/gtest.h>
#include <netinet/in.h>
#include <prometheus/text_serializer.h>
#include <sys/socket.h>
#include <unistd.h>

#include <chrono>
#include <sstream>
#include <vector>

#include "common/base/status_matchers.h"
#include "common/transport/batch_validation.h"
#include "deploy/monitoring/metrics_endpoint.h"

namespace remps {
namespace {

using namespace std::chrono_literals;

// The registry in the exposition format, as a scrape would get it.
std::string Scrape(const RunMetrics& metrics) {
  std::ostringstream out;
  prometheus::TextSerializer().Serialize(out, metrics.registry()->Collect());
  return out.str();
}

// The value of the series named exactly `series` (name and labels as
// exposed), or NaN if there is none.
double Value(const std::string& text, const std::string& series) {
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) {
    if (line.rfind(series + " ", 0) == 0)
      return std::stod(line.substr(series.size() + 1));
  }
  return NAN;
}

ProcessReport Actor(uint32_t id, uint64_t transitions) {
  return {.run_id = "r",
          .role = ProcessReport::Role::kActor,
          .process_id = id,
          .policy_version = 3,
          .transitions = transitions,
          .episodes = transitions / 10,
          .transitions_per_second = 2.5e6,
          .idle_share = 0.25};
}

TEST(RunMetricsTest, ActorTotalsBecomeCountersThatSurviveARestart) {
  RunMetrics metrics;
  const auto t0 = RunMetrics::Clock::time_point{} + 1h;
  metrics.Update(Actor(1, 100), t0);
  metrics.Update(Actor(1, 150), t0 + 1s);
  // The process restarted and counts from zero: its 20 are new.
  metrics.Update(Actor(1, 20), t0 + 2s);
  const std::string text = Scrape(metrics);
  const std::string labels = "{actor=\"1\",role=\"actor\",run_id=\"r\"}";
  EXPECT_EQ(Value(text, "remps_actor_transitions_total" + labels), 170);
  EXPECT_EQ(Value(text, "remps_actor_busy_transitions_per_second" + labels),
            2.5e6);
  EXPECT_EQ(Value(text, "remps_actor_idle_ratio" + labels), 0.25);
  EXPECT_EQ(Value(text, "remps_actor_policy_version" + labels), 3);
  EXPECT_EQ(Value(text, "remps_actor_up" + labels), 1);
  // Silent for longer than 2 s: down, and the age says for how long.
  metrics.Refresh(t0 + 12s);
  const std::string later = Scrape(metrics);
  EXPECT_EQ(Value(later, "remps_actor_up" + labels), 0);
  EXPECT_EQ(Value(later, "remps_actor_last_report_age_seconds" + labels), 10);
}

TEST(RunMetricsTest, TheLearnersIterationSplitAndCurveAreExported) {
  RunMetrics metrics;
  const auto now = RunMetrics::Clock::time_point{} + 1h;
  ProcessReport learner{.run_id = "r",
                        .role = ProcessReport::Role::kLearner,
                        .iteration = 4,
                        .transitions = 50000,
                        .transitions_per_second = 4e6,
                        .collection_s = 0.03,
                        .optimisation_s = 0.01,
                        .projection_s = 0.2,
                        .publication_s = 0.001,
                        .live_actors = 2,
                        .late_batches = 3,
                        .message = "iteration done",
                        .completed_iterations = 5,
                        .return_mean = 120,
                        .eta = 0.5,
                        .kl = 0.01};
  learner.rejected_by_kind.assign(std::size(kAllBatchRejections), 0);
  learner.rejected_by_kind[0] = 7;
  metrics.Update(learner, now);
  const std::string text = Scrape(metrics);
  const std::string labels = "{role=\"learner\",run_id=\"r\"}";
  EXPECT_EQ(Value(text, "remps_learner_iteration" + labels), 4);
  EXPECT_EQ(Value(text, "remps_learner_ingested_transitions_total" + labels),
            50000);
  EXPECT_EQ(Value(text, "remps_learner_live_actors" + labels), 2);
  EXPECT_EQ(Value(text, "remps_learner_late_batches_total" + labels), 3);
  EXPECT_EQ(Value(text, "remps_learner_return" + labels), 120);
  EXPECT_EQ(Value(text, "remps_learner_kl" + labels), 0.01);
  EXPECT_EQ(Value(text,
                  "remps_learner_stage_seconds{role=\"learner\",run_id=\"r\","
                  "stage=\"projection\"}"),
            0.2);
  EXPECT_EQ(Value(text,
                  "remps_learner_rejected_batches_total{kind=\"unknown run "
                  "id\",role=\"learner\",run_id=\"r\"}"),
            7);
  // No exact model: no J series at all, rather than a NaN.
  EXPECT_EQ(text.find("remps_learner_exact_j{"), std::string::npos);
  // One observation per iteration, however often the learner reports it.
  metrics.Update(learner, now + 1s);
  EXPECT_EQ(Value(Scrape(metrics),
                  "remps_learner_stage_duration_seconds_count{role=\"learner\","
                  "run_id=\"r\",stage=\"projection\"}"),
            1);
}

TEST(RunMetricsTest, ConfiguratorDecisionsByOutcomeAndOmega) {
  RunMetrics metrics;
  metrics.Update({.run_id = "r",
                  .role = ProcessReport::Role::kConfigurator,
                  .configuration_version = 9,
                  .applied = 6,
                  .clipped = 2,
                  .rejected = 1,
                  .awaiting_approval = true,
                  .omega = {7.5, 0.25}},
                 RunMetrics::Clock::time_point{} + 1h);
  const std::string text = Scrape(metrics);
  EXPECT_EQ(Value(text,
                  "remps_configurator_decisions_total{outcome=\"clipped\","
                  "role=\"configurator\",run_id=\"r\"}"),
            2);
  EXPECT_EQ(Value(text,
                  "remps_configurator_awaiting_approval{role=\"configurator\","
                  "run_id=\"r\"}"),
            1);
  EXPECT_EQ(
      Value(text,
            "remps_configurator_omega{dimension=\"1\",role=\"configurator\","
            "run_id=\"r\"}"),
      0.25);
}

TEST(MetricsEndpointTest, AddressesAreCheckedAndABusyPortIsRefused) {
  EXPECT_EQ(*ParseListenAddress("9464"), "127.0.0.1:9464");
  EXPECT_EQ(*ParseListenAddress(":0"), "127.0.0.1:0");
  EXPECT_EQ(*ParseListenAddress("0.0.0.0:9464"), "0.0.0.0:9464");
  EXPECT_THAT(ParseListenAddress("localhost:http"),
              HasError(ErrorCode::kInvalidArgument, "not ADDR:PORT"));
  EXPECT_THAT(ParseListenAddress("127.0.0.1:70000"),
              HasError(ErrorCode::kInvalidArgument));
  EXPECT_THAT(ParseListenAddress("a b:1"),
              HasError(ErrorCode::kInvalidArgument, "not a host name"));
  // Not read as 231.1.1.1, as the server would.
  EXPECT_THAT(ParseListenAddress("999.1.1.1:19555"),
              HasError(ErrorCode::kInvalidArgument, "not an IPv4 address"));
  EXPECT_THAT(ParseListenAddress("1.2.3:9464"),
              HasError(ErrorCode::kInvalidArgument, "not an IPv4 address"));
  EXPECT_EQ(*ParseListenAddress("localhost:9464"), "localhost:9464");
  RunMetrics metrics;
  auto first = MetricsEndpoint::Start("127.0.0.1:0", metrics.registry());
  ASSERT_TRUE(first.has_value()) << first.error().message();
  EXPECT_GT((*first)->port(), 0);
  EXPECT_NE((*first)->url().find("http://127.0.0.1:"), std::string::npos);
  const auto second = MetricsEndpoint::Start(
      "127.0.0.1:" + std::to_string((*first)->port()), metrics.registry());
  EXPECT_THAT(second, HasError(ErrorCode::kUnavailable, "cannot serve"));
  // Checked before a run begins, with the same verdict.
  EXPECT_THAT(CheckCanListen("127.0.0.1:" + std::to_string((*first)->port())),
              HasError(ErrorCode::kUnavailable, "cannot serve"));
  EXPECT_TRUE(CheckCanListen("127.0.0.1:0"));
  EXPECT_THAT(CheckCanListen("no-such-host.invalid:9464"),
              HasError(ErrorCode::kUnavailable, "does not resolve"));
  EXPECT_THAT(CheckCanListen("999.1.1.1:9464"),
              HasError(ErrorCode::kInvalidArgument));
}

// GET /metrics from the endpoint on loopback port `port`: the whole response,
// or "" if it cannot connect.
std::string HttpGetMetrics(int port) {
  const int fd = ::socket(AF_INET, SOCK_STREAM, 0);
  if (fd < 0) return "";
  timeval limit{.tv_sec = 10, .tv_usec = 0};
  ::setsockopt(fd, SOL_SOCKET, SO_RCVTIMEO, &limit, sizeof(limit));
  sockaddr_in address{};
  address.sin_family = AF_INET;
  address.sin_port = htons(static_cast<uint16_t>(port));
  address.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  std::string response;
  if (::connect(fd, reinterpret_cast<sockaddr*>(&address), sizeof(address)) ==
      0) {
    const std::string request =
        "GET /metrics HTTP/1.0\r\nHost: 127.0.0.1\r\n\r\n";
    if (::send(fd, request.data(), request.size(), 0) ==
        static_cast<ssize_t>(request.size())) {
      char buffer[4096];
      for (ssize_t n; (n = ::recv(fd, buffer, sizeof(buffer), 0)) > 0;)
        response.append(buffer, static_cast<size_t>(n));
    }
  }
  ::close(fd);
  return response;
}

TEST(MetricsEndpointTest, CountsScrapesAndEachCarriesTheFiguresBeforeIt) {
  RunMetrics metrics;
  auto endpoint = MetricsEndpoint::Start("127.0.0.1:0", metrics.registry());
  ASSERT_TRUE(endpoint.has_value()) << endpoint.error().message();
  EXPECT_EQ((*endpoint)->scrapes(), 0u);
  const auto now = RunMetrics::Clock::now();
  ProcessReport learner{.run_id = "r",
                        .role = ProcessReport::Role::kLearner,
                        .iteration = 41,
                        .completed_iterations = 42};
  learner.rejected_by_kind.assign(std::size(kAllBatchRejections), 0);
  metrics.Update(learner, now);
  const std::string series =
      "remps_learner_iteration{role=\"learner\",run_id=\"r\"}";
  const std::string first = HttpGetMetrics((*endpoint)->port());
  EXPECT_EQ((*endpoint)->scrapes(), 1u);
  const size_t body = first.find("\r\n\r\n");
  ASSERT_NE(body, std::string::npos) << first;
  EXPECT_EQ(Value(first.substr(body + 4), series), 41);
  // An update, then a scrape counted after it: that scrape has the update.
  learner.iteration = 42;
  learner.completed_iterations = 43;
  metrics.Update(learner, now);
  const uint64_t before = (*endpoint)->scrapes();
  const std::string second = HttpGetMetrics((*endpoint)->port());
  EXPECT_EQ((*endpoint)->scrapes(), before + 1);
  EXPECT_EQ(Value(second.substr(second.find("\r\n\r\n") + 4), series), 42);
}

// A client that sends half a request and waits does not hold the others up:
// a scrape beside eight of them is served by a free server thread, not after
// their read timeouts.
TEST(MetricsEndpointTest, AnUnfinishedRequestDoesNotDelayAScrape) {
  RunMetrics metrics;
  auto endpoint = MetricsEndpoint::Start("127.0.0.1:0", metrics.registry());
  ASSERT_TRUE(endpoint.has_value()) << endpoint.error().message();
  std::vector<int> stalled;
  for (int k = 0; k < 8; ++k) {
    const int fd = ::socket(AF_INET, SOCK_STREAM, 0);
    ASSERT_GE(fd, 0);
    sockaddr_in address{};
    address.sin_family = AF_INET;
    address.sin_port = htons(static_cast<uint16_t>((*endpoint)->port()));
    address.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    ASSERT_EQ(
        ::connect(fd, reinterpret_cast<sockaddr*>(&address), sizeof(address)),
        0);
    const std::string half = "GET /metrics HTTP/1.1\r\nHost: x\r\n";
    ASSERT_EQ(::send(fd, half.data(), half.size(), 0),
              static_cast<ssize_t>(half.size()));
    stalled.push_back(fd);
  }
  // HttpGetMetrics gives up after 10 s of silence: a server of one thread
  // with a 30 s read timeout answered only after the stalled clients had
  // timed out, one after the other.
  const std::string response = HttpGetMetrics((*endpoint)->port());
  EXPECT_NE(response.find("200 OK"), std::string::npos) << response;
  for (const int fd : stalled) ::close(fd);
}

}  // namespace
}  // namespace remps
