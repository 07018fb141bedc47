"""Jumping benchmark: wall time of one simulated jump (target <= 20 ms), and the report sections.

Run with ``python benchmarks/jumping.py``; prints the best-of-N wall time of
:func:`geomotion.jumping.simulate_jump` for a vaulting jump (α₁ = 60°, ρ = 10: vault, unsupported
push, flight), an unsupported one (α₁ = 110°) and a stiff vault (α₁ = 30°, ρ = 1000), each with the
default rtol = 1e-10 and 64 trajectory samples per phase.

``--sections`` also times the report's chapter-6 sections (jump regimes, vaulting region,
flatness claim, in report order in one process, so that they share their jumps) and the PD
tracking section, each in a fresh process with empty caches (``GEOMOTION_CACHE`` and
``GEOMOTION_JIT_CACHE`` in a new folder): serially (one worker, nothing run side by side) and as
the report runs them (one worker per core). ``--baseline REV`` adds the same sections at a git
revision (its ``src`` exported to a temporary folder), e.g. the commit before issue 16. Each
configuration runs ``--repeats`` times; the best wall time is printed with its CPU time
(parent and workers).
"""

from __future__ import annotations

import json
import math
import os
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import geomotion.jumping as gj
from _revision import export_source  # benchmarks/ is the script's path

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


_SECTIONS = """
import json, os, resource, sys, time
import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt
from geomotion.studies import jumping, tracking

if sys.argv[1] == "serial":  # one core: no pool (the patches only exist from issue 16 on)
    os.sched_getaffinity = lambda pid: {0}
    try:
        from geomotion.studies.jumping import _cache
        _cache._workers = lambda: 1
    except ImportError:
        pass


def cpu():
    own = resource.getrusage(resource.RUSAGE_SELF)
    kids = resource.getrusage(resource.RUSAGE_CHILDREN)
    return own.ru_utime + own.ru_stime + kids.ru_utime + kids.ru_stime


out = {}
for study in (jumping.jump_regimes_study, jumping.vaulting_region_study,
              jumping.flatness_claim_study, tracking.tracking_study):
    start, used = time.perf_counter(), cpu()
    section = study(quick=False)
    out[section.title] = [time.perf_counter() - start, cpu() - used]
    for item in section.figures:
        plt.close(item.figure)
print(json.dumps(out))
"""


def _sections(src: Path, mode: str) -> dict[str, list[float]]:
    """Wall and CPU seconds of each section, in a fresh process with empty caches."""
    with tempfile.TemporaryDirectory() as cache:
        env = {**os.environ, "PYTHONPATH": str(src), "MPLBACKEND": "Agg",
               "GEOMOTION_CACHE": f"{cache}/c", "GEOMOTION_JIT_CACHE": f"{cache}/jit"}  # fmt: skip
        run = subprocess.run([sys.executable, "-c", _SECTIONS, mode], env=env, check=True,
                             capture_output=True, text=True)  # fmt: skip
    result: dict[str, list[float]] = json.loads(run.stdout.strip().splitlines()[-1])
    return result


def sections_report(baseline: str | None, repeats: int) -> None:
    """Print the sections' best wall time (and its CPU time) for each configuration."""
    here = Path(__file__).resolve().parents[1] / "src"
    with tempfile.TemporaryDirectory() as folder:
        runs = (
            [(f"{baseline}, serial", export_source(baseline, folder), "serial")] if baseline else []
        )
        runs += [("this tree, serial", here, "serial"), ("this tree, as the report", here, "pool")]
        best: dict[str, dict[str, list[float]]] = {}
        for _ in range(repeats):  # interleaved, so that a busy spell hits every configuration
            for label, src, mode in runs:
                for title, (wall, cpu) in _sections(src, mode).items():
                    kept = best.setdefault(label, {}).get(title)
                    if kept is None or wall < kept[0]:
                        best[label][title] = [wall, cpu]
    titles = list(next(iter(best.values())))
    print(f"report sections, best of {repeats} (wall s / CPU s, {os.cpu_count()} cores):")
    for title in titles:
        cells = "  ".join(f"{label}: {best[label][title][0]:6.2f} / {best[label][title][1]:6.2f}"
                          for label, _, _ in runs)  # fmt: skip
        print(f"  {title[:48]:48s}  {cells}")
    for label, _, _ in runs:
        wall = sum(v[0] for v in best[label].values())
        print(f"  total, {label}: {wall:.2f} s")


def main() -> None:
    import argparse

    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("--sweep", type=int, default=40, help="sweep size N (N × N points)")
    parser.add_argument("--sections", action="store_true", help="time the report sections")
    parser.add_argument("--baseline", help="also time the sections at this git revision")
    parser.add_argument("--repeats", type=int, default=2, help="runs of each configuration")
    args = parser.parse_args()
    if args.sections:
        sections_report(args.baseline, args.repeats)
        return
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
