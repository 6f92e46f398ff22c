"""The registry's environments, stepped from Python.

``Env`` steps one environment; ``VectorEnv`` steps N copies with one call on
numpy arrays (C++ underneath, the GIL released), replacing ended episodes at
once. Environments are named by their config: a dict such as
``{"cartpole": {}}``, ``{"registered": {"name": "queue", "params": {...}}}``
(with an optional ``"initial_omega": [...]``), or just a name.
"""

import json

import numpy as np

from remps._core import core


def _environment_json(environment):
    if isinstance(environment, str):
        name = environment
        typed = {"chain", "cartpole", "racing", "scr"}
        environment = ({name: {}} if name in typed
                       else {"registered": {"name": name}})
    return json.dumps(environment)


def environment_names():
    """The registered environment names of this build."""
    return list(core().environment_names())


def Rng(seed):
    """remps's random numbers with numpy.random.Generator's method names."""
    return core().Rng(int(seed))


class Env:
    """One environment. reset(seed) -> obs; step(action) -> (obs, reward,
    terminated, truncated); configure(omega). Episode randomness is
    remps.Rng(seed), so a Python environment drawing from the same Rng in the
    same order reproduces it."""

    def __init__(self, environment):
        self._env = core().Env(_environment_json(environment))

    def reset(self, seed=1):
        return self._env.reset(int(seed))

    def step(self, action):
        return self._env.step(action)

    def configure(self, omega):
        self._env.configure(np.asarray(omega, dtype=np.float64).ravel().tolist())

    def __getattr__(self, name):
        return getattr(self._env, name)


class VectorEnv:
    """num_envs copies of one environment stepped together.

    reset() -> observations (num_envs × dim). step(actions) with actions of
    shape (num_envs,) (discrete) or (num_envs, action dim) returns
    (observations, rewards, terminated, truncated); a copy whose episode ended
    has already started its next one (its row is the new first observation;
    ``final_observations`` holds the last one of the ended episode). Copy k's
    episode e is seeded from (seed, k, e); threads > 1 steps in parallel with
    the same result.
    """

    def __init__(self, environment, num_envs, seed=1, threads=1):
        self._envs = core().VectorEnv(_environment_json(environment),
                                      int(num_envs), int(seed), int(threads))

    def reset(self):
        return self._envs.reset()

    def step(self, actions):
        return self._envs.step(actions)

    def configure(self, omega):
        self._envs.configure(np.asarray(omega, dtype=np.float64).ravel().tolist())

    @property
    def final_observations(self):
        return np.array(self._envs.final_observations)

    def __getattr__(self, name):
        return getattr(self._envs, name)
