"""Shared pieces of the sweep tests: picklable points and a real ``geomotion`` subprocess."""

from __future__ import annotations

import os
import subprocess
import sys
import time
from pathlib import Path

import numpy as np

from geomotion.errors import InvalidParameterError

SRC = Path(__file__).resolve().parents[2] / "src"

# a 5 × 4 jump sweep: 20 points, about 0.5 s of simulation
JUMP = ["jump-sweep", "--front-leg-angle", "40:100:5", "--stiffness", "1:10:4"]
POINTS = 20


def noisy_square(config, seed):
    """A random point: the seed matters, so rows show which seed computed them."""
    rng = np.random.default_rng(seed)
    return {"a": config["a"], "y": config["a"] ** 2, "noise": float(rng.random())}


def slow_square(config, seed):
    time.sleep(0.05)
    return noisy_square(config, seed)


def failing_at_three(config, seed):
    if config["a"] == 3:
        raise InvalidParameterError("a = 3 is not allowed here")
    return noisy_square(config, seed)


def wider_for_odd(config, seed):
    row = noisy_square(config, seed)
    if config["a"] % 2:
        row["odd"] = True
    return row


def start(args, *, delay=0.0, cwd=None, **kwargs):
    """``geomotion ARGS`` in a subprocess (``GEOMOTION_SWEEP_DELAY`` seconds after each point)."""
    env = dict(os.environ, PYTHONPATH=f"{SRC}{os.pathsep}{os.environ.get('PYTHONPATH', '')}")
    env["GEOMOTION_SWEEP_DELAY"] = str(delay)
    return subprocess.Popen(
        [sys.executable, "-m", "geomotion", *args],
        env=env,
        cwd=cwd,
        stdout=subprocess.PIPE,
        stderr=subprocess.PIPE,
        text=True,
        **kwargs,
    )


def data_rows(path):
    """Data rows in a table now (0 if it does not exist yet)."""
    try:
        return max(Path(path).read_bytes().count(b"\n") - 1, 0)
    except FileNotFoundError:
        return 0


def wait_for_rows(path, count, process, timeout=60.0):
    """Wait until ``path`` holds ``count`` data rows while ``process`` runs."""
    deadline = time.monotonic() + timeout
    while data_rows(path) < count:
        assert process.poll() is None, process.communicate()
        assert time.monotonic() < deadline, "the sweep did not start"
        time.sleep(0.02)
