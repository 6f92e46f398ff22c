"""Spaces, with Gymnasium's methods: ``sample()``, ``contains(x)``, ``seed()``,
``shape``, ``dtype``.

Environments written in Python describe themselves with them, and
``remps.Env``/``remps.VectorEnv`` hand them out. remps reads an environment's
spaces by duck typing (a Box is anything with ``.low`` and ``.high``, a
Discrete anything with ``.n``), so Gymnasium's own space objects do as well.
These classes are plain Python with numpy only, so an environment module may
import them inside ``remps-actor`` without loading anything else of remps.
"""

import numpy as np


class Space:
    """What the spaces share: a numpy Generator for ``sample()``."""

    def __init__(self, shape, dtype):
        self.shape = tuple(shape)
        self.dtype = np.dtype(dtype)
        self._np_random = None

    @property
    def np_random(self):
        if self._np_random is None:
            self.seed()
        return self._np_random

    def seed(self, seed=None):
        """Seeds sample(); None: from the operating system's entropy. Returns
        the seeds used, as Gymnasium's spaces do."""
        seeds = np.random.SeedSequence(seed)
        self._np_random = np.random.default_rng(seeds)
        return [seeds.entropy]

    def __contains__(self, x):
        return self.contains(x)


class Box(Space):
    """A box [low, high] of real vectors (bounds may be infinite)."""

    def __init__(self, low, high, shape=None, dtype=np.float64):
        if shape is not None:
            low = np.full(shape, low, dtype=np.float64)
            high = np.full(shape, high, dtype=np.float64)
        low = np.asarray(low, dtype=np.float64)
        high = np.asarray(high, dtype=np.float64)
        if low.shape != high.shape or low.size == 0:
            raise ValueError("Box: low and high need one non-empty shape")
        if np.any(low > high):
            raise ValueError("Box: low > high")
        super().__init__(low.shape, dtype)
        self.low, self.high = low, high

    def sample(self):
        """Uniform where both bounds are finite, a normal where neither is,
        and a shifted exponential where one is (Gymnasium's rule)."""
        rng = self.np_random
        low, high = self.low, self.high
        bounded_below, bounded_above = np.isfinite(low), np.isfinite(high)
        out = rng.normal(size=self.shape)
        both = bounded_below & bounded_above
        out[both] = rng.uniform(low[both], high[both])
        only_low = bounded_below & ~bounded_above
        out[only_low] = low[only_low] + rng.exponential(size=only_low.sum())
        only_high = ~bounded_below & bounded_above
        out[only_high] = high[only_high] - rng.exponential(size=only_high.sum())
        return out.astype(self.dtype)

    def contains(self, x):
        try:
            x = np.asarray(x, dtype=np.float64)
        except (TypeError, ValueError):
            return False
        if x.shape != self.shape and x.size == self.low.size:
            x = x.reshape(self.shape)  # a flat vector of the right length
        return (x.shape == self.shape and bool(np.all(np.isfinite(x)))
                and bool(np.all(x >= self.low)) and bool(np.all(x <= self.high)))

    def __eq__(self, other):
        return (isinstance(other, Box) and self.shape == other.shape
                and np.array_equal(self.low, other.low)
                and np.array_equal(self.high, other.high))

    def __repr__(self):
        return (f"Box(low={self.low.ravel().tolist()}, "
                f"high={self.high.ravel().tolist()}, shape={self.shape})")


class Discrete(Space):
    """The actions 0, 1, …, n − 1."""

    def __init__(self, n):
        if int(n) != n or n < 2:
            raise ValueError("Discrete: n must be an integer >= 2")
        super().__init__((), np.int64)
        self.n = int(n)
        self.start = 0

    def sample(self):
        return np.int64(self.np_random.integers(self.n))

    def contains(self, x):
        try:
            value = np.asarray(x)
        except (TypeError, ValueError):
            return False
        if value.shape != () or not np.issubdtype(value.dtype, np.number):
            return False
        return float(value) == int(value) and 0 <= int(value) < self.n

    def __eq__(self, other):
        return isinstance(other, Discrete) and self.n == other.n

    def __repr__(self):
        return f"Discrete({self.n})"


class MultiDiscrete(Space):
    """A vector of discrete values, entry k in 0 … nvec[k] − 1: the action
    space of a VectorEnv over a Discrete one."""

    def __init__(self, nvec):
        self.nvec = np.asarray(nvec, dtype=np.int64)
        if self.nvec.size == 0 or np.any(self.nvec < 1):
            raise ValueError("MultiDiscrete: nvec must be positive integers")
        super().__init__(self.nvec.shape, np.int64)

    def sample(self):
        return self.np_random.integers(self.nvec).astype(np.int64)

    def contains(self, x):
        try:
            x = np.asarray(x)
        except (TypeError, ValueError):
            return False
        return (x.shape == self.shape and np.issubdtype(x.dtype, np.number)
                and bool(np.all(x == np.floor(x))) and bool(np.all(x >= 0))
                and bool(np.all(x < self.nvec)))

    def __eq__(self, other):
        return (isinstance(other, MultiDiscrete)
                and np.array_equal(self.nvec, other.nvec))

    def __repr__(self):
        return f"MultiDiscrete({self.nvec.tolist()})"


class ConfigurationSpace:
    """The box of configurations ω, with names, a default ω and optionally
    each coordinate's unit (labels of plots)."""

    def __init__(self, low, high, default, names=None, units=None):
        self.low = np.asarray(low, dtype=np.float64).ravel()
        self.high = np.asarray(high, dtype=np.float64).ravel()
        self.default = np.asarray(default, dtype=np.float64).ravel()
        self.names = (list(names) if names is not None
                      else [f"omega_{k}" for k in range(self.low.size)])
        self.units = list(units) if units is not None else None
        sizes = {self.low.size, self.high.size, self.default.size, len(self.names)}
        if self.units is not None:
            sizes.add(len(self.units))
        if len(sizes) != 1 or self.low.size == 0:
            raise ValueError("ConfigurationSpace: names, low, high, default "
                             "(and units) need one non-empty length")
        if np.any(self.default < self.low) or np.any(self.default > self.high):
            raise ValueError("ConfigurationSpace: the default is outside the box")

    def contains(self, omega):
        omega = np.asarray(omega, dtype=np.float64).ravel()
        return (omega.shape == self.low.shape and bool(np.all(omega >= self.low))
                and bool(np.all(omega <= self.high)))

    def __repr__(self):
        return (f"ConfigurationSpace(names={self.names}, low={self.low.tolist()}, "
                f"high={self.high.tolist()}, default={self.default.tolist()})")


def from_description(description):
    """A space from the C++ core's description of one (a dict)."""
    if description["kind"] == "discrete":
        return Discrete(description["n"])
    return Box(np.asarray(description["low"]), np.asarray(description["high"]))
