#include "common/cli/bus_file.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>

#include "common/cli/command_line.h"

namespace remps {
namespace {

namespace fs = std::filesystem;

class BusFileTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("remps_bus_file_test_" + std::to_string(::getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  fs::path dir_;
};

TEST_F(BusFileTest, EverythingARunMeetsByRoundTrips) {
  const BusAddress written{.domain_id = 42,
                           .profiles = "/opt/remps/profiles.xml",
                           .participant_profile = "remps_udp",
                           .run_id = "r1",
                           .security_dir = "/etc/remps/sec",
                           .peers = {"10.0.0.1", "head-node"},
                           .discovery_server = "10.0.0.1:11811"};
  ASSERT_TRUE(WriteBusFile(dir_, written).has_value());
  const auto read = ReadBusFile(dir_);
  ASSERT_TRUE(read.has_value()) << read.error().message();
  EXPECT_EQ(read->domain_id, 42u);
  EXPECT_EQ(read->profiles, written.profiles);
  EXPECT_EQ(read->participant_profile, "remps_udp");
  EXPECT_EQ(read->run_id, "r1");
  EXPECT_EQ(read->security_dir, written.security_dir);
  EXPECT_EQ(read->peers, written.peers);
  EXPECT_EQ(read->discovery_server, "10.0.0.1:11811");
}

TEST_F(BusFileTest, AnUnsecuredLocalRunHasNoPeersOrServer) {
  ASSERT_TRUE(WriteBusFile(dir_, {.domain_id = 3,
                                  .profiles = "/p.xml",
                                  .participant_profile = "remps_shm",
                                  .run_id = "local"})
                  .has_value());
  const auto read = ReadBusFile(dir_);
  ASSERT_TRUE(read.has_value());
  EXPECT_TRUE(read->peers.empty());
  EXPECT_TRUE(read->discovery_server.empty());
  EXPECT_TRUE(read->security_dir.empty());
}

TEST_F(BusFileTest, AMissingOrDamagedFileIsRefusedByName) {
  const auto missing = ReadBusFile(dir_);
  ASSERT_FALSE(missing.has_value());
  EXPECT_NE(missing.error().message().find("bus.txt"), std::string::npos);
  std::ofstream(dir_ / "bus.txt")
      << "domain 999\nprofiles /p.xml\n"
      << "participant_profile remps_shm\nrun_id r\n";
  const auto bad = ReadBusFile(dir_);
  ASSERT_FALSE(bad.has_value());
  EXPECT_NE(bad.error().message().find("bad domain '999'"), std::string::npos);
  std::ofstream(dir_ / "bus.txt")
      << "domain 9\nprofiles /p.xml\nparticipant_profile remps_udp\n"
      << "run_id r\ndiscovery_server abc:99999\n";
  const auto server = ReadBusFile(dir_);
  ASSERT_FALSE(server.has_value());
  EXPECT_NE(
      server.error().message().find("discovery_server: expected IPv4:PORT"),
      std::string::npos)
      << server.error().message();
  EXPECT_EQ(DiscoveryServerProblem("10.0.0.1:11811"), "");
  EXPECT_NE(DiscoveryServerProblem("10.0.0.1:0"), "");
  EXPECT_NE(DiscoveryServerProblem("300.0.0.1:11811"), "");
  // A directory is not the bus file.
  std::filesystem::remove(dir_ / "bus.txt");
  std::filesystem::create_directory(dir_ / "bus.txt");
  const auto directory = ReadBusFile(dir_);
  ASSERT_FALSE(directory.has_value());
  EXPECT_NE(directory.error().message().find("is a directory"),
            std::string::npos);
}

TEST_F(BusFileTest, TheDiscoveryServerComesFromTheFlagOrTheEnvironment) {
  BusFlags flags{.domain = 5, .profiles = "p.xml"};
  ::setenv("ROS_DISCOVERY_SERVER", "10.1.1.1:11811", 1);
  EXPECT_EQ(BusAddressOf(flags, "r").discovery_server, "10.1.1.1:11811");
  flags.discovery_server = "10.2.2.2:11900";
  EXPECT_EQ(BusAddressOf(flags, "r").discovery_server, "10.2.2.2:11900");
  ::unsetenv("ROS_DISCOVERY_SERVER");
  EXPECT_TRUE(BusAddressOf({}, "r").discovery_server.empty());
  EXPECT_TRUE(BusAddressOf(flags, "r").profiles.is_absolute());
}

}  // namespace
}  // namespace remps
