// What the transport costs the learner: cart-pole transition batches from N
// writer participants (the actors' side: conversion to the wire type and a
// write) to one reader (the learner's side: take, conversion back, validation)
// over the shared-memory profile, as fast as the writers can push them. Every
// participant lives in this process, but intraprocess delivery is off in the
// profile, so every sample is serialised and crosses shared memory.
// Reported in docs/performance.md.

#include <benchmark/benchmark.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <functional>
#include <optional>
#include <thread>
#include <vector>

#include "common/base/check.h"
#include "common/cmdp/cartpole.h"
#include "common/policy/linear_softmax_policy.h"
#include "common/rollout/rollout.h"
#include "common/transport/batch_validation.h"
#include "common/transport/dds/conversions.h"
#include "common/transport/dds/dds_bus.h"
#include "common/transport/dds/dds_participant.h"
#include "common/transport/dds/remps_bus.h"
#include "remps_topicsPubSubTypes.h"

namespace remps {
namespace {

using namespace std::chrono_literals;

constexpr size_t kTransitionsPerIteration = 100'000;

uint32_t BenchDomain() { return 150 + static_cast<uint32_t>(::getpid()) % 50; }

// A real cart-pole batch of about `transitions` transitions, in whole
// episodes, from the thesis's uniform start policy.
BatchMessage CartPoleBatch(uint32_t actor_id, size_t transitions) {
  auto env = *CartPoleCmdp::Create({});
  (void)env->Configure(std::vector<double>{8.0});
  const size_t longest = static_cast<size_t>(env->spec().max_episode_steps);
  RolloutWorker worker = *RolloutWorker::Create(
      std::move(env), *LinearSoftmaxPolicy::Create(4, 2));
  BatchMessage message{.run_id = "bench",
                       .actor_id = actor_id,
                       .batch = TransitionBatch(4, 1, transitions + longest)};
  for (uint64_t e = 0; message.batch.size() < transitions; ++e)
    REMPS_CHECK(
        worker.RunEpisode(EpisodeSeed(7, e), e, message.batch).has_value());
  return message;
}

void BM_BatchToWire(benchmark::State& state) {
  const BatchMessage message = CartPoleBatch(0, 2000);
  wire::TransitionBatch sample;
  for (auto _ : state) {
    ToWire(message, sample);
    benchmark::DoNotOptimize(sample.s().data());
  }
  state.SetItemsProcessed(state.iterations() * message.batch.size());
}
BENCHMARK(BM_BatchToWire);

void BM_BatchFromWireAndValidate(benchmark::State& state) {
  const BatchMessage message = CartPoleBatch(0, 2000);
  wire::TransitionBatch sample;
  ToWire(message, sample);
  const EnvSpec spec = (*CartPoleCmdp::Create({}))->spec();
  const BatchExpectation expected{
      .run_id = "bench", .max_transitions = 1u << 20, .spec = &spec};
  for (auto _ : state) {
    auto received = FromWire(sample);
    const BatchVerdict verdict = ValidateBatch(*received, expected, {});
    benchmark::DoNotOptimize(verdict.accepted);
  }
  state.SetItemsProcessed(state.iterations() * message.batch.size());
}
BENCHMARK(BM_BatchFromWireAndValidate);

// Sends bursts of `share` transitions in batches of about `batch_size`, one
// burst per increment of `generation`, until `stop`: an actor's part of an
// iteration.
// `ready` counts the writers matched with the reader: a burst written before
// matching would not reach it.
void WriteBursts(uint32_t actor_id, size_t batch_size, size_t share,
                 const std::atomic<uint64_t>& generation,
                 const std::atomic<bool>& stop, std::atomic<int>& ready) {
  auto bus = DdsParticipant::Create(BenchDomain(), REMPS_DDS_PROFILES,
                                    topics::kParticipantProfile);
  if (!bus) return;
  auto writer = (*bus)->CreateWriter<wire::TransitionBatchPubSubType>(
      topics::kTransitions, topics::kStreamProfile);
  if (!writer) return;
  const auto deadline = std::chrono::steady_clock::now() + 10s;
  while ((*writer)->matched_readers() == 0 &&
         std::chrono::steady_clock::now() < deadline && !stop)
    std::this_thread::sleep_for(5ms);  // polling a matching status, bounded
  if ((*writer)->matched_readers() == 0) return;
  ++ready;
  BatchMessage message = CartPoleBatch(actor_id, batch_size);
  wire::TransitionBatch sample;
  uint64_t done = 0;
  while (!stop) {
    if (generation.load() == done) {
      generation.wait(done);
      continue;
    }
    done = generation.load();
    for (size_t sent = 0; sent < share && !stop; sent += message.batch.size()) {
      ToWire(message, sample);
      while (!stop && !(*writer)->Write(sample)) {
      }
      ++message.sequence_number;
    }
  }
}

// Takes what arrived: the number of transitions accepted, 0 for a rejected
// batch, nothing when no sample is waiting.
using TakeOne = std::function<std::optional<size_t>()>;

// One iteration = one burst: each of `writers` writers sends its share of
// 100 000 cart-pole transitions and the reader takes, converts and validates
// all of them — the learner's side of collecting one iteration, with the
// simulation left out. `wait` blocks (bounded) for data.
void RunIngest(benchmark::State& state, const TakeOne& take,
               const std::function<void()>& wait) {
  const int writers = static_cast<int>(state.range(0));
  const size_t batch_size = static_cast<size_t>(state.range(1));
  std::atomic<bool> stop = false;
  std::atomic<uint64_t> generation = 0;
  std::atomic<int> ready = 0;
  std::vector<std::thread> threads;
  for (int w = 0; w < writers; ++w) {
    threads.emplace_back(WriteBursts, static_cast<uint32_t>(w), batch_size,
                         kTransitionsPerIteration / writers,
                         std::cref(generation), std::cref(stop),
                         std::ref(ready));
  }
  const auto finish = [&] {
    stop = true;
    generation.fetch_add(1);
    generation.notify_all();
    for (std::thread& t : threads) t.join();
  };
  const auto matched_by = std::chrono::steady_clock::now() + 15s;
  while (ready.load() < writers && std::chrono::steady_clock::now() < matched_by)
    std::this_thread::sleep_for(5ms);  // polling the writers' count, bounded
  if (ready.load() < writers) {
    finish();
    state.SkipWithError("the writers did not match the reader within 15 s");
    return;
  }
  size_t rejected = 0, carried = 0;
  // Receives until `needed` transitions came (the surplus of a burst's last
  // batches counts towards the next burst); false if none came for 10 s.
  auto receive = [&](size_t needed) {
    size_t received = carried;
    auto last_data = std::chrono::steady_clock::now();
    while (received < needed) {
      const std::optional<size_t> taken = take();
      if (!taken) {
        if (std::chrono::steady_clock::now() - last_data > 10s) return false;
        wait();
        continue;
      }
      last_data = std::chrono::steady_clock::now();
      if (*taken == 0) ++rejected;
      received += *taken;
    }
    carried = received - needed;
    return true;
  };
  // A first, untimed burst covers discovery and matching.
  generation.fetch_add(1);
  generation.notify_all();
  if (!receive(kTransitionsPerIteration)) {
    finish();
    state.SkipWithError("no batch arrived for 10 s");
    return;
  }
  for (auto _ : state) {
    generation.fetch_add(1);
    generation.notify_all();
    if (!receive(kTransitionsPerIteration)) {
      state.SkipWithError("no batch arrived for 10 s");
      break;
    }
  }
  finish();
  state.SetItemsProcessed(state.iterations() * kTransitionsPerIteration);
  state.counters["rejected"] = static_cast<double>(rejected);
}

// The reader is a bare DDS reader: take, FromWire, ValidateBatch.
void BM_IngestOverSharedMemory(benchmark::State& state) {
  auto participant = DdsParticipant::Create(
      BenchDomain(), REMPS_DDS_PROFILES, topics::kParticipantProfile);
  if (!participant) {
    state.SkipWithError(participant.error().message().c_str());
    return;
  }
  auto reader = (*participant)
                    ->CreateReader<wire::TransitionBatchPubSubType>(
                        topics::kTransitions, topics::kStreamProfile);
  if (!reader) {
    state.SkipWithError(reader.error().message().c_str());
    return;
  }
  const EnvSpec spec = (*CartPoleCmdp::Create({}))->spec();
  const BatchExpectation expected{
      .run_id = "bench", .max_transitions = 1u << 20, .spec = &spec};
  std::map<uint32_t, uint64_t> last_sequence;
  wire::TransitionBatch sample;
  RunIngest(
      state,
      [&]() -> std::optional<size_t> {
        if (!(*reader)->Take(sample)) return std::nullopt;
        auto message = FromWire(sample);
        if (!message ||
            !ValidateBatch(*message, expected, last_sequence).accepted)
          return 0;
        last_sequence[message->actor_id] = message->sequence_number;
        return message->batch.size();
      },
      [&] { (*reader)->WaitForData(100ms); });
}

// The learner's path: the bus's batch subscriber (its arrays moved, not
// copied, and recycled), ValidateBatch.
void BM_IngestOverTheBus(benchmark::State& state) {
  auto bus = ConnectDdsBus({.domain_id = BenchDomain(),
                            .profiles = REMPS_DDS_PROFILES});
  if (!bus) {
    state.SkipWithError(bus.error().message().c_str());
    return;
  }
  auto batches = (*bus)->SubscribeBatches();
  if (!batches) {
    state.SkipWithError(batches.error().message().c_str());
    return;
  }
  const EnvSpec spec = (*CartPoleCmdp::Create({}))->spec();
  const BatchExpectation expected{
      .run_id = "bench", .max_transitions = 1u << 20, .spec = &spec};
  std::map<uint32_t, uint64_t> last_sequence;
  RunIngest(
      state,
      [&]() -> std::optional<size_t> {
        auto delivery = (*batches)->Take();
        if (!delivery) return std::nullopt;
        if (!delivery->message ||
            !ValidateBatch(*delivery->message, expected, last_sequence)
                 .accepted)
          return 0;
        last_sequence[delivery->message->actor_id] =
            delivery->message->sequence_number;
        const size_t n = delivery->message->batch.size();
        (*batches)->Recycle(std::move(*delivery->message));
        return n;
      },
      [&] { (*batches)->WaitForData(100ms); });
}
BENCHMARK(BM_IngestOverTheBus)
    ->ArgNames({"writers", "batch"})
    ->Args({1, 2000})
    ->Args({2, 2000})
    ->Args({2, 10000})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

BENCHMARK(BM_IngestOverSharedMemory)
    ->ArgNames({"writers", "batch"})
    ->Args({1, 2000})
    ->Args({2, 2000})
    ->Args({2, 10000})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

}  // namespace
}  // namespace remps
