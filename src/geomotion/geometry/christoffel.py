"""Christoffel symbols and covariant acceleration (dissertation eqs. 2.6–2.7).

Index convention (used everywhere in geomotion)::

    dmetric[..., i, j, k]     = ∂M_ij / ∂q_k
    christoffel[..., i, j, k] = Γⁱ_jk   (contravariant index first, symmetric in j, k)

The geodesic equation is ``q̈ⁱ + Γⁱ_jk q̇ʲ q̇ᵏ = 0`` and the generalised force of inverse dynamics
is ``τ = M q̈ + C(q, q̇) q̇ = M (q̈ + Γ(q̇, q̇))``.
"""

from __future__ import annotations

import numpy as np
from numpy.typing import ArrayLike

from geomotion._typing import FloatArray
from geomotion.errors import InvalidParameterError
from geomotion.geometry._metric import MetricField, as_points

__all__ = [
    "christoffel_first_kind",
    "christoffel",
    "christoffel_from_field",
    "quadratic_christoffel",
    "covariant_acceleration",
    "inverse_dynamics",
]


def _cubic(dmetric: ArrayLike) -> FloatArray:
    d = np.asarray(dmetric, dtype=float)
    if d.ndim < 3 or not (d.shape[-1] == d.shape[-2] == d.shape[-3]):
        raise InvalidParameterError(f"dmetric must have shape (..., n, n, n), got {d.shape}")
    return d


def christoffel_first_kind(dmetric: ArrayLike) -> FloatArray:
    """Christoffel symbols of the first kind ``Γ_ljk = ½(∂_k M_lj + ∂_j M_lk − ∂_l M_jk)``.

    Parameters
    ----------
    dmetric : array_like, shape=(..., n, n, n)
        ``dmetric[..., i, j, k] = ∂M_ij/∂q_k``.

    Returns
    -------
    ndarray, shape=(..., n, n, n)
        ``out[..., l, j, k] = Γ_ljk``.
    """
    d = _cubic(dmetric)
    term_k = d  # ∂_k M_lj  -> [l, j, k]
    term_j = np.swapaxes(d, -1, -2)  # ∂_j M_lk -> [l, j, k]
    term_l = np.moveaxis(d, -1, -3)  # ∂_l M_jk -> [l, j, k]
    return 0.5 * (term_k + term_j - term_l)


def christoffel(metric: ArrayLike, dmetric: ArrayLike) -> FloatArray:
    """Christoffel symbols of the second kind, eq. (2.7) with corrected index placement.

    Parameters
    ----------
    metric : array_like, shape=(..., n, n)
    dmetric : array_like, shape=(..., n, n, n)

    Returns
    -------
    ndarray, shape=(..., n, n, n)
        ``out[..., i, j, k] = Γⁱ_jk = M⁻¹_il Γ_ljk``.
    """
    m = np.asarray(metric, dtype=float)
    first = christoffel_first_kind(dmetric)
    n = first.shape[-1]
    if m.ndim < 2 or m.shape[-2:] != (n, n):
        raise InvalidParameterError(
            f"metric must have shape (..., {n}, {n}) to match dmetric, got {m.shape}"
        )
    flat = first.reshape(first.shape[:-2] + (n * n,))
    solved = np.linalg.solve(m, flat)
    return solved.reshape(first.shape)


def christoffel_from_field(field: MetricField, q: ArrayLike) -> FloatArray:
    """Christoffel symbols Γⁱ_jk of a metric field at ``q`` (``shape=(..., n)``).

    Parameters
    ----------
    field : MetricField
        The metric ``M(q)`` with its exact derivative.
    q : array_like, shape=(..., n)
        Configurations.

    Returns
    -------
    ndarray, shape=(..., n, n, n)
        ``Γ[..., i, j, k] = Γⁱ_jk`` (contravariant index first).
    """
    pts = as_points(q, field.dim)
    return christoffel(field.metric(pts), field.metric_derivative(pts))


def quadratic_christoffel(dmetric: ArrayLike, qdot: ArrayLike) -> FloatArray:
    """Coriolis–centripetal force ``C(q, q̇) q̇``, i.e. ``Γ_ljk q̇ʲ q̇ᵏ`` (first kind).

    Parameters
    ----------
    dmetric : array_like, shape=(..., n, n, n)
    qdot : array_like, shape=(..., n)

    Returns
    -------
    ndarray, shape=(..., n)
    """
    first = christoffel_first_kind(dmetric)
    v = np.asarray(qdot, dtype=float)
    return np.einsum("...ljk,...j,...k->...l", first, v, v)


def covariant_acceleration(
    field: MetricField, q: ArrayLike, qdot: ArrayLike, qddot: ArrayLike
) -> FloatArray:
    """Covariant acceleration ``∇_q̇ q̇ = q̈ + Γ(q̇, q̇)`` (zero exactly along geodesics, eq. 2.6).

    Parameters
    ----------
    field : MetricField
    q, qdot, qddot : array_like, shape=(..., n)

    Returns
    -------
    ndarray, shape=(..., n)
    """
    pts = as_points(q, field.dim)
    v = as_points(qdot, field.dim, "qdot")
    a = as_points(qddot, field.dim, "qddot")
    gamma = christoffel(field.metric(pts), field.metric_derivative(pts))
    return a + np.einsum("...ijk,...j,...k->...i", gamma, v, v)


def inverse_dynamics(
    field: MetricField, q: ArrayLike, qdot: ArrayLike, qddot: ArrayLike
) -> FloatArray:
    """Generalised force ``τ = M q̈ + C(q, q̇) q̇`` of the standard equation of motion (eq. 2.1).

    Computed directly from ``M`` and ``∂M/∂q`` (Christoffel symbols of the first kind), without
    inverting ``M``.

    Parameters
    ----------
    field : MetricField
        The metric (mass matrix) ``M(q)``.
    q, qdot, qddot : array_like, shape=(..., n)
        Configuration, velocity and acceleration.

    Returns
    -------
    ndarray, shape=(..., n)
        Generalised forces, SI units of the coordinates (N·m or N).
    """
    pts = as_points(q, field.dim)
    v = as_points(qdot, field.dim, "qdot")
    a = as_points(qddot, field.dim, "qddot")
    m = field.metric(pts)
    return np.einsum("...ij,...j->...i", m, a) + quadratic_christoffel(
        field.metric_derivative(pts), v
    )
