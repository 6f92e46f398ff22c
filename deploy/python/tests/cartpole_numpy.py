"""The configurable cart-pole of remps (common/cmdp/cartpole.h) in numpy.

A known environment to test the Python API against: it draws its noise from
``self.np_random`` in the C++ cart-pole's order (4 uniforms at reset; per
step one normal for the force, then one per state component), so on the same
seed it follows the C++ one step for step.
"""

import math

import numpy as np

from remps.spaces import Box, ConfigurationSpace, Discrete

GRAVITY, CART_MASS, POLE_MASS, HALF_LENGTH, TAU = 9.8, 1.0, 0.1, 0.5, 0.02
TOTAL_MASS = CART_MASS + POLE_MASS
POLE_MASS_LENGTH = POLE_MASS * HALF_LENGTH
X_THRESHOLD = 2.4
ANGLE_THRESHOLD = 12.0 * 2.0 * 3.14159265358979323846 / 360.0


class CartPole:
    def __init__(self, action_noise_std=0.1, state_noise_std=1e-3,
                 max_steps=200):
        self.action_noise_std = float(action_noise_std)
        self.state_noise_std = float(state_noise_std)
        self.max_episode_steps = int(max_steps)
        self.observation_space = Box(-np.inf, np.inf, shape=4)
        self.action_space = Discrete(2)
        self.configuration_space = ConfigurationSpace(
            low=[0.0], high=[30.0], default=[8.0], names=["force_magnitude"])
        self.omega = 8.0
        self.state = np.zeros(4)

    def configure(self, omega):
        self.omega = float(omega[0])

    def reset(self, seed=None, options=None):
        self.state = self.np_random.uniform(-0.05, 0.05, size=4)
        self.steps = 0
        return self.state.copy(), {}

    def step(self, action):
        s = self.state
        force = ((1.0 if int(action) == 1 else -1.0) * self.omega
                 + self.action_noise_std * self.np_random.normal())
        sin_a, cos_a = math.sin(s[2]), math.cos(s[2])
        centripetal = POLE_MASS_LENGTH * s[3] * s[3] * sin_a
        denominator = HALF_LENGTH * (4.0 / 3.0
                                     - POLE_MASS * cos_a * cos_a / TOTAL_MASS)
        temp0 = centripetal / TOTAL_MASS
        temp_per_force = 1.0 / TOTAL_MASS
        angle0 = (GRAVITY * sin_a - cos_a * temp0) / denominator
        angle_per_force = -cos_a * temp_per_force / denominator
        k = POLE_MASS_LENGTH * cos_a / TOTAL_MASS
        x0 = temp0 - k * angle0
        x_per_force = temp_per_force - k * angle_per_force
        x_dot = s[1] + TAU * x0
        angle_dot = s[3] + TAU * angle0
        base = np.array([s[0] + TAU * x_dot, x_dot, s[2] + TAU * angle_dot,
                         angle_dot])
        sensitivity = np.array([TAU * TAU * x_per_force, TAU * x_per_force,
                                TAU * TAU * angle_per_force,
                                TAU * angle_per_force])
        noise = self.np_random.normal(size=4)
        self.state = base + force * sensitivity + self.state_noise_std * noise
        self.steps += 1
        s = self.state
        if abs(s[0]) > X_THRESHOLD or abs(s[2]) > ANGLE_THRESHOLD:
            return s.copy(), 0.0, True, False, {}
        reward = 10.0 - force * force / 20.0 - 20.0 * (1.0 - math.cos(s[2]))
        return s.copy(), reward, False, self.steps >= self.max_episode_steps, {}
