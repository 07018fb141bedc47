"""Phase equations of the spider jumper in closed form (§6.3, fig. 6.4), vectorised.

Frame and angle conventions are those of :mod:`geomotion.jumping.model` (rear foot at the
origin, ground ``y = 0``, front foot at ``(L, 0)``).

Rear-leg force (virtual work)
-----------------------------
The rear leg is a massless chain foot–knee–hip with pins at both ends, so it can only transmit a
force along the foot→hip line ``û = B/|B|``; call its push ``P`` (> 0 pushes the body away from
the foot). With ``ℓ² = L₁² + L₂² + 2 L₁ L₂ cos α₂``, ``dℓ/dα₂ = −L₁ L₂ sin α₂ / ℓ``, and virtual
work against the spring's energy ``V = ½ k α₂²`` gives ``P δℓ = −k α₂ δα₂``, i.e.

``P(ℓ) = −k α₂ / (dℓ/dα₂) = k ℓ α₂ / (L₁ L₂ sin α₂)``                                 (J1)

(``= k α₂ / (L₁ sin(α₂/2))`` for ``L₁ = L₂``). ``P`` stays finite at full extension,
``P → k (L₁ + L₂)/(L₁ L₂)``: the spring's torque vanishes but its leverage diverges. ``V(ℓ)`` is
analytic across ``ℓ = L₁ + L₂`` (``α₂² = arccos²(c)``, ``c = cos α₂``, is analytic in ``1 − c``);
:func:`rear_leg_force` continues it smoothly past full extension (``α₂ = iθ``, ``P = k ℓ θ /
(L₁ L₂ sinh θ)``) so that an integrator's dense output stays accurate across the extension event.
The ground's force on the rear foot is ``P û`` (normal part ``P y/ℓ``, positive while ``y > 0``).

Vaulting (both feet pinned)
---------------------------
The front leg is a two-force member, so the body moves on the circle ``B = F + L₃ ê_r(φ)``,
``ê_r = (cos φ, sin φ)``, ``ê_t = (−sin φ, cos φ)``. With the front leg's compression ``C`` (its
push on the body along ``ê_r``):

``m L₃ φ̈ = P (û·ê_t) − m g cos φ``                                                     (J2)
``C = m g sin φ − m L₃ φ̇² − P (û·ê_r)``                                                (J3)

The ground's force on the front foot is ``C ê_r``; its normal part ``C sin φ`` is positive
exactly while ``C > 0``, so the front foot lifts off where ``C`` falls to zero.

Unsupported (rear foot only) and pivoting (front foot only)
-----------------------------------------------------------
``m B̈ = P(ℓ) û − m g ŷ``                                                                 (J4)

and, once the rear leg has straightened during a vault, (J2)–(J3) with ``P = 0``. Flight is
ballistic. The pinned feet do not move and the legs are massless, so the constraint forces do no
work and ``½ m |Ḃ|² + m g y + V(ℓ)`` is conserved through every phase (``V = 0`` after the rear
foot lifts off, where the spring is at rest).
"""

from __future__ import annotations

import numpy as np
from numpy.typing import ArrayLike

from geomotion._typing import FloatArray
from geomotion.errors import InvalidParameterError
from geomotion.jumping.model import Jumper

__all__ = [
    "front_reaction",
    "knee_angle_from_length",
    "mechanical_energy",
    "pivot_position",
    "pivot_velocity",
    "pivoting_dynamics",
    "rear_leg_force",
    "rear_leg_length",
    "rear_reaction",
    "spring_energy",
    "unsupported_acceleration",
    "vaulting_dynamics",
]


#: Floor of ``1 + cos α₂`` (the knee folded flat, where the force (J1) diverges).
_FOLD_FLOOR = 1e-30

#: Cap of ``tanh(θ/2)`` far past full extension (keeps the continuation finite).
_TANH_CAP = 1.0 - 1e-15

#: Below this bend the ratios ``α/sin α`` and ``θ/sinh θ`` use their Taylor series.
_SMALL_BEND = 1e-4


def _bend(leg_length: FloatArray, l1: float, l2: float) -> tuple[FloatArray, FloatArray]:
    """Signed squared bend (``α₂²``, or ``−θ²`` past full extension) and ``α₂/sin α₂``."""
    ell = leg_length
    lmax, lmin = l1 + l2, abs(l1 - l2)
    denom = 2.0 * l1 * l2
    s = (lmax - ell) * (lmax + ell) / denom  # 1 − cos α₂, computed without cancellation
    # 1 + cos α₂; floored so that an integrator's trial point inside the unreachable region
    # ℓ < |L₁ − L₂| meets a huge but finite force (and rejects the step) rather than a NaN
    p = np.maximum((ell - lmin) * (ell + lmin) / denom, _FOLD_FLOOR)
    q = np.abs(s)
    bent = s >= 0.0
    with np.errstate(divide="ignore", invalid="ignore"):
        root_q, root_p = np.sqrt(q), np.sqrt(p)
        angle = np.where(
            bent,
            2.0 * np.arctan2(root_q, root_p),
            2.0 * np.arctanh(np.minimum(root_q / root_p, _TANH_CAP)),
        )
        sine = root_q * root_p  # sin α₂, or sinh θ past full extension
        sign = np.where(bent, 1.0, -1.0)
        series = 1.0 + sign * angle * angle / 6.0
        ratio = np.where(angle < _SMALL_BEND, series, angle / sine)
    return sign * angle * angle, ratio


def _signed_bend_sq(leg_length: ArrayLike, jumper: Jumper) -> FloatArray:
    """``α₂(ℓ)²``, or ``−θ²`` past full extension."""
    l1, l2, _ = jumper.lengths
    return _bend(np.asarray(leg_length, dtype=float), l1, l2)[0]


def rear_leg_length(knee_angle: ArrayLike, jumper: Jumper) -> FloatArray:
    """Foot–hip distance ``ℓ(α₂) = √(L₁² + L₂² + 2 L₁ L₂ cos α₂)`` of the rear leg.

    Parameters
    ----------
    knee_angle : array_like, shape=(...)
        Knee bend ``α₂``, rad (0 straight).
    jumper : Jumper

    Returns
    -------
    ndarray, shape=(...)
        ``ℓ``, m.
    """
    l1, l2, _ = jumper.lengths
    a = np.asarray(knee_angle, dtype=float)
    return np.asarray(np.sqrt(l1 * l1 + l2 * l2 + 2.0 * l1 * l2 * np.cos(a)), dtype=float)


def knee_angle_from_length(leg_length: ArrayLike, jumper: Jumper) -> FloatArray:
    """Knee bend ``α₂(ℓ)``, rad, the inverse of :func:`rear_leg_length` on ``[|L₁ − L₂|, L₁ + L₂]``.

    Lengths past full extension give 0 (the knee is straight).

    Parameters
    ----------
    leg_length : array_like, shape=(...)
        Foot–hip distance ``ℓ``, m.
    jumper : Jumper
        Supplies the segments ``L₁``, ``L₂``.

    Returns
    -------
    ndarray, shape=(...)
        ``α₂ ∈ [0, π]``, rad.
    """
    return np.asarray(np.sqrt(np.maximum(_signed_bend_sq(leg_length, jumper), 0.0)), dtype=float)


def rear_leg_force(leg_length: ArrayLike, jumper: Jumper) -> FloatArray:
    """Push of the rear leg along the foot→hip line, ``P = k ℓ α₂ / (L₁ L₂ sin α₂)`` (J1).

    Parameters
    ----------
    leg_length : array_like, shape=(...)
        Foot–hip distance ``ℓ``, m; past full extension ``L₁ + L₂`` the analytic continuation
        ``k ℓ θ / (L₁ L₂ sinh θ)``, ``cosh θ = cos α₂``, is returned (used only inside an
        integrator step that straddles the extension event). The force diverges as the knee
        folds flat (``ℓ → |L₁ − L₂|``); there, and below, it is capped at a huge finite value.
    jumper : Jumper

    Returns
    -------
    ndarray, shape=(...)
        ``P``, N (> 0).
    """
    l1, l2, _ = jumper.lengths
    ell = np.asarray(leg_length, dtype=float)
    _, ratio = _bend(ell, l1, l2)
    return np.asarray(jumper.knee_stiffness * ell * ratio / (l1 * l2), dtype=float)


def spring_energy(leg_length: ArrayLike, jumper: Jumper) -> FloatArray:
    """Energy in the knee spring, ``V = ½ k α₂(ℓ)²``, J (zero at and past full extension).

    Parameters
    ----------
    leg_length : array_like, shape=(...)
        Rear foot–hip distance ``ℓ``, m.
    jumper : Jumper
        Supplies ``k``, ``L₁`` and ``L₂``.

    Returns
    -------
    ndarray, shape=(...)
        ``V``, J.
    """
    signed_sq = _signed_bend_sq(leg_length, jumper)
    return np.asarray(0.5 * jumper.knee_stiffness * np.maximum(signed_sq, 0.0), dtype=float)


def pivot_position(pivot_angle: ArrayLike, jumper: Jumper) -> FloatArray:
    """Body position on the front leg's circle, ``B = F + L₃ (cos φ, sin φ)``.

    Parameters
    ----------
    pivot_angle : array_like, shape=(...)
        ``φ``, direction of the front foot→body line, rad.
    jumper : Jumper

    Returns
    -------
    ndarray, shape=(..., 2)
        ``B``, m.
    """
    phi = np.asarray(pivot_angle, dtype=float)
    l3 = jumper.lengths[2]
    return np.stack([jumper.foot_spacing + l3 * np.cos(phi), l3 * np.sin(phi)], axis=-1)


def pivot_velocity(pivot_angle: ArrayLike, pivot_rate: ArrayLike, jumper: Jumper) -> FloatArray:
    """Body velocity ``Ḃ = L₃ φ̇ ê_t`` on the front leg's circle.

    Parameters
    ----------
    pivot_angle, pivot_rate : array_like, shape=(...)
        ``φ`` (rad) and ``φ̇`` (rad/s).
    jumper : Jumper

    Returns
    -------
    ndarray, shape=(..., 2)
        ``Ḃ``, m/s.
    """
    phi = np.asarray(pivot_angle, dtype=float)
    speed = jumper.lengths[2] * np.asarray(pivot_rate, dtype=float)
    return np.stack([-speed * np.sin(phi), speed * np.cos(phi)], axis=-1)


def _pivot_dynamics(
    pivot_angle: ArrayLike, pivot_rate: ArrayLike, jumper: Jumper, spring: bool
) -> tuple[FloatArray, FloatArray]:
    """(J2)–(J3) on the front leg's circle, with the rear leg's push ``P`` or without it."""
    phi = np.asarray(pivot_angle, dtype=float)
    rate = np.asarray(pivot_rate, dtype=float)
    m, g, l3 = jumper.mass, jumper.gravity, jumper.lengths[2]
    cos_p, sin_p = np.cos(phi), np.sin(phi)
    if spring:
        bx, by = jumper.foot_spacing + l3 * cos_p, l3 * sin_p
        ell = np.hypot(bx, by)
        push_per_length = rear_leg_force(ell, jumper) / ell
        along_t = push_per_length * (-bx * sin_p + by * cos_p)  # P û·ê_t
        along_r = push_per_length * (bx * cos_p + by * sin_p)  # P û·ê_r
    else:
        along_t = along_r = np.zeros_like(phi)
    accel = (along_t - m * g * cos_p) / (m * l3)
    compression = m * g * sin_p - m * l3 * rate * rate - along_r
    return np.asarray(accel, dtype=float), np.asarray(compression, dtype=float)


def vaulting_dynamics(
    pivot_angle: ArrayLike, pivot_rate: ArrayLike, jumper: Jumper
) -> tuple[FloatArray, FloatArray]:
    """Vaulting phase, both feet pinned: ``φ̈`` (J2) and the front leg's compression ``C`` (J3).

    Parameters
    ----------
    pivot_angle, pivot_rate : array_like, shape=(...)
        ``φ`` (rad) and ``φ̇`` (rad/s) of the body on the front leg's circle, both feet down.
    jumper : Jumper
        Its knee spring pushes along the rear leg with ``P(ℓ)`` (J1).

    Returns
    -------
    pivot_acceleration : ndarray, shape=(...)
        ``φ̈``, rad/s².
    front_leg_force : ndarray, shape=(...)
        ``C``, N (> 0 compression; the front foot's normal reaction is ``C sin φ``).
    """
    return _pivot_dynamics(pivot_angle, pivot_rate, jumper, spring=True)


def pivoting_dynamics(
    pivot_angle: ArrayLike, pivot_rate: ArrayLike, jumper: Jumper
) -> tuple[FloatArray, FloatArray]:
    """Front foot only (rear leg straight and lifted): (J2)–(J3) with no spring force.

    Parameters
    ----------
    pivot_angle, pivot_rate : array_like, shape=(...)
        Direction ``φ`` (rad) of the front foot→body line and its rate ``φ̇`` (rad/s).
    jumper : Jumper
        Only ``m``, ``g`` and ``L₃`` enter (the lifted rear leg carries no force).

    Returns
    -------
    pivot_acceleration : ndarray, shape=(...)
        ``φ̈ = −g cos φ / L₃``, rad/s².
    front_leg_force : ndarray, shape=(...)
        ``C = m g sin φ − m L₃ φ̇²``, N.
    """
    return _pivot_dynamics(pivot_angle, pivot_rate, jumper, spring=False)


def unsupported_acceleration(position: ArrayLike, jumper: Jumper) -> FloatArray:
    """Body acceleration with only the rear foot down, ``B̈ = P(ℓ) û / m − g ŷ`` (J4).

    Parameters
    ----------
    position : array_like, shape=(..., 2)
        Body position ``B`` relative to the rear foot, m.
    jumper : Jumper

    Returns
    -------
    ndarray, shape=(..., 2)
        ``B̈``, m/s².
    """
    p = _points(position, "position")
    ell = np.hypot(p[..., 0], p[..., 1])
    scale = rear_leg_force(ell, jumper) / (jumper.mass * ell)
    return np.stack([scale * p[..., 0], scale * p[..., 1] - jumper.gravity], axis=-1)


def rear_reaction(position: ArrayLike, jumper: Jumper) -> FloatArray:
    """Ground force on the rear foot while it is down, ``P(ℓ) û``, N.

    Parameters
    ----------
    position : array_like, shape=(..., 2)
        Body position relative to the rear foot, m.
    jumper : Jumper

    Returns
    -------
    ndarray, shape=(..., 2)
        ``(friction, normal)`` components, N.
    """
    p = _points(position, "position")
    ell = np.hypot(p[..., 0], p[..., 1])
    scale = rear_leg_force(ell, jumper) / ell
    return np.asarray(scale[..., None] * p, dtype=float)


def front_reaction(pivot_angle: ArrayLike, front_leg_force: ArrayLike) -> FloatArray:
    """Ground force on the front foot, ``C ê_r(φ)``, N.

    Parameters
    ----------
    pivot_angle : array_like, shape=(...)
        ``φ``, rad.
    front_leg_force : array_like, shape=(...)
        Front leg's compression ``C``, N.

    Returns
    -------
    ndarray, shape=(..., 2)
        ``(friction, normal)`` components, N.
    """
    phi = np.asarray(pivot_angle, dtype=float)
    c = np.asarray(front_leg_force, dtype=float)
    return np.stack([c * np.cos(phi), c * np.sin(phi)], axis=-1)


def mechanical_energy(
    position: ArrayLike, velocity: ArrayLike, jumper: Jumper, rear_foot_down: ArrayLike = True
) -> FloatArray:
    """``½ m |Ḃ|² + m g y + V(ℓ)``, the conserved total energy, J.

    Parameters
    ----------
    position, velocity : array_like, shape=(..., 2)
        Body position (relative to the rear foot's start) and velocity, m and m/s.
    jumper : Jumper
    rear_foot_down : array_like of bool, shape=(...)
        Whether the rear foot is still on the ground (the spring energy counts only then).

    Returns
    -------
    ndarray, shape=(...)
        Energy, J.
    """
    p = _points(position, "position")
    v = _points(velocity, "velocity")
    ell = np.hypot(p[..., 0], p[..., 1])
    kinetic = 0.5 * jumper.mass * (v[..., 0] ** 2 + v[..., 1] ** 2)
    potential = jumper.mass * jumper.gravity * p[..., 1]
    spring = np.where(np.asarray(rear_foot_down, dtype=bool), spring_energy(ell, jumper), 0.0)
    return np.asarray(kinetic + potential + spring, dtype=float)


def _points(value: ArrayLike, name: str) -> FloatArray:
    arr = np.asarray(value, dtype=float)
    if arr.shape[-1:] != (2,):
        raise InvalidParameterError(f"`{name}` must have shape (..., 2), got {arr.shape}")
    return arr
