"""Contact-weighted snake study (app. A.4–A.5): optimal gaits against the number of wavelengths.

Run with ``python benchmarks/contact_snake.py`` (about 3–4 minutes on 2 cores: the elbow-down
cases need several hundred SLSQP iterations). For contact = normal, elbow-up and elbow-down and
n = 1, 2, 3 wavelengths it prints the maximum-efficiency and the maximum-displacement gait's net
translation per cycle (body lengths), efficiency (translation / power-metric path length), solver
iterations and time, and whether a shape bound is active. Each optimisation starts from a
clockwise circle of radius 3 rad/m about the straight shape.
"""

from __future__ import annotations

import time

import numpy as np

from geomotion.locomotion import CircleGait, PacedGait, build_connection
from geomotion.locomotion.gait_optimizer import optimize_gait
from geomotion.systems.locomotors import get_locomotor


def main() -> None:
    start = PacedGait.from_gait(CircleGait([0.0, 0.0], 3.0, clockwise=True), 16)
    print(f"{'contact':<11}{'n':>2}  {'objective':<13}{'|g_xy|':>8}{'η':>9}  it    s  bound")
    for contact in ("normal", "elbow-up", "elbow-down"):
        for waves in (1, 2, 3):
            params = {"contact": contact, "wavelengths": float(waves)}
            conn = build_connection(get_locomotor("contact-snake", params))
            for objective in ("efficiency", "displacement"):
                t0 = time.perf_counter()
                res = optimize_gait(conn, start, objective=objective)
                wall = time.perf_counter() - t0
                moved = float(np.hypot(*res.displacement[:2]))
                flag = "yes" if res.active_bounds else "no"
                state = "" if res.success else f"  ({res.status})"
                print(
                    f"{contact:<11}{waves:>2}  {objective:<13}{moved:8.4f}{res.efficiency:9.4f}"
                    f"  {res.iterations:3d} {wall:5.1f}  {flag}{state}",
                    flush=True,
                )


if __name__ == "__main__":
    main()
