"""Gaits read from files: a CSV of shape samples becomes a periodic spline gait."""

from __future__ import annotations

from pathlib import Path

import numpy as np

from geomotion.errors import InvalidParameterError
from geomotion.locomotion.gaits import SplineGait

__all__ = ["gait_from_csv"]


def gait_from_csv(path: str | Path) -> SplineGait:
    """A gait from a CSV file of shape samples, one row per sample (a header row is allowed).

    The last row must repeat the first (that is how the file says the gait is closed).

    Parameters
    ----------
    path : str or Path
        The CSV file: ``n`` comma-separated shape values per row (rad, or rad/m).

    Returns
    -------
    SplineGait
        The periodic cubic spline through the samples, evenly spaced in phase.
    """
    file = Path(path)
    if not file.is_file():
        raise InvalidParameterError(f"gait file {str(file)!r} does not exist")
    try:
        rows = np.genfromtxt(file, delimiter=",", dtype=float)
    except ValueError as exc:
        raise InvalidParameterError(f"gait file {file.name}: {exc}") from None
    rows = np.atleast_2d(rows)
    if rows.size and np.all(np.isnan(rows[0])):
        rows = rows[1:]
    if rows.size == 0 or not np.all(np.isfinite(rows)):
        raise InvalidParameterError(
            f"gait file {file.name} must hold numbers only, one sample a row"
        )
    return SplineGait(rows, require_closed=True)
