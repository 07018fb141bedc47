"""Tangential–normal decomposition of a trajectory on a Riemannian chart (eqs. 2.12–2.18, 3.6).

For a trajectory ``q(t)`` with metric ``M``:

* ``E = [e_t, e_n, e_3, …]`` is an ``M``-orthonormal basis (``Eᵀ M E = I``) built by
  Gram–Schmidt: ``e_t = q̇ / v`` with ``v = √(q̇ᵀ M q̇)``; ``e_n`` the normalised part of the
  covariant acceleration ``A = q̈ + Γ(q̇, q̇)`` orthogonal to ``e_t``; the rest completes the basis.
* ``J = E⁻¹ = Eᵀ M`` maps joint velocities into tangential–normal coordinates, so
  ``J q̇ = (v, 0, …)`` and ``JᵀJ = M`` (eq. 2.13 with ``v = √(2𝒯)``, not ``2√𝒯``).
* ``J A = (a_t, κ_g v², 0, …)``: tangential acceleration ``a_t = dv/dt`` and normal
  acceleration ``κ_g v²`` (eq. 2.17, with ``+Γ``).
* Generalised force ``τ = M A = Jᵀ (a_t, κ_g v², …)`` (eq. 3.3), so for actuator effort
  ``‖u‖² = τᵀ W τ`` the everted metric is ``J W Jᵀ`` and
  ``‖u‖² = [a_t, κ_g v²] J W Jᵀ [a_t, κ_g v²]ᵀ`` (eq. 3.6; ``W = I`` for joint torques).

For ``n = 2`` the normal is fixed by the tangent (positively oriented, so κ_g is signed).
For ``n > 2`` the normal part of the acceleration spans one direction of the ``(n−1)``-dimensional
normal space: ``e_n`` is the principal normal and κ_g ≥ 0; the remaining basis vectors carry no
acceleration, so the cost does not depend on how they are chosen (any completion gives the same
``‖u‖²``). Where ``v = 0`` (start–stop endpoints) ``e_t`` is taken along ``A`` — the limit of
the direction of motion — so ``a_t = ‖A‖`` and κ_g is reported as 0.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from numpy.typing import ArrayLike

from geomotion._typing import FloatArray
from geomotion.errors import InvalidParameterError
from geomotion.geometry._metric import MetricField, as_points, check_spd
from geomotion.geometry.christoffel import christoffel

__all__ = ["CurveDecomposition", "tangent_normal_frame", "decompose_trajectory", "everted_metric"]


_TINY = 1e-12


def _mnorm(metric: FloatArray, x: FloatArray) -> FloatArray:
    return np.sqrt(np.maximum(np.einsum("...i,...ij,...j->...", x, metric, x), 0.0))


def _project_out(metric: FloatArray, basis: FloatArray, x: FloatArray) -> FloatArray:
    """Remove from ``x (..., n, m)`` its M-components along the M-orthonormal ``basis``.

    Classical Gram–Schmidt applied twice ("twice is enough"), so the result is orthogonal to
    round-off even when ``x`` is nearly in the span of ``basis``.
    """
    for _ in range(2):
        coeff = np.swapaxes(basis, -1, -2) @ metric @ x
        x = x - basis @ coeff
    return x


def _complete_basis(metric: FloatArray, basis: FloatArray) -> FloatArray:
    """Extend ``k`` M-orthonormal columns ``basis (..., n, k)`` to ``(..., n, n)``.

    Each new column is the coordinate axis with the largest part M-orthogonal to the columns so
    far (chosen per batch element), normalised.
    """
    n = metric.shape[-1]
    eye = np.broadcast_to(np.eye(n), metric.shape)
    while basis.shape[-1] < n:
        residual = _project_out(metric, basis, eye)
        norms = np.sqrt(
            np.maximum(np.einsum("...ij,...ik,...kj->...j", residual, metric, residual), 0.0)
        )
        best = np.argmax(norms, axis=-1)
        pick = np.take_along_axis(residual, best[..., None, None], axis=-1)
        pick = _project_out(metric, basis, pick)
        length = np.sqrt(
            np.maximum(np.einsum("...i,...ij,...j->...", pick[..., 0], metric, pick[..., 0]), _TINY)
        )
        basis = np.concatenate([basis, pick / length[..., None, None]], axis=-1)
    return basis


def tangent_normal_frame(
    metric: ArrayLike, qdot: ArrayLike, acceleration: ArrayLike | None = None
) -> FloatArray:
    """M-orthonormal frame ``E`` (columns ``e_t, e_n, …``) along a trajectory, eqs. 2.13–2.16.

    Parameters
    ----------
    metric : array_like, shape=(..., n, n)
    qdot : array_like, shape=(..., n)
    acceleration : array_like, shape=(..., n), optional
        Covariant acceleration; fixes the principal normal for ``n > 2`` and the tangent where
        ``q̇ = 0``.

    Returns
    -------
    ndarray, shape=(..., n, n)
        ``E`` with ``Eᵀ M E = I``; the Jacobian into tangential–normal coordinates is
        ``J = E⁻¹ = Eᵀ M``.
    """
    m = np.asarray(metric, dtype=float)
    v = np.asarray(qdot, dtype=float)
    n = m.shape[-1]
    shape = np.broadcast_shapes(m.shape[:-2], v.shape[:-1])
    m = np.broadcast_to(m, shape + (n, n))
    v = np.broadcast_to(v, shape + (n,))
    acc = (
        np.zeros(shape + (n,))
        if acceleration is None
        else np.broadcast_to(np.asarray(acceleration, dtype=float), shape + (n,))
    )
    scale = np.maximum(np.abs(m).max(axis=(-1, -2)), _TINY)
    speed = _mnorm(m, v)
    acc_norm = _mnorm(m, acc)
    first_axis = np.zeros(shape + (n,))
    first_axis[..., 0] = 1.0
    moving = speed > _TINY * np.sqrt(scale) * np.maximum(1.0, acc_norm)
    accelerating = acc_norm > _TINY
    direction = np.where(moving[..., None], v, np.where(accelerating[..., None], acc, first_axis))
    e_t = direction / _mnorm(m, direction)[..., None]
    basis = e_t[..., None]
    if n == 1:
        return basis
    if n > 2:
        normal = _project_out(m, basis, acc[..., None])[..., 0]
        normal_norm = _mnorm(m, normal)
        has_normal = normal_norm > 1e-9 * np.maximum(acc_norm, _TINY)
        e_n = normal / np.maximum(normal_norm, _TINY)[..., None]
        two = _complete_basis(m, basis)[..., :, :2]
        chosen = np.where(has_normal[..., None], e_n, two[..., :, 1])
        basis = np.concatenate([basis, chosen[..., None]], axis=-1)
        return _complete_basis(m, basis)
    frame = _complete_basis(m, basis)
    orient = np.sign(np.linalg.det(frame))
    orient = np.where(orient == 0, 1.0, orient)
    frame = frame.copy()
    frame[..., :, 1] *= orient[..., None]
    return frame


def everted_metric(jacobian: ArrayLike, effort_weight: ArrayLike | None = None) -> FloatArray:
    """Everted metric ``J W Jᵀ`` (ch. 3, footnote 2), ``shape=(..., n, n)``.

    ``W`` is the quadratic form of actuator effort on generalised forces, ``‖u‖² = τᵀ W τ``
    (identity for joint torques). With ``W = I`` this is the dissertation's ``J Jᵀ``.

    Parameters
    ----------
    jacobian : array_like, shape=(..., n, n)
        ``J`` into tangential–normal coordinates (``JᵀJ = M``).
    effort_weight : array_like, shape=(..., n, n), optional
        ``W``; the identity when omitted.

    Returns
    -------
    ndarray, shape=(..., n, n)
        ``J W Jᵀ``.
    """
    j = np.asarray(jacobian, dtype=float)
    if effort_weight is None:
        return j @ np.swapaxes(j, -1, -2)
    return j @ np.asarray(effort_weight, dtype=float) @ np.swapaxes(j, -1, -2)


@dataclass(frozen=True)
class CurveDecomposition:
    """Tangential–normal quantities of a trajectory, each sampled at the trajectory's times.

    Attributes
    ----------
    speed : ndarray, shape=(...)
        ``v = √(q̇ᵀ M q̇)``.
    tangential_acceleration : ndarray, shape=(...)
        ``a_t = dv/dt``.
    normal_acceleration : ndarray, shape=(...)
        ``κ_g v²`` (signed for ``n = 2``, ≥ 0 otherwise).
    geodesic_curvature : ndarray, shape=(...)
        ``κ_g`` (0 where the trajectory is at rest).
    covariant_acceleration : ndarray, shape=(..., n)
        ``A = q̈ + Γ(q̇, q̇)``.
    frame : ndarray, shape=(..., n, n)
        ``E`` with columns ``e_t, e_n, …``.
    jacobian : ndarray, shape=(..., n, n)
        ``J = Eᵀ M``, so ``JᵀJ = M``.
    everted : ndarray, shape=(..., n, n)
        ``J W Jᵀ``.
    """

    speed: FloatArray
    tangential_acceleration: FloatArray
    normal_acceleration: FloatArray
    geodesic_curvature: FloatArray
    covariant_acceleration: FloatArray
    frame: FloatArray
    jacobian: FloatArray
    everted: FloatArray

    @property
    def manifold_force(self) -> FloatArray:
        """``F_tn = J A = (a_t, κ_g v², 0, …)``, ``shape=(..., n)``."""
        n = self.frame.shape[-1]
        force = np.zeros(self.speed.shape + (n,))
        force[..., 0] = self.tangential_acceleration
        if n > 1:
            force[..., 1] = self.normal_acceleration
        return force

    @property
    def inertial_cost_rate(self) -> FloatArray:
        """Integrand of IC_F: ``a_t² + (κ_g v²)²`` (eqs. 2.8, 2.18)."""
        return self.tangential_acceleration**2 + self.normal_acceleration**2

    @property
    def torque_cost_rate(self) -> FloatArray:
        """Integrand of IC_τ: ``[a_t, κ_g v²] J W Jᵀ [a_t, κ_g v²]ᵀ`` (eq. 3.6)."""
        f = self.manifold_force
        return np.einsum("...i,...ij,...j->...", f, self.everted, f)


def decompose_trajectory(
    field: MetricField,
    q: ArrayLike,
    qdot: ArrayLike,
    qddot: ArrayLike,
    effort_weight: ArrayLike | None = None,
) -> CurveDecomposition:
    """Decompose a trajectory into speed, tangential acceleration and geodesic curvature.

    Implements eqs. (2.12)–(2.17) (corrected, see module docstring) and the everted metric of
    eq. (3.6).

    Parameters
    ----------
    field : MetricField
    q, qdot, qddot : array_like, shape=(..., n)
    effort_weight : array_like, shape=(..., n, n), optional
        ``W`` in ``‖u‖² = τᵀ W τ``; identity when omitted.

    Returns
    -------
    CurveDecomposition
    """
    n = field.dim
    pts = as_points(q, n)
    v = as_points(qdot, n, "qdot")
    a = as_points(qddot, n, "qddot")
    m = field.metric(pts)
    gamma = christoffel(m, field.metric_derivative(pts))
    acc = a + np.einsum("...ijk,...j,...k->...i", gamma, v, v)
    frame = tangent_normal_frame(m, v, acc)
    jac = np.swapaxes(frame, -1, -2) @ m
    force = np.einsum("...ij,...j->...i", jac, acc)
    speed = _mnorm(m, v)
    a_t = force[..., 0]
    a_n = force[..., 1] if n > 1 else np.zeros_like(a_t)
    with np.errstate(divide="ignore", invalid="ignore"):
        kappa = np.where(speed > _TINY, a_n / np.maximum(speed, _TINY) ** 2, 0.0)
    if effort_weight is None:
        weight = None
    else:
        weight = np.asarray(effort_weight, dtype=float)
        if weight.ndim < 2 or weight.shape[-2:] != (n, n):
            raise InvalidParameterError(
                f"effort_weight must have shape (..., {n}, {n}), got {weight.shape}"
            )
        check_spd(weight, "effort weight")
    return CurveDecomposition(
        speed=speed,
        tangential_acceleration=a_t,
        normal_acceleration=a_n,
        geodesic_curvature=kappa,
        covariant_acceleration=acc,
        frame=frame,
        jacobian=jac,
        everted=everted_metric(jac, weight),
    )
