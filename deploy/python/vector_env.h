// N copies of one environment of the registry stepped together, for the
// Python API's batched step (remps.VectorEnv): actions in, observations,
// rewards and end flags out, each as one contiguous array. An episode that
// ends is replaced by the copy's next one at once (its first observation is in
// the returned row; the last one of the ended episode is kept apart), so every
// step yields N transitions. Copy k's episode e draws from
// Rng(DeriveSeed(seed, {k, e})): a batch is a function of the seed, whatever
// the thread count.

#ifndef REMPS_DEPLOY_PYTHON_VECTOR_ENV_H_
#define REMPS_DEPLOY_PYTHON_VECTOR_ENV_H_

#include <cstdint>
#include <memory>
#include <optional>
#include <span>
#include <vector>

#include "common/base/random.h"
#include "common/base/status.h"
#include "common/cmdp/conf_mdp.h"

namespace remps {

struct VectorStepOutput {
  std::span<double> observations;        // num_envs × observation dim
  std::span<double> rewards;             // num_envs
  std::span<uint8_t> terminated;         // num_envs, 0 or 1
  std::span<uint8_t> truncated;          // num_envs, 0 or 1
  std::span<double> final_observations;  // num_envs × dim: rows that ended
};

class VectorEnv {
 public:
  // Clones `prototype` num_envs times. Fails for num_envs < 1 or threads < 1.
  static Result<std::unique_ptr<VectorEnv>> Create(const ConfMdp& prototype,
                                                   int num_envs, uint64_t seed,
                                                   int threads);

  int num_envs() const { return static_cast<int>(envs_.size()); }
  const EnvSpec& spec() const { return envs_[0]->spec(); }

  // With `seed`, starts every copy's first episode under that seed (copy k's
  // episode e from DeriveSeed(seed, {k, e})); without, every copy starts its
  // next episode of the stream it is on (the first ones on the first call).
  void Reset(std::span<double> observations,
             std::optional<uint64_t> seed = std::nullopt);
  // Validates every action first (nothing is stepped if one is invalid,
  // naming its row), then steps all copies; `actions` is num_envs × action
  // dim. Fails before Reset() or if an environment fails.
  Status Step(std::span<const double> actions, const VectorStepOutput& out);
  Status Configure(std::span<const double> omega);

 private:
  VectorEnv(std::vector<std::unique_ptr<ConfMdp>> envs, uint64_t seed,
            int threads);
  void StartEpisode(size_t k, std::span<double> observation);

  std::vector<std::unique_ptr<ConfMdp>> envs_;
  std::vector<Rng> rngs_;
  std::vector<uint64_t> episodes_;
  uint64_t seed_;
  int threads_;
  bool started_ = false;
};

}  // namespace remps

#endif  // REMPS_DEPLOY_PYTHON_VECTOR_ENV_H_
