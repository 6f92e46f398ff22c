"""remps from Python: configs, runs, and environments.

    import remps
    run = remps.run(remps.load_config("deploy/configs/cartpole_remps.txt"),
                    actors=2, overrides=["iterations=20"])
    run.metrics["return_mean"]            # a numpy array, one value per iteration

    envs = remps.VectorEnv({"cartpole": {}}, num_envs=10_000)
    obs, info = envs.reset(seed=1)
    obs, reward, terminated, truncated, info = envs.step(np.zeros(10_000))

    policy = remps.load_policy(run.run_dir)     # what the run learnt
    env = policy.make_env()                      # its environment, at its ω
    obs, info = env.reset(seed=0)
    obs, reward, terminated, truncated, info = env.step(policy.act(obs))

``Env`` and ``VectorEnv`` follow Gymnasium's API (gymnasium.Env,
gymnasium.vector.VectorEnv with same-step autoreset); ``RecordEpisodeStatistics``
is its wrapper of that name, ``check_env`` its checker.

An environment written in Python is a class (see remps.spaces and
docs/environments.md, "In Python"); ``remps.python_environment(path, "Class")``
makes the config that names it, and remps runs it in-process or in every actor
process.

The C++ core (remps._remps) is imported on first use, so that an environment
module imported inside remps-actor may use remps.spaces alone.
"""

from remps.spaces import (Box, ConfigurationSpace, Discrete,  # noqa: F401
                          MultiDiscrete)

__all__ = [
    "Box", "ConfigurationSpace", "Discrete", "Env", "MultiDiscrete",
    "RecordEpisodeStatistics", "Rng", "Run", "RunError", "RunPolicy",
    "VectorEnv", "check_env", "config_text", "environment_names",
    "load_config", "load_policy", "python_environment", "run",
]

_LAZY = {
    "Env": "remps.envs", "VectorEnv": "remps.envs", "Rng": "remps.envs",
    "environment_names": "remps.envs", "check_env": "remps.envs",
    "RecordEpisodeStatistics": "remps.envs", "load_policy": "remps.envs",
    "RunPolicy": "remps.envs",
    "load_config": "remps.runs", "config_text": "remps.runs",
    "python_environment": "remps.runs", "run": "remps.runs",
    "Run": "remps.runs", "RunError": "remps.runs",
}


def __getattr__(name):
    if name in _LAZY:
        import importlib
        return getattr(importlib.import_module(_LAZY[name]), name)
    raise AttributeError(f"module 'remps' has no attribute '{name}'")
