"""Environments that misbehave in one way each, for the host's error paths."""

import numpy as np

from remps.spaces import Box, ConfigurationSpace, Discrete


class Walk:
    """A 1-D walk; the subclasses break it at step `at`."""

    def __init__(self, at=3):
        self.at = int(at)
        self.observation_space = Box([-100.0], [100.0])
        self.action_space = Discrete(2)
        self.configuration_space = ConfigurationSpace([0.0], [1.0], [0.5])
        self.max_episode_steps = 20

    def configure(self, omega):
        self.omega = float(omega[0])

    def reset(self, seed=None, options=None):
        self.x, self.t = 0.0, 0
        return np.array([self.x])

    def observation(self):
        return np.array([self.x])

    def step(self, action):
        self.t += 1
        self.x += (1 if action == 1 else -1) * self.omega + self.np_random.normal()
        obs = self.observation() if self.t == self.at else np.array([self.x])
        return obs, -abs(self.x), False, False, {}


class Raises(Walk):
    def observation(self):
        raise ZeroDivisionError("the model of the plant divided by zero")


class ReturnsNan(Walk):
    def observation(self):
        return np.array([np.nan])


class WrongShape(Walk):
    def observation(self):
        return np.array([self.x, self.x])


class OutsideItsSpace(Walk):
    def observation(self):
        return np.array([1000.0])


class BadReward(Walk):
    def step(self, action):
        obs, reward, terminated, truncated, info = super().step(action)
        return obs, (float("inf") if self.t == self.at else reward), terminated, \
            truncated, info


class NoStep:
    observation_space = Box([0.0], [1.0])
    action_space = Discrete(2)
    configuration_space = ConfigurationSpace([0.0], [1.0], [0.5])

    def configure(self, omega):
        pass

    def reset(self, seed=None, options=None):
        return np.zeros(1)


class Hangs(Walk):
    """A step that never returns (a simulator that deadlocked)."""

    def observation(self):
        import time
        while True:
            time.sleep(3600)


class Wide(Walk):
    """Observations of 5000 numbers: more than a batch between processes
    carries."""

    def __init__(self, at=3):
        super().__init__(at)
        self.observation_space = Box([-100.0] * 5000, [100.0] * 5000)

    def observation(self):
        return np.full(5000, self.x)

    def reset(self, seed=None, options=None):
        super().reset(seed, options)
        return self.observation()

    def step(self, action):
        obs, reward, terminated, truncated, info = super().step(action)
        return self.observation(), reward, terminated, truncated, info


class OldGymStep(Walk):
    """Old Gym's step: (obs, reward, done, info)."""

    def step(self, action):
        obs, reward, terminated, truncated, info = super().step(action)
        return obs, reward, terminated or truncated, info
