"""A git revision's ``src``, exported for benchmarks that time it beside this tree, and a timed
``geomotion`` process run from a ``src`` with its own cache folders."""

from __future__ import annotations

import os
import subprocess
import sys
import time
from pathlib import Path

__all__ = ["export_source", "time_geomotion"]


def export_source(rev: str, folder: str) -> Path:
    """``src`` of the git revision ``rev``, exported into ``folder``.

    Parameters
    ----------
    rev : str
        Any revision ``git archive`` accepts.
    folder : str
        An existing folder (a temporary one).

    Returns
    -------
    Path
        ``folder/src``, to put first on ``PYTHONPATH``.
    """
    root = Path(__file__).resolve().parents[1]
    archive = subprocess.run(
        ["git", "-C", str(root), "archive", rev, "src"], check=True, capture_output=True
    ).stdout
    subprocess.run(["tar", "-x", "-C", folder], input=archive, check=True)
    return Path(folder) / "src"


def time_geomotion(source: Path, cache: Path, args: list[str]) -> float:
    """Wall time of one fresh process running ``geomotion ARGS`` from ``source``, s.

    Parameters
    ----------
    source : Path
        A ``src`` folder (put first on ``PYTHONPATH``).
    cache : Path
        ``GEOMOTION_CACHE``; the JIT cache is its ``jit`` folder.
    args : list of str
        The command line after ``geomotion``; its output is discarded, a failure raises.

    Returns
    -------
    float
    """
    env = {
        **os.environ,
        "PYTHONPATH": str(source),
        "GEOMOTION_CACHE": str(cache),
        "GEOMOTION_JIT_CACHE": str(cache / "jit"),
        "MPLBACKEND": "Agg",
    }
    start = time.perf_counter()
    subprocess.run(
        [sys.executable, "-c", "from geomotion.cli import main; main()", *args],
        env=env,
        check=True,
        stdout=subprocess.DEVNULL,
        stderr=subprocess.DEVNULL,
    )
    return time.perf_counter() - start
