"""End-effector error of a non-ideal (stretching) tether and its Lie-bracket estimate (§5.7).

An ideal tether bounces the puck instantly, like a fixed virtual wall perpendicular to the tether
(§5.1): over a contact of duration ``T`` the puck would go out and back along ``r̂`` and slide
``v_θ T`` along the wall, ending at ``p_wall = p₀ + v_θ T θ̂₀``. A real tether stretches, and while
stretched it turns about the anchor, so the puck leaves from ``p₁ ≠ p_wall``. The **error** is
``p₁ − p_wall``, resolved in the tether frame at contact (radial, tangential).

Estimate (eqs. 5.32–5.36, corrected)
------------------------------------
The stretch is a loop in the radial direction ``X = r̂`` (out and back) while the puck moves along
the tangential field ``Y``; to second order the net displacement is the loop's area times the Lie
bracket. With ``[X, Y] = ∇Y·X − ∇X·Y`` (eq. 5.35) and the constant-speed fields of eq. (5.33),
``[v_r r̂, v_θ θ̂] = v_r v_θ (y, −x)/(x² + y²)`` — eq. (5.36) has the opposite sign. For a linear
tether the stretch is ``δ(t) = (v_r/ω_n) sin ω_n t`` over ``T = π/ω_n``, sweeping
``∫δ dt = 2 v_r T²/π²``; and since the angular momentum about the anchor is conserved, the
tangential field is ``(L₀ v_θ / r) θ̂``, whose bracket with ``r̂`` is *twice* the constant-speed
one. The estimate is therefore

    Δp ≈ (2 T²/π²) · c · [v_r r̂, v_θ θ̂](p₀) = −c (2/π²) v_r v_θ T² / L₀ · θ̂₀,

with ``c = 2`` (``tangential_field="angular_momentum"``, the default, exact at leading order) or
``c = 1`` (``"constant"``, eq. 5.33 as printed). It misses the radial curvature term
``−(v_θ T)²/(2 L₀) r̂₀``, which is why it is good for small tether angles (``v_θ ≪ v_r``) and short
impacts only (fig. 5.14). The study is for a tether at the centre of mass, as in eq. (5.36).
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Literal

import numpy as np
from numpy.typing import ArrayLike

from geomotion._typing import FloatArray
from geomotion.errors import InvalidParameterError
from geomotion.impact._results import Evaluated
from geomotion.impact.hybrid import simulate_bounce
from geomotion.impact.puck import Puck, Tether, as_puck
from geomotion.validation import as_float_array, non_negative, positive, positive_scalar

__all__ = [
    "TetherErrorStudy",
    "lie_bracket_polar",
    "stretch_error_estimate",
    "tether_error_study",
]

TangentialField = Literal["angular_momentum", "constant"]


def lie_bracket_polar(position: ArrayLike, v_r: ArrayLike, v_theta: ArrayLike) -> FloatArray:
    """Lie bracket of the polar fields ``v_r r̂`` and ``v_θ θ̂`` (eqs. 5.32–5.36, sign corrected).

    Parameters
    ----------
    position : array_like, shape=(..., 2)
        Point ``(x, y)`` relative to the anchor, m (not the origin).
    v_r, v_theta : array_like, shape=(...)
        Constant speeds of the two fields, m/s.

    Returns
    -------
    ndarray, shape=(..., 2)
        ``[v_r r̂, v_θ θ̂] = ∇Y·X − ∇X·Y = v_r v_θ (y, −x)/(x² + y²)``, m/s²; times the two
        flow durations of the loop ``X, Y, −X, −Y`` it is the loop's net displacement.
    """
    p = as_float_array(position, "position")
    if p.shape[-1:] != (2,):
        raise InvalidParameterError("`position` must have shape (..., 2)")
    r2 = p[..., 0] ** 2 + p[..., 1] ** 2
    if np.any(r2 == 0.0):
        raise InvalidParameterError(
            "`position` must not be the anchor (the polar frame is singular there)"
        )
    scale = as_float_array(v_r, "v_r") * as_float_array(v_theta, "v_theta") / r2
    return np.stack([scale * p[..., 1], -scale * p[..., 0]], axis=-1)


def stretch_error_estimate(
    position: ArrayLike,
    v_r: ArrayLike,
    v_theta: ArrayLike,
    duration: ArrayLike,
    *,
    tangential_field: TangentialField = "angular_momentum",
) -> FloatArray:
    """Lie-bracket estimate of the end-effector error over a stretch of duration ``T``.

    Parameters
    ----------
    position : array_like, shape=(..., 2)
        Centre of mass at the slack→taut instant, relative to the anchor, m.
    v_r, v_theta : array_like, shape=(...)
        Pre-impact velocity along / across the tether, m/s.
    duration : array_like, shape=(...)
        Stretch duration ``T``, s (>= 0), e.g. from the full simulation as in §5.7.
    tangential_field : {"angular_momentum", "constant"}
        See the module notes; ``"constant"`` is eq. (5.33) as printed (half the leading term).

    Returns
    -------
    ndarray, shape=(..., 2)
        ``(2 T²/π²) c [v_r r̂, v_θ θ̂](p₀)`` in world components, m.
    """
    if tangential_field == "angular_momentum":
        factor = 2.0
    elif tangential_field == "constant":
        factor = 1.0
    else:
        raise InvalidParameterError(
            "`tangential_field` must be 'angular_momentum' or 'constant' "
            f"(got {tangential_field!r})"
        )
    t = non_negative(duration, "duration")
    bracket = lie_bracket_polar(position, v_r, v_theta)
    return np.asarray(factor * (2.0 / math.pi**2) * (t**2)[..., None] * bracket, dtype=float)


@dataclass(frozen=True)
class TetherErrorStudy(Evaluated):
    """Full-simulation error against the Lie-bracket estimate (fig. 5.14).

    Attributes
    ----------
    tether_angle : ndarray, shape=(n,)
        ``ψ``, rad.
    nominal_duration : ndarray, shape=(m,)
        ``π √(m/k)``, the half period that set the stiffness, s.
    duration : ndarray, shape=(n, m)
        Simulated stretch duration, s.
    displacement : ndarray, shape=(n, m, 2)
        ``p₁ − p₀`` (radial, tangential), m.
    error : ndarray, shape=(n, m, 2)
        ``p₁ − p_wall`` (radial, tangential), m.
    estimate : ndarray, shape=(n, m, 2)
        Lie-bracket estimate (radial, tangential), m.
    relative_error : ndarray, shape=(n, m)
        ``|error − estimate| / |error|``.
    tangential_field : str
    speed, length : float
    """

    tether_angle: FloatArray
    nominal_duration: FloatArray
    duration: FloatArray
    displacement: FloatArray
    error: FloatArray
    estimate: FloatArray
    relative_error: FloatArray
    tangential_field: str
    speed: float
    length: float

    _how = "one spring-tether simulation per grid point, against the Lie-bracket estimate"

    @property
    def curvature_term(self) -> FloatArray:
        """Radial curvature error the bracket omits, ``−(v_θ T)²/(2 L₀)``, shape=(n, m), m.

        ``v_θ = speed · sin ψ`` and ``T`` the simulated stretch duration (§5.7, fig. 5.14b).
        """
        v_theta = self.speed * np.sin(np.asarray(self.tether_angle, dtype=float))
        return np.asarray(-((v_theta[:, None] * self.duration) ** 2) / (2.0 * self.length))

    @property
    def tangential_relative_error(self) -> FloatArray:
        """``|error_θ − estimate_θ| / |error_θ|`` of the tangential component, shape=(n, m)."""
        err, est = self.error[..., 1], self.estimate[..., 1]
        return np.asarray(np.abs(err - est) / np.maximum(np.abs(err), 1e-300))


def tether_error_study(
    tether_angles: ArrayLike,
    durations: ArrayLike,
    *,
    puck: Puck | None = None,
    speed: float = 1.0,
    length: float = 1.0,
    tangential_field: TangentialField = "angular_momentum",
) -> TetherErrorStudy:
    """Error of a stretching tether over tether angles and impact durations (§5.7, fig. 5.14).

    Parameters
    ----------
    tether_angles : array_like, shape=(n,)
        ``ψ``, rad, with ``|ψ| < π/2``.
    durations : array_like, shape=(m,)
        Nominal impact durations ``π √(m/k)``, s (> 0); each sets the stiffness.
    puck : Puck, optional
        Must be tethered at its centre of mass; defaults to the catalogue puck so tethered.
    speed : float
        Pre-impact speed, m/s.
    length : float
        Tether length ``L₀``, m.
    tangential_field : {"angular_momentum", "constant"}
        See :func:`stretch_error_estimate`.

    Returns
    -------
    TetherErrorStudy
    """
    puck = as_puck(puck, Puck().at_center())
    if puck.attachment_ratio != 0.0:
        raise InvalidParameterError(
            "the §5.7 tether-error study needs a tether at the centre of mass "
            f"(`attachment_ratio` = 0, got {puck.attachment_ratio:g}); use `puck.at_center()`"
        )
    psi = np.atleast_1d(as_float_array(tether_angles, "tether_angles"))
    nominal = np.atleast_1d(positive(durations, "durations"))
    s = positive_scalar(speed, "speed")
    length_ = positive_scalar(length, "length")
    shape = (psi.size, nominal.size)
    duration = np.empty(shape)
    displacement = np.empty(shape + (2,))
    error = np.empty(shape + (2,))
    estimate = np.empty(shape + (2,))
    for i, angle in enumerate(psi):
        for j, tau in enumerate(nominal):
            tether = Tether(length=length_, stiffness=puck.mass * math.pi**2 / tau**2)
            rec = simulate_bounce(
                puck, tether, float(angle), 0.0, speed=s, t_max=1e3 * (tau + length_ / s)
            ).first_bounce
            ux, uy = math.cos(rec.tether_direction), math.sin(rec.tether_direction)
            frame = np.array([[ux, uy], [-uy, ux]])
            p0, p1 = rec.state_taut[:2], rec.state_slack[:2]
            wall = p0 + rec.v_theta_before * rec.duration * frame[1]
            duration[i, j] = rec.duration
            displacement[i, j] = frame @ (p1 - p0)
            error[i, j] = frame @ (p1 - wall)
            estimate[i, j] = frame @ stretch_error_estimate(
                p0,
                rec.v_r_before,
                rec.v_theta_before,
                rec.duration,
                tangential_field=tangential_field,
            )
    norm = np.linalg.norm(error, axis=-1)
    diff = np.linalg.norm(error - estimate, axis=-1)
    relative = np.divide(diff, norm, out=np.zeros_like(norm), where=norm > 0.0)
    return TetherErrorStudy(
        tether_angle=psi,
        nominal_duration=nominal,
        duration=duration,
        displacement=displacement,
        error=error,
        estimate=estimate,
        relative_error=relative,
        tangential_field=str(tangential_field),
        speed=s,
        length=length_,
    )
