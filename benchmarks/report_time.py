"""The whole report's wall time, this tree against a baseline revision, and the same figures.

Run with ``python benchmarks/report_time.py [--quick] [--cold] [--baseline REV] [--repeats N]``.
Each run is ``geomotion report`` in a fresh process (``geomotion.cli.main`` with this tree's
``src``, or the baseline revision's exported with ``git archive``), the two trees interleaved so
that a busy spell on a shared machine hits both. Warm (the default): both share one cache
folder, filled by a first run of this tree that is not timed; ``--cold``: every run gets empty
caches (``GEOMOTION_CACHE``, ``GEOMOTION_JIT_CACHE``). It prints each run's wall time, the best
of each tree, and whether the last runs of the two trees wrote byte-identical figures.
"""

from __future__ import annotations

import argparse
import json
import os
import shutil
import tempfile
from pathlib import Path

from _revision import export_source, time_geomotion  # benchmarks/ is the script's path

ROOT = Path(__file__).resolve().parents[1]


def run_report(source: Path, cache: Path, out: Path, quick: bool) -> float:
    """Wall time of one ``geomotion report`` from ``source``, s."""
    return time_geomotion(
        source, cache, ["report", "--out", str(out)] + (["--quick"] if quick else [])
    )


def figures_differing(a: Path, b: Path) -> list[str]:
    """Names of the PNGs that differ between two reports (or exist in one only)."""
    names = {p.name for p in (a / "figures").glob("*.png")} | {
        p.name for p in (b / "figures").glob("*.png")
    }
    return sorted(
        n
        for n in names
        if not (a / "figures" / n).is_file()
        or not (b / "figures" / n).is_file()
        or (a / "figures" / n).read_bytes() != (b / "figures" / n).read_bytes()
    )


def numbers_differing(a: Path, b: Path) -> list[str]:
    """Paths of the ``report.json`` values that differ between two reports (timings aside)."""
    out: list[str] = []

    def walk(x: object, y: object, path: str) -> None:
        if isinstance(x, dict) and isinstance(y, dict):
            for key in x.keys() | y.keys():
                walk(x.get(key), y.get(key), f"{path}.{key}")
        elif isinstance(x, list) and isinstance(y, list) and len(x) == len(y):
            for i, (u, v) in enumerate(zip(x, y, strict=True)):
                walk(u, v, f"{path}[{i}]")
        elif x != y and not path.endswith(("seconds", "_s")):
            out.append(path)

    load = [json.loads((r / "report.json").read_text(encoding="utf-8")) for r in (a, b)]
    walk(load[0], load[1], "")
    return out


def main() -> None:
    """Print the timings."""
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--quick", action="store_true", help="time `geomotion report --quick`")
    parser.add_argument("--cold", action="store_true", help="empty caches for every run")
    parser.add_argument("--baseline", default="HEAD", help="git revision to compare with")
    parser.add_argument("--repeats", type=int, default=2, help="timed runs per tree")
    parser.add_argument("--keep", help="copy the last reports of both trees into this folder")
    options = parser.parse_args()
    with tempfile.TemporaryDirectory() as folder:
        work = Path(folder)
        (work / "baseline").mkdir()
        trees = {
            "this tree": ROOT / "src",
            options.baseline: export_source(options.baseline, str(work / "baseline")),
        }
        shared = work / "cache"
        if not options.cold:
            warmup = run_report(trees["this tree"], shared, work / "warmup", options.quick)
            print(f"warm-up run (this tree, not counted): {warmup:.1f} s", flush=True)
        times: dict[str, list[float]] = {name: [] for name in trees}
        for k in range(options.repeats):
            for i, (name, source) in enumerate(trees.items()):
                cache = work / f"cache-{k}-{i}" if options.cold else shared
                seconds = run_report(source, cache, work / f"out-{i}", options.quick)
                times[name].append(seconds)
                print(f"run {k + 1}, {name}: {seconds:.1f} s", flush=True)
        for name, values in times.items():
            print(f"best of {len(values)}, {name}: {min(values):.1f} s")
        differing = figures_differing(work / "out-0", work / "out-1")
        count = len(list((work / "out-0" / "figures").glob("*.png")))
        print(f"figures: {count} written, {len(differing)} differ {differing[:5]}")
        numbers = numbers_differing(work / "out-0", work / "out-1")
        print(f"report.json: {len(numbers)} values differ {numbers[:5]}")
        if options.keep:
            for i, name in enumerate(("tree", "baseline")):
                shutil.copytree(work / f"out-{i}", Path(options.keep) / name, dirs_exist_ok=True)
        print(f"load average at the end: {os.getloadavg()[0]:.2f}")


if __name__ == "__main__":
    main()
