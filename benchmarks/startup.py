"""Start-up: whole-process wall time of short commands, this tree against a baseline revision.

Each command runs as a user runs it (a fresh Python process, ``geomotion.cli.main``), for this
tree's ``src`` and for the baseline revision's (exported with ``git archive``), interleaved so
that both see the same machine. Every tree has its own cache folders: one first run from empty
caches (stated as such), then the best and the median of ``--repeat`` warm runs.

    .venv/bin/python benchmarks/startup.py                   # baseline: the revision 1d771ea
    .venv/bin/python benchmarks/startup.py --baseline HEAD~3 --repeat 7
"""

from __future__ import annotations

import argparse
import os
import statistics
import tempfile
from pathlib import Path

from _revision import export_source, time_geomotion  # benchmarks/ is the script's path

ROOT = Path(__file__).resolve().parents[1]

ARM = """name = "my-arm"
tip_mass = 0.5
[[links]]
length = 0.4
mass = 1.2
com = 0.2
inertia = 0.016
[[links]]
length = 0.3
mass = 0.8
[bounds]
lower = [-3.0, -2.5]
upper = [3.0, 2.5]
"""


def commands(arm: Path) -> list[list[str]]:
    """The timed command lines (after ``geomotion``)."""
    return [
        ["--help"],
        ["plan", "minitaur", "--start", "0.1,-0.2", "--goal", "-0.1,-0.22", "--json"],
        ["plan", "two-link-arm", "--start", "0.1,0.2", "--goal", "0.5,0.9", "--json"],
        ["plan", str(arm), "--start", "0.5,0.2", "--goal", "0.1,0.5", "--json"],
        ["connection", "low-re-swimmer", "--shape", "0.1,0.2", "--json"],
        ["gait", "low-re-swimmer", "--json"],
    ]


def main() -> None:
    """Print the table."""
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--baseline", default="1d771ea", help="git revision to compare with")
    parser.add_argument("--repeat", type=int, default=5, help="warm runs per command and tree")
    options = parser.parse_args()
    with tempfile.TemporaryDirectory() as folder:
        work = Path(folder)
        arm = work / "my_arm.toml"
        arm.write_text(ARM, encoding="utf-8")
        (work / "baseline").mkdir()
        trees = {
            "this tree": (ROOT / "src", work / "cache-now"),
            options.baseline: (
                export_source(options.baseline, str(work / "baseline")),
                work / "cache-base",
            ),
        }
        print(f"{'command':<58} {'tree':<10} {'first run':>9} {'best':>7} {'median':>7}")
        for args in commands(arm):
            first = {name: time_geomotion(src, cache, args) for name, (src, cache) in trees.items()}
            warm: dict[str, list[float]] = {name: [] for name in trees}
            for _ in range(options.repeat):
                for name, (src, cache) in trees.items():
                    warm[name].append(time_geomotion(src, cache, args))
            label = " ".join(args).replace(str(arm), "my_arm.toml")[:58]
            for name in trees:
                print(
                    f"{label:<58} {name[:10]:<10} {first[name]:>8.2f}s {min(warm[name]):>6.2f}s "
                    f"{statistics.median(warm[name]):>6.2f}s"
                )
                label = ""
        print(f"load average at the end: {os.getloadavg()[0]:.2f}")


if __name__ == "__main__":
    main()
