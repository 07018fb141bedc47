"""JSON-safe documents from results: one conversion used by every ``to_dict``.

Every number leaves as a plain Python ``float``/``int``/``bool`` (arrays as nested lists), so
``json.dumps(result.to_dict(), allow_nan=False)`` either succeeds or names a non-finite value.
"""

from __future__ import annotations

import dataclasses
import math
from collections.abc import Iterable, Mapping
from pathlib import PurePath
from typing import Any

import numpy as np

__all__ = ["jsonable", "dataclass_dict", "non_finite_paths", "limits_or_none"]


def jsonable(value: Any) -> Any:
    """``value`` as JSON-safe Python data.

    Parameters
    ----------
    value : Any
        A scalar, NumPy array or scalar, mapping, sequence, path, or an object with ``to_dict``
        (used as is) or a dataclass (converted field by field).

    Returns
    -------
    Any
        ``None``, ``bool``, ``int``, ``float``, ``str``, or lists and dicts of them. NumPy
        floats become ``float`` and integer arrays stay integers; non-finite floats are kept (the
        CLI refuses to print them).
    """
    if value is None or isinstance(value, bool | str | int | float):
        return value
    if isinstance(value, np.bool_):
        return bool(value)
    if isinstance(value, np.integer):
        return int(value)
    if isinstance(value, np.floating):
        return float(value)
    if isinstance(value, np.ndarray):
        return value.tolist()
    if isinstance(value, PurePath):
        return str(value)
    to_dict = getattr(value, "to_dict", None)
    if callable(to_dict):
        return to_dict()
    if dataclasses.is_dataclass(value) and not isinstance(value, type):
        return dataclass_dict(value)
    if isinstance(value, Mapping):
        return {str(k): jsonable(v) for k, v in value.items()}
    if isinstance(value, Iterable):
        return [jsonable(v) for v in value]
    raise TypeError(f"cannot convert {type(value).__name__} to JSON")


def dataclass_dict(
    obj: Any, *, exclude: Iterable[str] = (), extra: Mapping[str, Any] | None = None
) -> dict[str, Any]:
    """Every dataclass field of ``obj`` (less ``exclude``) through :func:`jsonable`, plus ``extra``.

    Parameters
    ----------
    obj : dataclass instance
        The result to convert.
    exclude : iterable of str
        Field names to leave out (large or non-serialisable members).
    extra : mapping, optional
        Derived entries appended after the fields (converted too).

    Returns
    -------
    dict
        Field order first, then ``extra`` in its order.
    """
    skip = set(exclude)
    out = {
        f.name: jsonable(getattr(obj, f.name))
        for f in dataclasses.fields(obj)
        if f.name not in skip
    }
    if extra:
        out.update({k: jsonable(v) for k, v in extra.items()})
    return out


def non_finite_paths(data: Any, prefix: str = "") -> list[str]:
    """Dotted paths of every NaN or infinite float inside JSON-safe ``data``.

    Parameters
    ----------
    data : Any
        Output of :func:`jsonable`.
    prefix : str
        Path of ``data`` itself (used in recursion).

    Returns
    -------
    list of str
        For example ``["efficiency", "gait.points[3][0]"]``; empty when all numbers are finite.
    """
    if isinstance(data, float):
        return [] if math.isfinite(data) else [prefix or "<value>"]
    if isinstance(data, Mapping):
        paths: list[str] = []
        for key, value in data.items():
            paths += non_finite_paths(value, f"{prefix}.{key}" if prefix else str(key))
        return paths
    if isinstance(data, list | tuple):
        paths = []
        for i, value in enumerate(data):
            paths += non_finite_paths(value, f"{prefix}[{i}]")
        return paths
    return []


def limits_or_none(values: Any) -> list[float | None]:
    """Per-joint limits as JSON numbers, ``None`` where a joint has none (±inf).

    Parameters
    ----------
    values : array_like, shape=(n,)

    Returns
    -------
    list of float or None
    """
    return [float(v) if math.isfinite(v) else None for v in values]
