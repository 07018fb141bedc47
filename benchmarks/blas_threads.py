"""BLAS threads on small-matrix kernels: one thread against the default, idle and under load.

Run with ``python benchmarks/blas_threads.py [--repeats N]``. Each kernel runs in a fresh
process with ``OPENBLAS_NUM_THREADS`` (and ``OMP_…``) set to 1 and to the machine's core count,
once with the machine otherwise idle and once beside a competing busy process (a pure-Python
spin loop on one core, as another user's job would be). The kernels are the hot loops the
``geomotion`` command now runs single-threaded (:mod:`geomotion.blas`): the coupled-flow
Pfaffian of one shape (boundary-element solve, no cache), one studio readout of the low-Re
serpenoid (spectral quadrature, many small products) and one exact displacement of the low-Re
three-link swimmer. The table gives the median time and the ratio default / one thread.
"""

from __future__ import annotations

import argparse
import multiprocessing
import os
import subprocess
import sys
import time

KERNELS = {
    "coupled Pfaffian, one shape": (
        "from geomotion.systems.locomotors import get_locomotor\n"
        "import numpy as np\n"
        "body = get_locomotor('high-re-swimmer-coupled')\n"
        "r = np.array([0.3, -0.5])\n"
        "body.pfaffian_values(r)\n"
        "def run():\n"
        "    body.pfaffian_values(r)\n"
    ),
    "serpenoid-low-re readout": (
        "from geomotion.studio import LocomotionSession\n"
        "s = LocomotionSession('serpenoid-low-re')\n"
        "s.readout()\n"
        "def run():\n"
        "    s.readout()\n"
    ),
    "low-re-swimmer displacement": (
        "from geomotion.locomotion import CircleGait, displacement\n"
        "from geomotion.locomotion.models import locomotion_model\n"
        "c = locomotion_model('low-re-swimmer').connection\n"
        "g = CircleGait([0, 0], 1.0)\n"
        "displacement(c, g)\n"
        "def run():\n"
        "    displacement(c, g)\n"
    ),
}

_TIMER = (
    "import time, statistics\n"
    "times = []\n"
    "for _ in range({repeats}):\n"
    "    t0 = time.perf_counter(); run(); times.append(time.perf_counter() - t0)\n"
    "print(statistics.median(times))\n"
)


def _spin(stop: float) -> None:
    """Keep one core busy until ``stop`` (time.monotonic())."""
    x = 0
    while time.monotonic() < stop:
        x += 1


def _time(setup: str, threads: int, repeats: int) -> float:
    """Median seconds of ``run()`` in a fresh process with ``threads`` BLAS threads."""
    env = {
        **os.environ,
        "OPENBLAS_NUM_THREADS": str(threads),
        "OMP_NUM_THREADS": str(threads),
        "MKL_NUM_THREADS": str(threads),
        "MPLBACKEND": "Agg",
    }
    env.pop("GEOMOTION_BLAS_THREADS", None)
    code = setup + _TIMER.format(repeats=repeats)
    out = subprocess.run(
        [sys.executable, "-c", code], capture_output=True, text=True, env=env, check=True
    )
    return float(out.stdout.strip().splitlines()[-1])


def main() -> None:
    """Print the table."""
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--repeats", type=int, default=7)
    args = parser.parse_args()
    cores = os.cpu_count() or 2
    print(f"| kernel | load | 1 thread (ms) | {cores} threads (ms) | ratio |")
    print("|---|---|---|---|---|")
    for name, setup in KERNELS.items():
        for load in ("idle", "one busy process"):
            spinner = None
            if load != "idle":
                spinner = multiprocessing.Process(target=_spin, args=(time.monotonic() + 600,))
                spinner.start()
            try:
                one = _time(setup, 1, args.repeats)
                many = _time(setup, cores, args.repeats)
            finally:
                if spinner is not None:
                    spinner.terminate()
                    spinner.join()
            print(
                f"| {name} | {load} | {1e3 * one:.1f} | {1e3 * many:.1f} | {many / one:.2f} |",
                flush=True,
            )


if __name__ == "__main__":
    main()
