"""The build's Python package installs with pip, offline, into a venv, and the
installed copy is the one imported there (not the build tree's)."""

import os
import subprocess
import sys
import tempfile
import unittest

import remps

PACKAGE_ROOT = os.path.dirname(os.path.dirname(os.path.abspath(remps.__file__)))


class InstallTest(unittest.TestCase):
    def test_pip_installs_the_build_into_a_venv_offline(self):
        self.assertTrue(os.path.isfile(os.path.join(PACKAGE_ROOT, "pyproject.toml")),
                        f"{PACKAGE_ROOT} has no pyproject.toml (rerun cmake)")
        with tempfile.TemporaryDirectory() as tmp:
            venv = os.path.join(tmp, "venv")
            subprocess.run([sys.executable, "-m", "venv", "--system-site-packages",
                            venv], check=True, timeout=120)
            python = os.path.join(venv, "bin", "python")
            pip = subprocess.run(
                [python, "-m", "pip", "install", "--no-build-isolation",
                 "--no-index", "--no-cache-dir", PACKAGE_ROOT],
                capture_output=True, text=True, timeout=300)
            self.assertEqual(pip.returncode, 0, pip.stdout + pip.stderr)
            environment = {k: v for k, v in os.environ.items() if k != "PYTHONPATH"}
            probe = subprocess.run(
                [python, "-c",
                 "import remps; e = remps.Env('cartpole');"
                 "obs, info = e.reset(seed=1); print(remps.__file__);"
                 "print(len(e.step(0)))"],
                capture_output=True, text=True, timeout=60, cwd=tmp,
                env=environment)
            self.assertEqual(probe.returncode, 0, probe.stderr)
            where, parts = probe.stdout.split()
            self.assertTrue(where.startswith(venv), where)
            self.assertEqual(parts, "5")


if __name__ == "__main__":
    unittest.main()
