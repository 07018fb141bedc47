"""Studio benchmark: the latency of one live readout after a control point is dragged.

Run with ``python benchmarks/studio.py [--systems a,b] [--repeats N]``. For every catalogue
locomotor in its own frame and in minimum-perturbation coordinates it drags one control point
of an 8-point gait ``N`` times and prints the median and the worst time of
:meth:`geomotion.studio.LocomotionSession.readout` (exact and Stokes displacement, length, the
costs at 64 waypoints and the efficiency), beside the same readout with the costs left out (the
displacement alone), so the cost of each part shows, and the time to compute the animation
(three cycles of :func:`geomotion.locomotion.motion.body_motion` and its figure data), which
the page does only when asked. Target (issue 14): ≤ 100 ms per readout for the three-link
systems on a 2-core machine.
"""

from __future__ import annotations

import argparse
import time

import numpy as np

from geomotion.locomotion.motion import body_motion
from geomotion.locomotion.reconstruction import displacement
from geomotion.studio import LocomotionSession
from geomotion.studio.animation import animation_data
from geomotion.systems.locomotors import LOCOMOTORS


def _time_drags(session: LocomotionSession, repeats: int) -> tuple[list[float], list[float]]:
    """Readout times and displacement-only times over ``repeats`` drags, s."""
    lo, hi = session.connection.shape_range
    session.preset((0.5 * (lo + hi),) * 2, (0.3 * (hi - lo),) * 2, count=8)
    session.readout()  # warm-up: evaluators built, frame solved
    full, bare = [], []
    base = session.points.copy()
    for k in range(repeats):
        points = base.copy()
        points[0, 0] += 0.01 * (hi - lo) * np.sin(k + 1.0)
        session.set_points(points)
        t0 = time.perf_counter()
        session.readout()
        full.append(time.perf_counter() - t0)
        t0 = time.perf_counter()
        displacement(session.connection, session.gait())
        bare.append(time.perf_counter() - t0)
    return full, bare


def main() -> None:
    """Print the latency table."""
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--systems", default=",".join(LOCOMOTORS))
    parser.add_argument("--repeats", type=int, default=7)
    parser.add_argument(
        "--blas-threads", type=int, default=1, help="BLAS threads (the studio server uses 1)"
    )
    args = parser.parse_args()
    from threadpoolctl import threadpool_limits

    threadpool_limits(limits=args.blas_threads, user_api="blas")
    print(
        "| system | frame | readout median (ms) | worst (ms) | displacement only (ms) "
        "| animation (ms) |"
    )
    print("|---|---|---|---|---|---|")
    for name in args.systems.split(","):
        for frame in (None, "minimum-perturbation"):
            session = LocomotionSession(name, frame=frame)
            full, bare = _time_drags(session, args.repeats)
            t0 = time.perf_counter()
            animation_data(body_motion(session.model, session.gait(), cycles=3))
            animated = time.perf_counter() - t0
            print(
                f"| {name} | {frame or 'own'} | {1e3 * np.median(full):.0f} | "
                f"{1e3 * max(full):.0f} | {1e3 * np.median(bare):.0f} | {1e3 * animated:.0f} |",
                flush=True,
            )


if __name__ == "__main__":
    main()
