"""How cost grows with problem size, with the fitted exponent of each series.

Run with ``python benchmarks/scaling.py [--quick]``. Each series times one front door over a
range of sizes in this process (BLAS on one thread, as the command line runs it) and fits
``time ∝ size^p`` by least squares on the logarithms:

* ``plan`` of the Minitaur (torque cost) against knots, 50 … 800;
* ``plan`` of planar serial chains (TOML-equivalent ``planar_serial_chain``) against degrees of
  freedom, 2 … 5, at 100 knots (the sympy model is built outside the timing);
* the gait optimizer (low-Re swimmer, com frame, max efficiency) against waypoints, 8 … 64, with
  refinement off (one solve at that count), and refined as the optimizer does by default (from 8
  waypoints, doubled with warm starts up to 16, 32, 64; ``tol=0`` so every level runs);
* the constraint curvature (x, y, θ) of the low-Re swimmer against grid points, 25² … 201²;
* a 30 × 30 jump sweep (≈ 6 ms a point) on 1 and 2 local processes and on a two-process Dask
  LocalCluster, its points in chunks and, as the baseline in the same run, one point a task
  (``--sweeps``: this row alone).

The first call of each series warms the caches and is not timed. Prints a Markdown table.
"""

from __future__ import annotations

import argparse
import time
from collections.abc import Callable
from typing import Any

import numpy as np

from geomotion.blas import limit_blas_threads


def _best(func: Callable[[], Any], repeats: int) -> float:
    """Best wall time of ``repeats`` calls, s."""
    times = []
    for _ in range(repeats):
        t0 = time.perf_counter()
        func()
        times.append(time.perf_counter() - t0)
    return min(times)


def _exponent(sizes: list[float], times: list[float]) -> float:
    """Least-squares slope of log time against log size."""
    slope, _ = np.polyfit(np.log(sizes), np.log(times), 1)
    return float(slope)


def plan_against_knots(knots: list[int]) -> list[float]:
    """Minitaur torque plans, s."""
    from geomotion.planning import plan
    from geomotion.systems import get_system

    leg = get_system("minitaur")
    points = {"start": [0.1, -0.2], "goal": [-0.1, -0.22]}
    plan(leg, knots=knots[0], **points)
    return [_best(lambda k=k: plan(leg, knots=k, **points), 2) for k in knots]


def plan_against_dof(dofs: list[int]) -> list[float]:
    """Joint-space plans of n-link planar chains at 100 knots, s."""
    from geomotion.mechanics.chains import Link, planar_serial_chain
    from geomotion.planning import plan

    out = []
    for n in dofs:
        length, mass = 1.0 / n, 1.0 / n  # a uniform rod of 1 m and 1 kg in n links
        link = Link(length=length, mass=mass, com=length / 2, inertia=mass * length**2 / 12)
        arm = planar_serial_chain(f"arm{n}", [link] * n)
        start, goal = np.zeros(n), np.full(n, 0.8 / n)
        plan(arm, start_q=start, goal_q=goal, knots=20)  # warm: compiled evaluators
        out.append(_best(lambda a=arm, s=start, g=goal: plan(a, start_q=s, goal_q=g), 2))
    return out


def gait_against_waypoints(counts: list[int]) -> list[float]:
    """One max-efficiency solve at each waypoint count (refinement off), s."""
    from geomotion.locomotion import CircleGait, PacedGait
    from geomotion.locomotion.gait_optimizer import optimize_gait
    from geomotion.locomotion.models import locomotion_model

    conn = locomotion_model("low-re-swimmer").connection
    out = []
    for n in counts:
        start = PacedGait.from_gait(CircleGait([0.0, 0.0], 1.0, clockwise=True), n)
        out.append(_best(lambda s=start, m=n: optimize_gait(conn, s, max_waypoints=m), 1))
    return out


def refined_gait_against_waypoints(counts: list[int]) -> list[float]:
    """The optimizer's own path: from 8 waypoints, doubled (warm-started) up to each count, s."""
    from geomotion.locomotion import CircleGait, PacedGait
    from geomotion.locomotion.gait_optimizer import optimize_gait
    from geomotion.locomotion.models import locomotion_model

    conn = locomotion_model("low-re-swimmer").connection
    start = PacedGait.from_gait(CircleGait([0.0, 0.0], 1.0, clockwise=True), 8)
    return [
        _best(lambda m=n: optimize_gait(conn, start, max_waypoints=m, tol=0.0), 1) for n in counts
    ]


def ccf_against_grid(grids: list[int]) -> list[float]:
    """CCF (x, y, θ) of the low-Re swimmer on grid × grid shapes, s."""
    from geomotion.locomotion import constraint_curvature, shape_grid
    from geomotion.locomotion.models import locomotion_model

    conn = locomotion_model("low-re-swimmer").connection
    out = []
    for g in grids:
        _, mesh = shape_grid([conn.shape_range] * 2, g)
        constraint_curvature(conn.values(mesh))
        out.append(_best(lambda m=mesh: constraint_curvature(conn.values(m)), 3))
    return out


def sweep_against_workers(points: int) -> dict[str, float]:
    """A points × points jump sweep on 1 and 2 local processes and a 2-process Dask cluster."""
    from geomotion.jumping import run_jump_sweep

    angles, stiffness = np.linspace(30, 120, points), np.linspace(0.5, 50, points)
    out = {}
    for label, options in (("1 process", {"workers": 1}), ("2 processes", {"workers": 2})):
        t0 = time.perf_counter()
        run_jump_sweep(angles, stiffness, progress=False, **options)
        out[label] = time.perf_counter() - t0
    from dask.distributed import Client, LocalCluster

    from geomotion import sweep_executors

    chunk = sweep_executors.DASK_CHUNK_POINTS
    with LocalCluster(n_workers=2, threads_per_worker=1, processes=True) as cluster:
        with Client(cluster) as client:
            for label, size in (
                ("Dask LocalCluster, 2 workers", chunk),
                ("the same, one point a task (before chunks)", 1),
            ):
                sweep_executors.DASK_CHUNK_POINTS = size
                try:
                    t0 = time.perf_counter()
                    run_jump_sweep(angles, stiffness, progress=False, executor=client)
                    out[label] = time.perf_counter() - t0
                finally:
                    sweep_executors.DASK_CHUNK_POINTS = chunk
    return out


def main() -> None:
    """Print the scaling table."""
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--quick", action="store_true", help="smaller ranges")
    parser.add_argument("--sweeps", action="store_true", help="only the sweep row")
    args = parser.parse_args()
    limit_blas_threads()
    quick = args.quick
    series = [
        (
            "plan (Minitaur) against knots",
            [50, 100, 200] if quick else [50, 100, 200, 400, 800],
            plan_against_knots,
        ),
        ("plan (planar chain) against DOF", [2, 3] if quick else [2, 3, 4, 5], plan_against_dof),
        (
            "gait optimisation against waypoints",
            [8, 16] if quick else [8, 16, 32, 64],
            gait_against_waypoints,
        ),
        (
            "gait optimisation refined from 8 waypoints to",
            [16, 32] if quick else [16, 32, 64],
            refined_gait_against_waypoints,
        ),
        ("CCF against grid points", [25, 51] if quick else [25, 51, 101, 201], ccf_against_grid),
    ]
    print("| series | sizes | times (s) | fitted exponent |")
    print("|---|---|---|---|")
    for title, sizes, run in [] if args.sweeps else series:
        times = run(sizes)
        measure = [s * s for s in sizes] if "grid" in title else sizes
        shown = ", ".join(f"{s}²" if "grid" in title else str(s) for s in sizes)
        print(
            f"| {title} | {shown} | {', '.join(f'{t:.3g}' for t in times)} | "
            f"{_exponent(measure, times):.2f} |",
            flush=True,
        )
    timings = sweep_against_workers(6 if quick else 30)
    row = ", ".join(f"{k}: {v:.2f}" for k, v in timings.items())
    print(f"| jump sweep {'6 × 6' if quick else '30 × 30'} | workers | {row} | — |")


if __name__ == "__main__":
    main()
