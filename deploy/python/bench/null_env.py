"""The cheapest environment the Python host can run: a constant observation,
no numpy work. Timing it against the numpy cart-pole separates what the host
costs per step (the calls, conversions and checks) from what the
environment's own Python costs."""

import numpy as np

from remps.spaces import Box, ConfigurationSpace, Discrete


class Null:
    def __init__(self, length=200):
        self.observation_space = Box(-np.inf, np.inf, shape=4)
        self.action_space = Discrete(2)
        self.configuration_space = ConfigurationSpace([0.0], [30.0], [8.0])
        self.max_episode_steps = int(length)
        self.obs = np.zeros(4)

    def configure(self, omega):
        pass

    def reset(self, seed=None, options=None):
        return self.obs

    def step(self, action):
        return self.obs, 1.0, False, False, None
