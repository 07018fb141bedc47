"""Jumping benchmark: wall time of one simulated jump (target <= 20 ms).

Run with ``python benchmarks/jumping.py``; prints the best-of-N wall time of
:func:`geomotion.jumping.simulate_jump` for a vaulting jump (α₁ = 60°, ρ = 10: vault, unsupported
push, flight), an unsupported one (α₁ = 110°) and a stiff vault (α₁ = 30°, ρ = 1000), each with the
default rtol = 1e-10 and 64 trajectory samples per phase.
"""

from __future__ import annotations

import math
import time

import geomotion.jumping as gj

CASES = {
    "vault (α1 = 60°, ρ = 10)": (60.0, 10.0),
    "unsupported (α1 = 110°, ρ = 10)": (110.0, 10.0),
    "stiff vault (α1 = 30°, ρ = 1000)": (30.0, 1000.0),
}


def jump_time(alpha1_deg: float, rho: float, repeats: int = 20) -> tuple[float, gj.JumpResult]:
    jumper = gj.Jumper.from_stiffness_ratio(rho, front_leg_angle=math.radians(alpha1_deg))
    gj.simulate_jump(jumper)  # warm-up
    best = math.inf
    result = None
    for _ in range(repeats):
        start = time.perf_counter()
        result = gj.simulate_jump(jumper)
        best = min(best, time.perf_counter() - start)
    assert result is not None
    return best, result


def sweep_time(workers: int, size: int) -> float:
    """Wall time of a size × size α1 × ρ sweep (with the hypothetical jumps) on a local pool."""
    import numpy as np

    start = time.perf_counter()
    gj.run_jump_sweep(
        np.linspace(30.0, 120.0, size),
        np.geomspace(0.5, 100.0, size),
        executor="process",
        workers=workers,
        progress=False,
    )
    return time.perf_counter() - start


def main() -> None:
    import argparse

    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("--sweep", type=int, default=40, help="sweep size N (N × N points)")
    args = parser.parse_args()
    for label, (alpha1, rho) in CASES.items():
        wall, result = jump_time(alpha1, rho)
        print(
            f"one jump, {label}: {wall * 1e3:.2f} ms  "
            f"[{' > '.join(result.phase_sequence)}; launch {result.launch_angle_deg:.2f}°, "
            f"aim {result.aim_angle_deg:.2f}°]"
        )
    if args.sweep > 0:
        one = sweep_time(1, args.sweep)
        two = sweep_time(2, args.sweep)
        print(
            f"{args.sweep} × {args.sweep} sweep (vault + hypothetical jump per point): "
            f"{one:.2f} s on 1 worker, {two:.2f} s on 2 workers, speed-up {one / two:.2f}×"
        )


if __name__ == "__main__":
    main()
