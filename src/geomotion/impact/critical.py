"""The five critical points of §5.9 and the offset-angle loci of fig. 5.7 c, e, f.

For a pre-impact state without spin, with ``x = m ℓ² sin²α / I`` the post-impact velocity along
the tether is ``v_r⁺ = v_r (x − e) / (1 + x)`` and ``v_θ`` is unchanged, so

1. **maximal deflection** at ``α = 0, π`` (``x = 0``: the line of action passes through the centre
   of mass, mirror reflection of ``v_r``, no energy into spin);
2. **minimal deflection** at ``α = π/2`` (largest moment arm: the puck rotates into the tether and
   slackens it before its momentum is redirected);
3. **maximal deceleration** where ``v_r⁺ = 0``: ``x = e``, i.e. ``ℓ² sin²α = e I / m`` — for
   ``e = 1`` the line of action is tangent to the radius of gyration (eq. 5.10, fig. 5.8); for
   ``e I / (m ℓ²) > 1`` it stays at ``α = π/2``. For the inline tether this is the **deadspin**
   (zero translational velocity, pure rotation);
4. **prediction with non-zero spin** by the energy ellipse and line of action;
5. **prediction with dissipation** by the family of ellipses in the normalised coordinates.

Points 1–3 are closed forms for zero spin; with spin they are found numerically over the
half-circle sweep ``α ∈ [0, π]`` of fig. 5.7 (see :func:`extremal_offset`).
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Literal

import numpy as np
from numpy.typing import ArrayLike, NDArray
from scipy.optimize import minimize_scalar

from geomotion._typing import FloatArray
from geomotion.errors import InvalidParameterError
from geomotion.impact._results import Evaluated
from geomotion.impact._validation import numbers_only, restitution
from geomotion.impact.ellipse import (
    ellipse_of_bounce,
    from_normalized,
    restitution_frame,
    to_normalized,
)
from geomotion.impact.outcomes import BounceResult, bounce, bounce_sweep, pre_impact_velocity
from geomotion.impact.puck import Puck, as_puck
from geomotion.validation import finite_scalar, non_negative, positive

__all__ = [
    "CriticalPoint",
    "CriticalPoints",
    "OffsetLocus",
    "critical_points",
    "deadspin_offsets",
    "dissipation_prediction",
    "extremal_offset",
    "maximal_deceleration",
    "maximal_deceleration_locus",
    "maximal_deflection",
    "minimal_deflection",
    "spin_prediction",
]

Extremum = Literal["max_deflection", "min_deflection", "max_deceleration"]


@dataclass(frozen=True)
class CriticalPoint(Evaluated):
    """A critical point of §5.9 with the bounce there and its geometric prediction.

    Attributes
    ----------
    name : str
        ``"maximal_deflection"``, ``"minimal_deflection"``, ``"maximal_deceleration"``,
        ``"spin_prediction"`` or ``"dissipation_prediction"``.
    description : str
    offset_angles : tuple of float
        The offset angles ``α`` (rad) where the point occurs, in ``[0, π]`` (one for 4–5).
    result : BounceResult
        The impulse-model bounce at ``offset_angles[0]``.
    predicted_v_r, predicted_omega : float
        The same post-impact ``(v_r, φ̇)`` from the ellipse construction (points 1–4) or the
        normalised-coordinate construction (point 5), m/s and rad/s.
    """

    name: str
    description: str
    offset_angles: tuple[float, ...]
    result: BounceResult
    predicted_v_r: float
    predicted_omega: float

    _how = "impulse-model bounce and its geometric prediction, closed form (§5.9)"


def _point(
    name: str, description: str, offsets: tuple[float, ...], result: BounceResult
) -> CriticalPoint:
    pred = ellipse_of_bounce(result)
    return CriticalPoint(name, description, offsets, result, float(pred.v_r), float(pred.omega))


def _spin_free_point(
    name: str,
    description: str,
    offsets: tuple[float, ...],
    puck: Puck | None,
    tether_angle: float,
    speed: float,
    restitution_coefficient: float,
) -> CriticalPoint:
    """The critical point ``name`` of a spin-free bounce at ``offsets[0]``."""
    res = bounce(
        as_puck(puck),
        tether_angle,
        offsets[0],
        speed=speed,
        restitution_coefficient=restitution_coefficient,
    )
    return _point(name, description, offsets, res)


def _objective(quantity: Extremum) -> tuple[str, float]:
    if not isinstance(quantity, str):
        quantity = repr(quantity)[:40]  # type: ignore[assignment]
    if quantity == "max_deflection":
        return "deflection_deg", -1.0
    if quantity == "min_deflection":
        return "deflection_deg", 1.0
    if quantity == "max_deceleration":
        return "speed_ratio", 1.0
    raise InvalidParameterError(
        "`quantity` must be 'max_deflection', 'min_deflection' or 'max_deceleration' "
        f"(got {quantity!r})"
    )


@numbers_only(
    "tether_angle",
    "offset_angle",
    "speed",
    "spin",
    "restitution_coefficient",
    integers=("samples",),
)
def extremal_offset(
    puck: Puck | None = None,
    tether_angle: float = math.pi / 4,
    quantity: Extremum = "max_deceleration",
    *,
    speed: float = 1.0,
    spin: float = 0.0,
    restitution_coefficient: float = 1.0,
    samples: int = 721,
) -> float:
    """Numerical extremum of the bounce over the half-circle sweep ``α ∈ [0, π]``.

    A vectorised grid over the offsets that stretch the tether, refined by a bounded scalar
    minimisation around the best grid point.

    Parameters
    ----------
    puck : Puck, optional
    tether_angle : float
        ``ψ``, rad.
    quantity : {"max_deflection", "min_deflection", "max_deceleration"}
    speed, spin, restitution_coefficient : float
        Pre-impact speed (m/s), spin (rad/s), ``e``.
    samples : int
        Grid size (>= 11).

    Returns
    -------
    float
        The offset angle ``α`` of the (first) extremum, rad.

    Raises
    ------
    InvalidParameterError
        If no offset in ``[0, π]`` stretches the tether.
    """
    puck = as_puck(puck)
    field, sign = _objective(quantity)
    if not 11 <= samples <= 1_000_000:
        raise InvalidParameterError(f"`samples` must be between 11 and 1000000 (got {samples})")
    alpha = np.linspace(0.0, math.pi, samples)
    v_r, _ = pre_impact_velocity(tether_angle, speed)
    ok = v_r + spin * puck.attachment_radius * np.sin(alpha) > 0.0
    if not np.any(ok):
        raise InvalidParameterError("no offset angle in [0, π] stretches the tether for this state")
    grid = alpha[ok]
    sweep = bounce_sweep(
        puck,
        offset_angle=grid,
        tether_angle=tether_angle,
        speed=speed,
        spin=spin,
        restitution_coefficient=restitution_coefficient,
    )
    values = sign * np.asarray(getattr(sweep, field))
    best = int(np.argmin(values))
    lo = grid[max(best - 1, 0)]
    hi = grid[min(best + 1, grid.size - 1)]
    if hi <= lo:
        return float(grid[best])

    def f(a: float) -> float:
        try:
            res = bounce(
                puck,
                tether_angle,
                a,
                speed=speed,
                spin=spin,
                restitution_coefficient=restitution_coefficient,
            )
        except InvalidParameterError:
            return math.inf
        return sign * float(getattr(res, field))

    opt = minimize_scalar(f, bounds=(lo, hi), method="bounded", options={"xatol": 1e-12})
    candidate = float(opt.x)
    return candidate if f(candidate) <= values[best] else float(grid[best])


@numbers_only("tether_angle", "offset_angle", "speed", "spin", "restitution_coefficient")
def maximal_deflection(
    puck: Puck | None = None,
    tether_angle: float = math.pi / 4,
    *,
    speed: float = 1.0,
    restitution_coefficient: float = 1.0,
) -> CriticalPoint:
    """Critical point 1: maximal deflection, line of action through the centre of mass.

    Parameters
    ----------
    puck, tether_angle, speed, restitution_coefficient
        The puck (default: the catalogue disk), ``ψ`` (rad), pre-impact speed (m/s) and ``e``;
        no pre-impact spin.

    Returns
    -------
    CriticalPoint
        At ``α = 0`` and ``α = π``; for ``e = 1`` the deflection is ``π − 2|ψ|``.
    """
    return _spin_free_point(
        "maximal_deflection",
        "line of action through the centre of mass: no energy into spin",
        (0.0, math.pi),
        puck,
        tether_angle,
        speed,
        restitution_coefficient,
    )


@numbers_only("tether_angle", "offset_angle", "speed", "spin", "restitution_coefficient")
def minimal_deflection(
    puck: Puck | None = None,
    tether_angle: float = math.pi / 4,
    *,
    speed: float = 1.0,
    restitution_coefficient: float = 1.0,
) -> CriticalPoint:
    """Critical point 2: minimal deflection, line of action at right angles to the offset.

    Parameters
    ----------
    puck, tether_angle, speed, restitution_coefficient
        As in :func:`maximal_deflection`.

    Returns
    -------
    CriticalPoint
        At ``α = π/2``.
    """
    return _spin_free_point(
        "minimal_deflection",
        "line of action perpendicular to the attachment-centre line: largest moment arm",
        (math.pi / 2,),
        puck,
        tether_angle,
        speed,
        restitution_coefficient,
    )


def _deceleration_sin2(kappa: FloatArray, ratio: FloatArray, e: FloatArray) -> FloatArray:
    target = e * kappa
    denom = ratio**2
    return np.asarray(
        np.divide(target, denom, out=np.where(target > 0.0, np.inf, 0.0), where=denom > 0.0),
        dtype=float,
    )


@numbers_only("tether_angle", "offset_angle", "speed", "spin", "restitution_coefficient")
def maximal_deceleration(
    puck: Puck | None = None,
    tether_angle: float = math.pi / 4,
    *,
    speed: float = 1.0,
    restitution_coefficient: float = 1.0,
) -> CriticalPoint:
    """Critical point 3: maximal deceleration, ``ℓ² sin²α = e I / m`` (eq. 5.10 for ``e = 1``).

    Parameters
    ----------
    puck, tether_angle, speed, restitution_coefficient
        As in :func:`maximal_deflection`.

    Returns
    -------
    CriticalPoint
        At ``α = arcsin √(e I/(m ℓ²))`` and its mirror ``π − α`` (both ``π/2`` when
        ``e I/(m ℓ²) >= 1``). Translational speed ratio there: ``|sin ψ|`` when ``v_r⁺ = 0``.
    """
    puck = as_puck(puck)
    e = float(restitution(restitution_coefficient, "restitution"))
    s2 = float(
        _deceleration_sin2(
            np.asarray(puck.inertia_ratio), np.asarray(puck.attachment_ratio), np.asarray(e)
        )
    )
    lower = math.asin(math.sqrt(min(s2, 1.0)))
    offsets = (lower, math.pi - lower) if s2 < 1.0 else (math.pi / 2,)
    res = bounce(puck, tether_angle, lower, speed=speed, restitution_coefficient=e)
    return _point(
        "maximal_deceleration",
        "line of action tangent to the radius of gyration (scaled by √e)",
        offsets,
        res,
    )


@numbers_only("tether_angle", "offset_angle", "speed", "spin", "restitution_coefficient")
def spin_prediction(
    puck: Puck | None = None,
    tether_angle: float = math.pi / 4,
    offset_angle: float = math.pi / 2,
    *,
    speed: float = 1.0,
    spin: float = 5.0,
    restitution_coefficient: float = 1.0,
) -> CriticalPoint:
    """Critical point 4: the ellipse construction predicts the bounce of a spinning puck.

    Parameters
    ----------
    puck : Puck, optional
    tether_angle, offset_angle : float
        ``ψ`` and ``α``, rad.
    speed, spin, restitution_coefficient : float
        Pre-impact speed (m/s), spin (rad/s), ``e``.

    Returns
    -------
    CriticalPoint
        ``predicted_*`` from :func:`geomotion.impact.ellipse_prediction`, ``result`` from the
        impulse model; they agree to rounding.
    """
    puck = as_puck(puck)
    res = bounce(
        puck,
        tether_angle,
        offset_angle,
        speed=speed,
        spin=spin,
        restitution_coefficient=restitution_coefficient,
    )
    return _point(
        "spin_prediction",
        "energy ellipse and line of action with non-zero spin",
        (float(offset_angle),),
        res,
    )


@numbers_only("tether_angle", "offset_angle", "speed", "spin", "restitution_coefficient")
def dissipation_prediction(
    puck: Puck | None = None,
    tether_angle: float = 0.0,
    offset_angle: float = -math.pi / 2,
    *,
    speed: float = 1.0,
    spin: float = 0.0,
    restitution_coefficient: float = 0.66,
) -> CriticalPoint:
    """Critical point 5: the bounce with dissipation from the normalised coordinates (fig. 5.10).

    In ``w = T⁻¹ Ĵ⁻¹ (v_r, φ̇)`` the energy ellipses are circles and the line of action is the
    ``w₁`` axis; the post-impact state is ``(−e w₁, w₂)``, mapped back by ``Ĵ T``.

    Parameters
    ----------
    puck : Puck, optional
    tether_angle, offset_angle : float
        ``ψ`` and ``α``, rad (defaults: the worked example of §5.6.2).
    speed, spin, restitution_coefficient : float
        Pre-impact speed (m/s), spin (rad/s), ``e``.

    Returns
    -------
    CriticalPoint
    """
    puck = as_puck(puck)
    e = float(restitution(restitution_coefficient, "restitution"))
    res = bounce(
        puck, tether_angle, offset_angle, speed=speed, spin=spin, restitution_coefficient=e
    )
    frame = restitution_frame(
        offset_angle, mass=puck.mass, inertia=puck.inertia, attachment_radius=puck.attachment_radius
    )
    w = to_normalized(speed * math.cos(tether_angle), spin, frame)
    after = from_normalized(np.array([-e * w[0], w[1]]), frame)
    return CriticalPoint(
        "dissipation_prediction",
        "family of energy ellipses in the normalised (Tissot) coordinates",
        (float(offset_angle),),
        res,
        float(after[0]),
        float(after[1]),
    )


@dataclass(frozen=True)
class CriticalPoints(Evaluated):
    """All five critical points of §5.9 for one puck and tether angle."""

    maximal_deflection: CriticalPoint
    minimal_deflection: CriticalPoint
    maximal_deceleration: CriticalPoint
    spin_prediction: CriticalPoint
    dissipation_prediction: CriticalPoint

    _how = "closed forms and geometric predictions of the five critical points (§5.9)"


@numbers_only("tether_angle", "offset_angle", "speed", "spin", "restitution_coefficient")
def critical_points(
    puck: Puck | None = None,
    tether_angle: float = math.pi / 4,
    *,
    speed: float = 1.0,
    spin: float = 5.0,
    restitution_coefficient: float = 0.66,
) -> CriticalPoints:
    """The five critical points of §5.9.

    Points 1–3 are elastic with zero spin (as in §5.5); point 4 uses ``spin`` at ``α = π/2``;
    point 5 uses ``restitution_coefficient`` at ``α = π/2`` without spin.

    Parameters
    ----------
    puck : Puck, optional
    tether_angle : float
        ``ψ``, rad.
    speed, spin, restitution_coefficient : float
        Pre-impact speed (m/s), the spin of point 4 (rad/s), the ``e`` of point 5.

    Returns
    -------
    CriticalPoints
    """
    finite_scalar(spin, "spin")
    return CriticalPoints(
        maximal_deflection=maximal_deflection(puck, tether_angle, speed=speed),
        minimal_deflection=minimal_deflection(puck, tether_angle, speed=speed),
        maximal_deceleration=maximal_deceleration(puck, tether_angle, speed=speed),
        spin_prediction=spin_prediction(puck, tether_angle, math.pi / 2, speed=speed, spin=spin),
        dissipation_prediction=dissipation_prediction(
            puck,
            tether_angle,
            math.pi / 2,
            speed=speed,
            restitution_coefficient=restitution_coefficient,
        ),
    )


@dataclass(frozen=True)
class OffsetLocus(Evaluated):
    """Offset angles against ``I/(mR²)`` (figs. 5.7 c and f).

    Attributes
    ----------
    inertia_ratio : ndarray, shape=(n,)
    lower, upper : ndarray, shape=(n,)
        The two branches ``α`` and ``π − α``, rad (``π/2`` where they have merged or, for
        deadspins, where none exists).
    exists : ndarray of bool, shape=(n,)
        Whether the point exists (always for maximal deceleration; for deadspin only while
        ``e I/(m ℓ²) <= 1``).
    """

    inertia_ratio: FloatArray
    lower: FloatArray
    upper: FloatArray
    exists: NDArray[np.bool_]

    _how = "closed form sin²α = e κ / (ℓ/R)² (eq. 5.10)"


def _locus(
    inertia_ratio: ArrayLike, attachment_ratio: float, e: float
) -> tuple[FloatArray, FloatArray, FloatArray, NDArray[np.bool_]]:
    kappa = np.atleast_1d(positive(inertia_ratio, "inertia_ratio"))
    ratio = non_negative(attachment_ratio, "attachment_ratio")
    ev = restitution(e, "restitution")
    s2 = _deceleration_sin2(kappa, ratio, ev)
    lower = np.arcsin(np.sqrt(np.minimum(s2, 1.0)))
    return kappa, lower, math.pi - lower, np.asarray(s2 <= 1.0)


def maximal_deceleration_locus(
    inertia_ratio: ArrayLike, *, attachment_ratio: float = 1.0, restitution_coefficient: float = 1.0
) -> OffsetLocus:
    """Offsets of maximal deceleration against ``I/(mR²)`` (fig. 5.7c; eq. 5.10).

    Parameters
    ----------
    inertia_ratio : array_like, shape=(n,)
        ``κ = I/(mR²)`` (> 0).
    attachment_ratio : float
        ``ℓ / R``.
    restitution_coefficient : float
        ``e``.

    Returns
    -------
    OffsetLocus
        Two branches ``sin²α = e κ / (ℓ/R)²`` merging at ``π/2`` when that reaches 1; beyond it
        maximal deceleration stays at ``α = π/2`` (``exists`` is all true).
    """
    kappa, lower, upper, _ = _locus(inertia_ratio, attachment_ratio, restitution_coefficient)
    return OffsetLocus(kappa, lower, upper, np.ones(kappa.shape, dtype=bool))


def deadspin_offsets(
    inertia_ratio: ArrayLike, *, attachment_ratio: float = 1.0, restitution_coefficient: float = 1.0
) -> OffsetLocus:
    """Deadspin offsets of the inline tether (figs. 5.7 d–f): zero translational velocity.

    Parameters
    ----------
    inertia_ratio : array_like, shape=(n,)
        ``κ = I/(mR²)`` (> 0).
    attachment_ratio : float
        ``ℓ / R``.
    restitution_coefficient : float
        ``e``.

    Returns
    -------
    OffsetLocus
        ``sin²α = e κ / (ℓ/R)²``; no deadspin (``exists`` false) above 1 — for ``e = 1`` and a rim
        attachment, above the ring's ``κ = 1``.
    """
    kappa, lower, upper, exists = _locus(inertia_ratio, attachment_ratio, restitution_coefficient)
    lower = np.where(exists, lower, math.pi / 2)
    upper = np.where(exists, upper, math.pi / 2)
    return OffsetLocus(kappa, lower, upper, exists)
