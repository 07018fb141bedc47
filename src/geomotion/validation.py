"""Boundary checks for the public functions: each names the argument and the allowed range.

One module serves every chapter, so that the same bad value gets the same message everywhere.
Every check raises :class:`~geomotion.errors.InvalidParameterError` (a ``ValueError``).
"""

from __future__ import annotations

import math
from collections.abc import Mapping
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
    "bounded_scalar",
    "whole_number",
]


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


def _not_numbers(value: Any) -> str | None:
    """Why ``value`` cannot be read as real numbers (None when it can be tried)."""
    if value is None:
        return "None"
    if isinstance(value, str | bytes):
        return f"a string ({value!r:.40})"
    if isinstance(value, Mapping | set | frozenset):
        return f"a {type(value).__name__}"
    return None


def as_float_array(value: Any, name: str, shape: tuple[int, ...] | None = None) -> FloatArray:
    """Finite real numbers, strictly: strings, None, mappings and complex numbers are refused.

    Nothing is parsed: ``"0.5"`` is not an angle, and a bool is not a number.

    Parameters
    ----------
    value : array_like
        The argument as given (a number, a sequence of numbers or an array).
    name : str
        The argument's name, used in the message.
    shape : tuple of int, optional
        The required shape.

    Returns
    -------
    ndarray
        ``value`` as float64.

    Raises
    ------
    InvalidParameterError
        Naming ``name``: not real numbers, non-finite entries or the wrong shape.
    """
    why = _not_numbers(value)
    if why is None and isinstance(value, list | tuple):
        why = next((_not_numbers(v) for v in value if _not_numbers(v)), None)
    if why is not None:
        raise InvalidParameterError(f"`{name}` must be real numbers, got {why}")
    if isinstance(value, bool | np.bool_):
        raise InvalidParameterError(f"`{name}` must be a real number, got a bool")
    try:
        raw = np.asarray(value)
        if raw.dtype.kind not in "biuf":
            if raw.dtype.kind != "O" or any(
                isinstance(v, str | bytes | complex) or v is None for v in raw.ravel()
            ):
                raise TypeError(raw.dtype)
        arr = np.asarray(raw, dtype=float)
    except (TypeError, ValueError, OverflowError) as exc:
        raise InvalidParameterError(
            f"`{name}` must be a real number or an array of them, got {type(value).__name__}"
        ) from exc
    if not np.all(np.isfinite(arr)):
        raise InvalidParameterError(f"all entries of `{name}` must be finite")
    if shape is not None and arr.shape != tuple(shape):
        raise InvalidParameterError(
            f"`{name}` must have shape {tuple(shape)} ({int(np.prod(shape))} numbers), "
            f"got shape {arr.shape}"
        )
    return arr


def finite_scalar(value: Any, name: str) -> float:
    """One finite real number; strings, bools, None and arrays are refused.

    Parameters
    ----------
    value : Any
        The argument as given.
    name : str
        The argument's name, used in the message.

    Returns
    -------
    float

    Raises
    ------
    InvalidParameterError
        Naming ``name``.
    """
    why = _not_numbers(value) or ("a bool" if isinstance(value, bool | np.bool_) else None)
    if why is not None:
        raise InvalidParameterError(f"`{name}` must be a number, got {why}")
    arr = as_float_array(value, name)
    if arr.ndim != 0:
        raise InvalidParameterError(f"`{name}` must be a single number (got shape {arr.shape})")
    return float(arr)


def bounded_scalar(
    value: Any,
    name: str,
    low: float | None = None,
    high: float | None = None,
    unit: str = "",
    *,
    open_low: bool = False,
    open_high: bool = False,
) -> float:
    """A finite real number in ``[low, high]`` (either end open on request, or absent).

    Used for magnitudes whose extremes would overflow, underflow or lose all precision in the
    computation that follows (the ranges are documented where each is used).

    Parameters
    ----------
    value : Any
        The argument as given (read strictly, as by :func:`finite_scalar`).
    name : str
        The argument's name, used in the message.
    low, high : float, optional
        The allowed range; ``None`` leaves that side unbounded.
    unit : str, optional
        Unit named in the message.
    open_low, open_high : bool, optional
        Exclude ``low`` (``high``) itself.

    Returns
    -------
    float

    Raises
    ------
    InvalidParameterError
        Naming ``name`` and the range.
    """
    out = finite_scalar(value, name)
    below = low is not None and (out <= low if open_low else out < low)
    above = high is not None and (out >= high if open_high else out > high)
    if below or above:
        left, right = "(" if open_low else "[", ")" if open_high else "]"
        lo = "-inf" if low is None else f"{low:.9g}"
        hi = "inf" if high is None else f"{high:.9g}"
        raise InvalidParameterError(
            f"`{name}` must be in {left}{lo}, {hi}{right}{_unit(unit)} (got {out:.9g})"
        )
    return out


def whole_number(value: Any, name: str, minimum: int | None = 0) -> int:
    """An integer ``>= minimum`` (an integral float is accepted; bools and strings are not).

    Parameters
    ----------
    value : Any
        The argument as given.
    name : str
        The argument's name, used in the message.
    minimum : int or None, optional
        The smallest allowed value (``None``: any integer).

    Returns
    -------
    int

    Raises
    ------
    InvalidParameterError
        Naming ``name``.
    """
    ok = isinstance(value, int | np.integer) and not isinstance(value, bool | np.bool_)
    if isinstance(value, float | np.floating) and math.isfinite(value):
        if float(value).is_integer():
            value, ok = int(value), True
    if not ok:
        raise InvalidParameterError(f"`{name}` must be an integer, got {value!r:.40}")
    if minimum is not None and int(value) < minimum:
        raise InvalidParameterError(f"`{name}` must be an integer >= {minimum}, got {value!r:.40}")
    return int(value)
