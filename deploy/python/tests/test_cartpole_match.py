"""The numpy cart-pole follows the C++ one step for step on the same seeds:
the Python API (remps.Env, remps.Rng) against a known environment.

The two agree to rounding: they draw the same random numbers in the same
order, and differ only where the compiler fuses a multiply and an add (or libm
and numpy round differently); the pole's dynamics amplify that last-bit
difference by about 8% a step, from 1e-17 to 1e-11 over a 200-step episode."""

import unittest

import numpy as np

import remps
from cartpole_numpy import CartPole


class CartPoleMatchTest(unittest.TestCase):
    def play(self, seed, omega, actions_seed):
        cpp = remps.Env({"cartpole": {}})
        cpp.configure([omega])
        py = CartPole()
        py.configure([omega])
        py.np_random = remps.Rng(seed)
        choose = np.random.default_rng(actions_seed)
        obs_cpp, _ = cpp.reset(seed=seed)
        obs_py, _ = py.reset(seed)
        np.testing.assert_allclose(obs_py, obs_cpp, rtol=0, atol=0)
        steps = 0
        while True:
            action = int(choose.integers(2))
            o_c, r_c, term_c, trunc_c, _ = cpp.step(action)
            o_p, r_p, term_p, trunc_p, _ = py.step(action)
            steps += 1
            np.testing.assert_allclose(o_p, o_c, rtol=0, atol=1e-9,
                                       err_msg=f"step {steps}")
            self.assertAlmostEqual(r_p, r_c, delta=1e-10, msg=f"step {steps}")
            self.assertEqual((term_p, trunc_p), (term_c, trunc_c), f"step {steps}")
            if term_c or trunc_c:
                return steps

    def test_every_step_of_many_episodes_matches(self):
        lengths = [self.play(seed, omega, seed + 100)
                   for seed in range(1, 21) for omega in (2.0, 8.0, 25.0)]
        # Random pushes drop the pole (the time limit is the next test's).
        self.assertTrue(all(n < 200 for n in lengths))
        self.assertGreater(sum(lengths), 1000)

    def test_a_balancing_policy_reaches_the_time_limit_in_both(self):
        cpp = remps.Env({"cartpole": {}})
        py = CartPole()
        py.np_random = remps.Rng(5)
        (o_c, _), (o_p, _) = cpp.reset(seed=5), py.reset(5)
        for step in range(200):
            action = 1 if o_c[2] + 0.5 * o_c[3] > 0 else 0
            o_c, r_c, term_c, trunc_c, _ = cpp.step(action)
            o_p, r_p, term_p, trunc_p, _ = py.step(action)
            np.testing.assert_allclose(o_p, o_c, rtol=0, atol=1e-9,
                                       err_msg=f"step {step + 1}")
            self.assertAlmostEqual(r_p, r_c, delta=1e-8)
            self.assertFalse(term_c or term_p)
        self.assertTrue(trunc_c and trunc_p)

    def test_the_class_hosted_by_remps_env_plays_the_cpp_episodes(self):
        # The same class, made and stepped by remps's host in this interpreter
        # (the host points its np_random at the episode's stream).
        cpp = remps.Env({"cartpole": {}})
        hosted = remps.Env(CartPole)
        for env in (cpp, hosted):
            env.configure([8.0])
        choose = np.random.default_rng(3)
        (o_c, _), (o_h, _) = cpp.reset(seed=7), hosted.reset(seed=7)
        np.testing.assert_array_equal(o_h, o_c)
        for step in range(100):
            action = int(choose.integers(2))
            o_c, r_c, term_c, trunc_c, _ = cpp.step(action)
            o_h, r_h, term_h, trunc_h, _ = hosted.step(action)
            np.testing.assert_allclose(o_h, o_c, rtol=0, atol=1e-9,
                                       err_msg=f"step {step + 1}")
            self.assertEqual((term_h, trunc_h), (term_c, trunc_c))
            if term_c or trunc_c:
                (o_c, _), (o_h, _) = cpp.reset(), hosted.reset()


if __name__ == "__main__":
    unittest.main()
