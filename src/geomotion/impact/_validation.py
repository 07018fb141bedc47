"""Boundary checks of the impact physics (generic ones live in :mod:`geomotion.validation`)."""

from __future__ import annotations

import functools
import inspect
from collections.abc import Callable
from typing import ParamSpec, TypeVar

import numpy as np
from numpy.typing import ArrayLike

from geomotion._typing import FloatArray
from geomotion.errors import InvalidParameterError
from geomotion.validation import (
    as_float_array,
    finite_scalar,
    non_negative,
    positive,
    unit_interval,
)

P = ParamSpec("P")
R = TypeVar("R")

__all__ = [
    "ANGLE_LIMIT",
    "SPEED_RANGE",
    "SPIN_RATIO_LIMIT",
    "check_magnitudes",
    "numbers_only",
    "require_stretching",
    "restitution",
    "tether_geometry",
]

ANGLE_LIMIT = 2000.0 * np.pi
"""Largest |angle| (offset, tether), rad: a thousand turns; beyond it the angle's rounding
error exceeds 1e-12 rad and its sine means nothing."""

SPEED_RANGE = (1e-9, 1e9)
"""Allowed pre-impact speed, m/s."""

SPIN_RATIO_LIMIT = 1e9
"""Largest rim speed ``|ω| R`` relative to the pre-impact speed (the scale-aware spin bound)."""

INERTIA_RATIO_RANGE = (1e-6, 1e6)
"""Allowed ``I/(mR²)``."""


def restitution(
    value: ArrayLike, name: str = "restitution", *, allow_zero: bool = True
) -> FloatArray:
    """A coefficient of restitution in ``[0, 1]`` (or ``(0, 1]`` when ``allow_zero`` is false).

    Parameters
    ----------
    value : array_like, shape=(...)
        ``e``.
    name : str
        The argument's name, for the message.
    allow_zero : bool
        Whether ``e = 0`` (a perfectly plastic bounce) is allowed.

    Returns
    -------
    ndarray, shape=(...)
    """
    return unit_interval(value, name, allow_zero=allow_zero)


def require_stretching(u: FloatArray, scale: ArrayLike = 0.0) -> None:
    """Raise unless every attachment velocity along the tether ``u`` is ``> 0`` (a bounce).

    Parameters
    ----------
    u : ndarray, shape=(...)
        ``v_r + ω ℓ sin α``, m/s.
    scale : array_like, shape=(...)
        A typical speed of each state, m/s: ``u`` within ``1e-12 · scale`` of zero (a grazing,
        rounding-level stretch) also counts as slack.

    Raises
    ------
    InvalidParameterError
        Naming the first slack state.
    """
    u = np.asarray(u, dtype=float)
    if np.any(u <= 1e-12 * np.asarray(scale, dtype=float)):
        index = np.unravel_index(int(np.argmin(u)), u.shape) if u.ndim else ()
        where = f" at index {tuple(int(i) for i in index)}" if u.ndim else ""
        raise InvalidParameterError(
            "the pre-impact velocity slackens the tether (no bounce): the attachment point's "
            f"velocity along the tether, v_r + ω ℓ sin α, must be > 0, got {float(u[index]):.6g} "
            f"m/s{where}"
        )


def tether_geometry(
    offset_angle: ArrayLike, mass: ArrayLike, inertia: ArrayLike, attachment_radius: ArrayLike
) -> tuple[FloatArray, FloatArray, FloatArray, FloatArray]:
    """Checked tether geometry: a finite offset angle, ``m > 0``, ``I > 0``, ``ℓ >= 0``.

    Parameters
    ----------
    offset_angle : array_like, shape=(...)
        ``α``, rad.
    mass : array_like, shape=(...)
        ``m``, kg.
    inertia : array_like, shape=(...)
        ``I``, kg·m².
    attachment_radius : array_like, shape=(...)
        ``ℓ``, m.

    Returns
    -------
    alpha, mass, inertia, attachment_radius : ndarray, shape=(...)
        As float arrays (not broadcast).
    """
    return (
        as_float_array(offset_angle, "offset_angle"),
        positive(mass, "mass"),
        positive(inertia, "inertia"),
        non_negative(attachment_radius, "attachment_radius"),
    )


def check_magnitudes(
    offset_angle: FloatArray,
    tether_angle: FloatArray,
    inertia_ratio: FloatArray,
    speed: FloatArray,
    spin: FloatArray,
    radius: float,
) -> None:
    """Refuse magnitudes whose bounce would overflow or lose all precision (finite arrays).

    Parameters
    ----------
    offset_angle, tether_angle : ndarray, shape=(...)
        ``α`` and ``ψ``, rad: ``|·| <=`` :data:`ANGLE_LIMIT`.
    inertia_ratio : ndarray, shape=(...)
        ``I/(mR²)`` in :data:`INERTIA_RATIO_RANGE`.
    speed : ndarray, shape=(...)
        m/s, in :data:`SPEED_RANGE`.
    spin : ndarray, shape=(...)
        rad/s, with ``|ω| R <=`` :data:`SPIN_RATIO_LIMIT` ``· speed``.
    radius : float
        Puck radius ``R``, m.

    Raises
    ------
    InvalidParameterError
        Naming the argument and its range.
    """
    for value, name in ((offset_angle, "offset_angle"), (tether_angle, "tether_angle")):
        if np.any(np.abs(value) > ANGLE_LIMIT):
            raise InvalidParameterError(
                f"`{name}` must be within ±{ANGLE_LIMIT:.6g} rad (a thousand turns), got "
                f"{float(np.max(np.abs(value))):g}"
            )
    for value, name, (low, high), unit in (
        (inertia_ratio, "inertia_ratio", INERTIA_RATIO_RANGE, ""),
        (speed, "speed", SPEED_RANGE, " m/s"),
    ):
        if np.any((value < low) | (value > high)):
            raise InvalidParameterError(
                f"`{name}` must be between {low:g} and {high:g}{unit}, got "
                f"{float(np.asarray(value)[(value < low) | (value > high)].flat[0]):g}"
            )
    try:
        too_fast = np.any(np.abs(spin) * radius > SPIN_RATIO_LIMIT * speed)
    except ValueError:  # shapes that do not broadcast: refused by the caller
        return
    if too_fast:
        raise InvalidParameterError(
            f"`spin` is too large for the speed: the rim speed |ω| R must be at most "
            f"{SPIN_RATIO_LIMIT:g} times the pre-impact speed"
        )


def numbers_only(
    *names: str, arrays: bool = False, integers: tuple[str, ...] = ()
) -> Callable[[Callable[P, R]], Callable[P, R]]:
    """Decorate a public function: refuse non-numbers (strings, None, dicts …) in ``names``.

    Parameters
    ----------
    *names : str
        Arguments that must be real numbers: one each, or arrays of them with ``arrays``.
    arrays : bool
        Whether the arguments may be arrays.
    integers : tuple of str
        Arguments that must be integers (not bools).

    Returns
    -------
    callable
        The decorator; the decorated function raises
        :class:`~geomotion.errors.InvalidParameterError` naming the first bad argument.
    """
    check = as_float_array if arrays else finite_scalar

    def decorate(fn: Callable[P, R]) -> Callable[P, R]:
        signature = inspect.signature(fn)
        present = [name for name in names if name in signature.parameters]

        @functools.wraps(fn)
        def checked(*args: P.args, **kwargs: P.kwargs) -> R:
            given = signature.bind_partial(*args, **kwargs).arguments
            for name in present:
                optional = signature.parameters[name].default is None
                if name in given and not (optional and given[name] is None):
                    check(given[name], name)
            for name in integers:
                value = given.get(name)
                if name in given and (
                    isinstance(value, bool | np.bool_) or not isinstance(value, int | np.integer)
                ):
                    raise InvalidParameterError(f"`{name}` must be an integer, got {value!r:.40}")
            return fn(*args, **kwargs)

        return checked

    return decorate
