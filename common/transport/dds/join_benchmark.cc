// How long a participant takes to join a running run: from creating its
// participant to holding the run's current parameters — discovery and, with
// DDS Security, authentication, access control and the key exchange — on
// shared memory and over UDP on loopback, unsecured and secured (the material
// of deploy/security/remps-security.sh, made once in a temporary directory).
// The join offset of secured roles (SecuredJoinOffset) comes on top and is
// left out: it is a wait, not work.

#include <benchmark/benchmark.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <optional>
#include <string>
#include <thread>

#include "common/transport/dds/conversions.h"
#include "common/transport/dds/dds_participant.h"
#include "common/transport/dds/remps_bus.h"
#include "remps_topicsPubSubTypes.h"

namespace remps {
namespace {

using namespace std::chrono_literals;
namespace fs = std::filesystem;

uint32_t JoinDomain() { return 100 + static_cast<uint32_t>(::getpid()) % 50; }

// The security material, made on first use and removed at exit; empty when
// the script failed.
class Material {
 public:
  Material()
      : dir_(fs::temp_directory_path() /
             ("remps_join_benchmark_" + std::to_string(::getpid()))) {
    fs::remove_all(dir_);
    const std::string command = std::string("bash ") + REMPS_SECURITY_SCRIPT +
                                " init " + dir_.string() +
                                " --actors 1 > /dev/null";
    if (std::system(command.c_str()) != 0) dir_.clear();
  }
  ~Material() {
    if (!dir_.empty()) fs::remove_all(dir_);
  }
  const fs::path& dir() const { return dir_; }

 private:
  fs::path dir_;
};

const fs::path& SecurityDir() {
  static const Material material;
  return material.dir();
}

std::optional<SecurityIdentity> Identity(bool secured,
                                         const std::string& identity) {
  if (!secured) return std::nullopt;
  return SecurityIdentity{.dir = SecurityDir(), .identity = identity};
}

// range(0): secured; range(1): 0 shared memory, 1 UDP on loopback.
void BM_JoinARunningRun(benchmark::State& state) {
  const bool secured = state.range(0) != 0;
  const std::string profile = state.range(1) ? "remps_udp" : "remps_shm";
  if (secured && SecurityDir().empty()) {
    state.SkipWithError(
        "remps-security.sh init failed (is openssl installed?)");
    return;
  }
  auto learner = DdsParticipant::Create(JoinDomain(), REMPS_DDS_PROFILES,
                                        profile, Identity(secured, "learner"));
  if (!learner) {
    state.SkipWithError(learner.error().message().c_str());
    return;
  }
  auto writer = (*learner)->CreateWriter<wire::ParameterUpdatePubSubType>(
      topics::kParameters, topics::kLatestProfile);
  if (!writer) {
    state.SkipWithError(writer.error().message().c_str());
    return;
  }
  wire::ParameterUpdate update;
  ToWire(ParameterMessage{.run_id = "join", .version = 1, .theta = {0.5}},
         update);
  if (!(*writer)->Write(update)) {
    state.SkipWithError("the learner could not publish its parameters");
    return;
  }
  for (auto _ : state) {
    const auto start = std::chrono::steady_clock::now();
    auto actor = DdsParticipant::Create(JoinDomain(), REMPS_DDS_PROFILES,
                                        profile, Identity(secured, "actor-0"));
    if (!actor) {
      state.SkipWithError(actor.error().message().c_str());
      return;
    }
    auto reader = (*actor)->CreateReader<wire::ParameterUpdatePubSubType>(
        topics::kParameters, topics::kLatestProfile);
    if (!reader) {
      state.SkipWithError(reader.error().message().c_str());
      return;
    }
    wire::ParameterUpdate received;
    bool joined = false;
    while (!joined && std::chrono::steady_clock::now() - start < 20s) {
      (*reader)->WaitForData(100ms);
      joined = (*reader)->Take(received);
    }
    if (!joined) {
      state.SkipWithError("the joining participant got no parameters in 20 s");
      return;
    }
    state.SetIterationTime(
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start)
            .count());
  }
}
BENCHMARK(BM_JoinARunningRun)
    ->ArgsProduct({{0, 1}, {0, 1}})
    ->ArgNames({"secured", "udp"})
    ->Iterations(10)
    ->UseManualTime()
    ->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace remps
