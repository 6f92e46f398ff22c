"""The registry's environments — and environments written in Python — stepped
from Python with Gymnasium's API.

``Env`` is one environment (``gymnasium.Env``'s methods: ``reset(seed=None,
options=None) -> (obs, info)``, ``step(action) -> (obs, reward, terminated,
truncated, info)``, ``render()``, ``close()``, the spaces). ``VectorEnv`` steps
N copies with one call on numpy arrays (C++ underneath, the GIL released),
with ``gymnasium.vector.VectorEnv``'s methods and its same-step autoreset.

An environment is named by its config: a dict such as ``{"cartpole": {}}``,
``{"registered": {"name": "queue", "params": {...}}}`` (with an optional
``"initial_omega": [...]``), a name, the config of a Python class
(``remps.python_environment(...)``), or the class itself. A Python class runs
in this interpreter through the same host as in ``remps-actor``, with the same
checks and messages.
"""

import inspect
import json
import types

import numpy as np

from remps import spaces
from remps._core import core

_TYPED = {"chain", "cartpole", "racing", "scr"}


def _environment_json(environment, params=None):
    if inspect.isclass(environment):
        from remps.runs import python_environment
        environment = python_environment(environment, **(params or {}))
    elif params:
        raise ValueError("params go with a Python class; put them in the "
                         "environment's config otherwise")
    if isinstance(environment, str):
        name = environment
        environment = ({name: {}} if name in _TYPED
                       else {"registered": {"name": name}})
    return json.dumps(environment)


def _seed(seed):
    if seed is None:
        return None
    if isinstance(seed, (bool, np.bool_)) or not isinstance(seed, (int, np.integer)):
        raise ValueError(f"seed must be an int or None, got {seed!r}")
    if not 0 <= int(seed) < 2**64:
        raise ValueError(f"seed must be in [0, 2**64), got {seed}")
    return int(seed)


def _apply_options(target, options):
    """reset()'s options: {"omega": [...]} configures ω first."""
    if options is None:
        return
    if not isinstance(options, dict):
        raise ValueError(f"options must be a dict or None, got {options!r}")
    unknown = set(options) - {"omega"}
    if unknown:
        raise ValueError(f"unknown reset option(s) {sorted(unknown)}; remps "
                         "environments take {'omega': [...]}")
    if "omega" in options:
        target.configure(options["omega"])


def _check_render_mode(render_mode):
    if render_mode is not None:
        raise ValueError(f"render_mode {render_mode!r}: remps environments "
                         "render nothing (render_mode must be None)")


def environment_names():
    """The registered environment names of this build."""
    return list(core().environment_names())


def Rng(seed):
    """remps's random numbers with numpy.random.Generator's method names."""
    return core().Rng(int(seed))


class _Closable:
    """What Env and VectorEnv share: the core object until close(), no
    rendering, the context manager."""

    metadata = {"render_modes": []}
    render_mode = None

    def _live(self):
        if self._core is None:
            raise ValueError("the environment is closed")
        return self._core

    def configure(self, omega):
        self._live().configure(np.asarray(omega, dtype=np.float64).ravel().tolist())

    @property
    def unwrapped(self):
        return self

    def render(self):
        return None

    def close(self):
        self._core = None

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        self.close()
        return False


class Env(_Closable):
    """One environment, with gymnasium.Env's API.

    reset(seed=s) starts the episode stream of seed s (the same first
    observation every time); reset() goes on with the stream (the next
    episode), seeded from the operating system's entropy if no seed was ever
    given. Episode randomness is remps.Rng, so a Python environment drawing
    from ``self.np_random`` in the same order reproduces a C++ one.
    ``configure(omega)`` (or ``reset(options={"omega": ...})``) sets the
    configuration ω of the Conf-MDP.
    """

    def __init__(self, environment, render_mode=None, **params):
        _check_render_mode(render_mode)
        self._core = core().Env(_environment_json(environment, params))
        self.observation_space = spaces.from_description(
            self._core.observation_space)
        self.action_space = spaces.from_description(self._core.action_space)
        self.configuration_space = spaces.ConfigurationSpace(
            **self._core.configuration_space)
        self.spec = types.SimpleNamespace(
            id=self._core.name, max_episode_steps=self._core.max_episode_steps or None)

    def reset(self, *, seed=None, options=None):
        env = self._live()
        _apply_options(self, options)
        return env.reset(_seed(seed)), {}

    def step(self, action):
        obs, reward, terminated, truncated = self._live().step(action)
        return obs, float(reward), bool(terminated), bool(truncated), {}

    @property
    def omega(self):
        return np.array(self._live().omega)

    def __repr__(self):
        return f"<remps.Env {self.spec.id}>"


def _batched(space, n):
    if isinstance(space, spaces.Discrete):
        return spaces.MultiDiscrete([space.n] * n)
    return spaces.Box(np.broadcast_to(space.low, (n,) + space.shape),
                      np.broadcast_to(space.high, (n,) + space.shape))


class VectorEnv(_Closable):
    """num_envs copies of one environment stepped together, with
    gymnasium.vector.VectorEnv's API and same-step autoreset
    (``metadata["autoreset_mode"]``): a copy whose episode ends starts its
    next one in the same step, its row of the returned observations is the
    new episode's first observation, and ``info["final_obs"]`` holds the last
    one of the ended episode (None where no episode ended; the mask in
    ``info["_final_obs"]``).

    reset(seed=s) seeds copy k's episode e from (s, k, e) — a batch is a
    function of the seed, whatever ``threads`` — and reset() goes on with
    each copy's next episode. Actions: shape (num_envs,) for a discrete
    action space, (num_envs, action dim) otherwise.
    """

    metadata = {"render_modes": [], "autoreset_mode": "same-step"}

    def __init__(self, environment, num_envs, seed=None, threads=1,
                 render_mode=None, **params):
        _check_render_mode(render_mode)
        first_seed = _seed(seed)
        self._core = core().VectorEnv(_environment_json(environment, params),
                                      int(num_envs),
                                      1 if first_seed is None else first_seed,
                                      int(threads))
        self._seeded = first_seed is not None
        self.num_envs = int(num_envs)
        self.single_observation_space = spaces.from_description(
            self._core.observation_space)
        self.single_action_space = spaces.from_description(self._core.action_space)
        self.observation_space = _batched(self.single_observation_space,
                                          self.num_envs)
        self.action_space = _batched(self.single_action_space, self.num_envs)

    def reset(self, *, seed=None, options=None):
        envs = self._live()
        if isinstance(seed, (list, tuple)):
            raise ValueError("seed: one int for all copies (copy k's episodes "
                             "derive from it), not a list")
        seed = _seed(seed)
        if seed is None and not self._seeded:
            seed = int(np.random.SeedSequence().generate_state(2, np.uint64)[0])
        self._seeded = True
        _apply_options(self, options)
        return envs.reset(seed), {}

    def step(self, actions):
        obs, rewards, terminated, truncated = self._live().step(actions)
        ended = terminated | truncated
        infos = {}
        if ended.any():
            final = np.empty(self.num_envs, dtype=object)
            final_info = np.empty(self.num_envs, dtype=object)
            rows = np.array(self._core.final_observations)
            for k in np.flatnonzero(ended):
                final[k] = rows[k].copy()
                final_info[k] = {}
            infos = {"final_obs": final, "_final_obs": ended.copy(),
                     "final_info": final_info, "_final_info": ended.copy()}
        return obs, rewards, terminated, truncated, infos

    @property
    def final_observations(self):
        """The last observation of each copy's latest ended episode."""
        return np.array(self._live().final_observations)


class RecordEpisodeStatistics:
    """Gymnasium's RecordEpisodeStatistics for an Env or a VectorEnv: when an
    episode ends, ``info["episode"]`` holds its return ``r``, length ``l`` and
    wall time ``t`` (for a VectorEnv arrays over the copies, with the mask of
    the copies that ended in ``info["_episode"]``); ``return_queue`` and
    ``length_queue`` keep the last ``buffer_length`` episodes."""

    def __init__(self, env, buffer_length=100):
        import collections
        import time
        self.env = env
        self._time = time.perf_counter
        self.vector = isinstance(env, VectorEnv)
        n = env.num_envs if self.vector else 1
        self._returns = np.zeros(n)
        self._lengths = np.zeros(n, dtype=np.int64)
        self._starts = np.full(n, self._time())
        self.return_queue = collections.deque(maxlen=buffer_length)
        self.length_queue = collections.deque(maxlen=buffer_length)
        self.episode_count = 0

    def __getattr__(self, name):
        return getattr(self.env, name)

    def reset(self, **kwargs):
        result = self.env.reset(**kwargs)
        self._returns[:] = 0
        self._lengths[:] = 0
        self._starts[:] = self._time()
        return result

    def step(self, action):
        obs, reward, terminated, truncated, info = self.env.step(action)
        self._returns += reward
        self._lengths += 1
        ended = np.atleast_1d(np.logical_or(terminated, truncated))
        if ended.any():
            now = self._time()
            info = dict(info)
            r = np.where(ended, self._returns, 0.0)
            length = np.where(ended, self._lengths, 0)
            t = np.where(ended, np.round(now - self._starts, 6), 0.0)
            if self.vector:
                info["episode"] = {"r": r, "l": length, "t": t}
                info["_episode"] = ended.copy()
            else:
                info["episode"] = {"r": float(r[0]), "l": int(length[0]),
                                   "t": float(t[0])}
            for k in np.flatnonzero(ended):
                self.return_queue.append(float(self._returns[k]))
                self.length_queue.append(int(self._lengths[k]))
                self.episode_count += 1
            self._returns[ended] = 0
            self._lengths[ended] = 0
            self._starts[ended] = now
        return obs, reward, terminated, truncated, info


def check_env(environment, steps=200, seed=0, **params):
    """Runs an environment through the checks remps's host makes of every
    call, and Gymnasium's basic ones: reset() returns an observation in the
    observation space, the same seed gives the same first observation, random
    actions step without error for `steps` steps (new episodes as they end),
    configure(default ω) is accepted. Raises ValueError with the host's
    message (naming the class, the call and the step) on the first failure;
    returns the number of episodes it ran."""
    env = Env(environment, **params)
    env.action_space.seed(seed)
    first, _ = env.reset(seed=seed)
    again, _ = env.reset(seed=seed)
    if not env.observation_space.contains(first):
        raise ValueError(f"reset(): the observation {first!r} is outside "
                         f"{env.observation_space!r}")
    if not np.array_equal(first, again):
        raise ValueError("reset(seed=...) twice gave two first observations: "
                         "draw from self.np_random (or seed from `seed`) only")
    env.configure(env.configuration_space.default)
    episodes = 1
    for _ in range(int(steps)):
        obs, reward, terminated, truncated, _ = env.step(env.action_space.sample())
        if not np.isfinite(reward):
            raise ValueError(f"step(): the reward {reward} is not finite")
        if terminated or truncated:
            env.reset()
            episodes += 1
    env.close()
    return episodes


class RunPolicy:
    """The policy a run learnt (its last checkpoint's θ) and its ω.

    ``act(obs)`` draws an action from π(·|obs); ``make_env()`` makes the
    run's environment configured with the run's ω."""

    def __init__(self, run_dir, seed=1):
        self._policy = core().Policy(str(run_dir), int(seed))
        self.run_dir = str(run_dir)
        self.observation_space = spaces.from_description(
            self._policy.observation_space)
        self.action_space = spaces.from_description(self._policy.action_space)
        self.configuration_space = spaces.ConfigurationSpace(
            **self._policy.configuration_space)

    def act(self, observation):
        return self._policy.act(observation)

    @property
    def theta(self):
        return np.array(self._policy.theta)

    @property
    def omega(self):
        return np.array(self._policy.omega)

    @property
    def iterations(self):
        """The iterations the run had completed at its checkpoint."""
        return self._policy.iterations

    def make_env(self):
        env = Env(json.loads(self._policy.environment_json))
        if self.omega.size:
            env.configure(self.omega)
        return env


def load_policy(run_dir, seed=1):
    """The policy of a run directory (``remps run … --out RUN_DIR``)."""
    return RunPolicy(run_dir, seed)
