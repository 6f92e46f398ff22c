"""The Python API: configs in and out, runs returning numpy arrays, and the
registry's environments stepped one at a time and in batches."""

import os
import tempfile
import unittest

import numpy as np

import remps

ROOT = os.path.abspath(os.path.join(os.path.dirname(__file__), "..", "..", ".."))
CARTPOLE_REMPS = os.path.join(ROOT, "deploy", "configs", "cartpole_remps.txt")


class ConfigTest(unittest.TestCase):
    def test_a_config_file_a_text_and_a_dict_give_one_config(self):
        from_file = remps.load_config(CARTPOLE_REMPS)
        self.assertIn("cartpole", from_file["environment"])
        with open(CARTPOLE_REMPS) as f:
            self.assertEqual(remps.load_config(f.read()), from_file)
        self.assertEqual(remps.load_config(from_file), from_file)
        self.assertIn('name: "cartpole-remps"', remps.config_text(from_file))

    def test_a_bad_config_is_refused_naming_what_is_wrong(self):
        config = remps.load_config(CARTPOLE_REMPS)
        config["algorithm"]["remps"]["epsilon"] = -1
        with self.assertRaisesRegex(ValueError, "algorithm.remps.epsilon"):
            remps.config_text(config)
        with self.assertRaisesRegex(ValueError, "environmnt"):
            remps.config_text({"environmnt": {}})
        with self.assertRaisesRegex(ValueError, "no environment 'nope'"):
            remps.Env("nope")

    def test_registered_names_include_the_worked_example(self):
        self.assertIn("queue", remps.environment_names())
        self.assertIn("python", remps.environment_names())


class RunTest(unittest.TestCase):
    def test_a_run_returns_its_metrics_as_arrays(self):
        with tempfile.TemporaryDirectory() as out:
            run = remps.run(CARTPOLE_REMPS, out=out,
                            overrides=["iterations=3",
                                       "transitions_per_iteration=3000"],
                            timeout=120)
            self.assertEqual(run.run_dir, out)
            self.assertTrue(os.path.exists(os.path.join(out, "metrics.csv")))
        self.assertEqual(run.metrics["iteration"].tolist(), [0.0, 1.0, 2.0])
        self.assertEqual(run.metrics["return_mean"].dtype, np.float64)
        self.assertTrue(np.all(run.metrics["samples"] >= 3000))

    def test_progress_comes_line_by_line_and_a_taken_directory_is_refused(self):
        with tempfile.TemporaryDirectory() as out:
            seen = []
            remps.run(CARTPOLE_REMPS, out=out,
                      overrides=["iterations=2",
                                 "transitions_per_iteration=2000"],
                      timeout=120, progress=seen.append)
            self.assertTrue(any(line.startswith("iteration    1 (2/2)")
                                for line in seen), seen)
            self.assertTrue(seen[-1].startswith("done: 2 iterations"), seen)
            before = sorted(os.listdir(out))
            with self.assertRaisesRegex(remps.RunError, "already holds a run"):
                remps.run(CARTPOLE_REMPS, out=out, timeout=60)
            self.assertEqual(sorted(os.listdir(out)), before)

    def test_a_failing_run_raises_with_remps_message(self):
        with tempfile.TemporaryDirectory() as out:
            with self.assertRaisesRegex(remps.RunError,
                                        "override iterations: 'x' is not"):
                remps.run(CARTPOLE_REMPS, out=out, overrides=["iterations=x"],
                          timeout=60)


class EnvTest(unittest.TestCase):
    def test_an_episode_is_a_function_of_its_seed(self):
        env = remps.Env({"cartpole": {}, "initial_omega": [5.0]})
        self.assertEqual(env.omega.tolist(), [5.0])
        self.assertEqual(env.action_space, remps.Discrete(2))
        first = [env.reset(seed=4)[0]] + [env.step(1)[0] for _ in range(5)]
        second = [env.reset(seed=4)[0]] + [env.step(1)[0] for _ in range(5)]
        np.testing.assert_array_equal(np.array(first), np.array(second))

    def test_bad_actions_and_configurations_are_refused(self):
        env = remps.Env("queue")
        with self.assertRaisesRegex(ValueError, "before reset|no running"):
            env.step(1)
        env.reset(seed=1)
        with self.assertRaisesRegex(ValueError, "action"):
            env.step(2)
        with self.assertRaisesRegex(ValueError, "service_rate"):
            env.configure([9.0])


class VectorEnvTest(unittest.TestCase):
    def test_it_steps_every_copy_and_starts_ended_episodes_again(self):
        envs = remps.VectorEnv({"cartpole": {}}, num_envs=64, seed=3)
        obs, _ = envs.reset()
        self.assertEqual(obs.shape, (64, 4))
        ended = np.zeros(64, dtype=bool)
        for _ in range(250):
            obs, reward, terminated, truncated, _ = envs.step(np.zeros(64))
            self.assertEqual(reward.shape, (64,))
            self.assertEqual(terminated.dtype, np.bool_)
            done = terminated | truncated
            # A new episode starts inside the start box of the cart-pole.
            self.assertTrue(np.all(np.abs(obs[done]) <= 0.05))
            final = envs.final_observations
            self.assertTrue(np.all(np.abs(final[terminated][:, [0, 2]]).max(axis=1)
                                   > 0.2))
            ended |= done
        self.assertTrue(ended.all())  # always pushing left falls soon

    def test_threads_do_not_change_the_result(self):
        results = []
        for threads in (1, 2):
            envs = remps.VectorEnv("cartpole", num_envs=1000, seed=9,
                                   threads=threads)
            envs.reset()
            pick = np.random.default_rng(0)
            rewards = [envs.step(pick.integers(2, size=1000))[1]
                       for _ in range(50)]
            results.append(np.array(rewards))
        np.testing.assert_array_equal(results[0], results[1])

    def test_copy_k_plays_the_episodes_of_its_own_seed(self):
        many = remps.VectorEnv("queue", num_envs=5, seed=11)
        self.assertEqual(many.reset()[0].shape, (5, 1))
        actions = np.ones(5)
        rows = [many.step(actions)[0][3] for _ in range(10)]
        again = remps.VectorEnv("queue", num_envs=5, seed=11)
        again.reset()
        np.testing.assert_array_equal(
            np.array(rows), np.array([again.step(actions)[0][3]
                                      for _ in range(10)]))

    def test_a_bad_batch_of_actions_is_refused_before_any_step(self):
        envs = remps.VectorEnv("cartpole", num_envs=4)
        before, _ = envs.reset(seed=5)
        with self.assertRaisesRegex(ValueError, "row 2"):
            envs.step(np.array([0, 1, 3, 0]))
        with self.assertRaisesRegex(ValueError, "expected 4"):
            envs.step(np.zeros(3))
        with self.assertRaisesRegex(ValueError, "num_envs"):
            remps.VectorEnv("cartpole", num_envs=0)
        after, _, _, _, _ = envs.step(np.zeros(4))
        # The refused batches stepped nothing: the first step equals that of
        # copies that saw no refused batch.
        fresh = remps.VectorEnv("cartpole", num_envs=4)
        np.testing.assert_array_equal(fresh.reset(seed=5)[0], before)
        np.testing.assert_array_equal(fresh.step(np.zeros(4))[0], after)

    def test_rng_draws_remps_stream(self):
        a, b = remps.Rng(42), remps.Rng(42)
        self.assertEqual(a.next_u64(), b.next_u64())
        x = a.normal(size=(2, 3))
        self.assertEqual(x.shape, (2, 3))
        np.testing.assert_array_equal(x, b.normal(size=(2, 3)))
        u = a.uniform(-1.0, 1.0, size=1000)
        self.assertTrue(np.all((u >= -1.0) & (u < 1.0)))
        self.assertTrue(0 <= a.integers(10) < 10)


if __name__ == "__main__":
    unittest.main()
