"""Gaits read from files: a CSV of shape samples becomes a periodic spline gait."""

from __future__ import annotations

import csv
from pathlib import Path

import numpy as np

from geomotion.errors import InvalidParameterError
from geomotion.limits import check_file_size, check_size
from geomotion.locomotion._arguments import checked_path
from geomotion.locomotion._limits import MAX_GAIT_SAMPLES
from geomotion.locomotion.gaits import SplineGait

__all__ = ["MAX_GAIT_CSV_BYTES", "gait_from_csv"]

#: largest gait file read (``GEOMOTION_MAX_GAIT_CSV_BYTES``): 16 MiB, far above the
#: ``GAIT_SAMPLES`` ceiling of samples
MAX_GAIT_CSV_BYTES = 16 * 2**20


def gait_from_csv(path: str | Path) -> SplineGait:
    """A gait from a CSV file of shape samples, one row per sample (a header row is allowed).

    The last row must repeat the first (that is how the file says the gait is closed). Text
    after ``#`` is a comment; empty lines are skipped.

    Parameters
    ----------
    path : str or Path
        The CSV file: ``n`` comma-separated shape values per row (rad, or rad/m).

    Returns
    -------
    SplineGait
        The periodic cubic spline through the samples, evenly spaced in phase.
    """
    name = checked_path(path, "path")
    if name is None:
        raise InvalidParameterError("`path` is required (a CSV file of gait samples)")
    file = Path(name)
    if not file.is_file():
        raise InvalidParameterError(f"gait file {str(file)!r} does not exist")
    check_file_size(
        file,
        "GAIT_CSV_BYTES",
        MAX_GAIT_CSV_BYTES,
        "a gait file is read into memory whole",
    )
    try:
        text = file.read_bytes().decode("utf-8")
    except UnicodeDecodeError as exc:
        raise InvalidParameterError(
            f"gait file {file.name}: not UTF-8 text (byte {exc.start})"
        ) from None
    except OSError as exc:
        raise InvalidParameterError(f"gait file {file.name}: cannot read ({exc})") from None
    rows = _rows(text, file.name)
    check_size(
        len(rows),
        f"samples in {file.name}",
        "GAIT_SAMPLES",
        MAX_GAIT_SAMPLES,
        "one spline knot each",
    )
    return SplineGait(np.array(rows, dtype=float), require_closed=True)


def _rows(text: str, name: str) -> list[list[float]]:
    """The numeric rows of a gait file (a first row of words is a header)."""
    rows: list[list[float]] = []
    first = True
    for number, line in enumerate(text.splitlines(), start=1):
        content = line.split("#", 1)[0].strip()
        if not content:
            continue
        try:
            cells = next(csv.reader([content]))
        except csv.Error as exc:
            raise InvalidParameterError(f"gait file {name} line {number}: {exc}") from None
        values = [_number(cell) for cell in cells]
        if first and all(v is None for v in values):
            first = False
            continue  # the header
        first = False
        if any(v is None or not np.isfinite(v) for v in values):
            raise InvalidParameterError(
                f"gait file {name} must hold numbers only, one sample a row (line {number})"
            )
        if rows and len(values) != len(rows[0]):
            raise InvalidParameterError(
                f"gait file {name} line {number}: {len(values)} values, the first sample has "
                f"{len(rows[0])}"
            )
        rows.append([float(v) for v in values if v is not None])
    if not rows:
        raise InvalidParameterError(f"gait file {name} must hold numbers only, one sample a row")
    return rows


def _number(cell: str) -> float | None:
    try:
        return float(cell)
    except ValueError:
        return None
