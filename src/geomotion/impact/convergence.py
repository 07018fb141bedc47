"""Convergence of the full hybrid model to the impulse model as ``ρ`` grows (eq. 5.9, fig. 5.5).

``ρ = ω_n / θ̇ = √(k/m) · L₀ / v_θ`` compares the tether's spring-mass frequency with the rate at
which the tether turns at the start of the bounce. For each ``ρ`` the stiffness is set to
``k = m (ρ v_θ / L₀)²`` and the bounce simulated from the slack→taut instant; the bounce
direction (signed angle from the pre- to the post-bounce velocity) is compared with the impulse
model's.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from numpy.typing import ArrayLike

from geomotion._typing import FloatArray
from geomotion.errors import InvalidParameterError
from geomotion.impact._results import Evaluated
from geomotion.impact.hybrid import simulate_bounce
from geomotion.impact.outcomes import bounce
from geomotion.impact.puck import Puck, Tether, as_puck
from geomotion.validation import positive, positive_scalar

__all__ = ["ConvergenceStudy", "characteristic_ratio", "convergence_study", "tether_stiffness"]


def characteristic_ratio(
    stiffness: ArrayLike, mass: ArrayLike, length: ArrayLike, v_theta: ArrayLike
) -> FloatArray:
    """``ρ = √(k/m) · L / |v_θ|`` (eq. 5.9), dimensionless, shape=(...).

    Parameters
    ----------
    stiffness, mass, length : array_like, shape=(...)
        ``k`` (N/m), ``m`` (kg), ``L`` (m), all > 0.
    v_theta : array_like, shape=(...)
        Velocity across the tether at the slack→taut instant, m/s (non-zero).

    Returns
    -------
    ndarray, shape=(...)
    """
    vt = positive(np.abs(np.asarray(v_theta, dtype=float)), "|v_theta|")
    return np.asarray(
        np.sqrt(positive(stiffness, "stiffness") / positive(mass, "mass"))
        * positive(length, "length")
        / vt,
        dtype=float,
    )


def tether_stiffness(
    rho: ArrayLike, *, mass: ArrayLike, length: ArrayLike, v_theta: ArrayLike
) -> FloatArray:
    """Stiffness that gives a characteristic ratio ``ρ``: ``k = m (ρ |v_θ| / L)²`` (eq. 5.9 solved).

    Parameters
    ----------
    rho : array_like, shape=(...)
        ``ρ = √(k/m)·L/|v_θ|`` (> 0 for a tether; not checked here).
    mass : array_like, shape=(...)
        ``m``, kg.
    length : array_like, shape=(...)
        Tether length ``L``, m.
    v_theta : array_like, shape=(...)
        Velocity across the tether at the slack→taut instant, m/s.

    Returns
    -------
    ndarray, shape=(...)
        ``k``, N/m.
    """
    rho_ = np.asarray(rho, dtype=float)
    return np.asarray(
        np.asarray(mass, dtype=float)
        * (rho_ * np.abs(np.asarray(v_theta, dtype=float)) / np.asarray(length, dtype=float)) ** 2,
        dtype=float,
    )


@dataclass(frozen=True)
class ConvergenceStudy(Evaluated):
    """Bounce direction of the full model against ``ρ`` (fig. 5.5).

    Attributes
    ----------
    rho : ndarray, shape=(n,)
    stiffness : ndarray, shape=(n,)
        ``k`` used for each ``ρ``, N/m.
    direction_full : ndarray, shape=(n,)
        Full-model bounce direction, rad.
    direction_impulse : float
        Impulse-model bounce direction, rad.
    error : ndarray, shape=(n,)
        ``direction_full − direction_impulse``, rad.
    duration : ndarray, shape=(n,)
        Stretch duration, s.
    tether_angle, offset_angle, speed, length : float
    puck : Puck
    """

    rho: FloatArray
    stiffness: FloatArray
    direction_full: FloatArray
    direction_impulse: float
    error: FloatArray
    duration: FloatArray
    tether_angle: float
    offset_angle: float
    speed: float
    length: float
    puck: Puck

    _how = "one spring-tether simulation per ρ (DOP853), against the impulse model"


def convergence_study(
    rho: ArrayLike,
    *,
    puck: Puck | None = None,
    tether_angle: float = math.pi / 4,
    offset_angle: float = 0.0,
    speed: float = 1.0,
    length: float = 1.0,
) -> ConvergenceStudy:
    """Full vs impulse bounce direction as ``ρ`` grows (fig. 5.5).

    Parameters
    ----------
    rho : array_like, shape=(n,)
        Values of ``ρ`` (> 0).
    puck : Puck, optional
        Defaults to the catalogue puck tethered at its centre of mass (as in fig. 5.5).
    tether_angle : float
        ``ψ``, rad (non-zero: ``ρ`` is undefined for ``v_θ = 0``); fig. 5.5 uses 45°.
    offset_angle : float
        ``α``, rad.
    speed : float
        Pre-impact speed, m/s.
    length : float
        Tether length ``L₀``, m.

    Returns
    -------
    ConvergenceStudy
    """
    puck = as_puck(puck, Puck().at_center())
    rho_arr = np.atleast_1d(positive(rho, "rho"))
    s = positive_scalar(speed, "speed")
    length_ = positive_scalar(length, "length")
    v_theta = s * math.sin(tether_angle)
    if abs(v_theta) < 1e-12 * s:
        raise InvalidParameterError(
            "`tether_angle` must not be 0 or π: ρ = √(k/m)·L/v_θ is undefined when v_θ = 0"
        )
    impulse = bounce(puck, tether_angle, offset_angle, speed=s).bounce_direction
    stiffness = tether_stiffness(rho_arr, mass=puck.mass, length=length_, v_theta=v_theta)
    direction = np.empty_like(rho_arr)
    duration = np.empty_like(rho_arr)
    for i, k in enumerate(stiffness):
        run = simulate_bounce(
            puck,
            Tether(length=length_, stiffness=float(k)),
            tether_angle,
            offset_angle,
            speed=s,
            t_max=1e3 * length_ / s,
        )
        direction[i] = run.first_bounce.bounce_direction
        duration[i] = run.first_bounce.duration
    return ConvergenceStudy(
        rho=rho_arr,
        stiffness=stiffness,
        direction_full=direction,
        direction_impulse=float(impulse),
        error=direction - impulse,
        duration=duration,
        tether_angle=float(tether_angle),
        offset_angle=float(offset_angle),
        speed=s,
        length=length_,
        puck=puck,
    )
