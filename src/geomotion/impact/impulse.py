"""The impulse model of a tether bounce (eqs. 5.7–5.8, 5.15), vectorised over batches.

Derivation (first principles)
-----------------------------
A taut tether applies an impulse ``−P r̂`` (``P >= 0``, a pull towards the anchor) at the
attachment point, whose position relative to the centre of mass is ``a = −R⃗``. For a planar
rigid body,

    Δv = −P r̂ / m,        Δω = (a × (−P r̂))_z / I = −P d / I,        d = ℓ sin α,

so ``Δv_θ = 0`` and ``Δφ̇ / Δv_r = m d / I`` (eqs. 5.7, 5.13). The attachment point's velocity
along the tether is ``u = v_r + ω d``; it changes by ``Δu = −P / m_eff`` with the effective mass
``m_eff = (1/m + d²/I)⁻¹``. Newton's restitution at the attachment point, ``u⁺ = −e u⁻``, gives

    P = (1 + e) m_eff u⁻,

and the kinetic energy changes by ``−½ (1 − e²) m_eff u⁻²``, zero for ``e = 1`` (eq. 5.8
corrected: ``ΔKE = ½ Δẋᵀ M (ẋ⁻ + ẋ⁺)``, not ``½ Δẋᵀ M Δẋ``). A bounce needs ``u⁻ > 0``: the
attachment point must be moving away from the anchor, stretching the tether.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from numpy.typing import ArrayLike

from geomotion._typing import FloatArray
from geomotion.impact._results import Evaluated
from geomotion.impact._validation import require_stretching, restitution, tether_geometry
from geomotion.validation import as_float_array

__all__ = [
    "ImpulseResponse",
    "attachment_velocity",
    "effective_mass",
    "puck_kinetic_energy",
    "tether_impulse",
]


@dataclass(frozen=True)
class ImpulseResponse(Evaluated):
    """Post-impact state of a batch of tether bounces, in the tether-aligned frame (fig. 5.4).

    Attributes
    ----------
    v_r, v_theta : ndarray, shape=(...)
        Post-impact centre-of-mass velocity along / across the tether, m/s.
    omega : ndarray, shape=(...)
        Post-impact spin, rad/s (counter-clockwise positive).
    impulse : ndarray, shape=(...)
        Magnitude ``P`` of the tether's impulse (a pull towards the anchor), N·s.
    attachment_velocity_before, attachment_velocity_after : ndarray, shape=(...)
        Attachment point's velocity along the tether before (``> 0``) and after the bounce, m/s.
    energy_before, energy_after : ndarray, shape=(...)
        Kinetic energies, J.
    """

    v_r: FloatArray
    v_theta: FloatArray
    omega: FloatArray
    impulse: FloatArray
    attachment_velocity_before: FloatArray
    attachment_velocity_after: FloatArray
    energy_before: FloatArray
    energy_after: FloatArray

    _how = "closed-form impulse model with Newton restitution (eqs. 5.7–5.8, 5.15)"


def effective_mass(
    offset_angle: ArrayLike, *, mass: ArrayLike, inertia: ArrayLike, attachment_radius: ArrayLike
) -> FloatArray:
    """Effective mass of the puck at the attachment point along the tether.

    Parameters
    ----------
    offset_angle : array_like, shape=(...)
        Offset angle ``α``, rad.
    mass : array_like, shape=(...)
        Puck mass ``m``, kg (> 0).
    inertia : array_like, shape=(...)
        Moment of inertia about the centre of mass ``I``, kg·m² (> 0).
    attachment_radius : array_like, shape=(...)
        Distance ``ℓ`` from the centre of mass to the attachment point, m (>= 0).

    Returns
    -------
    ndarray, shape=(...)
        ``m_eff = (1/m + (ℓ sin α)²/I)⁻¹ = m / (1 + m ℓ² sin²α / I)``, kg.
    """
    alpha, m, inertia_, ell = tether_geometry(offset_angle, mass, inertia, attachment_radius)
    arm = ell * np.sin(alpha)
    return np.asarray(1.0 / (1.0 / m + arm**2 / inertia_), dtype=float)


def attachment_velocity(
    v_r: ArrayLike, omega: ArrayLike, offset_angle: ArrayLike, attachment_radius: ArrayLike
) -> FloatArray:
    """Velocity of the attachment point along the tether, ``u = v_r + ω ℓ sin α``, m/s.

    Parameters
    ----------
    v_r : array_like, shape=(...)
        Centre-of-mass velocity along the tether, m/s.
    omega : array_like, shape=(...)
        Spin, rad/s.
    offset_angle : array_like, shape=(...)
        Offset angle ``α``, rad.
    attachment_radius : array_like, shape=(...)
        ``ℓ``, m.

    Returns
    -------
    ndarray, shape=(...)
        ``u``; positive stretches the tether.
    """
    alpha = as_float_array(offset_angle, "offset_angle")
    return np.asarray(
        as_float_array(v_r, "v_r")
        + as_float_array(omega, "omega")
        * as_float_array(attachment_radius, "attachment_radius")
        * np.sin(alpha),
        dtype=float,
    )


def puck_kinetic_energy(
    v_r: ArrayLike, v_theta: ArrayLike, omega: ArrayLike, *, mass: ArrayLike, inertia: ArrayLike
) -> FloatArray:
    """Kinetic energy ``½ m (v_r² + v_θ²) + ½ I ω²`` of the puck (eq. 5.3).

    Parameters
    ----------
    v_r, v_theta : array_like, shape=(...)
        Centre-of-mass velocity along / across the tether, m/s.
    omega : array_like, shape=(...)
        Spin, rad/s.
    mass : array_like, shape=(...)
        ``m``, kg.
    inertia : array_like, shape=(...)
        ``I``, kg·m².

    Returns
    -------
    ndarray, shape=(...)
        J.
    """
    m = np.asarray(mass, dtype=float)
    inertia_ = np.asarray(inertia, dtype=float)
    vr, vt, w = (np.asarray(x, dtype=float) for x in (v_r, v_theta, omega))
    return np.asarray(0.5 * m * (vr**2 + vt**2) + 0.5 * inertia_ * w**2, dtype=float)


def tether_impulse(
    v_r: ArrayLike,
    v_theta: ArrayLike,
    omega: ArrayLike,
    offset_angle: ArrayLike,
    *,
    mass: ArrayLike,
    inertia: ArrayLike,
    attachment_radius: ArrayLike,
    restitution_coefficient: ArrayLike = 1.0,
) -> ImpulseResponse:
    """Closed-form impulse model of a tether bounce with Newton restitution.

    Implements eqs. (5.7)–(5.8) (``e = 1``) and their dissipative generalisation (§5.6.2): the
    attachment point's velocity along the tether is reversed and scaled by ``e``, the
    centre-of-mass velocity across the tether is unchanged, and the angular momentum about the
    attachment point is conserved. The result equals the coordinate-change route of
    eqs. (5.16)–(5.26) (:func:`geomotion.impact.restitution_by_coordinate_change`).

    Parameters
    ----------
    v_r, v_theta : array_like, shape=(...)
        Pre-impact centre-of-mass velocity along / across the tether (fig. 5.4), m/s.
    omega : array_like, shape=(...)
        Pre-impact spin, rad/s (any value, including non-zero).
    offset_angle : array_like, shape=(...)
        Offset angle ``α``, rad (see :mod:`geomotion.impact.puck` for the convention).
    mass : array_like, shape=(...)
        ``m``, kg (> 0).
    inertia : array_like, shape=(...)
        ``I``, kg·m² (> 0).
    attachment_radius : array_like, shape=(...)
        ``ℓ``, m (>= 0); 0 is a tether at the centre of mass.
    restitution_coefficient : array_like, shape=(...)
        ``e`` in ``[0, 1]``.

    Returns
    -------
    ImpulseResponse
        Arrays broadcast to the common shape ``(...)``.

    Raises
    ------
    InvalidParameterError
        On a bad parameter, or when some pre-impact state does not stretch the tether
        (``v_r + ω ℓ sin α <= 0``: no bounce).
    """
    vr = as_float_array(v_r, "v_r")
    vt = as_float_array(v_theta, "v_theta")
    w = as_float_array(omega, "omega")
    alpha, m, inertia_, ell = tether_geometry(offset_angle, mass, inertia, attachment_radius)
    e = restitution(restitution_coefficient, "restitution")
    vr, vt, w, alpha, m, inertia_, ell, e = np.broadcast_arrays(
        vr, vt, w, alpha, m, inertia_, ell, e
    )
    arm = ell * np.sin(alpha)
    u = vr + w * arm
    require_stretching(u, np.hypot(vr, vt) + np.abs(w * ell))
    m_eff = 1.0 / (1.0 / m + arm**2 / inertia_)
    impulse = (1.0 + e) * m_eff * u
    vr_after = vr - impulse / m
    w_after = w - impulse * arm / inertia_
    return ImpulseResponse(
        v_r=np.asarray(vr_after, dtype=float),
        v_theta=np.array(vt, dtype=float),
        omega=np.asarray(w_after, dtype=float),
        impulse=np.asarray(impulse, dtype=float),
        attachment_velocity_before=np.array(u, dtype=float),
        attachment_velocity_after=np.asarray(vr_after + w_after * arm, dtype=float),
        energy_before=puck_kinetic_energy(vr, vt, w, mass=m, inertia=inertia_),
        energy_after=puck_kinetic_energy(vr_after, vt, w_after, mass=m, inertia=inertia_),
    )
