// A Conf-MDP written in Python, run through the embedded interpreter.
//
// The class (docs/environments.md, "In Python") is made with the config's
// params as keyword arguments and has, Gymnasium-like:
//   observation_space   a Box: .low and .high (array-likes of one shape)
//   action_space        a Discrete (.n) or a Box
//   configuration_space .low, .high, .default (and optionally .names)
//   max_episode_steps   optional: remps ends episodes there (time limit)
//   configure(omega)    omega a 1-D numpy array inside the space
//   reset(seed=None, options=None) -> obs or (obs, info)
//   step(action) -> (obs, reward, terminated, truncated[, info])
//                   or (obs, reward, done)
// Before each reset() and step() the host sets `self.np_random` to a view of
// the episode's remps Rng (common/python_bindings/rng_binding.h), and passes
// reset() a seed drawn from a copy of it, so that an environment may also seed
// a generator of its own: either way its episodes are a function of their seed.
//
// Anything wrong on the Python side — an exception, an observation of the wrong
// shape, a non-finite or out-of-bounds value, a reward that is not a finite
// number — fails the episode: episode_running() turns false and status() names
// the environment, the call and the step. The rollout then drops the episode
// (common/rollout), as for any environment that fails.
//
// Calls take the GIL; clones (one per sampler thread) are new instances of the
// class made with the same arguments and configured with the same ω.

#ifndef REMPS_COMMON_PYTHON_HOST_PYTHON_CONF_MDP_H_
#define REMPS_COMMON_PYTHON_HOST_PYTHON_CONF_MDP_H_

#include <memory>

#include "common/cmdp/conf_mdp.h"
#include "common/environments/python/python_environment.h"

namespace remps {

// Imports the class and makes one instance; fails naming the module, the
// class or the malformed attribute.
Result<std::unique_ptr<ConfMdp>> MakePythonConfMdp(
    const PythonEnvironmentSource& source);

}  // namespace remps

#endif  // REMPS_COMMON_PYTHON_HOST_PYTHON_CONF_MDP_H_
