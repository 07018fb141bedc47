"""Energy ellipse, line of action and the normalised (Tissot) coordinates (§5.6, eqs. 5.11–5.29).

The post-impact state is found geometrically (figs. 5.9, 5.11): in the ``(v_r, φ̇)`` plane the
impulse moves the state along the **line of action** of slope ``tan γ = m ℓ sin α / I``
(eq. 5.13); for an elastic tether the post-impact state is the second intersection of that line
with the **energy ellipse** ``½ m v_r² + ½ I φ̇² = KE_rφ`` through the pre-impact state
(eqs. 5.11–5.12). ``KE_rφ`` excludes the ``½ m v_θ²`` the tether cannot touch. With restitution
``e`` the post-impact state lies on the smaller ellipse of the family, the one of energy
``KE_rφ − ½ (1 − e²) m_eff u²``.

The coordinate change ``(v_r, φ̇) = Ĵ (q̇₁, q̇₂)`` of eqs. (5.16)–(5.25) has ``q̇₁`` along the line
of action and ``q̇₂`` mass-orthogonal to it, so the impulse changes only ``q̇₁``; the attachment
point's velocity along the tether is ``u = (1 + m ℓ² sin²α / I) q̇₁``, so the restitution
``q̇₁ → −e q̇₁`` (eq. 5.26 corrected) *is* Newton restitution at the attachment point. The mass
matrix in these coordinates ``ℳ = Ĵᵀ M Ĵ`` (eq. 5.28) is diagonal; with its Tissot transform
``T = U Σ^{-1/2} Uᵀ = ℳ^{-1/2}`` (eqs. 5.27, 5.29) the normalised coordinates ``w = T⁻¹ q̇`` make
the energy ellipses circles ``½|w|² = KE_rφ`` and the line of action horizontal (fig. 5.10).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from numpy.typing import ArrayLike

from geomotion._typing import FloatArray
from geomotion.geometry.ellipses import ellipse_field
from geomotion.impact._results import Evaluated
from geomotion.impact._validation import restitution, tether_geometry
from geomotion.impact.impulse import attachment_velocity, effective_mass
from geomotion.impact.outcomes import BounceResult
from geomotion.validation import as_float_array, positive

__all__ = [
    "EllipseConstruction",
    "EllipsePrediction",
    "EnergyEllipse",
    "RestitutionFrame",
    "ellipse_construction",
    "ellipse_of_bounce",
    "energy_ellipse",
    "ellipse_prediction",
    "from_normalized",
    "line_of_action_slope",
    "restitution_by_coordinate_change",
    "restitution_frame",
    "to_normalized",
]


@dataclass(frozen=True)
class EnergyEllipse(Evaluated):
    """Level set ``½ m v_r² + ½ I φ̇² = energy`` in the ``(v_r, φ̇)`` plane (eqs. 5.11–5.12).

    Attributes
    ----------
    energy : ndarray, shape=(...)
        ``KE_rφ``, J (the kinetic energy less the untouched ``½ m v_θ²``).
    semi_axis_velocity : ndarray, shape=(...)
        ``a = √(2 KE_rφ / m)`` along ``v_r``, m/s (eq. 5.11).
    semi_axis_spin : ndarray, shape=(...)
        ``b = √(2 KE_rφ / I)`` along ``φ̇``, rad/s (eq. 5.12).
    """

    energy: FloatArray
    semi_axis_velocity: FloatArray
    semi_axis_spin: FloatArray

    _how = "closed form (eqs. 5.11–5.12)"

    def outline(self, points: int = 120) -> FloatArray:
        """Closed outline of the ellipse.

        Parameters
        ----------
        points : int
            Samples of the outline (first and last coincide).

        Returns
        -------
        ndarray, shape=(..., points, 2)
            ``(v_r, φ̇)`` in m/s and rad/s.
        """
        t = np.linspace(0.0, 2.0 * np.pi, points)
        a = np.asarray(self.semi_axis_velocity)[..., None]
        b = np.asarray(self.semi_axis_spin)[..., None]
        return np.stack([a * np.cos(t), b * np.sin(t)], axis=-1)


def energy_ellipse(
    v_r: ArrayLike, omega: ArrayLike, *, mass: ArrayLike, inertia: ArrayLike
) -> EnergyEllipse:
    """The energy ellipse through a state ``(v_r, φ̇)`` (eqs. 5.11–5.12).

    Parameters
    ----------
    v_r : array_like, shape=(...)
        Velocity along the tether, m/s.
    omega : array_like, shape=(...)
        Spin, rad/s.
    mass : array_like, shape=(...)
        ``m``, kg (> 0).
    inertia : array_like, shape=(...)
        ``I``, kg·m² (> 0).

    Returns
    -------
    EnergyEllipse
        Built on :func:`geomotion.geometry.ellipse_field` of the form ``M / (2 KE_rφ)``.
    """
    vr = as_float_array(v_r, "v_r")
    w = as_float_array(omega, "omega")
    m = positive(mass, "mass")
    inertia_ = positive(inertia, "inertia")
    vr, w, m, inertia_ = np.broadcast_arrays(vr, w, m, inertia_)
    energy = 0.5 * m * vr**2 + 0.5 * inertia_ * w**2
    a = np.sqrt(2.0 * energy / m)
    b = np.sqrt(2.0 * energy / inertia_)
    positive_energy = energy > 0.0
    if np.all(positive_energy):
        forms = np.zeros(energy.shape + (2, 2))
        forms[..., 0, 0] = m / (2.0 * energy)
        forms[..., 1, 1] = inertia_ / (2.0 * energy)
        field = ellipse_field(np.zeros(energy.shape + (2,)), forms)
        along_v = np.abs(np.cos(field.angle)) > np.abs(np.sin(field.angle))
        a = np.where(along_v, field.semi_major, field.semi_minor)
        b = np.where(along_v, field.semi_minor, field.semi_major)
    return EnergyEllipse(
        energy=np.asarray(energy, dtype=float),
        semi_axis_velocity=np.asarray(a, dtype=float),
        semi_axis_spin=np.asarray(b, dtype=float),
    )


def line_of_action_slope(
    offset_angle: ArrayLike, *, mass: ArrayLike, inertia: ArrayLike, attachment_radius: ArrayLike
) -> FloatArray:
    """Slope of the impact line of action, ``tan γ = Δφ̇ / Δv_r = m ℓ sin α / I`` (eq. 5.13).

    Every tether impulse moves the state ``(v_r, φ̇)`` along a line of this slope.

    Parameters
    ----------
    offset_angle, mass, inertia, attachment_radius : array_like, shape=(...)
        ``α`` (rad), ``m`` (kg), ``I`` (kg·m²) and ``ℓ`` (m), broadcast together.

    Returns
    -------
    ndarray, shape=(...)
        ``tan γ``, rad/(s·(m/s)) = 1/m.
    """
    alpha, m, inertia_, ell = tether_geometry(offset_angle, mass, inertia, attachment_radius)
    return np.asarray(m * ell * np.sin(alpha) / inertia_, dtype=float)


@dataclass(frozen=True)
class EllipsePrediction(Evaluated):
    """Post-impact state found by intersecting the line of action with an energy ellipse.

    Attributes
    ----------
    v_r, omega : ndarray, shape=(...)
        Predicted post-impact ``v_r`` (m/s) and ``φ̇`` (rad/s).
    other_v_r, other_omega : ndarray, shape=(...)
        The other intersection (the pre-impact state when ``e = 1``; a still-approaching state
        otherwise).
    slope : ndarray, shape=(...)
        ``tan γ`` of the line of action (eq. 5.13).
    ellipse_before, ellipse_after : EnergyEllipse
        The ellipse through the pre-impact state and the one of the post-impact energy.
    """

    v_r: FloatArray
    omega: FloatArray
    other_v_r: FloatArray
    other_omega: FloatArray
    slope: FloatArray
    ellipse_before: EnergyEllipse
    ellipse_after: EnergyEllipse

    _how = "intersection of the line of action with an energy ellipse (figs. 5.9, 5.11)"


def ellipse_prediction(
    v_r: ArrayLike,
    omega: ArrayLike,
    offset_angle: ArrayLike,
    *,
    mass: ArrayLike,
    inertia: ArrayLike,
    attachment_radius: ArrayLike,
    restitution_coefficient: ArrayLike = 1.0,
) -> EllipsePrediction:
    """The geometric construction of figs. 5.9 and 5.11, for any pre-impact spin.

    The line ``(v_r + t, φ̇ + t tan γ)`` through the pre-impact state meets the ellipse of
    post-impact energy ``KE_rφ − ½ (1 − e²) m_eff u²`` where
    ``(m + I tan²γ) t² + 2 m u t + (1 − e²) m_eff u² = 0``; of the two intersections the
    post-impact state is the one on the far side, the one whose attachment velocity ``u`` has
    reversed ("the point with opposite direction in ``q̇₁``", §5.6.2).

    Parameters
    ----------
    v_r : array_like, shape=(...)
        Pre-impact velocity along the tether, m/s.
    omega : array_like, shape=(...)
        Pre-impact spin, rad/s (non-zero allowed: critical point 4 of §5.9).
    offset_angle : array_like, shape=(...)
        ``α``, rad.
    mass, inertia, attachment_radius : array_like, shape=(...)
        ``m`` (kg), ``I`` (kg·m²), ``ℓ`` (m).
    restitution_coefficient : array_like, shape=(...)
        ``e`` in ``[0, 1]`` (critical point 5 of §5.9).

    Returns
    -------
    EllipsePrediction
    """
    vr = as_float_array(v_r, "v_r")
    w = as_float_array(omega, "omega")
    alpha, m, inertia_, ell = tether_geometry(offset_angle, mass, inertia, attachment_radius)
    e = restitution(restitution_coefficient, "restitution")
    vr, w, alpha, m, inertia_, ell, e = np.broadcast_arrays(vr, w, alpha, m, inertia_, ell, e)
    slope = line_of_action_slope(alpha, mass=m, inertia=inertia_, attachment_radius=ell)
    u = attachment_velocity(vr, w, alpha, ell)
    m_eff = effective_mass(alpha, mass=m, inertia=inertia_, attachment_radius=ell)
    quad_a = m + inertia_ * slope**2
    quad_b = 2.0 * (m * vr + inertia_ * slope * w)
    quad_c = (1.0 - e**2) * m_eff * u**2
    disc = np.sqrt(np.maximum(quad_b**2 - 4.0 * quad_a * quad_c, 0.0))
    # quad_b = 2 m u; the far root has the sign of −u.
    sign = np.where(quad_b >= 0.0, 1.0, -1.0)
    far = -(quad_b + sign * disc) / (2.0 * quad_a)
    near = np.divide(quad_c, quad_a * far, out=np.zeros_like(far), where=far != 0.0)
    energy_after = 0.5 * m * (vr + far) ** 2 + 0.5 * inertia_ * (w + far * slope) ** 2
    return EllipsePrediction(
        v_r=np.asarray(vr + far, dtype=float),
        omega=np.asarray(w + far * slope, dtype=float),
        other_v_r=np.asarray(vr + near, dtype=float),
        other_omega=np.asarray(w + near * slope, dtype=float),
        slope=slope,
        ellipse_before=energy_ellipse(vr, w, mass=m, inertia=inertia_),
        ellipse_after=EnergyEllipse(
            energy=np.asarray(energy_after, dtype=float),
            semi_axis_velocity=np.sqrt(2.0 * energy_after / m),
            semi_axis_spin=np.sqrt(2.0 * energy_after / inertia_),
        ),
    )


def ellipse_of_bounce(result: BounceResult) -> EllipsePrediction:
    """The energy-ellipse construction of an impulse-model bounce (figs. 5.9, 5.11).

    Parameters
    ----------
    result : BounceResult
        A bounce of :func:`geomotion.impact.bounce`.

    Returns
    -------
    EllipsePrediction
        From the bounce's pre-impact ``v_r = s cos ψ``, spin, offset, puck and ``e``; it agrees
        with the impulse model to rounding.
    """
    puck = result.puck
    return ellipse_prediction(
        result.speed * math.cos(result.tether_angle),
        result.spin,
        result.offset_angle,
        mass=puck.mass,
        inertia=puck.inertia,
        attachment_radius=puck.attachment_radius,
        restitution_coefficient=result.restitution,
    )


@dataclass(frozen=True)
class RestitutionFrame(Evaluated):
    """The coordinate change of eqs. (5.16)–(5.29) for one tether geometry.

    Attributes
    ----------
    jacobian : ndarray, shape=(..., 2, 2)
        ``Ĵ = [[1, −ℓ sin α], [m ℓ sin α / I, 1]]`` with ``(v_r, φ̇) = Ĵ (q̇₁, q̇₂)`` (eq. 5.25).
    metric : ndarray, shape=(..., 2, 2)
        ``ℳ = Ĵᵀ diag(m, I) Ĵ = (1 + m ℓ² sin²α / I) diag(m, I)`` (eq. 5.28).
    tissot : ndarray, shape=(..., 2, 2)
        ``T = U Σ^{-1/2} Uᵀ`` from the eigen (= singular value) decomposition of ``ℳ``
        (eqs. 5.27, 5.29); normalised coordinates are ``w = T⁻¹ q̇``.
    """

    jacobian: FloatArray
    metric: FloatArray
    tissot: FloatArray

    _how = "closed form (eqs. 5.16–5.29)"


def restitution_frame(
    offset_angle: ArrayLike, *, mass: ArrayLike, inertia: ArrayLike, attachment_radius: ArrayLike
) -> RestitutionFrame:
    """Jacobian ``Ĵ``, metric ``ℳ`` and Tissot transform ``T`` (eqs. 5.16–5.29).

    The moment arm ``ℓ sin α`` fixes ``Ĵ`` (eqs. 5.20, 5.24–5.25); the mass matrix
    ``diag(m, I)`` then gives ``ℳ`` (eq. 5.28) and its Tissot transform (eq. 5.29).

    Parameters
    ----------
    offset_angle : array_like, shape=(...)
        Offset ``α`` of the attachment→centre line from the tether, rad.
    mass : array_like, shape=(...)
        Puck mass ``m``, kg (> 0).
    inertia : array_like, shape=(...)
        Moment of inertia about the centre of mass ``I``, kg·m² (> 0).
    attachment_radius : array_like, shape=(...)
        Attachment distance from the centre of mass ``ℓ``, m (>= 0).

    Returns
    -------
    RestitutionFrame
    """
    alpha, m, inertia_, ell = np.broadcast_arrays(
        *tether_geometry(offset_angle, mass, inertia, attachment_radius)
    )
    arm = ell * np.sin(alpha)
    jac = np.empty(alpha.shape + (2, 2))
    jac[..., 0, 0] = 1.0
    jac[..., 0, 1] = -arm
    jac[..., 1, 0] = m * arm / inertia_
    jac[..., 1, 1] = 1.0
    mass_matrix = np.zeros(alpha.shape + (2, 2))
    mass_matrix[..., 0, 0] = m
    mass_matrix[..., 1, 1] = inertia_
    metric = np.swapaxes(jac, -1, -2) @ mass_matrix @ jac
    metric = 0.5 * (metric + np.swapaxes(metric, -1, -2))
    sigma, u_mat = np.linalg.eigh(metric)
    tissot = (u_mat * sigma[..., None, :] ** -0.5) @ np.swapaxes(u_mat, -1, -2)
    return RestitutionFrame(jacobian=jac, metric=metric, tissot=tissot)


def to_normalized(v_r: ArrayLike, omega: ArrayLike, frame: RestitutionFrame) -> FloatArray:
    """Normalised (Tissot) coordinates ``w = T⁻¹ Ĵ⁻¹ (v_r, φ̇)`` (fig. 5.10, eqs. 5.27–5.29).

    In them the kinetic energy ``½ m v_r² + ½ I φ̇²`` is ``½ |w|²`` and the impulse moves the state
    along ``w₁`` only.

    Parameters
    ----------
    v_r : array_like, shape=(...)
        Velocity along the tether, m/s.
    omega : array_like, shape=(...)
        Spin, rad/s.
    frame : RestitutionFrame
        The geometry's coordinate change, batch shape broadcasting with ``(...)``.

    Returns
    -------
    ndarray, shape=(..., 2)
        ``w``, √J = kg^½·m/s.
    """
    x = np.stack(
        np.broadcast_arrays(as_float_array(v_r, "v_r"), as_float_array(omega, "omega")), -1
    )
    qdot = np.linalg.solve(frame.jacobian, x[..., None])
    return np.asarray(np.linalg.solve(frame.tissot, qdot)[..., 0], dtype=float)


def from_normalized(w: ArrayLike, frame: RestitutionFrame) -> FloatArray:
    """Inverse of :func:`to_normalized`: ``(v_r, φ̇) = Ĵ T w``.

    Parameters
    ----------
    w : array_like, shape=(..., 2)
        Normalised coordinates, √J.
    frame : RestitutionFrame
        The geometry's coordinate change.

    Returns
    -------
    ndarray, shape=(..., 2)
        ``(v_r, φ̇)`` in m/s and rad/s.
    """
    w_arr = as_float_array(w, "w")
    return np.asarray((frame.jacobian @ frame.tissot @ w_arr[..., None])[..., 0], dtype=float)


def restitution_by_coordinate_change(
    v_r: ArrayLike,
    omega: ArrayLike,
    offset_angle: ArrayLike,
    *,
    mass: ArrayLike,
    inertia: ArrayLike,
    attachment_radius: ArrayLike,
    restitution_coefficient: ArrayLike = 1.0,
) -> tuple[FloatArray, FloatArray]:
    """Post-impact ``(v_r, φ̇)`` by the route of eqs. (5.16)–(5.26), corrected.

    ``(q̇₁, q̇₂) = Ĵ⁻¹ (v_r, φ̇)``, then ``(v_r⁺, φ̇⁺) = Ĵ (−e q̇₁, q̇₂)``. (As printed, eq. 5.26 has
    ``+e q̇₁`` and the pre-impact state on its left side; with ``e = 1`` that is the identity.)
    No check that the state stretches the tether is made here.

    Parameters
    ----------
    v_r, omega, offset_angle : array_like, shape=(...)
        Pre-impact ``v_r`` (m/s), ``φ̇`` (rad/s), ``α`` (rad).
    mass, inertia, attachment_radius : array_like, shape=(...)
        ``m`` (kg), ``I`` (kg·m²), ``ℓ`` (m).
    restitution_coefficient : array_like, shape=(...)
        ``e`` in ``[0, 1]``.

    Returns
    -------
    v_r, omega : ndarray, shape=(...)
    """
    e = restitution(restitution_coefficient, "restitution")
    frame = restitution_frame(
        offset_angle, mass=mass, inertia=inertia, attachment_radius=attachment_radius
    )
    x = np.stack(
        np.broadcast_arrays(as_float_array(v_r, "v_r"), as_float_array(omega, "omega")), -1
    )
    jac, x, e = _broadcast_batch(frame.jacobian, x, e)
    qdot = np.linalg.solve(jac, x[..., None])[..., 0]
    q_after = np.stack([-e * qdot[..., 0], qdot[..., 1]], axis=-1)
    out = (jac @ q_after[..., None])[..., 0]
    return np.asarray(out[..., 0], dtype=float), np.asarray(out[..., 1], dtype=float)


def _broadcast_batch(
    jac: FloatArray, x: FloatArray, e: FloatArray
) -> tuple[FloatArray, FloatArray, FloatArray]:
    shape = np.broadcast_shapes(jac.shape[:-2], x.shape[:-1], e.shape)
    return (
        np.broadcast_to(jac, shape + (2, 2)),
        np.broadcast_to(x, shape + (2,)),
        np.broadcast_to(e, shape),
    )


@dataclass(frozen=True)
class EllipseConstruction(Evaluated):
    """The geometric bounce construction of figs. 5.9–5.11 for one tether geometry.

    Attributes
    ----------
    offset_angle : float
        ``α``, rad.
    v_r : float
        Pre-impact velocity along the tether, m/s.
    slope : float
        ``tan γ = m ℓ sin α / I`` of the line of action (eq. 5.13), 1/m.
    frame : RestitutionFrame
        ``Ĵ``, ``ℳ``, ``T`` of the geometry (eqs. 5.16–5.29).
    elastic : EllipsePrediction
        The spin-free elastic bounce (fig. 5.9), scalar.
    restitutions : ndarray, shape=(k,)
        Coefficients of restitution of the family of ellipses (fig. 5.11).
    dissipative : EllipsePrediction
        The spin-free bounces for each of ``restitutions``, shape=(k,).
    spins : ndarray, shape=(j,)
        Pre-impact spins of the elastic spinning bounces (§5.9, point 4), rad/s.
    spinning : EllipsePrediction
        Those bounces, shape=(j,).
    normalized_before : ndarray, shape=(2,)
        The spin-free pre-impact state in the normalised coordinates ``w = T⁻¹ Ĵ⁻¹ (v_r, φ̇)``,
        √J (fig. 5.10).
    normalized_after : ndarray, shape=(k, 2)
        The post-impact states of ``dissipative`` in the same coordinates, √J.
    normalized_radius : ndarray, shape=(k,)
        ``√(2 KE⁺)``: radius of each post-impact energy circle in ``w``, √J.
    """

    offset_angle: float
    v_r: float
    slope: float
    frame: RestitutionFrame
    elastic: EllipsePrediction
    restitutions: FloatArray
    dissipative: EllipsePrediction
    spins: FloatArray
    spinning: EllipsePrediction
    normalized_before: FloatArray
    normalized_after: FloatArray
    normalized_radius: FloatArray

    _how = "energy ellipses and line of action, closed form (eqs. 5.11–5.13, 5.16–5.29)"


def ellipse_construction(
    offset_angle: float,
    *,
    mass: float,
    inertia: float,
    attachment_radius: float,
    v_r: float = 1.0,
    restitutions: ArrayLike = (1.0, 0.66, 0.33),
    spins: ArrayLike = (-12.0, 0.0, 6.0),
) -> EllipseConstruction:
    """Everything the energy-ellipse figure draws for one geometry (figs. 5.9–5.11).

    Parameters
    ----------
    offset_angle : float
        ``α``, rad.
    mass, inertia, attachment_radius : float
        ``m`` (kg), ``I`` (kg·m²), ``ℓ`` (m).
    v_r : float
        Pre-impact velocity along the tether, m/s (> 0: stretching).
    restitutions : array_like, shape=(k,)
        ``e`` of the family of ellipses, each in ``[0, 1]``.
    spins : array_like, shape=(j,)
        Pre-impact spins of the elastic spinning cases, rad/s.

    Returns
    -------
    EllipseConstruction
    """
    kw = {"mass": mass, "inertia": inertia, "attachment_radius": attachment_radius}
    e = np.atleast_1d(restitution(restitutions, "restitutions"))
    w = np.atleast_1d(as_float_array(spins, "spins"))
    frame = restitution_frame(offset_angle, **kw)
    dissipative = ellipse_prediction(v_r, 0.0, offset_angle, restitution_coefficient=e, **kw)
    return EllipseConstruction(
        offset_angle=float(offset_angle),
        v_r=float(v_r),
        slope=float(line_of_action_slope(offset_angle, **kw)),
        frame=frame,
        elastic=ellipse_prediction(v_r, 0.0, offset_angle, **kw),
        restitutions=e,
        dissipative=dissipative,
        spins=w,
        spinning=ellipse_prediction(v_r, w, offset_angle, **kw),
        normalized_before=to_normalized(v_r, 0.0, frame),
        normalized_after=to_normalized(dissipative.v_r, dissipative.omega, frame),
        normalized_radius=np.sqrt(2.0 * np.asarray(dissipative.ellipse_after.energy)),
    )
