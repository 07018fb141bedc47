"""Compiling a URDF arm's node functions: one long C function against the same cut in parts.

Run with ``python benchmarks/jit_compile.py [--quick] [--robots panda ur5]`` (not a test;
prints a Markdown table). For each robot's torque-cost node Hessian and integrand (with its
first derivatives), the C source CasADi writes is compiled twice in this run with the flags
geomotion uses (``-Og`` above 0.5 MB, else ``-O2``): as written (one straight-line function,
the baseline) and cut into parts (:mod:`geomotion.planning._c_split`, what geomotion compiles).
Reported: statements, compile wall time, evaluation time of 196 nodes (the 49 intervals × 4
Gauss nodes of a 50-knot plan; best of 30 after a warm-up) and whether both libraries give the
same bits on random inputs.
"""

from __future__ import annotations

import argparse
import tempfile
import time
from pathlib import Path

import casadi as ca
import numpy as np

from geomotion.blas import limit_blas_threads
from geomotion.planning._jit import _build, _generated, _source

NODES = 196


def _compile(source: str, folder: Path, name: str, stem: str) -> tuple[Path, float]:
    """geomotion's own compile of ``source`` (its compiler and flags) and its wall time."""
    library = folder / f"{stem}.so"
    start = time.perf_counter()
    if not _build(source, name, library):
        raise SystemExit(f"could not compile {stem}")
    return library, time.perf_counter() - start


def _evaluate(name: str, library: Path, inputs: np.ndarray) -> tuple[list[np.ndarray], float]:
    mapped = ca.external(name, str(library)).map(NODES)
    out = [np.asarray(v) for v in mapped.call([inputs])]
    best = np.inf
    for _ in range(30):
        start = time.perf_counter()
        mapped(inputs)
        best = min(best, time.perf_counter() - start)
    return out, best


def compare(robot_name: str, folder: Path) -> list[str]:
    """Table rows for one robot's node Hessian and integrand."""
    from geomotion.planning._node import NodeModel
    from geomotion.robots import load_robot

    node = NodeModel(load_robot(robot_name), "torque")
    inputs = np.random.default_rng(0).uniform(-1, 1, (node.size, NODES))
    rows = []
    for what, name, differentiable in (("hessian", "node_hessian", False),
                                       ("value", "integrand", True)):  # fmt: skip
        fn = getattr(node, what)
        whole, cut = _generated(fn, differentiable), _source(fn, differentiable)
        lib_whole, t_whole = _compile(whole, folder, name, f"{robot_name}_{name}_whole")
        lib_cut, t_cut = _compile(cut, folder, name, f"{robot_name}_{name}_cut")
        out_whole, e_whole = _evaluate(name, lib_whole, inputs)
        out_cut, e_cut = _evaluate(name, lib_cut, inputs)
        same = all(np.array_equal(a, b) for a, b in zip(out_whole, out_cut, strict=True))
        rows.append(
            f"| {robot_name} | {name} | {fn.n_instructions()} | {t_whole:.1f} | {t_cut:.1f} | "
            f"×{t_whole / t_cut:.1f} | {e_whole * 1e3:.2f} | {e_cut * 1e3:.2f} | "
            f"{'yes' if same else 'NO'} |"
        )
        print(rows[-1], flush=True)
    return rows


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("--quick", action="store_true", help="the UR5 only")
    parser.add_argument("--robots", nargs="+", default=None, help="catalogue names")
    args = parser.parse_args()
    limit_blas_threads(1)
    robots = args.robots or (["ur5"] if args.quick else ["panda", "ur5"])
    print("| robot | function | SX instructions | compile whole [s] | compile cut [s] | ratio "
          f"| eval whole [ms/{NODES}] | eval cut [ms/{NODES}] | same bits |")  # fmt: skip
    print("|---|---|---|---|---|---|---|---|---|")
    with tempfile.TemporaryDirectory() as tmp:
        for name in robots:
            compare(name, Path(tmp))


if __name__ == "__main__":
    main()
