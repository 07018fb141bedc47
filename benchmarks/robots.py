"""URDF robots: geomotion against Drake on the Panda, and how a robot plan's cost grows.

Run with ``python benchmarks/robots.py [--quick]`` (not a test; prints Markdown tables).

1. The Panda start–stop (home → home + (1, 1, 0, 0.75, 0, 1, 0) rad, T = 1 s, 50 knots, URDF
   velocity and position limits, gravity 9.81 m/s²) solved by geomotion (compiled exact node
   Hessians) and by Drake (DirectCollocation + IPOPT, gradients only) in this run, both
   re-scored by Pinocchio on 2001 samples, beside the joint-space quintic.
2. The first-run cost: the same plan in a fresh compile cache (symbolic build and compilation),
   then warm (the compiled functions loaded by the robot's model key).
3. Solve time against knots (25 … 400) on the Panda and against joints (2, 3, 6, 7: the
   double pendulum, the Solo leg, the UR5, the Panda) at 50 knots, with ``time ∝ size^p``
   fitted by least squares on the logarithms. Build (warm) and solve are reported apart.
"""

from __future__ import annotations

import argparse
import os
import tempfile
import time

import numpy as np

from geomotion.blas import limit_blas_threads

PANDA_MOVE = np.array([1.0, 1.0, 0.0, 0.75, 0.0, 1.0, 0.0])
DOF_MOVES = {
    "double-pendulum": np.array([1.0, -0.8]),
    "solo-leg": np.array([0.3, -0.6, 1.0]),
    "ur5": np.array([1.2, 0.6, -0.9, 0.6, 0.8, 0.0]),
    "panda": PANDA_MOVE,
}


def _exponent(sizes: list[float], times: list[float]) -> float:
    slope, _ = np.polyfit(np.log(sizes), np.log(times), 1)
    return float(slope)


def _plan(name: str, knots: int):  # type: ignore[no-untyped-def]
    from geomotion.planning import plan
    from geomotion.robots import load_robot

    robot = load_robot(name)
    return plan(robot, start_q=robot.home, goal_q=robot.home + DOF_MOVES[name], knots=knots)


def peers(knots: int) -> None:
    from geomotion.robots import load_robot
    from geomotion.robots.comparison import compare_with_drake

    panda = load_robot("panda")
    result = compare_with_drake(panda, panda.home, panda.home + PANDA_MOVE, 1.0, knots)
    d = result.to_dict()
    print(f"\n### Panda start–stop against Drake ({knots} knots, same run)\n")
    print("| solver | ∫‖τ‖² re-scored [N²m²s] | solve [s] | iterations | peak speed / limit |")
    print("|---|---|---|---|---|")
    for key, label in (("geomotion", "geomotion"), ("drake", "Drake"), ("quintic", "quintic")):
        solve = d["times"].get(f"{key}_solve_s", float("nan"))
        its = d["iterations"].get(key, 0)
        print(f"| {label} | {d['scores'][key]:.2f} | {solve:.3f} | {its} | "
              f"{d['peak_speed_ratio'][key]:.3f} |")  # fmt: skip
    print(f"\ngeomotion / Drake − 1 = {d['cost_gap']:+.3%}; Drake / geomotion solve time = "
          f"{d['speedup']:.1f}×; quintic / geomotion = "
          f"{d['scores']['quintic'] / d['scores']['geomotion']:.3f}")  # fmt: skip


def first_run() -> None:
    saved = os.environ.get("GEOMOTION_JIT_CACHE")
    with tempfile.TemporaryDirectory() as cache:
        os.environ["GEOMOTION_JIT_CACHE"] = cache
        t0 = time.perf_counter()
        cold = _plan("panda", 50)
        cold_wall = time.perf_counter() - t0
        t0 = time.perf_counter()
        warm = _plan("panda", 50)
        warm_wall = time.perf_counter() - t0
    if saved is None:
        os.environ.pop("GEOMOTION_JIT_CACHE", None)
    else:
        os.environ["GEOMOTION_JIT_CACHE"] = saved
    print("\n### First run and warm run (Panda, 50 knots, torque cost)\n")
    print("| run | build [s] | solve [s] | wall [s] |\n|---|---|---|---|")
    print(f"| first (cold compile cache) | {cold.build_time_s:.2f} | {cold.solve_time_s:.3f} | "
          f"{cold_wall:.2f} |")  # fmt: skip
    print(f"| warm (compiled functions loaded) | {warm.build_time_s:.2f} | "
          f"{warm.solve_time_s:.3f} | {warm_wall:.2f} |")  # fmt: skip


def scaling(knots_list: list[int], names: list[str]) -> None:
    _plan("panda", knots_list[0])  # compile once (cached), not timed
    print("\n### Panda plan against knots\n\n| knots | build [s] | solve [s] | iterations |")
    print("|---|---|---|---|")
    solves = []
    for knots in knots_list:
        result = _plan("panda", knots)
        solves.append(result.solve_time_s)
        print(f"| {knots} | {result.build_time_s:.2f} | {result.solve_time_s:.3f} | "
              f"{result.iterations} |")  # fmt: skip
    print(f"\nfitted exponent (solve ∝ knots^p): p = {_exponent(knots_list, solves):.2f}")
    print("\n### Plan against joints (50 knots)\n\n| robot | joints | build [s] | solve [s] |")
    print("|---|---|---|---|")
    dofs, times = [], []
    for name in names:
        _plan(name, 50)
        result = _plan(name, 50)
        dofs.append(result.system.dim)
        times.append(result.solve_time_s)
        print(f"| {name} | {result.system.dim} | {result.build_time_s:.2f} | "
              f"{result.solve_time_s:.3f} |")  # fmt: skip
    print(f"\nfitted exponent (solve ∝ joints^p): p = {_exponent(dofs, times):.2f}")


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("--quick", action="store_true", help="fewer sizes, no first-run cost")
    args = parser.parse_args()
    limit_blas_threads(1)
    peers(50)
    if not args.quick:
        first_run()
    scaling([25, 50, 100] if args.quick else [25, 50, 100, 200, 400], list(DOF_MOVES))


if __name__ == "__main__":
    main()
