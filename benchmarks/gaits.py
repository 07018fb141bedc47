"""Gait benchmark: the geometric optimizer against optimisation by forward simulation.

Run with ``python benchmarks/gaits.py``. For each three-link system it prints, in one run:

* the geometric optimizer (:func:`geomotion.locomotion.gait_optimizer.optimize_gait`: exact
  gradients of the Magnus displacement and of the cost, SLSQP) — wall time and efficiency;
* the baseline the dissertation argues against: the same gait family as a Fourier series
  (order 3), each candidate's displacement found by integrating the reconstruction equation
  (``solve_ivp`` DOP853, rtol 1e-8, one connection call per right-hand side) and its cost from
  the sampled trajectory, optimised gradient-free (Nelder–Mead) with a penalty on the net
  rotation — wall time and efficiency;

and their ratios. Targets: a max-efficiency gait in ≤ 1 s, ≥ 20× faster than the baseline at
equal or better efficiency.
"""

from __future__ import annotations

import argparse
import time
from typing import Any

import numpy as np
from scipy.integrate import solve_ivp
from scipy.optimize import minimize

from geomotion.locomotion import CircleGait, FourierGait, build_connection, exact_displacement
from geomotion.locomotion.gait_costs import gait_costs
from geomotion.locomotion.gait_optimizer import optimize_gait
from geomotion.locomotion.paced_gait import PacedGait
from geomotion.systems.locomotors import get_locomotor

CASES: dict[str, dict[str, Any]] = {
    "low-re-swimmer": {"direction": "x", "cost": "pathlength", "centre": (0.0, 0.0), "r": 1.0},
    "high-re-swimmer": {"direction": "x", "cost": "inertial", "centre": (0.0, 0.0), "r": 1.0},
    "floating-snake": {"direction": "theta", "cost": "inertial", "centre": (1.2, 1.2), "r": 0.6},
}


def simulate(conn: Any, gait: FourierGait) -> np.ndarray:
    """Forward simulation of the reconstruction equation for one candidate gait."""

    def rhs(t: float, g: np.ndarray) -> np.ndarray:
        point = gait.point(np.array([t]))
        xi = -conn.values(point).connection[0] @ gait.velocity(np.array([t]))[0]
        c, s = np.cos(g[2]), np.sin(g[2])
        return np.array([c * xi[0] - s * xi[1], s * xi[0] + c * xi[1], xi[2]])

    return solve_ivp(rhs, (0, 1), np.zeros(3), method="DOP853", rtol=1e-8, atol=1e-10).y[:, -1]


def baseline(conn: Any, case: dict[str, Any], evaluations: int) -> tuple[float, float, int]:
    """Nelder–Mead over Fourier coefficients; returns (seconds, efficiency, evaluations)."""
    centre = np.array(case["centre"])
    order = 3
    start = np.zeros(2 + 4 * order)
    start[:2] = centre
    start[2] = case["r"]  # cos α1 of the first harmonic
    start[2 + 2 * order + 1] = -case["r"]  # sin α2: clockwise circle
    lo, hi = conn.shape_range

    def unpack(p: np.ndarray) -> FourierGait:
        cos = p[2 : 2 + 2 * order].reshape(order, 2)
        sin = p[2 + 2 * order :].reshape(order, 2)
        return FourierGait(p[:2], cos, sin)

    def efficiency(p: np.ndarray) -> float:
        gait = unpack(p)
        curve = gait.point(np.linspace(0, 1, 64, endpoint=False))
        if np.any(curve < lo) or np.any(curve > hi):
            return 0.0
        g = simulate(conn, gait)
        costs = gait_costs(conn, PacedGait.from_fourier(gait, 32))
        cost = costs.optimised(case["cost"])
        if case["direction"] == "theta":
            return abs(g[2]) / cost
        return np.hypot(g[0], g[1]) / cost - 10.0 * g[2] ** 2

    t0 = time.perf_counter()
    result = minimize(
        lambda p: -efficiency(p),
        start,
        method="Nelder-Mead",
        options={"maxfev": evaluations, "xatol": 1e-6, "fatol": 1e-9},
    )
    wall = time.perf_counter() - t0
    best = unpack(result.x)
    g = exact_displacement(conn, best)
    costs = gait_costs(conn, PacedGait.from_fourier(best, 32))
    cost = costs.optimised(case["cost"])
    moved = abs(g[2]) if case["direction"] == "theta" else float(np.hypot(g[0], g[1]))
    return wall, moved / cost, int(result.nfev)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("--evaluations", type=int, default=600, help="baseline budget")
    args = parser.parse_args()
    for name, case in CASES.items():
        conn = build_connection(get_locomotor(name))
        start = PacedGait.from_gait(CircleGait(list(case["centre"]), case["r"], clockwise=True), 16)
        optimize_gait(conn, start, direction=case["direction"], cost=case["cost"])  # warm-up
        t0 = time.perf_counter()
        result = optimize_gait(conn, start, direction=case["direction"], cost=case["cost"])
        ours = time.perf_counter() - t0
        wall, eta, count = baseline(conn, case, args.evaluations)
        print(
            f"{name:<16} {case['direction']:>5} {case['cost']:<10}  geometric {ours:6.2f} s "
            f"η = {result.efficiency:.6f} ({result.iterations} it)  |  forward simulation "
            f"{wall:7.1f} s η = {eta:.6f} ({count} sims)  |  ×{wall / ours:.0f} faster, "
            f"η ratio {result.efficiency / eta:.3f}"
        )


if __name__ == "__main__":
    main()
