// A configurable service queue: the worked example of adding an environment
// (docs/environments.md, "Adding your own Conf-MDP"). It is not from the
// thesis.
//
// Work arrives at a fluid queue at `arrival_rate` per step; the policy admits
// it (action 1, reward `admission_reward`) or turns it away (action 0, reward
// 0). The server removes ω + N(0, service_noise_std²) per step, ω being the
// configured service rate; the queue stays in [0, capacity]. Every step costs
// `holding_cost` per unit left waiting:
//
//   q' = clamp(q + a·arrival_rate − ω − σ·ε, 0, capacity)
//   r  = a·admission_reward − holding_cost·q'
//
// The observation is q. Episodes start empty and last `episode_length` steps.
// The policy's best answer depends on ω (admit while the queue is short, and
// the shorter the slower the server), so policy and configuration are learned
// together; a faster server never hurts, so the best ω is the upper bound and
// what REMPS shows is how fast policy and configuration get there.

#ifndef REMPS_COMMON_ENVIRONMENTS_QUEUE_QUEUE_CMDP_H_
#define REMPS_COMMON_ENVIRONMENTS_QUEUE_QUEUE_CMDP_H_

#include "common/cmdp/conf_mdp.h"

namespace remps {

struct QueueParams {
  double arrival_rate = 1.0;
  double capacity = 20.0;
  double admission_reward = 1.0;
  double holding_cost = 0.1;
  double service_noise_std = 0.1;
  int episode_length = 100;
  double min_service_rate = 0.2, max_service_rate = 1.5;  // ω's range

  Status Validate() const;
};

class QueueCmdp final : public ConfMdp {
 public:
  static Result<std::unique_ptr<QueueCmdp>> Create(const QueueParams& params);

  const EnvSpec& spec() const override { return spec_; }
  Status Configure(std::span<const double> omega) override;
  std::span<const double> configuration() const override {
    return {&service_rate_, 1};
  }
  void Reset(Rng& rng, std::span<double> observation) override;
  StepOutcome Step(std::span<const double> action, Rng& rng,
                   std::span<double> observation) override;
  bool episode_running() const override { return running_; }
  std::unique_ptr<ConfMdp> Clone() const override;

 private:
  explicit QueueCmdp(const QueueParams& params);

  QueueParams params_;
  EnvSpec spec_;
  double service_rate_;
  double queue_ = 0;
  int steps_ = 0;
  bool running_ = false;
};

}  // namespace remps

#endif  // REMPS_COMMON_ENVIRONMENTS_QUEUE_QUEUE_CMDP_H_
