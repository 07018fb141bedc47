"""Piecewise-quintic Hermite trajectories: C² curves from (q, q̇, q̈) at time knots."""

from __future__ import annotations

from dataclasses import dataclass
from functools import cache

import numpy as np
from numpy.typing import ArrayLike

from geomotion._typing import FloatArray
from geomotion.errors import InvalidParameterError

__all__ = [
    "Trajectory",
    "PiecewiseTrajectory",
    "AnyTrajectory",
    "hermite_basis",
    "gauss_legendre",
    "trajectory_from_samples",
]


@cache
def _basis_coefficients() -> FloatArray:
    """Monomial coefficients (6×6) of the quintic Hermite basis on [0, 1].

    Column order of the basis: p0, p0', p0'', p1, p1', p1''.
    """
    conditions = np.zeros((6, 6))
    powers = np.arange(6)
    for row, (tau, order) in enumerate([(0, 0), (0, 1), (0, 2), (1, 0), (1, 1), (1, 2)]):
        for k in powers:
            if k >= order:
                fall = np.prod(np.arange(k, k - order, -1)) if order else 1.0
                conditions[row, k] = fall * (tau ** (k - order) if k - order > 0 else 1.0)
    return np.asarray(np.linalg.inv(conditions), dtype=float)  # coefficients[k, basis]


def hermite_basis(tau: ArrayLike, derivative: int = 0) -> FloatArray:
    """Quintic Hermite basis (or its 1st/2nd derivative) at ``tau ∈ [0, 1]``, shape ``(..., 6)``.

    Parameters
    ----------
    tau : array_like, shape=(...)
        Normalised time in ``[0, 1]``.
    derivative : int
        0, 1 or 2: the basis or its derivative in ``tau``.

    Returns
    -------
    ndarray, shape=(..., 6)
        The six basis functions of ``(q0, q̇0, q̈0, q1, q̇1, q̈1)``.
    """
    t = np.asarray(tau, dtype=float)[..., None]
    coef = _basis_coefficients()
    k = np.arange(6)
    if derivative == 0:
        mono = t**k
    elif derivative == 1:
        mono = np.where(k >= 1, k * t ** np.maximum(k - 1, 0), 0.0)
    elif derivative == 2:
        mono = np.where(k >= 2, k * (k - 1) * t ** np.maximum(k - 2, 0), 0.0)
    else:
        raise InvalidParameterError("derivative must be 0, 1 or 2")
    return np.asarray(mono @ coef, dtype=float)


@cache
def gauss_legendre(points: int) -> tuple[FloatArray, FloatArray]:
    """Gauss–Legendre nodes and weights on [0, 1].

    Parameters
    ----------
    points : int
        Number of nodes.

    Returns
    -------
    (ndarray, ndarray), each shape=(points,)
        Nodes in ``(0, 1)`` and weights summing to 1.
    """
    x, w = np.polynomial.legendre.leggauss(points)
    return 0.5 * (x + 1.0), 0.5 * w


@dataclass(frozen=True)
class Trajectory:
    """A C² trajectory: quintic Hermite interpolation of ``q, q̇, q̈`` at increasing times.

    Attributes
    ----------
    t : ndarray, shape=(K,)
        Knot times, s, strictly increasing.
    q, qdot, qddot : ndarray, shape=(K, n)
        Configuration, velocity and acceleration at the knots.
    """

    t: FloatArray
    q: FloatArray
    qdot: FloatArray
    qddot: FloatArray

    def __post_init__(self) -> None:
        if self.t.ndim != 1 or self.t.size < 2 or np.any(np.diff(self.t) <= 0):
            raise InvalidParameterError("trajectory knot times must be ≥ 2 increasing values")
        for name in ("q", "qdot", "qddot"):
            arr = getattr(self, name)
            if arr.shape != (self.t.size, self.q.shape[1]) or not np.all(np.isfinite(arr)):
                raise InvalidParameterError(f"trajectory {name} must be finite, shape (K, n)")

    @property
    def duration(self) -> float:
        """Total time, s."""
        return float(self.t[-1] - self.t[0])

    @property
    def dim(self) -> int:
        """Number of coordinates ``n``."""
        return int(self.q.shape[1])

    def evaluate(self, times: ArrayLike) -> tuple[FloatArray, FloatArray, FloatArray]:
        """``q, q̇, q̈`` at ``times`` (``shape=(m,)``), each ``shape=(m, n)``.

        Parameters
        ----------
        times : array_like, shape=(m,)
            Times inside the trajectory's span, s.

        Returns
        -------
        (q, qdot, qddot) : tuple of ndarray, shape=(m, n)
            Configuration and its first two time derivatives.
        """
        tt = np.clip(np.asarray(times, dtype=float), self.t[0], self.t[-1])
        idx = np.clip(np.searchsorted(self.t, tt, side="right") - 1, 0, self.t.size - 2)
        h = (self.t[idx + 1] - self.t[idx])[:, None]
        tau = (tt - self.t[idx]) / h[:, 0]
        coeffs = [
            self.q[idx],
            h * self.qdot[idx],
            h**2 * self.qddot[idx],
            self.q[idx + 1],
            h * self.qdot[idx + 1],
            h**2 * self.qddot[idx + 1],
        ]
        out = []
        for order in range(3):
            basis = hermite_basis(tau, order)
            value = sum(basis[:, k, None] * coeffs[k] for k in range(6))
            out.append(value / h**order)
        return out[0], out[1], out[2]

    def quadrature(self, points: int = 5) -> tuple[FloatArray, FloatArray]:
        """Gauss–Legendre nodes and weights over every interval (``shape=(m,)`` each).

        Parameters
        ----------
        points : int
            Gauss–Legendre nodes per knot interval.

        Returns
        -------
        (t, w) : tuple of ndarray, shape=(K−1)·points
            Nodes, s, and weights, s (``Σ w f(t) ≈ ∫ f dt``).
        """
        x, w = gauss_legendre(points)
        h = np.diff(self.t)
        nodes = (self.t[:-1, None] + h[:, None] * x[None, :]).ravel()
        weights = (h[:, None] * w[None, :]).ravel()
        return nodes, weights

    def sample(self, count: int) -> FloatArray:
        """``count`` equally spaced times over the trajectory.

        Parameters
        ----------
        count : int
            Number of times, both ends included.

        Returns
        -------
        ndarray, shape=(count,)
            Equally spaced times, s.
        """
        return np.linspace(self.t[0], self.t[-1], count)


@dataclass(frozen=True)
class PiecewiseTrajectory:
    """Trajectories joined end to end (C⁰ in q̈ at the joins, e.g. stops at corners).

    Offers the same ``t, q, qdot, qddot, evaluate, quadrature, sample, duration, dim`` interface as
    :class:`Trajectory`; at a join the later piece is used.
    """

    pieces: tuple[Trajectory, ...]

    def __post_init__(self) -> None:
        if not self.pieces:
            raise InvalidParameterError("a piecewise trajectory needs at least one piece")
        for a, b in zip(self.pieces[:-1], self.pieces[1:], strict=True):
            if not np.isclose(a.t[-1], b.t[0]):
                raise InvalidParameterError("trajectory pieces must join in time")

    def _cat(self, name: str) -> FloatArray:
        parts = [getattr(p, name) for p in self.pieces]
        return np.concatenate([parts[0]] + [x[1:] for x in parts[1:]])

    @property
    def t(self) -> FloatArray:
        """Knot times of all pieces (joins once)."""
        return self._cat("t")

    @property
    def q(self) -> FloatArray:
        """Configurations at the knots."""
        return self._cat("q")

    @property
    def qdot(self) -> FloatArray:
        """Velocities at the knots."""
        return self._cat("qdot")

    @property
    def qddot(self) -> FloatArray:
        """Accelerations at the knots (the later piece's value at a join)."""
        parts = [p.qddot for p in self.pieces]
        return np.concatenate([parts[0][:-1]] + [x[:-1] for x in parts[1:]] + [parts[-1][-1:]])

    @property
    def duration(self) -> float:
        """Total time, s."""
        return float(self.pieces[-1].t[-1] - self.pieces[0].t[0])

    @property
    def dim(self) -> int:
        """Number of coordinates ``n``."""
        return self.pieces[0].dim

    def evaluate(self, times: ArrayLike) -> tuple[FloatArray, FloatArray, FloatArray]:
        """``q, q̇, q̈`` at ``times``, each ``shape=(m, n)``.

        Parameters
        ----------
        times : array_like, shape=(m,)
            Times inside the trajectory's span, s.

        Returns
        -------
        (q, qdot, qddot) : tuple of ndarray, shape=(m, n)
            Configuration and its first two time derivatives.
        """
        tt = np.asarray(times, dtype=float)
        starts = np.array([p.t[0] for p in self.pieces])
        which = np.clip(np.searchsorted(starts, tt, side="right") - 1, 0, len(self.pieces) - 1)
        n = self.dim
        out = [np.empty(tt.shape + (n,)) for _ in range(3)]
        for i, piece in enumerate(self.pieces):
            mask = which == i
            if np.any(mask):
                for slot, value in zip(out, piece.evaluate(tt[mask]), strict=True):
                    slot[mask] = value
        return out[0], out[1], out[2]

    def quadrature(self, points: int = 5) -> tuple[FloatArray, FloatArray]:
        """Gauss–Legendre nodes and weights of every piece.

        Parameters
        ----------
        points : int
            Gauss–Legendre nodes per knot interval.

        Returns
        -------
        (t, w) : tuple of ndarray
            Nodes and weights of every piece, s.
        """
        nodes, weights = zip(*(p.quadrature(points) for p in self.pieces), strict=True)
        return np.concatenate(nodes), np.concatenate(weights)

    def sample(self, count: int) -> FloatArray:
        """``count`` equally spaced times.

        Parameters
        ----------
        count : int
            Number of times, both ends included.

        Returns
        -------
        ndarray, shape=(count,)
            Equally spaced times, s.
        """
        return np.linspace(self.pieces[0].t[0], self.pieces[-1].t[-1], count)


AnyTrajectory = Trajectory | PiecewiseTrajectory


def trajectory_from_samples(t: ArrayLike, q: ArrayLike, at_rest_ends: bool = False) -> Trajectory:
    """A C² trajectory through sampled configurations (discrete-curve kinematics).

    Fits an interpolating quintic spline (:func:`scipy.interpolate.make_interp_spline`,
    ``k = 5``) through the samples and takes its exact derivatives at the sample times.

    Parameters
    ----------
    t : array_like, shape=(m,)
        Strictly increasing sample times, s (m ≥ 6).
    q : array_like, shape=(m, n)
    at_rest_ends : bool
        Impose zero velocity and acceleration at both ends (start–stop data).

    Returns
    -------
    Trajectory
        Knots at the sample times with the spline's exact ``q̇, q̈``.
    """
    from scipy.interpolate import make_interp_spline

    times = np.asarray(t, dtype=float)
    values = np.asarray(q, dtype=float)
    if values.ndim == 1:
        values = values[:, None]
    if times.ndim != 1 or values.shape[0] != times.size:
        raise InvalidParameterError("samples need one time per row of q")
    if times.size < 6:
        raise InvalidParameterError(f"need at least 6 samples, got {times.size}")
    if np.any(np.diff(times) <= 0) or not np.all(np.isfinite(times)):
        raise InvalidParameterError("sample times must be finite and strictly increasing")
    if not np.all(np.isfinite(values)):
        raise InvalidParameterError("sampled configurations must be finite")
    n = values.shape[1]
    if at_rest_ends:
        zeros = [(1, np.zeros(n)), (2, np.zeros(n))]
        spline = make_interp_spline(times, values, k=5, bc_type=(zeros, zeros))
    else:
        spline = make_interp_spline(times, values, k=5)
    return Trajectory(times, spline(times), spline(times, 1), spline(times, 2))
