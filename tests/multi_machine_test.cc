// Several machines, emulated: the learner (with the discovery server), the
// configurator and two actors each in a network namespace of their own, joined
// by veth pairs to a bridge in a fifth namespace — all created and removed by
// this test, with addresses of its own, so that no traffic reaches any other
// network. They speak the UDP profile (remps_udp) and find each other through
// fast-discovery-server (ROS_DISCOVERY_SERVER); the run must complete and
// reproduce the in-process run exactly. The secured variant runs the same
// with DDS Security on and the switch dropping all multicast: every process
// announces itself by unicast to the learner's and the configurator's hosts
// (--peers), since Fast DDS 2.9 cannot secure a discovery server. Needs root
// (network namespaces), ip and fast-discovery-server; otherwise it is skipped,
// saying why.

#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "tests/run_files.h"
#include "tests/shm_cleanup.h"

namespace remps {
namespace {

using namespace std::chrono_literals;

constexpr char kDiscoveryServer[] = "/usr/bin/fast-discovery-server";

bool Sh(const std::string& command) {
  return std::system((command + " > /dev/null 2>&1").c_str()) == 0;
}

// The emulated machines: namespace names and addresses unique to this process.
class Network {
 public:
  Network() {
    const int pid = static_cast<int>(::getpid());
    prefix_ = "remps" + std::to_string(pid % 100000);
    subnet_ = "10.213." + std::to_string(pid % 250) + ".";
  }
  ~Network() {
    for (const std::string& ns : created_) Sh("ip netns del " + ns);
  }

  std::string Namespace(const std::string& host) const {
    return prefix_ + "-" + host;
  }
  std::string Address(int host) const {
    return subnet_ + std::to_string(host + 1);
  }

  // The switch namespace, then one namespace per host with a veth pair to it.
  // With `multicast` false the switch floods no multicast to any port (the
  // bridge's snooping off and every port's mcast_flood off), as on networks
  // that carry none.
  bool Create(const std::vector<std::string>& hosts, bool multicast = true) {
    const std::string sw = Namespace("sw");
    if (!Add(sw) ||
        !Sh("ip -n " + sw + " link add br0 type bridge mcast_snooping 0") ||
        !Sh("ip -n " + sw + " link set br0 up")) {
      return false;
    }
    for (size_t i = 0; i < hosts.size(); ++i) {
      const std::string ns = Namespace(hosts[i]),
                        port = "p" + std::to_string(i);
      if (!Add(ns) ||
          !Sh("ip -n " + ns + " link add eth0 type veth peer name " + port +
              " netns " + sw) ||
          !Sh("ip -n " + ns + " addr add " + Address(static_cast<int>(i)) +
              "/24 dev eth0") ||
          !Sh("ip -n " + ns + " link set eth0 up") ||
          !Sh("ip -n " + sw + " link set " + port + " master br0") ||
          !Sh("ip -n " + sw + " link set " + port + " up") ||
          (!multicast && !Sh("ip -n " + sw + " link set " + port +
                             " type bridge_slave mcast_flood off"))) {
        return false;
      }
    }
    return true;
  }

 private:
  bool Add(const std::string& ns) {
    if (!Sh("ip netns add " + ns)) return false;
    created_.push_back(ns);
    return Sh("ip -n " + ns + " link set lo up");
  }

  std::string prefix_, subnet_;
  std::vector<std::string> created_;
};

// Starts `argv` inside network namespace `ns` with `environment` added,
// output to `log`.
pid_t StartIn(const std::string& ns, const std::vector<std::string>& env,
              const std::vector<std::string>& argv,
              const std::filesystem::path& log) {
  std::vector<std::string> all = {"/usr/sbin/ip", "netns", "exec", ns,
                                  "/usr/bin/env"};
  all.insert(all.end(), env.begin(), env.end());
  all.insert(all.end(), argv.begin(), argv.end());
  const pid_t pid = fork();
  if (pid == 0) {
    const std::string redirect = log.string();
    if (!std::freopen(redirect.c_str(), "w", stdout) ||
        !std::freopen(redirect.c_str(), "a", stderr)) {
      _exit(126);
    }
    std::vector<char*> args;
    for (std::string& a : all) args.push_back(a.data());
    args.push_back(nullptr);
    execv(args[0], args.data());
    _exit(127);
  }
  return pid;
}

// How the emulated machines find each other.
enum class Discovery {
  kDiscoveryServer,   // unsecured, through fast-discovery-server
  kSecuredUnicast,    // DDS Security, --peers, no multicast on the network
};

// Runs the chain across four namespaces and checks that it reproduces the
// in-process run.
void RunAcrossNamespaces(Discovery discovery, const std::string& name) {
  const auto root = std::filesystem::temp_directory_path() /
                    ("remps_" + name + "_" + std::to_string(::getpid()));
  std::filesystem::remove_all(root);
  std::filesystem::create_directories(root);
  const auto config = WriteChainConfig(root / "config.txt", name, 4, 9);
  const std::string bin = REMPS_BIN_DIR;
  ASSERT_EQ(std::system(("timeout 120 " + bin + "/remps run " +
                         config.string() + " --actors 0 --out " +
                         (root / "reference").string() + " > /dev/null 2>&1")
                            .c_str()),
            0);
  const bool secured = discovery == Discovery::kSecuredUnicast;
  const auto security = root / "security";
  if (secured) {
    ASSERT_EQ(std::system(("timeout 60 " + bin + "/remps security init " +
                           security.string() + " --actors 2 > /dev/null")
                              .c_str()),
              0);
  }
  const auto segments = SegmentsNow();

  Network network;
  const std::vector<std::string> hosts = {"learner", "configurator", "actor0",
                                          "actor1"};
  ASSERT_TRUE(network.Create(hosts, /*multicast=*/!secured))
      << "could not create the namespaces";
  const std::string server = network.Address(0) + ":11811";
  const std::vector<std::string> client =
      secured ? std::vector<std::string>{}
              : std::vector<std::string>{"ROS_DISCOVERY_SERVER=" + server};
  const auto run = root / "run";
  std::vector<std::string> common = {"--config",   config.string(),
                                     "--run-id",   name,
                                     "--domain",   "7",
                                     "--profiles", REMPS_DDS_PROFILES,
                                     "--profile",  "remps_udp"};
  if (secured) {
    common.insert(common.end(),
                  {"--security", security.string(), "--peers",
                   network.Address(0) + "," + network.Address(1)});
  }
  const auto with = [&](const std::string& exe,
                        std::vector<std::string> extra) {
    std::vector<std::string> argv = {bin + "/" + exe};
    argv.insert(argv.end(), common.begin(), common.end());
    argv.insert(argv.end(), extra.begin(), extra.end());
    return argv;
  };
  std::vector<pid_t> helpers;
  if (!secured) {
    helpers.push_back(StartIn(
        network.Namespace("learner"), {},
        {kDiscoveryServer, "-i", "0", "-l", network.Address(0), "-p", "11811"},
        root / "discovery.log"));
  }
  helpers.push_back(
      StartIn(network.Namespace("configurator"), client,
              with("remps-configurator", {"--run-dir", run.string()}),
              root / "configurator.log"));
  for (int a = 0; a < 2; ++a) {
    helpers.push_back(
        StartIn(network.Namespace("actor" + std::to_string(a)), client,
                with("remps-actor", {"--actor-id", std::to_string(a)}),
                root / ("actor" + std::to_string(a) + ".log")));
  }
  const pid_t learner = StartIn(
      network.Namespace("learner"), client,
      with("remps-learner", {"--run-dir", run.string(), "--min-actors", "2"}),
      root / "learner.log");
  const int status = WaitForExit(learner, 120s);
  for (pid_t pid : helpers) kill(pid, SIGTERM);
  for (pid_t pid : helpers) WaitForExit(pid, 20s);
  RemoveOrphanedSegments(segments);

  ASSERT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0)
      << Read(root / "learner.log");
  EXPECT_EQ(MetricsWithoutTimes(run / "metrics.csv"),
            MetricsWithoutTimes(root / "reference" / "metrics.csv"));
  // Both actors, each on its own "machine", delivered samples.
  const std::string actors = Read(run / "actors.csv");
  EXPECT_NE(actors.find("\n3,0,1,"), std::string::npos) << actors;
  EXPECT_NE(actors.find("\n3,1,1,"), std::string::npos) << actors;
  if (secured) {
    EXPECT_NE(Read(run / "bus.txt").find("peers " + network.Address(0)),
              std::string::npos);
  }
  std::filesystem::remove_all(root);
}

bool CanEmulateMachines(std::string& why) {
  if (::geteuid() != 0) {
    why = "network namespaces need root";
    return false;
  }
  if (!std::filesystem::exists("/usr/sbin/ip") ||
      !std::filesystem::exists(kDiscoveryServer)) {
    why = std::string("needs ip (iproute2) and ") + kDiscoveryServer +
          " (fastdds-tools); deploy/install_deps.sh installs both";
    return false;
  }
  return true;
}

TEST(MultiMachineTest, ARunAcrossFourNamespacesOverUdpWithADiscoveryServer) {
  std::string why;
  if (!CanEmulateMachines(why)) GTEST_SKIP() << why;
  RunAcrossNamespaces(Discovery::kDiscoveryServer, "multi-machine");
}

TEST(MultiMachineTest, ASecuredRunAcrossNamespacesWithoutMulticast) {
  std::string why;
  if (!CanEmulateMachines(why)) GTEST_SKIP() << why;
  RunAcrossNamespaces(Discovery::kSecuredUnicast, "secured-multi-machine");
}

}  // namespace
}  // namespace remps
