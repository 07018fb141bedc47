"""Geodesics of a metric field: the exp map (eq. 2.6) and the two-point problem (eq. 2.4)."""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass

import numpy as np
from numpy.typing import ArrayLike

from geomotion._typing import FloatArray
from geomotion.errors import InvalidParameterError, SingularConfigurationError, SolverError
from geomotion.geometry._metric import MetricField, as_points, check_spd
from geomotion.geometry.christoffel import christoffel
from geomotion.limits import check_size, size_limit
from geomotion.results import ResultMixin
from geomotion.validation import bounded_scalar, finite_scalar, whole_number

__all__ = [
    "GEODESIC_EVALUATIONS_LIMIT",
    "GeodesicPath",
    "geodesic_ivp",
    "geodesic_bvp",
    "kinetic_energy",
    "metric_speed",
]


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


GEODESIC_EVALUATIONS_LIMIT = 100_000
"""Most right-hand-side evaluations of one initial-value integration
(``GEOMOTION_MAX_GEODESIC_EVALUATIONS``): about 16 s on one core for a two-coordinate metric
(160 µs each; the two-link arm needs 22 000 for 100 s of motion); a duration far longer than
the motion's time scale would otherwise integrate for hours."""


class _Budget(Exception):
    """The integration used up its right-hand-side evaluations."""


def geodesic_ivp(
    field: MetricField,
    q0: ArrayLike,
    qdot0: ArrayLike,
    duration: float = 1.0,
    samples: int = 201,
    rtol: float = 1e-10,
    atol: float = 1e-12,
    *,
    boundary: Callable[[FloatArray], float] | None = None,
    boundary_label: str = "the valid region of the chart",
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
    boundary : callable, optional
        ``q -> margin``, positive inside the chart's valid region and zero on its edge (a
        pole, a singular linkage pose): the integration stops there and the request is refused.
    boundary_label : str
        What the edge is, for the message.

    Returns
    -------
    GeodesicPath

    Raises
    ------
    SingularConfigurationError
        The geodesic reaches ``boundary`` within ``duration``.
    InvalidParameterError
        A bad argument, or an integration longer than ``GEOMOTION_MAX_GEODESIC_EVALUATIONS``
        right-hand-side evaluations (default 100 000).
    """
    n = field.dim
    q_start = _single_point(q0, n, "q0")
    v_start = _single_point(qdot0, n, "qdot0")
    duration = finite_scalar(duration, "duration")
    if not (np.isfinite(duration) and duration > 0):
        raise InvalidParameterError(f"duration must be finite and > 0, got {duration}")
    samples = whole_number(samples, "samples", 2)
    rtol = bounded_scalar(rtol, "rtol", 1e-14, 0.1)
    atol = bounded_scalar(atol, "atol", 1e-300, 1.0)
    check_spd(field.metric(q_start))
    budget = size_limit("GEODESIC_EVALUATIONS", GEODESIC_EVALUATIONS_LIMIT)
    used = [0]

    def rhs(_t: float, y: FloatArray) -> FloatArray:
        used[0] += 1
        if used[0] > budget:
            raise _Budget
        return np.concatenate([y[n:], _geodesic_rhs(field, y[:n], y[n:])])

    events = None
    if boundary is not None:
        edge = boundary

        def leaves(_t: float, y: FloatArray) -> float:
            return float(edge(y[:n]))

        leaves.terminal = True  # type: ignore[attr-defined]
        leaves.direction = -1  # type: ignore[attr-defined]
        events = [leaves]
    t_eval = np.linspace(0.0, duration, samples)
    try:
        with np.errstate(over="ignore", invalid="ignore"):
            from scipy.integrate import solve_ivp  # on first use: a light import geometry

            sol = solve_ivp(
                rhs,
                (0.0, duration),
                np.concatenate([q_start, v_start]),
                method="DOP853",
                t_eval=t_eval,
                rtol=rtol,
                atol=atol,
                events=events,
            )
    except _Budget:
        check_size(
            used[0],
            "right-hand-side evaluations of the geodesic integration",
            "GEODESIC_EVALUATIONS",
            GEODESIC_EVALUATIONS_LIMIT,
            f"duration {duration:g} s is too long for this velocity; shorten it",
        )
        raise  # pragma: no cover - check_size raised
    if sol.status == 1:
        hit = float(sol.t_events[0][0])
        raise SingularConfigurationError(
            f"the geodesic reaches the edge of {boundary_label} at t = {hit:.6g} s "
            f"(q = {np.round(sol.y_events[0][0][:n], 6).tolist()}); shorten the duration"
        )
    if not sol.success or not np.all(np.isfinite(sol.y)):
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
    nodes = whole_number(nodes, "nodes", 3)
    tol = bounded_scalar(tol, "tol", 1e-14, 0.1)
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
    s_out = np.linspace(0.0, 1.0, 101) if at is None else np.asarray(at, dtype=float)
    if np.array_equal(qa, qb):  # the zero-length request: the constant curve, exactly
        zeros = np.zeros((s_out.size, n))
        return GeodesicPath(
            s_out, np.tile(qa, (s_out.size, 1)), zeros, np.zeros(s_out.size), 0.0, True,
            "start and end coincide: the constant curve",
        )  # fmt: skip

    def rhs(_s: FloatArray, y: FloatArray) -> FloatArray:
        q = y[:n].T
        v = y[n:].T
        return np.concatenate([y[n:], _geodesic_rhs(field, q, v).T])

    def bc(ya: FloatArray, yb: FloatArray) -> FloatArray:
        return np.concatenate([ya[:n] - qa, yb[:n] - qb])

    from scipy.integrate import solve_bvp  # on first use: a light import geometry

    sol = solve_bvp(rhs, bc, s, np.concatenate([q_guess.T, v_guess.T]), tol=tol, max_nodes=20000)
    if not sol.success:
        raise SolverError(f"geodesic boundary-value problem failed: {sol.message}")
    fine = np.linspace(0.0, 1.0, 1001)
    y_fine = sol.sol(fine)
    length = _trapezoid_length(fine, metric_speed(field, y_fine[:n].T, y_fine[n:].T))
    y = sol.sol(s_out)
    q = y[:n].T
    qdot = y[n:].T
    energy = kinetic_energy(field, q, qdot)
    return GeodesicPath(s_out, q, qdot, energy, length, True, str(sol.message))
