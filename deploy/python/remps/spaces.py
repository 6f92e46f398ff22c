"""Spaces for environments written in Python, Gymnasium-like.

remps reads spaces by duck typing: a Box is anything with ``.low`` and
``.high`` (array-likes of one shape), a Discrete anything with ``.n``. These
classes are plain Python with numpy only, so an environment module may import
them inside ``remps-actor`` without loading anything else of remps.
"""

import numpy as np


class Box:
    """A box [low, high] of real vectors (bounds may be infinite)."""

    def __init__(self, low, high, shape=None):
        if shape is not None:
            low = np.full(shape, low, dtype=np.float64)
            high = np.full(shape, high, dtype=np.float64)
        self.low = np.asarray(low, dtype=np.float64).ravel()
        self.high = np.asarray(high, dtype=np.float64).ravel()
        if self.low.shape != self.high.shape or self.low.size == 0:
            raise ValueError("Box: low and high need one non-empty shape")
        if np.any(self.low > self.high):
            raise ValueError("Box: low > high")
        self.shape = self.low.shape

    def contains(self, x):
        x = np.asarray(x, dtype=np.float64).ravel()
        return (x.shape == self.shape and bool(np.all(np.isfinite(x)))
                and bool(np.all(x >= self.low)) and bool(np.all(x <= self.high)))

    def __repr__(self):
        return f"Box(low={self.low.tolist()}, high={self.high.tolist()})"


class Discrete:
    """The actions 0, 1, …, n − 1."""

    def __init__(self, n):
        if int(n) != n or n < 2:
            raise ValueError("Discrete: n must be an integer >= 2")
        self.n = int(n)

    def contains(self, x):
        return float(x) == int(x) and 0 <= int(x) < self.n

    def __repr__(self):
        return f"Discrete({self.n})"


class ConfigurationSpace:
    """The box of configurations ω, with names and a default ω."""

    def __init__(self, low, high, default, names=None):
        self.low = np.asarray(low, dtype=np.float64).ravel()
        self.high = np.asarray(high, dtype=np.float64).ravel()
        self.default = np.asarray(default, dtype=np.float64).ravel()
        self.names = (list(names) if names is not None
                      else [f"omega_{k}" for k in range(self.low.size)])
        sizes = {self.low.size, self.high.size, self.default.size, len(self.names)}
        if len(sizes) != 1 or self.low.size == 0:
            raise ValueError("ConfigurationSpace: names, low, high and default "
                             "need one non-empty length")
        if np.any(self.default < self.low) or np.any(self.default > self.high):
            raise ValueError("ConfigurationSpace: the default is outside the box")

    def __repr__(self):
        return (f"ConfigurationSpace(names={self.names}, low={self.low.tolist()}, "
                f"high={self.high.tolist()}, default={self.default.tolist()})")
