"""Argument checks of the jumping package: real numbers in documented ranges, named in messages.

:func:`bounded_scalar` refuses what :func:`geomotion.validation.finite_scalar` would
quietly convert (a string such as ``"0.1"``, ``None``) and values outside a closed range; the
ranges (``*_RANGE`` and the other constants below) are where the simulation is still accurate
and fast.
"""

from __future__ import annotations

import math
from typing import Any

from geomotion.errors import InvalidParameterError
from geomotion.validation import bounded_scalar

__all__ = [
    "FOOT_SPACING_MIN",
    "FRONT_LEG_ANGLE_MARGIN",
    "JUMPER_LENGTH_RATIO_RANGE",
    "JUMPER_SCALE_RANGE",
    "KNEE_ANGLE_MIN",
    "STIFFNESS_RATIO_RANGE",
    "check_jumper",
    "stiffness_ratio_value",
]


STIFFNESS_RATIO_RANGE = (1e-6, 1e12)
"""Admissible ``ρ``. Launch angles have converged to the stiff limit (to 1e-6 rad) by ``ρ = 1e6``
and stay there up to ``1e20``; beyond that double precision fails (``1e25`` is off by 6e-4 rad,
``1e308`` overflows the speed scale and never ends); below ``1e-6`` every jump is the same
fall."""

JUMPER_SCALE_RANGE = (1e-12, 1e12)
"""Admissible mass (kg), gravity (m/s²) and leg lengths (m): twelve decades either side of the SI
unit. Results are scale-invariant in between (checked from 1e-20 to 1e50 m); subnormal inputs
(a mass of 1e-320 kg) made the integrator hang."""

JUMPER_LENGTH_RATIO_RANGE = (1e-6, 1e6)
"""Admissible ``L₂/L₁`` and ``L₃/(L₁ + L₂)``; a front leg 1e30 times the rear one never ends its
vault."""

KNEE_ANGLE_MIN = 1e-6
"""Smallest initial knee bend ``α₂₀``, rad: at 1e-200 rad the stored energy (``∝ α₂₀²``)
underflows to zero and the integrator's tolerances with it (a hang)."""

FRONT_LEG_ANGLE_MARGIN = 1e-9
"""``α₁`` must keep this far from 0 and π, rad: at 2e-11 rad with the smallest knee bend a vault
took 7 s to integrate (1.5 s at 2e-9 rad, 10 ms from 1e-6 rad on)."""

FOOT_SPACING_MIN = 1e-4
"""Smallest foot spacing, as a fraction of the legs' size ``√(ℓ₀² + L₃²)``: below it the spacing
(a difference of nearly equal squares) has lost half its digits, or become imaginary."""


#: the relative slack of the ρ check: ``k`` computed from ``ρ`` need not give ``ρ`` back exactly
_ROUNDING = 1e-9


def stiffness_ratio_value(rho: Any) -> float:
    """``rho`` checked against :data:`STIFFNESS_RATIO_RANGE` (named ``stiffness_ratio``)."""
    low, high = STIFFNESS_RATIO_RANGE
    return bounded_scalar(rho, "stiffness_ratio", low, high)


def _check_spacing(l0: float, l3: float, alpha1: float) -> None:
    size = l0 * l0 + l3 * l3
    spacing_sq = size + 2.0 * l0 * l3 * math.cos(alpha1)
    if not spacing_sq >= FOOT_SPACING_MIN**2 * size:
        spacing = math.sqrt(max(spacing_sq, 0.0))
        raise InvalidParameterError(
            f"the feet would start {spacing:.3g} m apart, less than {FOOT_SPACING_MIN:g} of the "
            "legs' size: a front-leg angle this close to 180° needs a front leg unlike the "
            "compressed rear leg (change front_leg_angle, front_leg_length or knee_angle)"
        )


def check_jumper(
    mass: Any,
    gravity: Any,
    lengths: tuple[Any, Any, Any],
    knee_stiffness: Any,
    angles: tuple[Any, Any],
) -> float:
    """Check a jumper's fields (ranges above); return ``L₃`` (``None`` resolved to ``L₁ + L₂``)."""
    low, high = JUMPER_SCALE_RANGE
    m = bounded_scalar(mass, "mass", low, high, "kg")
    g = bounded_scalar(gravity, "gravity", low, high, "m/s²")
    l1 = bounded_scalar(lengths[0], "rear_lower_length", low, high, "m")
    l2 = bounded_scalar(lengths[1], "rear_upper_length", low, high, "m")
    # ``None`` resolves to ``L₁ + L₂`` (up to twice the range's top); that resolved value, read
    # back and passed again (``dataclasses.replace``), is accepted as the default it is.
    default = lengths[2] is None or (isinstance(lengths[2], float) and lengths[2] == l1 + l2)
    l3 = l1 + l2 if default else bounded_scalar(lengths[2], "front_leg_length", low, high, "m")
    k = bounded_scalar(knee_stiffness, "knee_stiffness", 0.0, math.inf, "N·m/rad", open_low=True)
    knee = bounded_scalar(angles[0], "knee_angle", KNEE_ANGLE_MIN, math.pi, "rad", open_high=True)
    margin = FRONT_LEG_ANGLE_MARGIN * (1.0 - _ROUNDING)
    alpha1 = bounded_scalar(angles[1], "front_leg_angle", margin, math.pi - margin, "rad")
    _check_spacing(math.sqrt(l1 * l1 + l2 * l2 + 2.0 * l1 * l2 * math.cos(knee)), l3, alpha1)
    low, high = JUMPER_LENGTH_RATIO_RANGE
    for name, ratio in (
        ("rear_upper_length / rear_lower_length", l2 / l1),
        ("front_leg_length / (rear_lower_length + rear_upper_length)", l3 / (l1 + l2)),
    ):
        if not low <= ratio <= high:
            raise InvalidParameterError(
                f"{name} = {ratio:g} is outside [{low:g}, {high:g}]: the legs are too unequal "
                "for the simulation"
            )
    rho = k / (m * g * (l1 + l2))
    low, high = STIFFNESS_RATIO_RANGE
    if not low * (1.0 - _ROUNDING) <= rho <= high * (1.0 + _ROUNDING):
        raise InvalidParameterError(
            f"`knee_stiffness` = {k:g} N·m/rad gives a stiffness ratio ρ = k / (m g (L1 + L2)) "
            f"= {rho:g}, outside [{low:g}, {high:g}] (beyond it the jump is the stiff or the "
            "soft limit and double precision fails)"
        )
    return l3 if lengths[2] is None else lengths[2]
