// The Conf-MDP interface: an environment whose transition model is configured
// by ω.
//
// An environment instance holds the state of one episode. Reset() and Step()
// draw all their randomness from the Rng they are given, so an episode is a
// pure function of (ω, the policy's actions, the Rng's seed). Step() is the hot
// path: it does not allocate, and it trusts its input (the rollout validated
// the policy and ω once); use CheckedStep() for input that comes from outside.
//
// Not thread-safe: one instance per thread, made with Clone().

#ifndef REMPS_COMMON_CMDP_CONF_MDP_H_
#define REMPS_COMMON_CMDP_CONF_MDP_H_

#include <cstdint>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "common/base/random.h"
#include "common/base/status.h"
#include "common/cmdp/space.h"

namespace remps {

// A pure-data description of an environment.
struct EnvSpec {
  std::string name;
  Space observation_space;
  Space action_space;
  ConfigurationSpace configuration_space;
  int max_episode_steps = 0;
};

// How a step ended. The values are those of the wire's `done` flags.
enum class StepKind : uint8_t {
  kRunning = 0,   // the episode goes on
  kTerminal = 1,  // a terminal state was reached (failure, goal)
  kTimeLimit =
      2,  // the step limit was reached; the state itself is not terminal
};

struct StepOutcome {
  double reward = 0;
  StepKind kind = StepKind::kRunning;
};

class ConfMdp {
 public:
  virtual ~ConfMdp() = default;

  virtual const EnvSpec& spec() const = 0;

  // Applies ω to all subsequent steps. Fails, leaving the current ω, if ω is
  // outside the configuration space.
  virtual Status Configure(std::span<const double> omega) = 0;
  virtual std::span<const double> configuration() const = 0;

  // Starts an episode and writes the first observation (size observation dim).
  virtual void Reset(Rng& rng, std::span<double> observation) = 0;

  // Advances one step. Preconditions: Reset() was called and the episode has
  // not ended; `action` is a valid element of the action space; observation has
  // the right size.
  virtual StepOutcome Step(std::span<const double> action, Rng& rng,
                           std::span<double> observation) = 0;

  // True between Reset() and the step that ends the episode.
  virtual bool episode_running() const = 0;

  virtual std::unique_ptr<ConfMdp> Clone() const = 0;

  // Why the last Reset() or Step() failed. Only an environment simulated by
  // another process (common/scr) fails: its failed Reset() or Step() ends the
  // episode (episode_running() turns false) with a meaningless observation,
  // and RolloutWorker drops the episode and returns this error. Environments
  // simulated in this process never fail.
  virtual Status status() const { return OkStatus(); }
};

// Step() for untrusted input: validates the action and the observation buffer
// first.
Result<StepOutcome> CheckedStep(ConfMdp& env, std::span<const double> action,
                                Rng& rng, std::span<double> observation);

}  // namespace remps

#endif  // REMPS_COMMON_CMDP_CONF_MDP_H_
