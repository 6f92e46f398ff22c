#include "actor/actor_worker_pool.h"

#include "common/base/clock.h"

namespace remps {

Result<std::unique_ptr<ActorWorkerPool>> ActorWorkerPool::Create(
    int workers, const MakeCore& make_core, Done done) {
  if (workers < 1) {
    return InvalidArgumentError("an actor needs at least one worker, got " +
                                std::to_string(workers));
  }
  auto pool = std::unique_ptr<ActorWorkerPool>(new ActorWorkerPool(done));
  for (int w = 0; w < workers; ++w) {
    auto worker = std::make_unique<Worker>();
    REMPS_ASSIGN_OR_RETURN(worker->core, make_core());
    pool->workers_.push_back(std::move(worker));
  }
  // Threads last: a failed core leaves none running.
  for (auto& worker : pool->workers_) {
    worker->thread =
        std::jthread([pool = pool.get(), w = worker.get()](
                         std::stop_token stop) { pool->Loop(*w, stop); });
  }
  return pool;
}

ActorWorkerPool::~ActorWorkerPool() {
  for (auto& worker : workers_) worker->thread.request_stop();
  for (auto& worker : workers_) worker->thread.join();
}

bool ActorWorkerPool::TryStart(const AssignmentMessage& assignment,
                               const ParameterMessage& parameters,
                               const ConfigurationMessage& configuration) {
  {
    const std::lock_guard lock(mutex_);
    Worker* idle = nullptr;
    for (auto& worker : workers_) {
      if (!worker->job) {
        idle = worker.get();
        break;
      }
    }
    if (idle == nullptr) return false;
    idle->job = Job{assignment, parameters, configuration};
  }
  work_.notify_all();
  return true;
}

int ActorWorkerPool::busy() const {
  const std::lock_guard lock(mutex_);
  int busy = 0;
  for (const auto& worker : workers_) busy += worker->job.has_value();
  return busy;
}

uint64_t ActorWorkerPool::steps_simulated() const {
  uint64_t steps = 0;  // the cores' own counters: no lock needed
  for (const auto& worker : workers_) steps += worker->core->steps_simulated();
  return steps;
}

void ActorWorkerPool::WaitForIdle(std::chrono::milliseconds timeout) {
  std::unique_lock lock(mutex_);
  idle_.wait_for(lock, timeout, [&] {
    for (const auto& worker : workers_)
      if (!worker->job) return true;
    return false;
  });
}

void ActorWorkerPool::Loop(Worker& worker, std::stop_token stop) {
  while (true) {
    std::optional<Job> job;
    {
      std::unique_lock lock(mutex_);
      if (!work_.wait(lock, stop, [&] { return worker.job.has_value(); }))
        return;  // stop requested while idle
      job = worker.job;
    }
    RunJob(worker, *job);
    {
      const std::lock_guard lock(mutex_);
      worker.job.reset();
    }
    idle_.notify_all();
  }
}

void ActorWorkerPool::RunJob(Worker& worker, const Job& job) {
  const auto start = std::chrono::steady_clock::now();
  ActorCore& core = *worker.core;
  // Messages the role's own core accepted: they apply here too, unless this
  // core holds them already.
  Status ran = OkStatus();
  if (core.policy_version() != job.parameters.version)
    ran = core.SetParameters(job.parameters);
  if (ran && core.configuration_version() != job.configuration.version)
    ran = core.SetConfiguration(job.configuration);
  if (ran) ran = core.Run(job.assignment, worker.batch);
  done_(job.assignment, worker.batch, ran,
        Seconds(std::chrono::steady_clock::now() - start));
}

}  // namespace remps
