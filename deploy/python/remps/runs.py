"""Experiment configs and runs from Python.

A config is a dict in protobuf's JSON mapping of ExperimentConfig (field names
as in idl/experiment.proto and the text files of deploy/configs/), or the
text format itself. ``run()`` validates it, writes it into the run directory
and runs ``remps run`` on it — in-process with actors=0, else a learner, a
configurator and that many actor processes — and returns the metrics as numpy
arrays.
"""

import csv
import inspect
import json
import os
import shutil
import subprocess
import sys
import tempfile
import threading

import numpy as np

from remps._core import core


class RunError(RuntimeError):
    """`remps run` failed; the message carries what it printed last."""


class Run:
    """A finished run: its directory, exit status, output and metrics."""

    def __init__(self, run_dir, output):
        self.run_dir = run_dir
        self.output = output
        self.metrics = read_csv(os.path.join(run_dir, "metrics.csv"))

    def __repr__(self):
        n = len(next(iter(self.metrics.values()), []))
        return f"Run({self.run_dir!r}, {n} iterations)"


def read_csv(path):
    """A CSV file with a header as {column: numpy array} (floats where every
    cell is a number or empty, strings otherwise)."""
    with open(path, newline="") as f:
        rows = list(csv.reader(f))
    if not rows:
        return {}
    columns = {}
    for k, name in enumerate(rows[0]):
        cells = [row[k] if k < len(row) else "" for row in rows[1:]]
        try:
            columns[name] = np.array([float(c) if c != "" else np.nan
                                      for c in cells])
        except ValueError:
            columns[name] = np.array(cells)
    return columns


def load_config(source):
    """A config as a dict, from a dict (checked), a text-format string or a
    path to a config file. Raises ValueError naming what is wrong."""
    if isinstance(source, dict):
        return json.loads(core().config_json_from_text(config_text(source)))
    text = source
    if isinstance(source, os.PathLike) or (
            isinstance(source, str) and "\n" not in source
            and os.path.exists(source)):
        with open(source) as f:
            text = f.read()
    return json.loads(core().config_json_from_text(text))


def config_text(config):
    """The text format of a config dict (validated)."""
    return core().config_text_from_json(json.dumps(config))


def python_environment(source, class_name=None, path=None, **params):
    """The environment config of a Conf-MDP written in Python.

    source: a class (its module file is used), a path to a .py file, or a
    module name; class_name: the class in it (default: the class's own name);
    params: numbers passed to the class as keyword arguments.
    """
    if inspect.isclass(source):
        class_name = class_name or source.__name__
        source = os.path.abspath(inspect.getfile(source))
    elif str(source).endswith(".py"):
        source = os.path.abspath(str(source))
    if not class_name:
        raise ValueError("python_environment: name the class")
    options = {"module": str(source), "class": class_name}
    if path:
        options["path"] = os.path.abspath(path)
    return {"registered": {"name": "python", "options": options,
                           "params": {k: float(v) for k, v in params.items()}}}


def _remps_executable():
    candidates = [os.environ.get("REMPS_BIN_DIR"), core().bin_dir()]
    for directory in candidates:
        if directory and os.access(os.path.join(directory, "remps"), os.X_OK):
            return os.path.join(directory, "remps")
    found = shutil.which("remps")
    if not found:
        raise RunError("cannot find the remps executable (set REMPS_BIN_DIR)")
    return found


def run(config, out=None, actors=0, overrides=(), domain=None, timeout=None,
        echo=False, progress=None):
    """Runs an experiment and returns a Run.

    config: a dict, text, or a config file's path. out: the run directory
    (default: a new temporary one); one that holds a run already is refused
    before anything is written. actors: 0 for in-process, else the number
    of actor processes. overrides: "path=value" settings (remps run --set).
    domain: the DDS domain (default: remps run's). timeout: seconds, then the
    run is stopped. echo: print remps's output as it comes. progress: called
    with each line of remps's output as it comes (one per iteration, "done:
    …" at the end), without its newline.
    """
    if isinstance(config, dict):
        text = config_text(config)
    else:
        text = config_text(load_config(config))
    if out is not None and os.path.exists(os.path.join(out, "metrics.csv")):
        raise RunError(f"run directory '{out}' already holds a run "
                       "(metrics.csv); choose another out")
    run_dir = out or tempfile.mkdtemp(prefix="remps-run-")
    # The config goes to remps through a file of its own, outside the run
    # directory (remps writes the run's config.txt there itself): a run that
    # remps refuses leaves the directory as it was.
    with tempfile.NamedTemporaryFile("w", prefix="remps-config-",
                                     suffix=".txt", delete=False) as f:
        f.write(text)
        config_path = f.name
    try:
        return _run(config_path, run_dir, actors, overrides, domain, timeout,
                    echo, progress)
    finally:
        os.unlink(config_path)


def _run(config_path, run_dir, actors, overrides, domain, timeout, echo,
         progress):
    command = [_remps_executable(), "run", config_path, "--out", run_dir,
               "--actors", str(int(actors))]
    if domain is not None:
        command += ["--domain", str(int(domain))]
    for setting in overrides:
        command += ["--set", setting]
    process = subprocess.Popen(command, stdout=subprocess.PIPE,
                               stderr=subprocess.STDOUT, text=True)
    lines = []

    def relay():
        for line in process.stdout:
            lines.append(line)
            if echo:
                sys.stdout.write(line)
            if progress is not None:
                progress(line.rstrip("\n"))

    reader = threading.Thread(target=relay, daemon=True)
    reader.start()
    try:
        status = process.wait(timeout=timeout)
    except subprocess.TimeoutExpired:
        process.terminate()
        process.wait()
        raise RunError(f"remps run did not end within {timeout} s")
    except BaseException:
        process.terminate()
        process.wait()
        raise
    finally:
        reader.join(timeout=10)
        process.stdout.close()
    output = "".join(lines)
    if status != 0:
        tail = "".join(lines[-15:])
        raise RunError(f"remps run exited with status {status}:\n{tail}")
    return Run(run_dir, output)
