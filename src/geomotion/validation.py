"""Boundary checks for the public functions: each names the argument and the allowed range.

One module serves every chapter, so that the same bad value gets the same message everywhere.
Every check raises :class:`~geomotion.errors.InvalidParameterError` (a ``ValueError``).
"""

from __future__ import annotations

import math
from typing import Any

import numpy as np
from numpy.typing import ArrayLike

from geomotion._typing import FloatArray
from geomotion.errors import InvalidParameterError

__all__ = [
    "as_float_array",
    "positive",
    "non_negative",
    "finite_scalar",
    "positive_scalar",
    "non_negative_scalar",
    "open_angle",
    "unit_interval",
]


def as_float_array(value: ArrayLike, name: str) -> FloatArray:
    """``value`` as a float array whose entries are all finite.

    Parameters
    ----------
    value : array_like
        The argument as given.
    name : str
        The argument's name, used in the message.

    Returns
    -------
    ndarray
        ``value`` as float64, same shape.
    """
    if isinstance(value, bool | np.bool_):
        raise InvalidParameterError(f"`{name}` must be a real number, got a bool")
    try:
        arr = np.asarray(value, dtype=float)
    except (TypeError, ValueError) as exc:
        raise InvalidParameterError(f"`{name}` must be a real number or array of them") from exc
    if not np.all(np.isfinite(arr)):
        raise InvalidParameterError(f"all entries of `{name}` must be finite")
    return arr


def positive(value: ArrayLike, name: str, unit: str = "") -> FloatArray:
    """``value`` as a float array whose entries are all finite and ``> 0``.

    Parameters
    ----------
    value : array_like
        The argument as given.
    name : str
        The argument's name, used in the message.
    unit : str, optional
        Unit named in the message (e.g. ``"m"``).

    Returns
    -------
    ndarray
        ``value`` as float64, same shape.

    Raises
    ------
    InvalidParameterError
        If the value is outside the allowed range (the message names ``name``).
    """
    arr = as_float_array(value, name)
    if np.any(arr <= 0.0):
        raise InvalidParameterError(
            f"`{name}` must be > 0{_unit(unit)} (got {float(np.min(arr)):g})"
        )
    return arr


def non_negative(value: ArrayLike, name: str, unit: str = "") -> FloatArray:
    """``value`` as a float array whose entries are all finite and ``>= 0``.

    Parameters
    ----------
    value : array_like
        The argument as given.
    name : str
        The argument's name, used in the message.
    unit : str, optional
        Unit named in the message (e.g. ``"m"``).

    Returns
    -------
    ndarray
        ``value`` as float64, same shape.

    Raises
    ------
    InvalidParameterError
        If the value is outside the allowed range (the message names ``name``).
    """
    arr = as_float_array(value, name)
    if np.any(arr < 0.0):
        raise InvalidParameterError(
            f"`{name}` must be >= 0{_unit(unit)} (got {float(np.min(arr)):g})"
        )
    return arr


def finite_scalar(value: Any, name: str) -> float:
    """A finite real scalar (a bool is refused).

    Parameters
    ----------
    value : array_like
        The argument as given.
    name : str
        The argument's name, used in the message.

    Returns
    -------
    float

    Raises
    ------
    InvalidParameterError
        If the value is outside the allowed range (the message names ``name``).
    """
    arr = as_float_array(value, name)
    if arr.ndim != 0:
        raise InvalidParameterError(f"`{name}` must be a scalar (got shape {arr.shape})")
    return float(arr)


def positive_scalar(value: Any, name: str, unit: str = "") -> float:
    """A finite scalar ``> 0``.

    Parameters
    ----------
    value : array_like
        The argument as given.
    name : str
        The argument's name, used in the message.
    unit : str, optional
        Unit named in the message (e.g. ``"m"``).

    Returns
    -------
    float

    Raises
    ------
    InvalidParameterError
        If the value is outside the allowed range (the message names ``name``).
    """
    out = finite_scalar(value, name)
    if out <= 0.0:
        raise InvalidParameterError(f"`{name}` must be > 0{_unit(unit)} (got {out:g})")
    return out


def non_negative_scalar(value: Any, name: str, unit: str = "") -> float:
    """A finite scalar ``>= 0``.

    Parameters
    ----------
    value : array_like
        The argument as given.
    name : str
        The argument's name, used in the message.
    unit : str, optional
        Unit named in the message (e.g. ``"m"``).

    Returns
    -------
    float

    Raises
    ------
    InvalidParameterError
        If the value is outside the allowed range (the message names ``name``).
    """
    out = finite_scalar(value, name)
    if out < 0.0:
        raise InvalidParameterError(f"`{name}` must be >= 0{_unit(unit)} (got {out:g})")
    return out


def open_angle(value: Any, name: str, low: float = 0.0, high: float = math.pi) -> float:
    """A finite angle in the open interval ``(low, high)``.

    Parameters
    ----------
    value : array_like
        The angle as given, rad.
    name : str
        The argument's name, used in the message.
    low, high : float, optional
        The open interval's ends, rad (default ``(0, π)``).

    Returns
    -------
    float
        The angle, rad.

    Raises
    ------
    InvalidParameterError
        If the value is outside the allowed range (the message names ``name``).
    """
    out = finite_scalar(value, name)
    if not low < out < high:
        raise InvalidParameterError(
            f"`{name}` must be in ({low:g}, {high:.6g}) rad, i.e. ({math.degrees(low):g}°, "
            f"{math.degrees(high):g}°) (got {out:.6g} rad = {math.degrees(out):.4g}°)"
        )
    return out


def unit_interval(value: ArrayLike, name: str, *, allow_zero: bool = True) -> FloatArray:
    """Entries in ``[0, 1]`` (``(0, 1]`` when ``allow_zero`` is false), e.g. a restitution.

    Parameters
    ----------
    value : array_like
        The argument as given.
    name : str
        The argument's name, used in the message.
    allow_zero : bool, optional
        Whether 0 is allowed (default True).

    Returns
    -------
    ndarray
        ``value`` as float64, same shape.

    Raises
    ------
    InvalidParameterError
        If the value is outside the allowed range (the message names ``name``).
    """
    arr = as_float_array(value, name)
    low_bad = arr < 0.0 if allow_zero else arr <= 0.0
    bad = np.logical_or(low_bad, arr > 1.0)
    if np.any(bad):
        interval = "[0, 1]" if allow_zero else "(0, 1]"
        raise InvalidParameterError(
            f"`{name}` must be in {interval} (got {float(arr[bad].ravel()[0]):g})"
        )
    return arr


def _unit(unit: str) -> str:
    return f" {unit}" if unit else ""
