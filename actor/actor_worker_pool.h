// The rollout workers of one actor process: W threads, each with its own
// ActorCore (its own copies of the environment and the policy), that run the
// process's assignments side by side. One process — one DDS participant —
// then serves many simulators: what a host with hundreds of slow or remote
// environments needs, since participants per host are what Fast DDS 2.9
// scales worst in (docs/performance.md, "Scale").
//
// Results do not depend on W: each assignment names its episodes, each episode
// is seeded by its index (actor_core.h), and a worker first brings its core to
// the parameters and configuration the assignment was made for.
//
// Thread safety: TryStart(), busy() and WaitForIdle() from any thread; `done`
// runs on the worker's thread, concurrently with other workers' calls.

#ifndef REMPS_ACTOR_ACTOR_WORKER_POOL_H_
#define REMPS_ACTOR_ACTOR_WORKER_POOL_H_

#include <chrono>
#include <condition_variable>
#include <functional>
#include <memory>
#include <mutex>
#include <optional>
#include <stop_token>
#include <thread>
#include <vector>

#include "actor/actor_core.h"

namespace remps {

class ActorWorkerPool {
 public:
  // Called on the worker's thread when an assignment has run: its batch (valid
  // during the call), whether it ran, and the seconds it took.
  using Done = std::function<void(const AssignmentMessage& assignment,
                                  BatchMessage& batch, const Status& ran,
                                  double seconds)>;
  using MakeCore = std::function<Result<std::unique_ptr<ActorCore>>()>;

  // Makes `workers` (≥ 1) cores with `make_core` and starts their threads.
  static Result<std::unique_ptr<ActorWorkerPool>> Create(
      int workers, const MakeCore& make_core, Done done);
  // Stops the threads after the assignments they run.
  ~ActorWorkerPool();

  // Hands `assignment` to an idle worker, which first applies `parameters`
  // and `configuration` (those of the assignment's versions) to its core;
  // false if every worker is busy.
  bool TryStart(const AssignmentMessage& assignment,
                const ParameterMessage& parameters,
                const ConfigurationMessage& configuration);

  int size() const { return static_cast<int>(workers_.size()); }
  int busy() const;
  // Steps the workers simulated so far, running assignments included.
  uint64_t steps_simulated() const;

  // Returns once a worker is idle, or after `timeout`.
  void WaitForIdle(std::chrono::milliseconds timeout);

 private:
  struct Job {
    AssignmentMessage assignment;
    ParameterMessage parameters;
    ConfigurationMessage configuration;
  };
  struct Worker {
    std::unique_ptr<ActorCore> core;
    BatchMessage batch;      // reused by every assignment
    std::optional<Job> job;  // guarded by ActorWorkerPool::mutex_
    std::jthread thread;
  };

  explicit ActorWorkerPool(Done done) : done_(std::move(done)) {}
  void Loop(Worker& worker, std::stop_token stop);
  // Runs a job on the worker's own core.
  void RunJob(Worker& worker, const Job& job);

  Done done_;
  mutable std::mutex mutex_;  // guards every Worker::job
  std::condition_variable_any work_, idle_;
  std::vector<std::unique_ptr<Worker>> workers_;
};

}  // namespace remps

#endif  // REMPS_ACTOR_ACTOR_WORKER_POOL_H_
