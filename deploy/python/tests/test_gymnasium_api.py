"""Conformance with Gymnasium's documented API (gymnasium.Env,
gymnasium.vector.VectorEnv with same-step autoreset, spaces, the
RecordEpisodeStatistics wrapper), for a C++ environment, a vector of them, and
a Conf-MDP written in Python; and a run's policy used from Python. Gymnasium is
not installed here: these checks are written from its documentation."""

import os
import tempfile
import unittest

import numpy as np

import remps
from bad_envs import OldGymStep, Raises, Walk
from cartpole_numpy import CartPole

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.abspath(os.path.join(HERE, "..", "..", ".."))


def environments():
    """One C++ environment, the worked example, and a Python-defined one."""
    return {"cartpole": {"cartpole": {}}, "queue": "queue",
            "python cartpole": remps.python_environment(CartPole)}


class SpaceTest(unittest.TestCase):
    def test_samples_lie_in_their_space_and_follow_their_seed(self):
        for space in (remps.Box(-1.0, 2.0, shape=3),
                      remps.Box([-np.inf, 0.0, -np.inf], [np.inf, np.inf, 5.0]),
                      remps.Discrete(4), remps.MultiDiscrete([2, 3, 4])):
            with self.subTest(space=space):
                space.seed(7)
                first = [space.sample() for _ in range(50)]
                self.assertTrue(all(space.contains(x) for x in first))
                self.assertTrue(all(x in space for x in first))
                space.seed(7)
                np.testing.assert_array_equal(
                    np.array(first), np.array([space.sample() for _ in range(50)]))
                self.assertEqual(np.asarray(first[0]).shape, space.shape)

    def test_contains_refuses_what_is_outside(self):
        box = remps.Box(-1.0, 1.0, shape=2)
        self.assertFalse(box.contains([0.0, 1.5]))
        self.assertFalse(box.contains([0.0, np.nan]))
        self.assertFalse(box.contains([0.0]))
        self.assertFalse(box.contains("ab"))
        discrete = remps.Discrete(3)
        self.assertFalse(discrete.contains(3))
        self.assertFalse(discrete.contains(0.5))
        self.assertFalse(discrete.contains([1]))
        self.assertTrue(discrete.contains(np.int64(2)))


class EnvTest(unittest.TestCase):
    def test_reset_and_step_return_gymnasiums_tuples(self):
        for name, config in environments().items():
            with self.subTest(env=name):
                env = remps.Env(config)
                obs, info = env.reset(seed=3)
                self.assertIsInstance(info, dict)
                self.assertIsInstance(obs, np.ndarray)
                self.assertTrue(env.observation_space.contains(obs))
                env.action_space.seed(0)
                result = env.step(env.action_space.sample())
                self.assertEqual(len(result), 5)
                obs, reward, terminated, truncated, info = result
                self.assertTrue(env.observation_space.contains(obs))
                self.assertIsInstance(reward, float)
                self.assertIsInstance(terminated, bool)
                self.assertIsInstance(truncated, bool)
                self.assertIsInstance(info, dict)
                env.close()

    def test_a_seed_starts_the_stream_and_no_seed_continues_it(self):
        for name, config in environments().items():
            with self.subTest(env=name):
                env = remps.Env(config)
                played = []
                for _ in range(2):
                    starts = [env.reset(seed=11)[0]]
                    for _ in range(3):
                        self.play_to_the_end(env)
                        starts.append(env.reset()[0])
                    played.append(np.array(starts))
                np.testing.assert_array_equal(played[0], played[1])
                # reset() begins the next episode, not the seed's first again
                # (the queue starts every episode empty, whatever its seed).
                if name != "queue":
                    self.assertFalse(any(np.array_equal(played[0][0], s)
                                         for s in played[0][1:]))

    def test_no_seed_at_all_is_seeded_from_entropy(self):
        for name, config in environments().items():
            with self.subTest(env=name):
                starts = {remps.Env(config).reset(seed=None)[0].tobytes()
                          for _ in range(4)}
                if name != "queue":  # the queue starts empty, whatever its seed
                    self.assertGreater(len(starts), 1)

    def play_to_the_end(self, env, limit=100_000):
        env.action_space.seed(1)
        for _ in range(limit):
            _, _, terminated, truncated, _ = env.step(env.action_space.sample())
            if terminated or truncated:
                return
        self.fail("no episode end")

    def test_render_close_and_options(self):
        env = remps.Env("cartpole")
        self.assertIsNone(env.render_mode)
        self.assertIsNone(env.render())
        self.assertIs(env.unwrapped, env)
        with self.assertRaisesRegex(ValueError, "render nothing"):
            remps.Env("cartpole", render_mode="human")
        env.reset(seed=1, options={"omega": [3.0]})
        self.assertEqual(env.omega.tolist(), [3.0])
        with self.assertRaisesRegex(ValueError, "unknown reset option"):
            env.reset(options={"omgea": [3.0]})
        with self.assertRaisesRegex(ValueError, "seed must be an int"):
            env.reset(seed=1.5)
        env.close()
        with self.assertRaisesRegex(ValueError, "closed"):
            env.step(0)

    def test_the_time_limit_truncates_and_a_fall_terminates(self):
        env = remps.Env("cartpole")
        obs, _ = env.reset(seed=5)
        for _ in range(200):
            action = 1 if obs[2] + 0.5 * obs[3] > 0 else 0
            obs, _, terminated, truncated, _ = env.step(action)
            if terminated or truncated:
                break
        self.assertEqual((terminated, truncated), (False, True))
        self.assertEqual(env.spec.max_episode_steps, 200)
        env.reset(seed=5)
        for _ in range(200):
            _, _, terminated, truncated, _ = env.step(0)
            if terminated or truncated:
                break
        self.assertEqual((terminated, truncated), (True, False))


class VectorEnvTest(unittest.TestCase):
    def test_gymnasiums_vector_api_with_same_step_autoreset(self):
        for name, config in environments().items():
            with self.subTest(env=name):
                envs = remps.VectorEnv(config, num_envs=8, threads=2)
                self.assertEqual(envs.metadata["autoreset_mode"], "same-step")
                obs, info = envs.reset(seed=2)
                self.assertEqual(info, {})
                self.assertEqual(obs.shape, (8,) + envs.single_observation_space.shape)
                self.assertTrue(envs.observation_space.contains(obs))
                envs.action_space.seed(3)
                ended_once = False
                for _ in range(300):
                    actions = envs.action_space.sample()
                    obs, rewards, terminated, truncated, info = envs.step(actions)
                    self.assertEqual(rewards.shape, (8,))
                    self.assertEqual(terminated.dtype, np.bool_)
                    ended = terminated | truncated
                    if not ended.any():
                        self.assertNotIn("final_obs", info)
                        continue
                    ended_once = True
                    np.testing.assert_array_equal(info["_final_obs"], ended)
                    for k in range(8):
                        if ended[k]:
                            self.assertTrue(envs.single_observation_space.contains(
                                info["final_obs"][k]))
                            self.assertEqual(info["final_info"][k], {})
                        else:
                            self.assertIsNone(info["final_obs"][k])
                self.assertTrue(ended_once)

    def test_a_seed_makes_the_batch_and_threads_do_not_change_it(self):
        for name, config in environments().items():
            with self.subTest(env=name):
                runs = []
                for threads in (1, 2):
                    envs = remps.VectorEnv(config, num_envs=6, threads=threads)
                    first, _ = envs.reset(seed=4)
                    envs.action_space.seed(0)
                    steps = [envs.step(envs.action_space.sample())[0]
                             for _ in range(20)]
                    again, _ = envs.reset(seed=4)
                    np.testing.assert_array_equal(first, again)
                    runs.append(np.array([first] + steps))
                np.testing.assert_array_equal(runs[0], runs[1])

    def test_reset_without_a_seed_starts_every_copys_next_episode(self):
        envs = remps.VectorEnv("cartpole", num_envs=4)
        first, _ = envs.reset(seed=9)
        following, _ = envs.reset()
        self.assertFalse(np.array_equal(first, following))
        again = remps.VectorEnv("cartpole", num_envs=4)
        again.reset(seed=9)
        np.testing.assert_array_equal(again.reset()[0], following)
        with self.assertRaisesRegex(ValueError, "not a list"):
            envs.reset(seed=[1, 2, 3, 4])

    def test_episode_statistics_count_what_was_played(self):
        envs = remps.RecordEpisodeStatistics(
            remps.VectorEnv("cartpole", num_envs=5, threads=2))
        envs.reset(seed=1)
        returns, lengths = np.zeros(5), np.zeros(5, dtype=int)
        seen = 0
        envs.action_space.seed(2)
        for _ in range(200):
            _, rewards, terminated, truncated, info = envs.step(
                envs.action_space.sample())
            returns += rewards
            lengths += 1
            ended = terminated | truncated
            if ended.any():
                np.testing.assert_array_equal(info["_episode"], ended)
                np.testing.assert_allclose(info["episode"]["r"][ended],
                                           returns[ended])
                np.testing.assert_array_equal(info["episode"]["l"][ended],
                                              lengths[ended])
                self.assertTrue(np.all(info["episode"]["t"][ended] >= 0))
                seen += int(ended.sum())
                returns[ended], lengths[ended] = 0, 0
        self.assertGreater(seen, 0)
        self.assertEqual(envs.episode_count, seen)
        self.assertEqual(len(envs.return_queue), min(seen, 100))

    def test_a_single_envs_statistics(self):
        env = remps.RecordEpisodeStatistics(remps.Env("cartpole"))
        env.reset(seed=1)
        total, steps = 0.0, 0
        while True:
            _, reward, terminated, truncated, info = env.step(0)
            total += reward
            steps += 1
            if terminated or truncated:
                break
        self.assertAlmostEqual(info["episode"]["r"], total)
        self.assertEqual(info["episode"]["l"], steps)


class PythonConfMdpTest(unittest.TestCase):
    def test_check_env_passes_a_sound_class_and_names_a_broken_one(self):
        self.assertGreaterEqual(remps.check_env(CartPole, steps=300), 2)
        self.assertGreaterEqual(remps.check_env(Walk), 1)
        with self.assertRaisesRegex(
                ValueError, r"python environment .*bad_envs.py:Raises, step\(\) "
                            r"at step 3: ZeroDivisionError"):
            remps.check_env(Raises)

    def test_old_gyms_four_tuple_is_refused(self):
        env = remps.Env(OldGymStep)
        env.reset(seed=1)
        with self.assertRaisesRegex(ValueError, "old Gym step API"):
            env.step(1)

    def test_the_class_gets_its_params(self):
        env = remps.Env(CartPole, max_steps=7)
        self.assertEqual(env.spec.max_episode_steps, 7)
        self.assertEqual(env.configuration_space.names, ["force_magnitude"])

    def test_configuration_spaces_carry_names_and_units(self):
        self.assertEqual(remps.Env("cartpole").configuration_space.units, ["N"])
        self.assertIsNone(remps.Env(CartPole).configuration_space.units)
        space = remps.ConfigurationSpace([0.1], [5.0], [2.0], names=["friction"],
                                         units=["N s/m"])
        self.assertEqual(space.units, ["N s/m"])
        with self.assertRaisesRegex(ValueError, "units"):
            remps.ConfigurationSpace([0.1], [5.0], [2.0], units=["a", "b"])


class LoadPolicyTest(unittest.TestCase):
    def test_a_runs_policy_acts_in_its_environment_at_its_omega(self):
        config = os.path.join(ROOT, "deploy", "configs", "cartpole_remps.txt")
        with tempfile.TemporaryDirectory() as out:
            run = remps.run(config, out=out, timeout=120,
                            overrides=["iterations=3",
                                       "transitions_per_iteration=2000"])
            policy = remps.load_policy(run.run_dir)
            self.assertEqual(policy.iterations, 3)
            self.assertEqual(policy.omega.size, 1)
            self.assertGreater(policy.theta.size, 0)
            env = policy.make_env()
            np.testing.assert_array_equal(env.omega, policy.omega)
            obs, _ = env.reset(seed=0)
            for _ in range(20):
                action = policy.act(obs)
                self.assertTrue(env.action_space.contains(action))
                obs, _, terminated, truncated, _ = env.step(action)
                if terminated or truncated:
                    obs, _ = env.reset()
            with self.assertRaisesRegex(ValueError, "expected 4 numbers"):
                policy.act([1.0, 2.0])
        with self.assertRaisesRegex(ValueError, "holds no checkpoint.pb"):
            remps.load_policy(HERE)


if __name__ == "__main__":
    unittest.main()
