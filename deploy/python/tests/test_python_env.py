"""Environments written in Python, run by remps: in-process and in actor
processes (one interpreter each), with REPS (which needs no model) and with
REMPS on a model fitted to what actors collected from it; and every way a
Python environment can misbehave fails its episode with a message naming the
environment and the step."""

import fcntl
import os
import subprocess
import tempfile
import unittest

import numpy as np

import remps

HERE = os.path.dirname(os.path.abspath(__file__))


_reservations = []


def test_domain():
    """A DDS domain no other test process holds, reserved the way
    tests/test_domain.h does: an exclusive lock on one file per domain, held
    until this process ends."""
    locks = os.path.join(tempfile.gettempdir(), "remps-test-domains")
    os.makedirs(locks, exist_ok=True)
    for offset in range(223):
        domain = 10 + (os.getpid() + offset) % 223
        f = open(os.path.join(locks, f"{domain}.lock"), "a")
        try:
            fcntl.flock(f, fcntl.LOCK_EX | fcntl.LOCK_NB)
        except OSError:
            f.close()
            continue
        _reservations.append(f)
        return domain
    raise RuntimeError("no free DDS domain")


def reps_config(environment, iterations=3, transitions=3000):
    return {
        "name": "python-env",
        "environment": environment,
        "policy": {"linear_softmax": {}},
        "algorithm": {"reps": {"epsilon": 0.01}},
        "transitions_per_iteration": transitions,
        "iterations": iterations,
        "seed": 3,
    }


class PythonEnvironmentRunTest(unittest.TestCase):
    def setUp(self):
        self.dir = tempfile.TemporaryDirectory(prefix="remps-python-env-")

    def tearDown(self):
        self.dir.cleanup()

    def out(self, name):
        return os.path.join(self.dir.name, name)

    def test_two_actor_processes_reproduce_the_in_process_run(self):
        env = remps.python_environment(os.path.join(HERE, "cartpole_numpy.py"),
                                       "CartPole")
        env["initial_omega"] = [8.0]
        config = reps_config(env)
        local = remps.run(config, out=self.out("local"), timeout=120)
        distributed = remps.run(config, out=self.out("two"), actors=2,
                                domain=test_domain(), timeout=120)
        self.assertEqual(len(local.metrics["return_mean"]), 3)
        for column, values in local.metrics.items():
            if column.endswith("_s"):
                continue  # timings
            np.testing.assert_array_equal(distributed.metrics[column], values,
                                          err_msg=column)

    def test_the_numpy_cartpole_runs_as_the_cpp_one_does(self):
        env = remps.python_environment(os.path.join(HERE, "cartpole_numpy.py"),
                                       "CartPole")
        python = remps.run(reps_config(env), out=self.out("python"),
                           timeout=120)
        cpp = remps.run(reps_config({"cartpole": {}}), out=self.out("cpp"),
                        timeout=120)
        for column in ("samples", "episodes", "return_mean", "kl", "theta_0",
                       "theta_9"):
            np.testing.assert_allclose(python.metrics[column],
                                       cpp.metrics[column], rtol=1e-9,
                                       err_msg=column)

    def test_remps_learns_with_a_model_fitted_to_what_actors_collected(self):
        env = remps.python_environment(os.path.join(HERE, "cartpole_numpy.py"),
                                       "CartPole")
        env["initial_omega"] = [8.0]
        config = {
            "name": "python-remps",
            "environment": env,
            "policy": {"linear_softmax": {}},
            "algorithm": {"remps": {"epsilon": 0.01,
                                    "dual_regularisation": 0.0001,
                                    "projection": "PROJECTION_STATE_KERNEL"}},
            "transitions_per_iteration": 3000,
            "iterations": 2,
        }
        config_path = self.out("remps.txt")
        with open(config_path, "w") as f:
            f.write(remps.config_text(config))
        remps_bin = os.path.join(remps._remps.bin_dir(), "remps")
        data, model = self.out("data"), self.out("model.pb")
        for args in (["collect", config_path, "--out", data, "--transitions",
                      "4000", "--actors", "2", "--omega-range", "2:12"],
                     ["fit", data, "--out", model, "--hidden", "8",
                      "--epochs", "2"]):
            done = subprocess.run([remps_bin] + args, capture_output=True,
                                  text=True, timeout=120)
            self.assertEqual(done.returncode, 0, done.stdout + done.stderr)
        self.assertTrue(os.path.exists(os.path.join(data, "actor-1.rec")))
        run = remps.run(config, out=self.out("remps"), timeout=120,
                        overrides=[f"model.learned_model_path={model}"])
        self.assertEqual(len(run.metrics["omega_0"]), 2)
        self.assertTrue(np.all(np.isfinite(run.metrics["kl"][1:])))

    def test_keyword_arguments_come_from_the_params(self):
        env = remps.python_environment(os.path.join(HERE, "cartpole_numpy.py"),
                                       "CartPole", max_steps=7)
        run = remps.run(reps_config(env, iterations=1), out=self.out("short"),
                        timeout=120)
        self.assertEqual(run.metrics["length_mean"][0], 7.0)

    def test_a_misbehaving_environment_fails_its_episode_by_name(self):
        cases = {
            "Raises": "ZeroDivisionError: the model of the plant divided by zero",
            "ReturnsNan": "observation[0] is nan",
            "WrongShape": "returned an observation of 2 values; "
                          "observation_space has 1",
            "OutsideItsSpace": "observation[0] = 1000.000000 is outside "
                               "observation_space",
            "BadReward": "returned the reward inf",
        }
        for name, why in cases.items():
            with self.subTest(name):
                env = remps.python_environment(os.path.join(HERE, "bad_envs.py"),
                                               name)
                with self.assertRaises(remps.RunError) as failed:
                    remps.run(reps_config(env, iterations=1),
                              out=self.out(name), timeout=120)
                message = str(failed.exception)
                self.assertIn(f"python environment {HERE}/bad_envs.py:{name}",
                              message)
                self.assertIn("step() at step 3", message)
                self.assertIn(why, message)
                # Nothing of the failed iteration was recorded.
                metrics = os.path.join(self.out(name), "metrics.csv")
                if os.path.exists(metrics):
                    with open(metrics) as f:
                        self.assertEqual(len(f.readlines()), 1)  # the header

    def test_a_missing_method_or_module_is_named_before_the_run(self):
        env = remps.python_environment(os.path.join(HERE, "bad_envs.py"),
                                       "NoStep")
        with self.assertRaises(remps.RunError) as failed:
            remps.run(reps_config(env), out=self.out("nostep"), timeout=120)
        self.assertIn("bad_envs.py:NoStep has no 'step'", str(failed.exception))
        env = remps.python_environment(os.path.join(HERE, "absent.py"), "X")
        with self.assertRaises(remps.RunError) as failed:
            remps.run(reps_config(env), out=self.out("absent"), timeout=120)
        self.assertIn("absent.py", str(failed.exception))

    def test_a_failure_in_an_actor_process_stops_the_run_with_its_message(self):
        env = remps.python_environment(os.path.join(HERE, "bad_envs.py"),
                                       "Raises")
        with self.assertRaises(remps.RunError) as failed:
            remps.run(reps_config(env, iterations=1), out=self.out("actor"),
                      actors=1, domain=test_domain(), timeout=120)
        message = str(failed.exception)
        # Whichever of the actor's workers failed first: its first episode.
        self.assertRegex(message, r"every actor failed its work in iteration "
                         r"0; actor 0: episode \d+: python environment")
        self.assertIn("ZeroDivisionError", message)

    def test_observations_too_wide_for_batches_are_refused_before_launch(self):
        env = remps.python_environment(os.path.join(HERE, "bad_envs.py"),
                                       "Wide")
        out = self.out("wide")
        with self.assertRaises(remps.RunError) as failed:
            remps.run(reps_config(env, iterations=1, transitions=100), out=out,
                      actors=1, domain=test_domain(), timeout=120)
        message = str(failed.exception)
        self.assertIn("5000-dimensional observations", message)
        self.assertIn("--actors 0", message)
        # Refused before any process ran: no run was recorded.
        self.assertFalse(os.path.exists(os.path.join(out, "metrics.csv")))

    def test_the_same_environment_runs_in_process(self):
        env = remps.python_environment(os.path.join(HERE, "bad_envs.py"),
                                       "Wide", at=1000)
        run = remps.run(reps_config(env, iterations=1, transitions=100),
                        out=self.out("wide-local"), timeout=120)
        self.assertEqual(len(run.metrics["iteration"]), 1)


if __name__ == "__main__":
    unittest.main()
