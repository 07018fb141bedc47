"""Geodesics of a metric field: the exp map (eq. 2.6) and the two-point problem (eq. 2.4)."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from numpy.typing import ArrayLike
from scipy.integrate import solve_bvp, solve_ivp

from geomotion._typing import FloatArray
from geomotion.errors import InvalidParameterError, SolverError
from geomotion.geometry._metric import MetricField, as_points, check_spd
from geomotion.geometry.christoffel import christoffel
from geomotion.results import ResultMixin

__all__ = ["GeodesicPath", "geodesic_ivp", "geodesic_bvp", "kinetic_energy", "metric_speed"]


@dataclass(frozen=True)
class GeodesicPath(ResultMixin):
    """A geodesic sampled at parameter values ``t``.

    Attributes
    ----------
    t : ndarray, shape=(m,)
        Curve parameter (time for the IVP, ``[0, 1]`` for the BVP).
    q, qdot : ndarray, shape=(m, n)
        Configuration and its derivative along the curve.
    energy : ndarray, shape=(m,)
        ``½ q̇ᵀ M q̇`` at each sample; constant along a geodesic.
    length : float
        Metric path length ``∫ √(q̇ᵀ M q̇) dt`` (eqs. 2.5, 3.9).
    success : bool
    message : str
    """

    t: FloatArray
    q: FloatArray
    qdot: FloatArray
    energy: FloatArray
    length: float
    success: bool
    message: str

    def summary(self) -> str:
        """One line: the metric length and the samples.

        Returns
        -------
        str
        """
        return f"geodesic of metric length {self.length:.8g} ({self.t.size} samples)"


def kinetic_energy(field: MetricField, q: ArrayLike, qdot: ArrayLike) -> FloatArray:
    """Kinetic energy ``½ q̇ᵀ M(q) q̇``, ``shape=(...)``.

    Parameters
    ----------
    field : MetricField
        The metric ``M(q)``.
    q : array_like, shape=(..., n)
        Configurations.
    qdot : array_like, shape=(..., n)
        Velocities.

    Returns
    -------
    ndarray, shape=(...)
        ``½ q̇ᵀ M q̇``, J for SI coordinates.
    """
    pts = as_points(q, field.dim)
    v = as_points(qdot, field.dim, "qdot")
    return 0.5 * np.einsum("...i,...ij,...j->...", v, field.metric(pts), v)


def metric_speed(field: MetricField, q: ArrayLike, qdot: ArrayLike) -> FloatArray:
    """Metric speed ``v = √(q̇ᵀ M q̇)`` (the integrand of eq. 2.5), ``shape=(...)``.

    Parameters
    ----------
    field : MetricField
        The metric ``M(q)``.
    q : array_like, shape=(..., n)
        Configurations.
    qdot : array_like, shape=(..., n)
        Velocities.

    Returns
    -------
    ndarray, shape=(...)
        ``√(q̇ᵀ M q̇)``, √kg·m/s for a point mass.
    """
    return np.sqrt(np.maximum(2.0 * kinetic_energy(field, q, qdot), 0.0))


def _geodesic_rhs(field: MetricField, q: FloatArray, v: FloatArray) -> FloatArray:
    gamma = christoffel(field.metric(q), field.metric_derivative(q))
    return -np.einsum("...ijk,...j,...k->...i", gamma, v, v)


def _single_point(value: ArrayLike, dim: int, name: str) -> FloatArray:
    point = as_points(value, dim, name)
    if point.shape != (dim,):
        raise InvalidParameterError(
            f"{name} must be one point of shape ({dim},), got {point.shape}"
        )
    return point


def _trapezoid_length(t: FloatArray, speed: FloatArray) -> float:
    return float(np.sum(0.5 * (speed[1:] + speed[:-1]) * np.diff(t)))


def geodesic_ivp(
    field: MetricField,
    q0: ArrayLike,
    qdot0: ArrayLike,
    duration: float = 1.0,
    samples: int = 201,
    rtol: float = 1e-10,
    atol: float = 1e-12,
) -> GeodesicPath:
    """Integrate the geodesic equation ``q̈ + Γ(q̇, q̇) = 0`` (eq. 2.6, sign corrected).

    Parameters
    ----------
    field : MetricField
    q0, qdot0 : array_like, shape=(n,)
        Initial configuration and velocity.
    duration : float
        Integration time, > 0.
    samples : int
        Number of output samples (≥ 2).
    rtol, atol : float
        Tolerances of the DOP853 integrator; energy is conserved to about ``rtol``.

    Returns
    -------
    GeodesicPath
    """
    n = field.dim
    q_start = _single_point(q0, n, "q0")
    v_start = _single_point(qdot0, n, "qdot0")
    if not (np.isfinite(duration) and duration > 0):
        raise InvalidParameterError(f"duration must be finite and > 0, got {duration}")
    if samples < 2:
        raise InvalidParameterError(f"samples must be at least 2, got {samples}")
    check_spd(field.metric(q_start))

    def rhs(_t: float, y: FloatArray) -> FloatArray:
        return np.concatenate([y[n:], _geodesic_rhs(field, y[:n], y[n:])])

    t_eval = np.linspace(0.0, duration, samples)
    sol = solve_ivp(
        rhs,
        (0.0, duration),
        np.concatenate([q_start, v_start]),
        method="DOP853",
        t_eval=t_eval,
        rtol=rtol,
        atol=atol,
    )
    if not sol.success:
        raise SolverError(f"geodesic integration failed: {sol.message}")
    q = sol.y[:n].T
    qdot = sol.y[n:].T
    energy = kinetic_energy(field, q, qdot)
    length = float(np.sqrt(2.0 * energy[0]) * duration)
    return GeodesicPath(sol.t, q, qdot, energy, length, True, str(sol.message))


def geodesic_bvp(
    field: MetricField,
    q_start: ArrayLike,
    q_end: ArrayLike,
    nodes: int = 41,
    tol: float = 1e-8,
    initial_guess: ArrayLike | None = None,
    at: ArrayLike | None = None,
) -> GeodesicPath:
    """Shortest (minimum-energy, eq. 2.4) geodesic between two configurations.

    Solves the two-point boundary-value problem of the geodesic equation on ``s ∈ [0, 1]``
    by collocation (:func:`scipy.integrate.solve_bvp`), starting from the straight chart line
    unless ``initial_guess`` (``shape=(nodes, n)``) is given. The curve is traversed at constant
    metric speed, so its energy ``½ L²`` and length ``L`` (eq. 3.9) are both returned.

    Parameters
    ----------
    field : MetricField
        The metric ``M(q)``.
    q_start, q_end : array_like, shape=(n,)
        End configurations.
    nodes : int
        Initial collocation nodes (≥ 3; refined by the solver).
    tol : float
        Collocation tolerance of :func:`scipy.integrate.solve_bvp`.
    initial_guess : array_like, shape=(nodes, n), optional
        Start curve; the straight chart line when omitted.
    at : array_like, shape=(m,), optional
        Curve parameters in ``[0, 1]`` to sample the solution at (default 101 equal steps).

    Returns
    -------
    GeodesicPath
        Samples at ``at`` and the metric length ``L`` (from 1001 fine samples).
    """
    n = field.dim
    qa = _single_point(q_start, n, "q_start")
    qb = _single_point(q_end, n, "q_end")
    if nodes < 3:
        raise InvalidParameterError(f"nodes must be at least 3, got {nodes}")
    s = np.linspace(0.0, 1.0, nodes)
    if initial_guess is None:
        q_guess = qa + s[:, None] * (qb - qa)
    else:
        q_guess = np.asarray(initial_guess, dtype=float)
        if q_guess.shape != (nodes, n):
            raise InvalidParameterError(
                f"initial_guess must have shape ({nodes}, {n}), got {q_guess.shape}"
            )
    v_guess = np.gradient(q_guess, s, axis=0)
    check_spd(field.metric(q_guess), "mass matrix along the initial guess")

    def rhs(_s: FloatArray, y: FloatArray) -> FloatArray:
        q = y[:n].T
        v = y[n:].T
        return np.concatenate([y[n:], _geodesic_rhs(field, q, v).T])

    def bc(ya: FloatArray, yb: FloatArray) -> FloatArray:
        return np.concatenate([ya[:n] - qa, yb[:n] - qb])

    sol = solve_bvp(rhs, bc, s, np.concatenate([q_guess.T, v_guess.T]), tol=tol, max_nodes=20000)
    if not sol.success:
        raise SolverError(f"geodesic boundary-value problem failed: {sol.message}")
    fine = np.linspace(0.0, 1.0, 1001)
    y_fine = sol.sol(fine)
    length = _trapezoid_length(fine, metric_speed(field, y_fine[:n].T, y_fine[n:].T))
    s_out = np.linspace(0.0, 1.0, 101) if at is None else np.asarray(at, dtype=float)
    y = sol.sol(s_out)
    q = y[:n].T
    qdot = y[n:].T
    energy = kinetic_energy(field, q, qdot)
    return GeodesicPath(s_out, q, qdot, energy, length, True, str(sol.message))
