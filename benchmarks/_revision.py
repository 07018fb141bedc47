"""A git revision's ``src``, exported for benchmarks that time it beside this tree."""

from __future__ import annotations

import subprocess
from pathlib import Path

__all__ = ["export_source"]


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
