// The SCR bridge across processes: `remps scr-server` serves the racing
// simulator on loopback, and a distributed `remps run` whose actors drive it
// over the SCR protocol learns for two iterations. Every command is bounded by
// `timeout`, the server is stopped with SIGTERM and reaped, the run uses a DDS
// domain of this test's own, and its shared-memory files are gone at the end.

#include <gtest/gtest.h>
#include <signal.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "common/scr/udp_socket.h"
#include "tests/run_files.h"
#include "tests/shm_cleanup.h"
#include "tests/test_domain.h"

namespace remps {
namespace {

namespace fs = std::filesystem;

// A loopback UDP port that was free a moment ago.
uint16_t FreePort() {
  auto probe = UdpSocket::Bind(*LoopbackEndpoint("127.0.0.1", 0));
  return probe ? probe->local().port : 0;
}

TEST(ScrProcessTest, ADistributedRunDrivesTheSimulatorThroughTheScrServer) {
  const fs::path root =
      fs::temp_directory_path() /
      ("remps_scr_process_test_" + std::to_string(::getpid()));
  fs::remove_all(root);
  fs::create_directories(root);
  const std::set<std::string> segments = SegmentsNow();
  const uint16_t port = FreePort();
  ASSERT_NE(port, 0);
  const std::string remps = std::string(REMPS_BIN_DIR) + "/remps";

  const pid_t server = fork();
  if (server == 0) {
    const std::string log = (root / "server.log").string();
    std::freopen(log.c_str(), "w", stdout);
    const std::string p = std::to_string(port);
    execl("/usr/bin/timeout", "timeout", "120", remps.c_str(), "scr-server",
          "--port", p.c_str(), "--max-steps", "400",
          static_cast<char*>(nullptr));
    _exit(127);
  }
  ASSERT_GT(server, 0);

  std::ofstream(root / "config.txt")
      << "name: \"scr\"\n"
         "environment { scr { port: "
      << port
      << " max_steps: 400 } }\n"
         "policy { gaussian { hidden_units: 8 initial_log_std: -0.5 } }\n"
         "algorithm { reps { epsilon: 0.01 } }\n"
         "transitions_per_iteration: 2000\n"
         "iterations: 2\n";
  const std::string domain = ReserveTestDomainText();
  // The actors' identifications are retried, so the server may still be
  // starting when they begin.
  const auto [output, status] =
      Capture("timeout 120 " + remps + " run " +
              (root / "config.txt").string() + " --actors 2 --domain " +
              domain + " --out " + (root / "run").string() + " 2>&1");
  kill(server, SIGTERM);
  const int server_status = WaitForExit(server, std::chrono::seconds(30));
  EXPECT_EQ(status, 0) << output;
  EXPECT_EQ(Rows(root / "run" / "metrics.csv"), 3u) << output;  // + header
  EXPECT_TRUE(WIFEXITED(server_status) && WEXITSTATUS(server_status) == 0);
  // The server's last line counts what it served: 2 iterations of 2000.
  const std::string served = Read(root / "server.log");
  EXPECT_NE(served.find("serving the racing simulator on 127.0.0.1:" +
                        std::to_string(port)),
            std::string::npos)
      << served;
  const size_t counts = served.rfind("episodes started, ");
  ASSERT_NE(counts, std::string::npos) << served;
  EXPECT_GE(std::stoull(served.substr(counts + 18)), 4000u) << served;
  EXPECT_NE(served.find(" 0 rejected datagrams"), std::string::npos) << served;

  RemoveOrphanedSegments(segments);
  fs::remove_all(root);
}

}  // namespace
}  // namespace remps
