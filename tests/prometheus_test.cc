// A real Prometheus scrapes a distributed run: the test starts Debian's
// `prometheus` on loopback with a config of its own (the shipped rules and
// alerts, file-based discovery of the run's exporter) and a temporary data
// directory, runs `remps run --actors 2 --prometheus 127.0.0.1:0`, and asks
// Prometheus's HTTP API what it saw: both actors' transition rates, the
// silent-actor alert once one actor is killed, and the learner's last
// iteration as in metrics.csv. Every wait is bounded; the server, the run and
// their files are gone at the end.

#include <arpa/inet.h>
#include <fcntl.h>
#include <gtest/gtest.h>
#include <netinet/in.h>
#include <signal.h>
#include <sys/socket.h>
#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "tests/run_files.h"
#include "tests/shm_cleanup.h"
#include "tests/test_domain.h"

namespace remps {
namespace {

using namespace std::chrono_literals;

// A loopback TCP port nobody listens on now (the kernel's pick).
int FreeLoopbackPort() {
  const int fd = ::socket(AF_INET, SOCK_STREAM, 0);
  sockaddr_in address{};
  address.sin_family = AF_INET;
  address.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  socklen_t length = sizeof(address);
  int port = -1;
  if (::bind(fd, reinterpret_cast<sockaddr*>(&address), sizeof(address)) == 0 &&
      ::getsockname(fd, reinterpret_cast<sockaddr*>(&address), &length) == 0)
    port = ntohs(address.sin_port);
  ::close(fd);
  return port;
}

// The first sample value of an instant query's answer, if any.
std::optional<double> FirstValue(const std::string& json) {
  const size_t at = json.find("\"value\":[");
  if (at == std::string::npos) return std::nullopt;
  const size_t open = json.find('"', json.find(',', at));
  const size_t close = json.find('"', open + 1);
  if (open == std::string::npos || close == std::string::npos)
    return std::nullopt;
  return std::stod(json.substr(open + 1, close - open - 1));
}

class PrometheusTest : public ::testing::Test {
 protected:
  void SetUp() override {
    root_ = std::filesystem::temp_directory_path() /
            ("remps_prometheus_test_" + std::to_string(::getpid()));
    std::filesystem::remove_all(root_);
    std::filesystem::create_directories(root_ / "runs");
    segments_ = SegmentsNow();
  }
  void TearDown() override {
    for (const pid_t pid : {launcher_, prometheus_}) {
      if (pid <= 0) continue;
      kill(pid, SIGTERM);
      WaitForExit(pid, 20s);
    }
    RemoveOrphanedSegments(segments_);
    std::filesystem::remove_all(root_);
  }

  // Starts the server with the shipped rules, scraping the exporters of the
  // runs under root_/runs every second; waits until it is ready.
  void StartPrometheus() {
    port_ = FreeLoopbackPort();
    ASSERT_GT(port_, 0);
    const std::string rules =
        std::string(REMPS_SOURCE_DIR) + "/deploy/prometheus";
    std::ofstream(root_ / "prometheus.yml")
        << "global: {scrape_interval: 1s, evaluation_interval: 1s, "
           "scrape_timeout: 1s}\n"
        << "rule_files: ['" << rules << "/rules.yml', '" << rules
        << "/alerts.yml']\n"
        << "scrape_configs:\n"
        << "  - job_name: remps\n"
        << "    honor_labels: true\n"
        << "    file_sd_configs:\n"
        << "      - files: ['" << (root_ / "runs/prometheus_targets").string()
        << "/*.json']\n"
        << "        refresh_interval: 1s\n";
    prometheus_ = StartLogged(
        {"prometheus", "--config.file=" + (root_ / "prometheus.yml").string(),
         "--storage.tsdb.path=" + (root_ / "data").string(),
         "--web.listen-address=127.0.0.1:" + std::to_string(port_),
         "--log.level=warn"},
        root_ / "prometheus.log");
    ASSERT_TRUE(WaitFor(
        [&] { return Get("/-/ready").find("Ready") != std::string::npos; },
        60s))
        << Read(root_ / "prometheus.log");
  }

  std::string Get(const std::string& path) const {
    return Capture("curl -s --max-time 5 'http://127.0.0.1:" +
                   std::to_string(port_) + path + "'")
        .first;
  }
  std::string Query(const std::string& promql) const {
    return Capture("curl -s --max-time 5 'http://127.0.0.1:" +
                   std::to_string(port_) +
                   "/api/v1/query' --data-urlencode 'query=" + promql + "'")
        .first;
  }

  std::filesystem::path root_;
  std::set<std::string> segments_;
  int port_ = -1;
  pid_t prometheus_ = -1, launcher_ = -1;
};

TEST_F(PrometheusTest, ARealPrometheusSeesTheRunAndItsSilentActor) {
  StartPrometheus();
  if (HasFatalFailure()) return;
  const auto config =
      WriteChainConfig(root_ / "config.txt", "scraped", 100000, 4);
  const auto run = root_ / "runs" / "scraped";
  launcher_ = StartLogged(
      {std::string(REMPS_BIN_DIR) + "/remps", "run", config.string(), "--out",
       run.string(), "--actors", "2", "--domain", ReserveTestDomainText(),
       "--prometheus", "127.0.0.1:0"},
      root_ / "run.log");
  // Both actors simulate: their transition counters rise.
  const std::string rising =
      "count(rate(remps_actor_transitions_total[5s]) > 0)";
  EXPECT_TRUE(WaitFor([&] { return FirstValue(Query(rising)) == 2.0; }, 90s))
      << Query(rising) << "\n"
      << Read(root_ / "run.log");
  // Kill actor 1: the silent-actor alert fires for it (10 s of silence).
  const auto processes = Processes(run);
  ASSERT_TRUE(processes.count("actor 1") && processes.count("learner"))
      << Read(run / "processes.txt");
  kill(processes.at("actor 1"), SIGKILL);
  const auto firing = [&] {
    const std::string alerts = Get("/api/v1/alerts");
    const size_t at = alerts.find("\"alertname\":\"RempsActorSilent\"");
    return at != std::string::npos &&
           alerts.find("\"actor\":\"1\"") != std::string::npos &&
           alerts.find("\"state\":\"firing\"") != std::string::npos;
  };
  EXPECT_TRUE(WaitFor(firing, 60s)) << Get("/api/v1/alerts");
  // End the run: the learner's last iteration reaches Prometheus.
  kill(processes.at("learner"), SIGTERM);
  const int status = WaitForExit(launcher_, 60s);
  launcher_ = -1;
  EXPECT_TRUE(WIFEXITED(status)) << Read(root_ / "run.log");
  const std::string metrics = Read(run / "metrics.csv");
  const size_t last_line = metrics.rfind('\n', metrics.size() - 2);
  ASSERT_NE(last_line, std::string::npos) << metrics;
  const double last_iteration = std::stod(metrics.substr(
      last_line + 1, metrics.find(',', last_line) - last_line - 1));
  // The exporter stayed until a scrape had read it (the launcher's log says
  // so); Prometheus stores what it scraped as it ingests it.
  EXPECT_NE(Read(root_ / "run.log").find("the run's last figures were scraped"),
            std::string::npos)
      << Read(root_ / "run.log");
  const std::string last = "last_over_time(remps_learner_iteration[5m])";
  EXPECT_TRUE(
      WaitFor([&] { return FirstValue(Query(last)) == last_iteration; }, 10s))
      << Query(last) << "\nthe run's last iteration: " << last_iteration;
  // The exporter is gone, and so is its discovery file.
  EXPECT_FALSE(
      std::filesystem::exists(root_ / "runs/prometheus_targets/scraped.json"));
}

}  // namespace
}  // namespace remps
