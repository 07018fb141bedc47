"""The worked example of §5.6.1–5.6.2 and the puck radius it implies.

Inline tether (``ψ = 0``), offset perpendicular to the tether, ``v_r = 1 m/s``, no spin, solid
disk tethered at its rim. The dissertation prints ``v_r⁺ = 0.33``, ``φ̇⁺ = 21.16 rad/s`` for an
elastic tether and ``v_r⁺ = 0.44``, ``φ̇⁺ = 17.57 rad/s`` for ``e = 0.66``. The closed form
gives ``v_r⁺ = (x − e)/(1 + x)`` with ``x = 1/κ = 2`` and ``|φ̇⁺| = (1 + e) v_r / ((1 + κ) R)``;
both printed spins hold (rounded to two decimals) exactly for ``R ∈ [0.0629971, 0.0630041] m``,
so the puck radius is ``R = 0.063 m``. The printed 0.44 is the truncation of
``(2 − 0.66)/3 = 0.4467`` (rounded, 0.45).

The printed spins are positive while ``Δv_r < 0``; with eq. (5.13)'s sign convention (ours) that
is the mirror configuration ``α = −π/2``, which is what :func:`worked_example` uses.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Any

from geomotion.errors import InvalidParameterError
from geomotion.impact._results import Evaluated
from geomotion.impact._validation import numbers_only, restitution
from geomotion.impact.outcomes import BounceResult, bounce
from geomotion.impact.puck import DISK_INERTIA_RATIO, Puck

__all__ = [
    "PRINTED_WORKED_EXAMPLE",
    "ImpliedRadius",
    "implied_puck_radius",
    "worked_example",
]

PRINTED_WORKED_EXAMPLE: dict[float, tuple[float, float]] = {1.0: (0.33, 21.16), 0.66: (0.44, 17.57)}
"""Printed ``(v_r⁺, φ̇⁺)`` of §5.6.1–5.6.2 keyed by the coefficient of restitution."""


@numbers_only("restitution_coefficient")
def worked_example(restitution_coefficient: float = 1.0, puck: Puck | None = None) -> BounceResult:
    """The §5.6 worked example: inline tether, ``α = −π/2``, ``v_r = 1 m/s``, no spin.

    Parameters
    ----------
    restitution_coefficient : float
        ``e`` (1 and 0.66 are the printed cases).
    puck : Puck, optional
        Defaults to the catalogue puck (disk, ``R = 0.063 m``).

    Returns
    -------
    BounceResult
    """
    return bounce(
        puck, 0.0, -math.pi / 2, speed=1.0, restitution_coefficient=restitution_coefficient
    )


@dataclass(frozen=True)
class ImpliedRadius(Evaluated):
    """Puck radii consistent with the printed spins of the worked example.

    Attributes
    ----------
    low, high : float
        Radii (m) for which every printed spin is reproduced when rounded to its printed decimals.
    value : float
        The shortest decimal in ``[low, high]``, m.
    consistent : bool
        Whether the cases' intervals overlap (``low <= high``).
    intervals : dict
        Per printed case (keyed by ``e``) the interval ``[low, high]`` it alone allows, m.
    """

    low: float
    high: float
    value: float
    consistent: bool
    intervals: dict[float, tuple[float, float]]

    _how = "intersection of the radius intervals the printed spins allow (§5.6)"


def _printed_case(case: Any) -> bool:
    """Whether ``case`` is ``(e, (v_r, spin))`` with finite numbers, ``e`` in [0, 1]."""
    try:
        e, pair = case
        v_r, spin = pair
    except (TypeError, ValueError):
        return False
    values = (e, v_r, spin)
    if any(isinstance(x, bool) or not isinstance(x, int | float) for x in values):
        return False
    return all(math.isfinite(x) for x in values) and 0 <= e <= 1


@numbers_only("inertia_ratio", integers=("decimals",))
def implied_puck_radius(
    printed: dict[float, tuple[float, float]] | None = None,
    *,
    inertia_ratio: float = DISK_INERTIA_RATIO,
    decimals: int = 2,
) -> ImpliedRadius:
    """Radius of the rim-tethered puck that the worked example's printed spins imply.

    For the inline tether with ``α = ±π/2`` the post-impact spin is
    ``|φ̇⁺| = (1 + e) v_r / ((1 + κ) R)``; a spin printed to ``decimals`` places constrains ``R``
    to an interval, and the cases together to their intersection.

    Parameters
    ----------
    printed : dict, optional
        ``{e: (v_r⁺, φ̇⁺)}``; defaults to :data:`PRINTED_WORKED_EXAMPLE`.
    inertia_ratio : float
        ``κ`` (1/2 for the disk).
    decimals : int
        Printed decimals of the spins.

    Returns
    -------
    ImpliedRadius
    """
    cases = PRINTED_WORKED_EXAMPLE if printed is None else printed
    if not isinstance(cases, dict) or not cases or not all(_printed_case(c) for c in cases.items()):
        raise InvalidParameterError(
            "`printed` must be a non-empty dict {e: (v_r, spin)} of finite numbers, with "
            "|spin| above its printing precision"
        )
    if not inertia_ratio > 0 or not 0 <= decimals <= 12:
        raise InvalidParameterError(
            "`inertia_ratio` must be > 0 and `decimals` in 0 … 12 "
            f"(got {inertia_ratio}, {decimals})"
        )
    half = 0.5 * 10.0 ** (-decimals)
    intervals: dict[float, tuple[float, float]] = {}
    for e, (_, spin) in cases.items():
        ev = float(restitution(e))
        scale = (1.0 + ev) / (1.0 + inertia_ratio)  # v_r = 1 m/s
        if abs(spin) <= half:
            raise InvalidParameterError(f"a printed spin ({spin}) must exceed its precision")
        intervals[e] = (scale / (abs(spin) + half), scale / (abs(spin) - half))
    low = max(a for a, _ in intervals.values())
    high = min(b for _, b in intervals.values())
    mid = 0.5 * (low + high)
    value = mid
    if low <= high:
        for digits in range(1, 12):
            candidate = float(f"{mid:.{digits}g}")
            if low <= candidate <= high:
                value = candidate
                break
    return ImpliedRadius(
        low=low, high=high, value=value, consistent=low <= high, intervals=intervals
    )
