// What the transport costs the learner: cart-pole transition batches from N
// writer participants in a child process (the actors' side: the publish) to
// one reader in this one (the learner's side: take, conversion back,
// validation) over the shared-memory profile, on the sequence wire or the
// block wire (data-sharing), as fast as the writers can push them.
// Reported in docs/performance.md.

#include <benchmark/benchmark.h>
#include <poll.h>
#include <signal.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <cstdlib>
#include <functional>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "common/base/check.h"
#include "common/cmdp/cartpole.h"
#include "common/policy/linear_softmax_policy.h"
#include "common/rollout/rollout.h"
#include "common/transport/batch_validation.h"
#include "common/transport/dds/addressee_filter.h"
#include "common/transport/dds/conversions.h"
#include "common/transport/dds/dds_bus.h"
#include "common/transport/dds/dds_participant.h"
#include "common/transport/dds/remps_bus.h"
#include "remps_topicsPubSubTypes.h"

namespace remps {
namespace {

using namespace std::chrono_literals;

constexpr size_t kTransitionsPerIteration = 100'000;

// The benchmark process's domain; its writers' process gets it passed down.
uint32_t bench_domain = 150 + static_cast<uint32_t>(::getpid()) % 50;
uint32_t BenchDomain() { return bench_domain; }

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

// What the learner's assignment writer spends per actor process and
// assignment: the content filter reads the actor id of the serialised sample
// (addressee_filter.h) and the writer sends to one reader.
void BM_AddresseeFilterOfAnAssignment(benchmark::State& state) {
  std::vector<uint64_t> episodes(32);
  for (size_t k = 0; k < episodes.size(); ++k) episodes[k] = 1000 + k;
  wire::WorkAssignment sample;
  ToWire(AssignmentMessage{.run_id = "a-run-of-typical-length-1234",
                           .actor_id = 17,
                           .sequence_number = 99,
                           .episode_ids = episodes},
         sample);
  wire::WorkAssignmentPubSubType type;
  eprosima::fastrtps::rtps::SerializedPayload_t payload(
      type.getSerializedSizeProvider(&sample)());
  REMPS_CHECK(type.serialize(&sample, &payload));
  for (auto _ : state) {
    benchmark::DoNotOptimize(
        AddresseeOfSerializedAssignment(payload.data, payload.length));
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_AddresseeFilterOfAnAssignment);

// The writers live in a child process, as actors do: the reader's process
// then holds only the learner's side, and its CPU time (getrusage, every
// thread: the DDS receive and data-sharing threads included) is the
// learner's cost of ingest. Parent and child talk over two pipes: the parent
// sends its participant id, the child answers once every writer reaches it,
// then each byte the parent sends is one burst; end of file stops the child.
constexpr char kWritersChild[] = "--writers-child";

struct WriterProcess {
  pid_t pid = -1;
  int to_child = -1;
  int from_child = -1;
};

// In the child: `writers` threads, each with its own bus, each sending
// bursts of `share` transitions in batches of about `batch_size`.
[[noreturn]] void RunWriters(int writers, size_t batch_size, bool blocks,
                             int commands, int answers) {
  ParticipantId learner{};
  if (::read(commands, learner.data(), learner.size()) !=
      static_cast<ssize_t>(learner.size()))
    ::_exit(2);
  std::atomic<uint64_t> generation = 0;
  std::atomic<bool> stop = false;
  std::atomic<int> ready = 0, failed = 0;
  std::vector<std::thread> threads;
  for (int w = 0; w < writers; ++w) {
    threads.emplace_back([&, w] {
      auto bus = ConnectDdsBus({.domain_id = BenchDomain(),
                                .profiles = REMPS_DDS_PROFILES,
                                .block_batches = blocks});
      if (!bus) return void(++failed);
      auto publisher = (*bus)->PublishBatches();
      if (!publisher) return void(++failed);
      const auto deadline = std::chrono::steady_clock::now() + 15s;
      while (!(*publisher)->Reaches(learner) &&
             std::chrono::steady_clock::now() < deadline)
        std::this_thread::sleep_for(5ms);  // polling the match, bounded
      if (!(*publisher)->Reaches(learner)) return void(++failed);
      BatchMessage message =
          CartPoleBatch(static_cast<uint32_t>(w), batch_size);
      ++ready;
      const size_t share = kTransitionsPerIteration / writers;
      uint64_t done = 0;
      while (!stop) {
        if (generation.load() == done) {
          generation.wait(done);
          continue;
        }
        done = generation.load();
        for (size_t sent = 0; sent < share && !stop;
             sent += message.batch.size()) {
          while (!stop && !(*publisher)->Publish(message)) {
          }
          ++message.sequence_number;
        }
      }
    });
  }
  while (ready.load() + failed.load() < writers)
    std::this_thread::sleep_for(5ms);  // the threads bound their own waits
  const char answer = failed.load() == 0 ? 'y' : 'n';
  (void)::write(answers, &answer, 1);
  char burst;
  while (::read(commands, &burst, 1) == 1) {
    generation.fetch_add(1);
    generation.notify_all();
  }
  stop = true;
  generation.fetch_add(1);
  generation.notify_all();
  for (std::thread& t : threads) t.join();
  ::_exit(0);
}

std::optional<WriterProcess> StartWriters(int writers, size_t batch_size,
                                          bool blocks) {
  int down[2], up[2];
  if (::pipe(down) != 0) return std::nullopt;
  if (::pipe(up) != 0) return std::nullopt;
  const pid_t pid = ::fork();
  if (pid < 0) return std::nullopt;
  if (pid == 0) {
    // A fresh image: Fast DDS's threads of this process do not survive a
    // fork, its singletons would.
    ::close(down[1]);
    ::close(up[0]);
    const std::string args[] = {
        std::to_string(BenchDomain()), std::to_string(writers),
        std::to_string(batch_size),    blocks ? "1" : "0",
        std::to_string(down[0]),       std::to_string(up[1])};
    ::execl("/proc/self/exe", "transport_benchmark", kWritersChild,
            args[0].c_str(), args[1].c_str(), args[2].c_str(), args[3].c_str(),
            args[4].c_str(), args[5].c_str(), static_cast<char*>(nullptr));
    ::_exit(127);
  }
  ::close(down[0]);
  ::close(up[1]);
  return WriterProcess{.pid = pid, .to_child = down[1], .from_child = up[0]};
}

// Closes the child's command pipe and reaps it; kills it if it has not
// exited within 10 s.
void StopWriters(WriterProcess& child) {
  ::close(child.to_child);
  const auto deadline = std::chrono::steady_clock::now() + 10s;
  int status = 0;
  while (::waitpid(child.pid, &status, WNOHANG) == 0) {
    if (std::chrono::steady_clock::now() > deadline) {
      ::kill(child.pid, SIGKILL);
      ::waitpid(child.pid, &status, 0);
      break;
    }
    std::this_thread::sleep_for(5ms);  // polling the child's exit, bounded
  }
  ::close(child.from_child);
}

// Whether the child answered 'y' within 20 s.
bool WritersReady(const WriterProcess& child) {
  pollfd fd{.fd = child.from_child, .events = POLLIN};
  char answer = 0;
  return ::poll(&fd, 1, 20'000) == 1 &&
         ::read(child.from_child, &answer, 1) == 1 && answer == 'y';
}

// This process's CPU seconds so far: in user space and in the kernel.
struct CpuSeconds {
  double user = 0, system = 0;
};
CpuSeconds ProcessCpuSeconds() {
  rusage usage{};
  ::getrusage(RUSAGE_SELF, &usage);
  return {.user = usage.ru_utime.tv_sec + 1e-6 * usage.ru_utime.tv_usec,
          .system = usage.ru_stime.tv_sec + 1e-6 * usage.ru_stime.tv_usec};
}

// Takes what arrived: the number of transitions accepted, 0 for a rejected
// batch, nothing when no sample is waiting.
using TakeOne = std::function<std::optional<size_t>()>;

// One iteration = one burst: each of `writers` writers sends its share of
// 100 000 cart-pole transitions and the reader takes, converts and validates
// all of them — the learner's side of collecting one iteration, with the
// simulation left out. `wait` blocks (bounded) for data. Reports the reader
// process's CPU per transition (`learner_ns`, of which `kernel_ns` in the
// kernel).
void RunIngest(benchmark::State& state, WriterProcess& child,
               const ParticipantId& reader_id, const TakeOne& take,
               const std::function<void()>& wait) {
  (void)::write(child.to_child, reader_id.data(), reader_id.size());
  if (!WritersReady(child)) {
    StopWriters(child);
    state.SkipWithError("the writers did not reach the reader within 20 s");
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
  const char burst = 'b';
  // A first, untimed burst warms both ends up.
  (void)::write(child.to_child, &burst, 1);
  if (!receive(kTransitionsPerIteration)) {
    StopWriters(child);
    state.SkipWithError("no batch arrived for 10 s");
    return;
  }
  const CpuSeconds cpu_before = ProcessCpuSeconds();
  for (auto _ : state) {
    (void)::write(child.to_child, &burst, 1);
    if (!receive(kTransitionsPerIteration)) {
      state.SkipWithError("no batch arrived for 10 s");
      break;
    }
  }
  const CpuSeconds cpu_after = ProcessCpuSeconds();
  StopWriters(child);
  const double transitions =
      static_cast<double>(state.iterations()) * kTransitionsPerIteration;
  state.SetItemsProcessed(state.iterations() * kTransitionsPerIteration);
  state.counters["rejected"] = static_cast<double>(rejected);
  // The learner's CPU per transition; of it, the kernel's share (on a
  // virtual machine mostly the wake-ups of the threads that wait for data).
  const double user = cpu_after.user - cpu_before.user,
               system = cpu_after.system - cpu_before.system;
  state.counters["learner_ns"] =
      transitions > 0 ? 1e9 * (user + system) / transitions : 0;
  state.counters["kernel_ns"] =
      transitions > 0 ? 1e9 * system / transitions : 0;
}

// The reader is a bare DDS reader of the sequence wire: take, FromWire,
// ValidateBatch.
void BM_IngestOverSharedMemory(benchmark::State& state) {
  auto child = StartWriters(static_cast<int>(state.range(0)),
                            static_cast<size_t>(state.range(1)), false);
  if (!child) return state.SkipWithError("cannot start the writers' process");
  auto participant = DdsParticipant::Create(BenchDomain(), REMPS_DDS_PROFILES,
                                            topics::kParticipantProfile);
  if (!participant) {
    StopWriters(*child);
    state.SkipWithError(participant.error().message().c_str());
    return;
  }
  auto reader = (*participant)
                    ->CreateReader<wire::TransitionBatchPubSubType>(
                        topics::kTransitions, topics::kStreamProfile);
  if (!reader) {
    StopWriters(*child);
    state.SkipWithError(reader.error().message().c_str());
    return;
  }
  const EnvSpec spec = (*CartPoleCmdp::Create({}))->spec();
  const BatchExpectation expected{
      .run_id = "bench", .max_transitions = 1u << 20, .spec = &spec};
  std::map<uint32_t, uint64_t> last_sequence;
  wire::TransitionBatch sample;
  RunIngest(
      state, *child, (*participant)->id(),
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

// The learner's path: the bus's batch subscriber, ValidateBatch, the batch
// recycled. Argument 2: 1 = the block wire (data-sharing), 0 = the sequence
// wire.
void BM_IngestOverTheBus(benchmark::State& state) {
  const bool blocks = state.range(2) != 0;
  auto child = StartWriters(static_cast<int>(state.range(0)),
                            static_cast<size_t>(state.range(1)), blocks);
  if (!child) return state.SkipWithError("cannot start the writers' process");
  auto bus = ConnectDdsBus({.domain_id = BenchDomain(),
                            .profiles = REMPS_DDS_PROFILES,
                            .block_batches = blocks});
  auto batches =
      bus ? (*bus)->SubscribeBatches()
          : Bus::SubscriberOf<BatchMessage>(std::unexpected(bus.error()));
  if (!batches) {
    StopWriters(*child);
    state.SkipWithError(batches.error().message().c_str());
    return;
  }
  const EnvSpec spec = (*CartPoleCmdp::Create({}))->spec();
  const BatchExpectation expected{
      .run_id = "bench", .max_transitions = 1u << 20, .spec = &spec};
  std::map<uint32_t, uint64_t> last_sequence;
  RunIngest(
      state, *child, (*bus)->id(),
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
    ->ArgNames({"writers", "batch", "blocks"})
    ->Args({1, 2000, 0})
    ->Args({1, 2000, 1})
    ->Args({2, 2000, 0})
    ->Args({2, 2000, 1})
    ->Args({2, 8000, 0})
    ->Args({2, 8000, 1})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

BENCHMARK(BM_IngestOverSharedMemory)
    ->ArgNames({"writers", "batch"})
    ->Args({1, 2000})
    ->Args({2, 2000})
    ->Args({2, 8000})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

}  // namespace
}  // namespace remps

// The benchmarks, or the writers' process of the ingest benchmarks
// (`--writers-child DOMAIN WRITERS BATCH BLOCKS COMMAND_FD ANSWER_FD`).
int main(int argc, char** argv) {
  if (argc == 8 && std::string(argv[1]) == remps::kWritersChild) {
    remps::bench_domain = static_cast<uint32_t>(std::atoi(argv[2]));
    remps::RunWriters(
        std::atoi(argv[3]), static_cast<size_t>(std::atoll(argv[4])),
        std::string(argv[5]) == "1", std::atoi(argv[6]), std::atoi(argv[7]));
  }
  benchmark::Initialize(&argc, argv);
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
