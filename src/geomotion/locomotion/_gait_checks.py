"""Argument checks of the gait curves (:mod:`geomotion.locomotion.gaits`), issue 12.

Gait coordinates are shapes (rad, or rad/m): finite, real (text refused) and at most
:data:`GAIT_MAGNITUDE` in size, so that areas and speeds (their squares) stay finite; a model
refuses shapes far outside its own range on top of this (``SHAPE_RANGE_FACTOR``). Samples,
vertices and harmonics are at most ``GAIT_SAMPLES`` (``GEOMOTION_MAX_GAIT_SAMPLES``).
"""

from __future__ import annotations

from typing import Any

import numpy as np

from geomotion._typing import FloatArray
from geomotion.errors import InvalidParameterError
from geomotion.limits import check_size
from geomotion.locomotion._arguments import checked_array, checked_flag
from geomotion.locomotion._limits import MAX_GAIT_SAMPLES
from geomotion.validation import bounded_scalar

__all__ = ["GAIT_MAGNITUDE", "gait_angle", "gait_array", "gait_flag", "gait_vector"]

#: largest gait coordinate (shape units): a million radians is already meaningless
GAIT_MAGNITUDE = 1e6


def gait_array(value: Any, name: str) -> FloatArray:
    """Finite real numbers no larger than :data:`GAIT_MAGNITUDE`, as a float array."""
    arr = checked_array(value, name)
    if arr.size and float(np.max(np.abs(arr))) > GAIT_MAGNITUDE:
        raise InvalidParameterError(
            f"{name} must be within ±{GAIT_MAGNITUDE:g} (shape units), got "
            f"{float(np.max(np.abs(arr))):g}"
        )
    if arr.ndim == 2:
        check_size(arr.shape[0], f"rows of {name}", "GAIT_SAMPLES", MAX_GAIT_SAMPLES, "one each")
    return arr


def gait_vector(value: Any, name: str, dim: int | None = None) -> FloatArray:
    """A vector of at least two (or exactly ``dim``) gait coordinates."""
    arr = np.atleast_1d(gait_array(value, name))
    if arr.ndim != 1 or (dim is not None and arr.size != dim) or arr.size < 2:
        want = f"{dim} numbers" if dim else "at least two numbers"
        raise InvalidParameterError(f"{name} needs {want}, got {arr.tolist()}")
    return arr


def gait_angle(value: Any) -> float:
    """An axis angle, rad (finite, at most :data:`GAIT_MAGNITUDE` in size)."""
    out = bounded_scalar(value, "angle")
    if abs(out) > GAIT_MAGNITUDE:
        raise InvalidParameterError(f"angle must be within ±{GAIT_MAGNITUDE:g} rad, got {out:g}")
    return out


def gait_flag(value: Any) -> bool:
    """The direction flag ``clockwise``."""
    return checked_flag(value, "clockwise")
