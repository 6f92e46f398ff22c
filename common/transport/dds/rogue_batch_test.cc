// A rogue participant joins a distributed run and floods the transition topic
// with malformed batches of every kind. Each kind must be rejected and counted
// by the learner (rejected_batches.txt), and none may enter a sample set: the
// run's results equal those of an in-process run. Every wait is bounded.

#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <memory>
#include <sstream>
#include <thread>

#include "common/transport/dds/conversions.h"
#include "common/transport/dds/dds_participant.h"
#include "common/transport/dds/remps_bus.h"
#include "common/transport/dds/transition_blocks.h"
#include "remps_topicsPubSubTypes.h"
#include "tests/run_files.h"
#include "tests/shm_cleanup.h"
#include "tests/test_domain.h"

namespace remps {
namespace {

using namespace std::chrono_literals;
using Clock = std::chrono::steady_clock;

// One malformed batch of the given kind, at the version the learner is at,
// under an actor id no actor of the run holds (but for the impersonation);
// kinds 7 and 8 are malformed on the wire only (Rogue, RogueBlock).
BatchMessage RogueMessage(int kind, const std::string& run_id, uint64_t version,
                          uint64_t sequence) {
  BatchMessage m{.run_id = run_id,
                 .actor_id = 40,
                 .policy_version = version,
                 .configuration_version = version,
                 .sequence_number = sequence,
                 .batch = TransitionBatch(2, 1, 4)};
  std::vector<double> s0{1, 0}, s1{0, 1}, a{0};
  double reward = 2;
  switch (kind) {
    case 0:
      m.run_id = "someone-else";
      break;
    case 1:
      m.policy_version = version + 7;
      break;  // future
    case 2:
      m.policy_version =
          version == 0 ? 0 : version - 1;  // stale (or unassigned)
      m.configuration_version = m.policy_version;
      break;
    case 3:
      reward = NAN;
      break;
    case 4:
      a = {5};
      break;  // out of range
    case 5:
      m.actor_id = 0;
      break;  // actor 0's id, from another participant
    case 6:
      m.actor_id = 99;
      m.sequence_number = 1000 + sequence;
      break;  // not whole
    default:
      break;
  }
  for (int i = 0; i < 4; ++i)
    m.batch.Append(s0, a, s1, reward, DoneFlag::kRunning, 0, -0.7);
  return m;
}

wire::TransitionBatch Rogue(int kind, const std::string& run_id,
                            uint64_t version, uint64_t sequence) {
  wire::TransitionBatch sample;
  ToWire(RogueMessage(kind, run_id, version, sequence), sample);
  if (kind == 7) sample.state_dim(3);  // arrays do not match the header
  if (kind == 8) sample.num_transitions(1u << 30);  // absurd size
  return sample;
}

// The same on the block wire: kind 8 is a block header beyond a block's
// arrays, kind 7 a block whose values do not match its rows.
void RogueBlock(int kind, const std::string& run_id, uint64_t version,
                uint64_t sequence, wire::TransitionBlock& block) {
  const BatchMessage m = RogueMessage(kind, run_id, version, sequence);
  EncodeBlock(m, {0, m.batch.size()}, 0, 1, block);
  if (kind == 7) block.num_values(block.num_values() + 1);
  if (kind == 8) block.num_transitions(1u << 30);
}

TEST(RogueBatchTest, RogueBatchesAreRejectedCountedAndNeverUsed) {
  const auto root = std::filesystem::temp_directory_path() /
                    ("remps_bad_input_test_" + std::to_string(::getpid()));
  std::filesystem::remove_all(root);
  std::filesystem::create_directories(root);
  const auto config = root / "config.txt";
  std::ofstream(config) << R"pb(
    name: "rogue"
    environment {
      chain {}
      initial_omega: 0.8
    }
    policy { chain { initial_theta: 0.2 } }
    algorithm { remps { epsilon: 0.01 projection: PROJECTION_STATIONARY } }
    transitions_per_iteration: 50000
    iterations: 16
    seed: 5
  )pb";
  const std::string remps = std::string(REMPS_BIN_DIR) + "/remps";
  const auto shm_before = SegmentsNow();
  ASSERT_EQ(std::system(("timeout 120 " + remps + " run " + config.string() +
                         " --actors 0 --out " + (root / "reference").string() +
                         " > /dev/null 2>&1")
                            .c_str()),
            0);
  const uint32_t domain = static_cast<uint32_t>(ReserveTestDomain());
  const std::string domain_text = std::to_string(domain);
  const pid_t launcher = fork();
  if (launcher == 0) {
    const std::string out = (root / "attacked").string();
    execl(remps.c_str(), remps.c_str(), "run", config.c_str(), "--out",
          out.c_str(), "--actors", "2", "--domain", domain_text.c_str(),
          static_cast<char*>(nullptr));
    _exit(127);
  }
  {
    auto rogue = DdsParticipant::Create(domain, REMPS_DDS_PROFILES,
                                        topics::kParticipantProfile);
    ASSERT_TRUE(rogue.has_value()) << rogue.error().message();
    auto parameters = (*rogue)->CreateReader<wire::ParameterUpdatePubSubType>(
        topics::kParameters, topics::kLatestProfile);
    auto batches = (*rogue)->CreateWriter<wire::TransitionBatchPubSubType>(
        topics::kTransitions, topics::kStreamProfile);
    // The run is on one machine without security: its actors send blocks,
    // and its learner reads both wires.
    auto blocks = (*rogue)->CreateWriter<wire::TransitionBlockPubSubType>(
        topics::kTransitionBlocks, topics::kBlockProfile);
    ASSERT_TRUE(parameters.has_value() && batches.has_value() &&
                blocks.has_value());
    auto block = std::make_unique<wire::TransitionBlock>();
    const auto deadline = Clock::now() + 120s;
    std::string run_id;
    uint64_t version = 0, sent = 0;
    int status = 0;
    while (Clock::now() < deadline &&
           waitpid(launcher, &status, WNOHANG) == 0 && sent < 5000) {
      wire::ParameterUpdate update;
      while ((*parameters)->Take(update)) {
        run_id = update.run_id();
        version = update.version();
      }
      if (run_id.empty()) {
        (*parameters)->WaitForData(20ms);
        continue;
      }
      // Absurd sizes come on the block wire only, so their count shows that
      // the learner counts what it refuses there; the other kinds come on
      // both wires in turn.
      const int kind = static_cast<int>(sent % 9);
      if (kind == 8 || (sent / 9) % 2 == 1) {
        RogueBlock(kind, run_id, version, sent, *block);
        (void)(*blocks)->Write(*block);
      } else {
        (void)(*batches)->Write(Rogue(kind, run_id, version, sent));
      }
      ++sent;
      std::this_thread::sleep_for(
          2ms);  // pacing the flood, not synchronisation
    }
    if (waitpid(launcher, &status, WNOHANG) == 0) {
      while (Clock::now() < deadline &&
             waitpid(launcher, &status, WNOHANG) == 0) {
        std::this_thread::sleep_for(20ms);
      }
    }
    if (!WIFEXITED(status)) {
      kill(launcher, SIGTERM);
      waitpid(launcher, &status, 0);
    }
    EXPECT_GT(sent, 0u) << "the rogue never saw the run";
  }
  EXPECT_EQ(MetricsWithoutTimes(root / "attacked" / "metrics.csv"),
            MetricsWithoutTimes(root / "reference" / "metrics.csv"));
  std::ifstream counts(root / "attacked" / "rejected_batches.txt");
  std::string text((std::istreambuf_iterator<char>(counts)),
                   std::istreambuf_iterator<char>());
  const auto count = [&text](const std::string& kind) {
    const size_t at = text.find(kind + ": ");
    return at == std::string::npos
               ? -1
               : std::stoi(text.substr(at + kind.size() + 2));
  };
  // Kinds whose defect does not depend on the version the rogue read.
  for (const char* kind : {"unknown run id", "wrong dimensions",
                           "future version", "absurd size", "impersonation"}) {
    EXPECT_GT(count(kind), 0) << kind << "\n" << text;
  }
  // NaN, out-of-range and broken-episode batches carry the version the rogue
  // last saw; when the learner has moved on by the time it reads them they are
  // rejected as stale instead (those checks themselves are unit-tested in
  // batch_validation_test).
  EXPECT_GT(count("non-finite values") + count("action out of range") +
                count("malformed episode") + count("stale version"),
            0)
      << text;
  RemoveOrphanedSegments(shm_before);
  std::filesystem::remove_all(root);
}

}  // namespace
}  // namespace remps
