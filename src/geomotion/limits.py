"""Size limits: refuse a problem that would exhaust memory or time, and say how to raise it.

A size option (knots, grid points, nodes, commands, links …) is checked against a ceiling
before any work. The ceiling is a documented default that the user can raise through an
environment variable ``GEOMOTION_MAX_<NAME>``; the message names the limit, why it exists and
that variable.
"""

from __future__ import annotations

import os
from pathlib import Path

from geomotion.errors import InvalidParameterError

__all__ = ["check_file_size", "check_size", "size_limit"]


def size_limit(name: str, default: int) -> int:
    """The ceiling for ``name``: ``GEOMOTION_MAX_<NAME>`` if set (a positive integer), else default.

    Parameters
    ----------
    name : str
        Short upper-case name of the quantity (``"KNOTS"``, ``"GRID"``).
    default : int
        The documented ceiling.

    Returns
    -------
    int

    Raises
    ------
    InvalidParameterError
        If the environment variable is set but is not a positive integer.
    """
    variable = f"GEOMOTION_MAX_{name.upper()}"
    text = os.environ.get(variable)
    if text is None or not text.strip():
        return default
    try:
        value = int(text)
    except ValueError:
        value = 0
    if value < 1:
        raise InvalidParameterError(f"{variable} must be a positive integer, got {text!r}")
    return value


def check_size(value: int, what: str, name: str, default: int, why: str) -> int:
    """Refuse ``value`` above the ceiling of ``name`` with a message that says how to raise it.

    Parameters
    ----------
    value : int
        The requested size.
    what : str
        How the user named it (``"knots"``, ``"--grid"``).
    name : str
        The limit's name (environment variable ``GEOMOTION_MAX_<NAME>``).
    default : int
        The documented ceiling.
    why : str
        What exceeding it would cost ("the NLP would need about 40 GB").

    Returns
    -------
    int
        ``value``.

    Raises
    ------
    InvalidParameterError
        When ``value`` exceeds the ceiling.
    """
    limit = size_limit(name, default)
    if value > limit:
        raise InvalidParameterError(
            f"{what} = {value} is above the limit of {limit} ({why}); "
            f"set GEOMOTION_MAX_{name.upper()} to raise it"
        )
    return value


def check_file_size(file: Path, name: str, default: int, why: str) -> int:
    """Refuse an input file larger than the ceiling of ``name`` before reading it.

    Parameters
    ----------
    file : Path
        An existing file.
    name : str
        The limit's name (environment variable ``GEOMOTION_MAX_<NAME>``), in bytes.
    default : int
        The documented ceiling, bytes.
    why : str
        Why the file's size matters ("a fit file is read into memory whole").

    Returns
    -------
    int
        The file's size, bytes.

    Raises
    ------
    InvalidParameterError
        When the file is larger than the ceiling.
    """
    return check_size(file.stat().st_size, f"the size of {file.name} (bytes)", name, default, why)
