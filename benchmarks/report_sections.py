"""Report sections: wall and CPU time of chosen studies, run as the report runs them.

Run with ``python benchmarks/report_sections.py [--quick] [--baseline REV] [--repeats N]
[STUDY ...]``. Each ``STUDY`` is ``module:function`` under ``geomotion.studies`` (default: the
locomotion chapter, ``locomotion.fields:locomotion_fields_study`` …
``contact_snake:contact_snake_study``, in report order). The studies run one after another in
one fresh process with empty caches (``GEOMOTION_CACHE`` and ``GEOMOTION_JIT_CACHE`` in a new
folder; ``--warm``: the user's) and one BLAS thread, as ``geomotion report`` runs them: so they
share what the process keeps, and the first pays for the code generation and the coupled-fluid
tabulations.
``--baseline REV`` runs the same studies at a git revision (its ``src`` exported to a temporary
folder), e.g. the commit before issue 16, interleaved with this tree's runs so that a busy spell
on a shared machine hits both. The best wall time of ``--repeats`` runs is printed with its CPU
time (parent and worker processes) and the ratio to the baseline.

``--compare --baseline REV`` instead checks that the studies report the same as at ``REV``:
every number (exactly, as ``repr``), table cell, claim, paragraph and caption, with the timings
masked (``runtime_s`` and the like; "1.2 s" in text; table columns headed "… s"), and every
figure as the hash of its PNG. It prints the differences and exits 1 if there are any.
"""

from __future__ import annotations

import argparse
import json
import os
import re
import subprocess
import sys
import tempfile
from pathlib import Path
from typing import Any

from _revision import export_source  # benchmarks/ is the script's path

DEFAULT = [
    "locomotion.fields:locomotion_fields_study",
    "locomotion.fields:body_frames_study",
    "locomotion.coupled:coupled_flow_study",
    "locomotion.gaits:pacing_study",
    "locomotion.gaits:gait_optimizer_study",
    "locomotion.empirical:empirical_study",
    "contact_snake:contact_snake_study",
]
#: numbers that are timings (left out of a comparison)
TIMINGS = {"runtime_s", "optimise_s", "solve_time_s", "flow_s", "nlp_s", "wall_s"}


def _masked(value: Any) -> Any:
    """``value`` with its timings taken out and every number as its exact ``repr``."""
    if isinstance(value, dict):
        return {str(k): _masked(v) for k, v in value.items() if k not in TIMINGS}
    if isinstance(value, list | tuple):
        return [_masked(v) for v in value]
    if isinstance(value, str):
        return re.sub(r"\d+(\.\d+)? s\b", "<t> s", value)
    if hasattr(value, "tolist"):
        return _masked(value.tolist())
    return repr(value)


def _digest(section: Any) -> dict[str, Any]:
    """Everything a section reports, timings masked; figures as hashes of their PNGs."""
    import hashlib
    import io

    tables = []
    for table in section.tables:
        drop = {i for i, h in enumerate(table.header) if str(h).endswith(" s")}
        rows = [[c for i, c in enumerate(r) if i not in drop] for r in table.rows]
        tables.append([table.title, list(table.header), _masked(rows)])
    figures = []
    for item in section.figures:
        png = io.BytesIO()
        item.figure.savefig(png, format="png", dpi=60, metadata={"Software": None})
        sha = hashlib.sha256(png.getvalue()).hexdigest()
        figures.append([item.name, _masked(item.caption), sha])
    claims = [
        _masked([c.statement, c.source, c.dissertation, c.ours, c.verdict, c.note])
        for c in section.claims
    ]
    return {"title": section.title, "paragraphs": _masked(section.paragraphs), "tables": tables,
            "numbers": _masked(section.numbers), "claims": claims, "figures": figures}  # fmt: skip


def _child(quick: bool, compare: bool, studies: list[str]) -> None:
    """Run the studies in this process (as the report does) and print their times as JSON."""
    import importlib
    import resource
    import time

    from geomotion.blas import limit_blas_threads

    limit_blas_threads()  # as the geomotion command does (one BLAS thread)
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    def cpu() -> float:
        own = resource.getrusage(resource.RUSAGE_SELF)
        kids = resource.getrusage(resource.RUSAGE_CHILDREN)
        return own.ru_utime + own.ru_stime + kids.ru_utime + kids.ru_stime

    out = []
    for spec in studies:
        module, name = spec.split(":")
        study = getattr(importlib.import_module("geomotion.studies." + module), name)
        start, used = time.perf_counter(), cpu()
        section = study(quick=quick)
        wall, spent = time.perf_counter() - start, cpu() - used
        out.append([spec, wall, spent, _digest(section) if compare else None])
        for item in section.figures:
            plt.close(item.figure)
    print(json.dumps(out))


def _run(
    src: Path, quick: bool, studies: list[str], compare: bool = False, warm: bool = False
) -> list[list[Any]]:
    """``[study, wall s, CPU s, digest]`` of each study, in a fresh process with empty caches."""
    with tempfile.TemporaryDirectory() as cache:
        env = {**os.environ, "PYTHONPATH": str(src), "MPLBACKEND": "Agg"}
        if not warm:
            env.update(GEOMOTION_CACHE=f"{cache}/c", GEOMOTION_JIT_CACHE=f"{cache}/jit")
        flags = ["--child", *(["--quick"] if quick else []), *(["--compare"] if compare else [])]
        run = subprocess.run([sys.executable, __file__, *flags, *studies], env=env, check=True,
                             capture_output=True, text=True)  # fmt: skip
    rows: list[list[Any]] = json.loads(run.stdout.strip().splitlines()[-1])
    return rows


def _differences(before: Any, after: Any, where: str = "") -> list[str]:
    """Where two digests differ (paths into them)."""
    if isinstance(before, dict) and isinstance(after, dict):
        out = [f"{where}/{k}: only in one" for k in sorted(set(before) ^ set(after))]
        for k in before:
            if k in after:
                out += _differences(before[k], after[k], f"{where}/{k}")
        return out
    if isinstance(before, list) and isinstance(after, list) and len(before) == len(after):
        return [d for i, (b, a) in enumerate(zip(before, after, strict=True))
                for d in _differences(b, a, f"{where}[{i}]")]  # fmt: skip
    return [] if before == after else [f"{where}: {before!r} -> {after!r}"[:300]]


def compare(baseline: Path, here: Path, quick: bool, studies: list[str]) -> int:
    """Print what differs between the studies' sections at ``baseline`` and here.

    Returns the number of studies that differ.
    """
    before = {row[0]: row[3] for row in _run(baseline, quick, studies, compare=True)}
    after = {row[0]: row[3] for row in _run(here, quick, studies, compare=True)}
    failed = 0
    for spec in studies:
        diffs = _differences(before[spec], after[spec])
        failed += bool(diffs)
        print(f"{spec}: {f'{len(diffs)} difference(s)' if diffs else 'the same'}", flush=True)
        for line in diffs[:20]:
            print(f"    {line}")
    return failed


def _timings(args: argparse.Namespace, here: Path) -> None:
    """Print the best wall (and its CPU) time of each study for each configuration."""
    with tempfile.TemporaryDirectory() as folder:
        runs = [(args.baseline, export_source(args.baseline, folder))] if args.baseline else []
        runs.append(("this tree", here))
        best: dict[str, dict[str, list[float]]] = {label: {} for label, _ in runs}
        for _ in range(args.repeats):  # interleaved: a busy spell hits every configuration
            for label, src in runs:
                for spec, wall, cpu, _ in _run(src, args.quick, args.studies, warm=args.warm):
                    kept = best[label].get(spec)
                    if kept is None or wall < kept[0]:
                        best[label][spec] = [wall, cpu]
    mode = "quick" if args.quick else "full"
    caches = "the user's caches" if args.warm else "cold caches"
    print(f"{mode} report sections, best of {args.repeats} (wall s / CPU s, "
          f"{os.cpu_count()} cores, {caches}):")  # fmt: skip
    for spec in args.studies:
        cells = "  ".join(f"{label}: {best[label][spec][0]:6.2f} / {best[label][spec][1]:6.2f}"
                          for label, _ in runs)  # fmt: skip
        if args.baseline:
            cells += f"  ({best[args.baseline][spec][0] / best['this tree'][spec][0]:.2f}×)"
        print(f"  {spec.split(':')[1]:26s} {cells}")
    for label, _ in runs:
        print(f"  total, {label}: {sum(v[0] for v in best[label].values()):.2f} s")


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("studies", nargs="*", default=DEFAULT, help="module:function")
    parser.add_argument("--quick", action="store_true", help="the quick report's studies")
    parser.add_argument("--baseline", help="also time the studies at this git revision")
    parser.add_argument("--repeats", type=int, default=2, help="runs of each configuration")
    parser.add_argument("--compare", action="store_true",
                        help="instead of timing, compare every number, table, claim, paragraph "
                        "and figure (PNG) with the baseline's, timings masked")  # fmt: skip
    parser.add_argument("--warm", action="store_true",
                        help="use the user's caches, not empty ones")  # fmt: skip
    parser.add_argument("--child", action="store_true", help=argparse.SUPPRESS)
    args = parser.parse_args()
    if args.child:
        _child(args.quick, args.compare, args.studies)
        return
    here = Path(__file__).resolve().parents[1] / "src"
    if not args.compare:
        _timings(args, here)
        return
    if not args.baseline:
        parser.error("--compare needs --baseline")
    with tempfile.TemporaryDirectory() as folder:
        failed = compare(export_source(args.baseline, folder), here, args.quick, args.studies)
    sys.exit(1 if failed else 0)


if __name__ == "__main__":
    main()
