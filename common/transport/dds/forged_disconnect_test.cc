// CVE-2023-50257 against a running run: Fast DDS 2.9.1 accepts an
// unauthenticated participant unregistration (an SPDP DATA(p[UD]) with status
// "disposed, unregistered"), even in a secured domain, and drops the
// participant it names. This test discovers the run's participants over UDP on
// loopback, then sends every one of them, for every other, a forged "it left"
// message built byte by byte, and checks that the learner dropped a
// participant (its log says so) and that the run then goes on: the dropped
// participant's next announcement (every second) brings it back. Unsecured and
// secured runs over the UDP profile. Traffic goes to 127.0.0.1 only; every
// wait is bounded; every process is stopped.

#include <arpa/inet.h>
#include <gtest/gtest.h>
#include <netinet/in.h>
#include <signal.h>
#include <sys/socket.h>
#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fastdds/dds/domain/DomainParticipant.hpp>
#include <fastdds/dds/domain/DomainParticipantFactory.hpp>
#include <fastdds/dds/domain/DomainParticipantListener.hpp>
#include <filesystem>
#include <map>
#include <mutex>
#include <set>
#include <vector>

#include "tests/run_files.h"
#include "tests/shm_cleanup.h"
#include "tests/test_domain.h"

namespace remps {
namespace {

using namespace std::chrono_literals;
namespace fs = std::filesystem;
namespace dds = eprosima::fastdds::dds;
using Prefix = std::array<uint8_t, 12>;

// The participants a plain (unsecured) participant hears announce themselves,
// with the UDP ports of their metatraffic unicast locators.
class Census final : public dds::DomainParticipantListener {
 public:
  void on_participant_discovery(
      dds::DomainParticipant*,
      eprosima::fastrtps::rtps::ParticipantDiscoveryInfo&& info) override {
    using Info = eprosima::fastrtps::rtps::ParticipantDiscoveryInfo;
    if (info.status != Info::DISCOVERED_PARTICIPANT) return;
    Prefix prefix;
    std::memcpy(prefix.data(), info.info.m_guid.guidPrefix.value, 12);
    std::set<uint16_t> ports;
    for (const auto& locator : info.info.metatraffic_locators.unicast) {
      if (locator.kind == LOCATOR_KIND_UDPv4)
        ports.insert(static_cast<uint16_t>(locator.port));
    }
    std::lock_guard lock(mutex_);
    ports_[prefix].insert(ports.begin(), ports.end());
  }
  std::map<Prefix, std::set<uint16_t>> Snapshot() const {
    std::lock_guard lock(mutex_);
    return ports_;
  }

 private:
  mutable std::mutex mutex_;
  std::map<Prefix, std::set<uint16_t>> ports_;
};

void Append(std::vector<uint8_t>& out, std::initializer_list<uint8_t> bytes) {
  out.insert(out.end(), bytes);
}

void AppendLittleEndian(std::vector<uint8_t>& out, uint32_t value) {
  for (int b = 0; b < 4; ++b)
    out.push_back(static_cast<uint8_t>(value >> 8 * b));
}

// An RTPS message of one DATA submessage from `sender`'s SPDP writer to the
// SPDP readers (RTPS 2.3, 8.3 and 9.4; little endian): `flags` besides E, the
// writer's sequence number, and what follows the submessage's fixed part
// (inline QoS, or a serialised payload).
std::vector<uint8_t> SpdpData(const Prefix& sender, uint8_t flags,
                              uint32_t sequence,
                              const std::vector<uint8_t>& body) {
  std::vector<uint8_t> m;
  Append(m,
         {'R', 'T', 'P', 'S', 2, 3, 0x01, 0x0f});   // protocol, version, vendor
  m.insert(m.end(), sender.begin(), sender.end());  // the claimed sender
  const uint16_t octets = static_cast<uint16_t>(20 + body.size());
  Append(m, {0x15, static_cast<uint8_t>(0x01 | flags),
             static_cast<uint8_t>(octets & 0xff),
             static_cast<uint8_t>(octets >> 8)});
  Append(m, {0, 0, 16, 0});             // extra flags, octets to inline QoS
  Append(m, {0x00, 0x01, 0x00, 0xc7});  // reader: SPDP participant reader
  Append(m, {0x00, 0x01, 0x00, 0xc2});  // writer: SPDP participant writer
  AppendLittleEndian(m, 0);             // sequence number, high and low
  AppendLittleEndian(m, sequence);
  m.insert(m.end(), body.begin(), body.end());
  return m;
}

// "The participant `victim` is disposed and unregistered", as from its own
// SPDP writer: inline QoS (flag Q), no payload, a sequence number above any
// announcement's.
std::vector<uint8_t> ForgedUnregistration(const Prefix& victim) {
  std::vector<uint8_t> qos;
  Append(qos, {0x70, 0x00, 16, 0});  // PID_KEY_HASH: the participant
  qos.insert(qos.end(), victim.begin(), victim.end());
  Append(qos, {0x00, 0x00, 0x01, 0xc1});
  Append(qos, {0x71, 0x00, 4, 0, 0, 0, 0, 0x03});  // PID_STATUS_INFO: D | U
  Append(qos, {0x01, 0x00, 0, 0});                 // PID_SENTINEL
  return SpdpData(victim, 0x02, 1'000'000, qos);
}

// A prefix as Fast DDS prints it: "01.0f.78.fd.…".
std::string Dotted(const Prefix& prefix) {
  std::string text;
  char byte[4];
  for (size_t i = 0; i < prefix.size(); ++i) {
    std::snprintf(byte, sizeof byte, i == 0 ? "%02x" : ".%02x", prefix[i]);
    text += byte;
  }
  return text;
}

// An SPDP announcement (flag D: a payload) of a participant `sender` whose
// identity token claims `count` properties (CVE-2025-62599: the reader sizes
// the sequence from the claim before reading any of it).
std::vector<uint8_t> ForgedTokenAnnouncement(const Prefix& sender,
                                             uint32_t count) {
  std::vector<uint8_t> payload;
  Append(payload, {0x00, 0x03, 0x00, 0x00});  // PL_CDR_LE
  Append(payload, {0x50, 0x00, 16, 0});       // PID_PARTICIPANT_GUID
  payload.insert(payload.end(), sender.begin(), sender.end());
  Append(payload, {0x00, 0x00, 0x01, 0xc1});
  // PID_IDENTITY_TOKEN: class id "DDS:Auth:PKI-DH:1.0", then the count.
  const std::string class_id = "DDS:Auth:PKI-DH:1.0";
  const uint32_t id_length = class_id.size() + 1;  // with its NUL
  const uint32_t padded = (id_length + 3) / 4 * 4;
  const uint16_t parameter = static_cast<uint16_t>(4 + padded + 4 + 8);
  Append(payload, {0x01, 0x10, static_cast<uint8_t>(parameter & 0xff),
                   static_cast<uint8_t>(parameter >> 8)});
  AppendLittleEndian(payload, id_length);
  payload.insert(payload.end(), class_id.begin(), class_id.end());
  payload.resize(payload.size() + (padded - class_id.size()), 0);
  AppendLittleEndian(payload, count);
  payload.resize(payload.size() + 8, 0);
  Append(payload, {0x01, 0x00, 0, 0});  // PID_SENTINEL
  return SpdpData(sender, 0x04, 1, payload);
}

// A run on the UDP profile (secured or not, the test's parameter) and a
// plain participant on its domain that hears its participants.
class ForgedDisconnectTest : public ::testing::TestWithParam<bool> {
 protected:
  void SetUp() override {
    root_ = fs::temp_directory_path() /
            ("remps_forged_disconnect_" + std::to_string(::getpid()));
    fs::remove_all(root_);
    fs::create_directories(root_);
    shm_before_ = SegmentsNow();
  }
  void TearDown() override {
    if (launcher_ > 0) {
      kill(launcher_, SIGINT);
      EXPECT_TRUE(WIFEXITED(WaitForExit(launcher_, 60s))) << Log();
    }
    if (observer_ != nullptr) Factory()->delete_participant(observer_);
    RemoveOrphanedSegments(shm_before_);
    fs::remove_all(root_);
  }

  static dds::DomainParticipantFactory* Factory() {
    return dds::DomainParticipantFactory::get_instance();
  }
  std::string Log() const { return Read(root_ / "run.log"); }
  size_t Iterations() const { return Rows(root_ / "run" / "metrics.csv"); }

  // Starts the run (long enough to outlast the test; stopped at the end) and
  // returns its participants once it has iterated and all three were heard.
  std::map<Prefix, std::set<uint16_t>> StartRunAndHearIt() {
    const std::string bin = REMPS_BIN_DIR;
    const auto config =
        WriteChainConfig(root_ / "config.txt", "forged", 100000, 6);
    const std::string domain = std::to_string(ReserveTestDomain());
    std::vector<std::string> argv = {bin + "/remps",
                                     "run",
                                     config.string(),
                                     "--out",
                                     (root_ / "run").string(),
                                     "--actors",
                                     "1",
                                     "--profile",
                                     "remps_udp",
                                     "--domain",
                                     domain};
    if (GetParam()) {
      EXPECT_EQ(
          std::system((bin + "/remps security init " +
                       (root_ / "sec").string() + " --actors 1 > /dev/null")
                          .c_str()),
          0);
      argv.insert(argv.end(), {"--security", (root_ / "sec").string()});
    }
    launcher_ = StartLogged(argv, root_ / "run.log");
    EXPECT_TRUE(WaitFor([&] { return Iterations() >= 4; }, 120s)) << Log();
    EXPECT_EQ(Factory()->load_XML_profiles_file(REMPS_DDS_PROFILES),
              eprosima::fastrtps::types::ReturnCode_t::RETCODE_OK);
    observer_ = Factory()->create_participant_with_profile(
        static_cast<dds::DomainId_t>(std::stoi(domain)), "remps_udp", &census_,
        dds::StatusMask::none());
    EXPECT_NE(observer_, nullptr);
    EXPECT_TRUE(WaitFor([&] { return census_.Snapshot().size() >= 3; }, 60s))
        << census_.Snapshot().size() << " participants heard";
    return census_.Snapshot();
  }

  // Sends `message` to every metatraffic port of `target`, on loopback.
  static size_t SendTo(const std::set<uint16_t>& ports,
                       const std::vector<uint8_t>& message) {
    const int socket_fd = socket(AF_INET, SOCK_DGRAM, 0);
    size_t sent = 0;
    for (const uint16_t port : ports) {
      sockaddr_in to{};
      to.sin_family = AF_INET;
      to.sin_port = htons(port);
      to.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
      if (sendto(socket_fd, message.data(), message.size(), 0,
                 reinterpret_cast<const sockaddr*>(&to), sizeof to) > 0)
        ++sent;
    }
    close(socket_fd);
    return sent;
  }

  // Whether the run goes on: 20 more iterations within a bound.
  bool GoesOn() const {
    const size_t then = Iterations();
    return WaitFor([&] { return Iterations() >= then + 20; }, 90s);
  }

  fs::path root_;
  std::set<std::string> shm_before_;
  pid_t launcher_ = -1;
  Census census_;
  dds::DomainParticipant* observer_ = nullptr;
};

TEST_P(ForgedDisconnectTest, TheRunGoesOnAfterItsParticipantsAreToldEachLeft) {
  const auto participants = StartRunAndHearIt();
  size_t sent = 0;
  for (const auto& [target, ports] : participants) {
    for (const auto& [victim, unused] : participants) {
      if (victim != target) sent += SendTo(ports, ForgedUnregistration(victim));
    }
  }
  EXPECT_GT(sent, 0u);
  // The learner dropped one of the run's participants (the observer, still
  // there, is not one of them), and the run went on afterwards.
  EXPECT_TRUE(WaitFor(
      [&] {
        const std::string log = Log();
        for (const auto& [victim, unused] : participants) {
          if (log.find("participant " + Dotted(victim) +
                       " said it left the domain") != std::string::npos)
            return true;
        }
        return false;
      },
      30s))
      << Log();
  EXPECT_TRUE(GoesOn()) << Log();
}

// CVE-2025-62599: an announcement whose identity token claims 2^30
// properties. Fast DDS 2.9.1 fails to allocate them, catches the bad_alloc
// and drops the announcement; the run's processes go on.
TEST_P(ForgedDisconnectTest, AnAbsurdTokenLeavesTheRunRunning) {
  const auto participants = StartRunAndHearIt();
  const Prefix stranger = {0x01, 0x0f, 0x42, 0x42, 0x42, 0x42,
                           0x42, 0x42, 0x01, 0x02, 0x03, 0x04};
  size_t sent = 0;
  for (const auto& [target, ports] : participants)
    sent += SendTo(ports, ForgedTokenAnnouncement(stranger, 1u << 30));
  EXPECT_GT(sent, 0u);
  // Read, and refused (Fast DDS says so on stderr), …
  EXPECT_TRUE(WaitFor(
      [&] { return Log().find("bad_alloc caught") != std::string::npos; }, 30s))
      << Log();
  // … and nobody went down.
  EXPECT_TRUE(GoesOn()) << Log();
}

INSTANTIATE_TEST_SUITE_P(Runs, ForgedDisconnectTest, ::testing::Bool(),
                         [](const auto& info) {
                           return info.param ? "Secured" : "Unsecured";
                         });

}  // namespace
}  // namespace remps
