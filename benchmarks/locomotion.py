"""Locomotion benchmark: CCF grids, exact displacement, coupled added mass per shape.

Run with ``python benchmarks/locomotion.py`` (BLAS limited to one thread, as the library's
command line does). Prints best-of-N wall times of

* the constraint curvature functions (x, y, θ) with exact derivatives on a 101×101 shape grid
  and at 256 random shapes (the gait optimizer's batch size), for each three-link system
  (target ≤ 10 ms on the grid) and the serpenoid continua (33 Chebyshev points; target ≤ 50 ms),
  beside the implementation before issue 16 (``tests/locomotion/ccf_reference.py``: generated
  link Jacobians and stacked small matmuls, the serpenoid's (N, 2, K, …) arrays,
  ``np.linalg.inv``) measured in the same run,
* the exact displacement (SE(2) reconstruction, rtol 1e-10) of a circle gait, against DOP853
  with one connection evaluation per right-hand side,
* the coupled potential-flow added mass of the three-link swimmer per shape point (BEM with
  96 panels per link), and the whole-Pfaffian cost per shape,

each against a baseline measured in the same run: the CCF from central finite differences of A
on the same grid (what a hand-written script would do) and, for the BEM, the decoupled
closed-form added mass.
"""

from __future__ import annotations

import argparse
import math
import sys
import time
from collections.abc import Callable
from pathlib import Path
from typing import Any

import numpy as np

from geomotion.blas import limit_blas_threads
from geomotion.locomotion import (
    CircleGait,
    build_connection,
    constraint_curvature,
    exact_displacement,
    shape_grid,
)
from geomotion.locomotion.curvature import lie_bracket
from geomotion.mechanics.potential_flow import ellipse_chain_added_mass
from geomotion.systems.locomotors import get_locomotor

THREE_LINK = ("floating-snake", "high-re-swimmer", "low-re-swimmer")
CONTINUA = ("serpenoid-low-re", "serpenoid-high-re", "contact-snake")
TARGETS = {name: 10.0 for name in THREE_LINK} | {"serpenoid-low-re": 50.0, "contact-snake": 50.0}


def previous_ccf() -> Callable[[Any, np.ndarray], np.ndarray] | None:
    """The CCF pipeline before issue 16 (kept in the tests), or None outside a checkout."""
    sys.path.insert(0, str(Path(__file__).resolve().parents[1]))
    try:
        from tests.locomotion import ccf_reference as reference
    except ImportError:
        return None

    def ccf(conn: Any, mesh: np.ndarray) -> np.ndarray:
        values = reference.reference_values(conn.locomotor, mesh)
        return reference.constraint_curvature(values)

    return ccf


def best(func: Callable[[], Any], repeats: int) -> float:
    func()  # warm-up (compilation, caches)
    wall = math.inf
    for _ in range(repeats):
        start = time.perf_counter()
        func()
        wall = min(wall, time.perf_counter() - start)
    return wall


def finite_difference_ccf(conn: Any, mesh: np.ndarray, h: float = 1e-5) -> np.ndarray:
    """Baseline: D from A alone, derivatives by central differences (4 extra grid evaluations)."""
    a = conn.values(mesh).connection
    d = []
    for k in range(2):
        e = np.zeros(2)
        e[k] = h
        d.append((conn.values(mesh + e).connection - conn.values(mesh - e).connection) / (2 * h))
    curl = d[0][..., :, 1] - d[1][..., :, 0]
    return -curl + lie_bracket(a[..., :, 0], a[..., :, 1])


def adaptive_baseline(conn: Any, gait: Any) -> np.ndarray:
    """Baseline: DOP853 (solve_ivp) calling the connection once per right-hand side."""
    from scipy.integrate import solve_ivp

    def rhs(t: float, g: np.ndarray) -> np.ndarray:
        point = gait.point(np.array([t]))
        xi = -conn.values(point).connection[0] @ gait.velocity(np.array([t]))[0]
        c, s = np.cos(g[2]), np.sin(g[2])
        return np.array([c * xi[0] - s * xi[1], s * xi[0] + c * xi[1], xi[2]])

    sol = solve_ivp(rhs, (0.0, 1.0), np.zeros(3), method="DOP853", rtol=1e-10, atol=1e-12)
    return sol.y[:, -1]


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("--grid", type=int, default=101, help="CCF grid points per axis")
    parser.add_argument("--repeats", type=int, default=5)
    args = parser.parse_args()

    limit_blas_threads(1)
    previous = previous_ccf()
    print(
        f"CCF (x, y, θ) with exact derivatives on a {args.grid}×{args.grid} grid and at 256 "
        f"shapes, best of {args.repeats}: now | before issue 16 (same run) | finite differences"
    )
    for name in THREE_LINK + CONTINUA:
        conn = build_connection(get_locomotor(name))
        lo, hi = conn.shape_range
        inset = 1e-4 * (hi - lo)  # room for the finite-difference baseline's steps
        _, mesh = shape_grid([(lo + inset, hi - inset)] * 2, args.grid)
        batch = np.random.default_rng(0).uniform(lo + inset, hi - inset, (256, 2))
        exact = best(lambda c=conn, m=mesh: constraint_curvature(c.values(m)), args.repeats)
        small = best(lambda c=conn, m=batch: constraint_curvature(c.values(m)), 10 * args.repeats)
        fd = best(lambda c=conn, m=mesh: finite_difference_ccf(c, m), args.repeats)
        gap = np.max(
            np.abs(
                finite_difference_ccf(conn, mesh) - constraint_curvature(conn.values(mesh))[..., 0]
            )
        )
        before = ""
        if previous is not None and hasattr(conn, "locomotor"):  # (a table has no former path)
            old = best(lambda c=conn, m=mesh: previous(c, m), args.repeats)
            old_small = best(lambda c=conn, m=batch: previous(c, m), 10 * args.repeats)
            now, then = constraint_curvature(conn.values(mesh)), previous(conn, mesh)
            change = np.max(np.abs(now - then)) / np.max(np.abs(then))
            before = (
                f" | before {old * 1e3:6.1f} ms (×{old / exact:.1f}; 256: "
                f"{old_small * 1e3:.2f} ms, ×{old_small / small:.1f}; max |ΔD|/|D| {change:.0e})"
            )
        target = f"  (target ≤ {TARGETS[name]:g} ms)" if name in TARGETS else ""
        print(
            f"  {name:<18} {exact * 1e3:6.1f} ms (256: {small * 1e3:.2f} ms){before} | "
            f"finite differences {fd * 1e3:6.1f} ms (×{fd / exact:.1f}, max |ΔD| {gap:.1e})"
            f"{target}"
        )

    print("exact displacement of a circle gait (centre 0,0, radius 1, rtol 1e-10)")
    for name in THREE_LINK + ("serpenoid-low-re",):
        conn = build_connection(get_locomotor(name))
        radius = 1.0 if name in THREE_LINK else 3.0
        gait = CircleGait([0.0, 0.0], radius)
        wall = best(lambda c=conn, g=gait: exact_displacement(c, g), 3)
        base = best(lambda c=conn, g=gait: adaptive_baseline(c, g), 1)
        g = exact_displacement(conn, gait)
        gap = np.max(np.abs(g - adaptive_baseline(conn, gait)))
        print(
            f"  {name:<20} {wall * 1e3:8.1f} ms   DOP853 per point {base * 1e3:8.1f} ms "
            f"(×{base / wall:.0f}, max |Δg| {gap:.1e})   "
            f"g = ({g[0]:+.5f}, {g[1]:+.5f}, {g[2]:+.5f})"
        )

    print("coupled added mass of the three-link swimmer (96 panels per link), per shape")
    swimmer = get_locomotor("high-re-swimmer-coupled")
    decoupled = get_locomotor("high-re-swimmer")
    poses = swimmer.element_poses(np.array([0.7, -0.4]))  # type: ignore[attr-defined]
    axes = np.array([link.semi_axes for link in swimmer.links])  # type: ignore[attr-defined]
    bem = best(lambda: ellipse_chain_added_mass(poses[:, :2], poses[:, 2], axes, 1.0), 10)
    whole = best(lambda: swimmer.pfaffian_values(np.array([0.7, -0.4])), 10)  # type: ignore[attr-defined]
    closed = best(lambda: decoupled.pfaffian(np.array([0.7, -0.4])), 10)
    print(f"  BEM fluid mass matrix     {bem * 1e3:8.2f} ms")
    print(
        f"  coupled Pfaffian          {whole * 1e3:8.2f} ms   (decoupled closed form "
        f"{closed * 1e3:.3f} ms, ×{whole / closed:.0f})"
    )
    count = 25 * 25
    print(f"  default 25×25 tabulation  ≈ {count * whole:6.1f} s (cached on disk after the first)")


if __name__ == "__main__":
    main()
