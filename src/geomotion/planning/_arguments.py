"""Boundary checks shared by the fixed-base front doors (plan, track, baseline, geodesic).

Each check names the argument and its allowed range; the ceilings on sizes go through
:func:`geomotion.limits.check_size` (raised with ``GEOMOTION_MAX_<NAME>``).
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from numbers import Integral
from typing import Any

import numpy as np

from geomotion._typing import FloatArray
from geomotion.errors import InvalidParameterError
from geomotion.limits import check_size
from geomotion.results import require_finite
from geomotion.validation import (
    as_float_array,
    non_negative,
    non_negative_scalar,
    positive_scalar,
    whole_number,
)

__all__ = [
    "per_joint_limits",
    "COORDINATE_LIMIT",
    "DURATION_RANGE",
    "KNOTS_LIMIT",
    "check_knots",
    "check_tracking_samples",
    "count_argument",
    "tracking_settings",
    "check_plan_duration",
    "joint_point",
    "joint_limits",
    "point_list",
    "require_finite_result",
]

KNOTS_LIMIT = 2000
"""Most time knots of a transcription (``GEOMOTION_MAX_KNOTS``): IPOPT takes about 10 s at 2000
knots (the Minitaur's torque plan, 240 MB) and its linear algebra stops converging there; at
30 000 knots a solve takes two minutes and 1.5 GB."""

DURATION_RANGE = (1e-6, 1e4)
"""Allowed durations of a plan, s: outside it the knot accelerations (∝ 1/T²) fall below
IPOPT's tolerances or the costs (∝ 1/T³) leave the floating-point range."""

COORDINATE_LIMIT = 1e6
"""Largest magnitude of a waypoint or joint coordinate (rad or m): the transcription squares
differences of coordinates, which must stay far inside the floating-point range."""


def check_knots(knots: Any, name: str = "knots", minimum: int = 3) -> int:
    """A knot count: an integer ``>= minimum`` within :data:`KNOTS_LIMIT`.

    Parameters
    ----------
    knots : int
        The count as given.
    name : str
        The argument's name, for the message.
    minimum : int
        The fewest knots allowed.

    Returns
    -------
    int
    """
    count = whole_number(knots, name, minimum)
    why = "the NLP grows linearly and IPOPT stops converging beyond it"
    return check_size(count, name, "KNOTS", KNOTS_LIMIT, why)


def check_plan_duration(duration: Any, name: str = "duration") -> float:
    """A plan's total time inside :data:`DURATION_RANGE`, s.

    Parameters
    ----------
    duration : float
        Total time T, s.
    name : str
        The argument's name, for the message.

    Returns
    -------
    float
    """
    value = as_float_array(duration, name)
    if value.ndim != 0:
        raise InvalidParameterError(f"`{name}` must be a single number of seconds")
    low, high = DURATION_RANGE
    if not low <= float(value) <= high:
        raise InvalidParameterError(
            f"duration must be between {low:g} and {high:g} s, got {float(value):g} (outside it "
            "the accelerations and costs of the transcription leave the solver's precision)"
        )
    return float(value)


def joint_point(value: Any, name: str, size: int) -> FloatArray:
    """One point of ``size`` finite coordinates within :data:`COORDINATE_LIMIT`.

    Parameters
    ----------
    value : array_like, shape=(size,)
        The point as given.
    name : str
        The argument's name, for the message.
    size : int
        Number of coordinates.

    Returns
    -------
    ndarray, shape=(size,)
    """
    if value is None:
        raise InvalidParameterError(f"`{name}` is required")
    point = as_float_array(value, name).reshape(-1)
    if point.shape != (size,):
        shown = [float(f"{v:.6g}") for v in point.ravel()[:8]]
        raise InvalidParameterError(f"`{name}` needs {size} coordinates, got {point.size}: {shown}")
    if np.any(np.abs(point) > COORDINATE_LIMIT):
        raise InvalidParameterError(
            f"`{name}` has a coordinate beyond ±{COORDINATE_LIMIT:g} (the chart's units)"
        )
    return point


def point_list(values: Any, name: str, size: int) -> list[FloatArray]:
    """A sequence of points (via points), each checked by :func:`joint_point`.

    Parameters
    ----------
    values : sequence of array_like
        The points, in order.
    name : str
        The argument's name, for the message.
    size : int
        Coordinates per point.

    Returns
    -------
    list of ndarray, shape=(size,)
    """
    if values is None:
        return []
    if isinstance(values, str | bytes) or not isinstance(values, Sequence | np.ndarray):
        raise InvalidParameterError(
            f"`{name}` must be a sequence of points, got {type(values).__name__}"
        )
    return [joint_point(value, f"{name}[{i}]", size) for i, value in enumerate(values)]


def per_joint_limits(
    value: Any, system: Any, name: str = "max_velocity", default: Any = None
) -> FloatArray:
    """Per-joint limits ``shape=(n,)`` (speeds, efforts); the system's ``velocity_limit`` default.

    ``value`` is one number or n numbers > 0 (``inf`` for none).

    Parameters
    ----------
    value : float, array_like or None
        rad/s or m/s (or the units of ``name``).
    system : FixedBaseSystem
        The planned system.
    name : str
        The argument's name (``max_velocity``, ``max_effort``).
    default : array_like, optional
        The limits when ``value`` is None (default the system's ``velocity_limit``).

    Returns
    -------
    ndarray, shape=(n,)
    """
    n = system.dim
    if value is None:
        return np.asarray(system.velocity_limit if default is None else default, dtype=float)
    raw = np.asarray(value)
    if raw.dtype.kind not in "iuf":  # bools, strings and objects are not speeds
        raise InvalidParameterError(f"`{name}` must be a number or {n} numbers, got {value!r:.60}")
    limits = raw.astype(float)
    if limits.size == 1:  # one number for every joint (also as a one-element list)
        limits = np.full(n, float(limits.ravel()[0]))
    if limits.shape != (n,) or np.any(np.isnan(limits)) or np.any(limits <= 0):
        raise InvalidParameterError(
            f"`{name}` must be one positive number or {n} (inf for none), got "
            f"{np.asarray(value).tolist()!r:.80}"
        )
    return np.asarray(limits, dtype=float)


def joint_limits(value: Any, name: str, size: int, default: float) -> FloatArray:
    """Joint bounds ``shape=(size,)``: numbers (±inf allowed, NaN not), ``default`` when None.

    Parameters
    ----------
    value : array_like, shape=(size,), or None
        The bounds as given.
    name : str
        The argument's name, for the message.
    size : int
        Number of joints.
    default : float
        The bound of every joint when ``value`` is None.

    Returns
    -------
    ndarray, shape=(size,)
    """
    if value is None:
        return np.full(size, default)
    bounds = _numbers(value, name).reshape(-1)
    if bounds.shape != (size,):
        raise InvalidParameterError(
            f"`{name}` needs {size} joint bounds (one per coordinate), got {bounds.size}"
        )
    return bounds


def _numbers(value: Any, name: str) -> FloatArray:
    """``value`` as floats with infinities allowed (strings, None and NaN refused)."""
    if isinstance(value, str | bytes) or value is None:
        raise InvalidParameterError(f"`{name}` must be numbers, got {type(value).__name__}")
    try:
        items = np.asarray(value)
        if items.dtype.kind not in "biuf" and any(
            isinstance(v, str | bytes | complex) or v is None for v in items.ravel()
        ):
            raise TypeError(items.dtype)
        arr = np.asarray(items, dtype=float)
    except (TypeError, ValueError) as exc:
        raise InvalidParameterError(f"`{name}` must be numbers, got {value!r:.40}") from exc
    if np.any(np.isnan(arr)):
        raise InvalidParameterError(f"`{name}` must not contain NaN")
    return arr


def require_finite_result(result: Any, what: str) -> Any:
    """:func:`geomotion.results.require_finite` with the fixed-base chapter's hint.

    Parameters
    ----------
    result : Result
        A front door's result.
    what : str
        What was computed, for the message.

    Returns
    -------
    Result
        ``result``.
    """
    return require_finite(result, what, "an input is too large or too small for the computation")


def count_argument(value: Any, name: str, minimum: int) -> int:
    """An integer (not a bool) ``>= minimum``: the tracking counts (commands, samples)."""
    if isinstance(value, bool | np.bool_) or not isinstance(value, Integral):
        raise InvalidParameterError(f"{name} must be an integer ≥ {minimum}, got {value!r:.40}")
    if int(value) < minimum:
        raise InvalidParameterError(f"{name} must be an integer ≥ {minimum}, got {int(value)}")
    return int(value)


def _per_joint(value: Any, name: str, n: int, units: str) -> FloatArray:
    """A scalar or per-joint array of finite values ≥ 0, broadcast to ``shape=(n,)``."""
    arr = non_negative(as_float_array(value, name), name, units)
    if arr.ndim > 1 or (arr.ndim == 1 and arr.shape != (n,)):
        raise InvalidParameterError(
            f"{name} must be a number or one per joint (shape ({n},)), got shape {arr.shape}"
        )
    return np.broadcast_to(arr, (n,)).astype(float)


def tracking_settings(
    n: int,
    kp: Any,
    kd: Any,
    viscous_friction: Any,
    coulomb_friction: Any,
    friction_smoothing: Any,
    settle_time: Any,
) -> tuple[FloatArray, FloatArray, FloatArray, FloatArray, float, float]:
    """Gains and friction per joint, ``shape=(n,)``, the Coulomb smoothing and the settle time."""
    return (
        _per_joint(kp, "kp", n, "(effort per joint unit)"),
        _per_joint(kd, "kd", n, "(effort·s per joint unit)"),
        _per_joint(viscous_friction, "viscous_friction", n, "(N·m·s/rad)"),
        _per_joint(coulomb_friction, "coulomb_friction", n, "(N·m)"),
        positive_scalar(
            as_float_array(friction_smoothing, "friction_smoothing"), "friction_smoothing", "rad/s"
        ),  # fmt: skip
        non_negative_scalar(as_float_array(settle_time, "settle_time"), "settle_time", "s"),
    )


def check_tracking_samples(
    duration: float, count: int, per: int, settle: float, limits: tuple[int, int]
) -> None:
    """Refuse too many commands, or output samples (hold intervals, settle time) beyond limits."""
    why = "one integration of the forward dynamics per command, about 7 ms each"
    check_size(count, "commands", "COMMANDS", limits[0], why)
    limit = limits[1]
    h = duration / (count - 1)
    settle_steps = math.ceil(min(settle / h, 1e18) - 1e-9) if settle > 0 else 0
    total = (count - 1) * per + max(settle_steps, 1 if settle > 0 else 0) * per + 1
    why = f"{count} commands × {per} samples each, settle time {settle:g} s included"
    check_size(total, "output samples", "TRACKING_SAMPLES", limit, why)
