"""Gaits: closed curves in shape space, parametrised by the phase ``t ∈ [0, 1)``.

Each gait gives points ``γ(t)``, velocities ``γ'(t)`` and a quadrature rule over one cycle that
is accurate for it: the periodic trapezoid rule (spectrally accurate) for smooth curves, Gauss
rules per edge for polygons. A circle starts at ``(c1 + R, c2)`` and runs counter-clockwise
unless ``clockwise``.
"""

from __future__ import annotations

from abc import ABC, abstractmethod
from typing import Any

import numpy as np
from numpy.typing import ArrayLike, NDArray

from geomotion._typing import FloatArray
from geomotion.errors import InvalidParameterError
from geomotion.locomotion._gait_checks import gait_angle, gait_array, gait_flag, gait_vector

__all__ = [
    "CircleGait",
    "EllipseGait",
    "FourierGait",
    "Gait",
    "PolygonGait",
    "SplineGait",
]


class Gait(ABC):
    """A closed shape-space curve over one cycle ``t ∈ [0, 1)``."""

    dim: int
    kind: str

    @abstractmethod
    def point(self, t: ArrayLike) -> FloatArray:
        """The curve ``γ(t)``.

        Parameters
        ----------
        t : array_like, shape=(...)
            Phases; one cycle is ``t ∈ [0, 1)`` (periodic).

        Returns
        -------
        ndarray, shape=(..., n)
            Shapes ``γ(t)`` (rad, or rad/m for serpenoid amplitudes).
        """

    @abstractmethod
    def velocity(self, t: ArrayLike) -> FloatArray:
        """The velocity ``dγ/dt``.

        Parameters
        ----------
        t : array_like, shape=(...)
            Phases; one cycle is ``t ∈ [0, 1)`` (periodic).

        Returns
        -------
        ndarray, shape=(..., n)
            ``dγ/dt`` per unit phase (rad, or rad/m for serpenoid amplitudes).
        """

    def acceleration(self, t: ArrayLike) -> FloatArray:
        """The acceleration ``d²γ/dt²`` (smooth gaits only).

        Parameters
        ----------
        t : array_like, shape=(...)
            Phases; one cycle is ``t ∈ [0, 1)`` (periodic).

        Returns
        -------
        ndarray, shape=(..., n)
            ``d²γ/dt²`` per unit phase squared (rad, or rad/m for serpenoid amplitudes).
        """
        raise InvalidParameterError(
            f"a {self.kind} gait has corners; this needs a smooth gait (circle, ellipse, "
            "Fourier or CSV spline)"
        )

    def quadrature(self, count: int = 256) -> tuple[FloatArray, FloatArray]:
        """Nodes and weights over one cycle (periodic trapezoid rule).

        Parameters
        ----------
        count : int
            Number of nodes (at least; a method may use more).

        Returns
        -------
        t : ndarray, shape=(m,)
            Phases in ``[0, 1)``.
        w : ndarray, shape=(m,)
            Weights, summing to 1.
        """
        t = np.arange(count) / count
        return t, np.full(count, 1.0 / count)

    @property
    def breaks(self) -> FloatArray:
        """Phases where the curve is not smooth (for step control in integrators)."""
        return np.array([0.0, 1.0])

    def signed_area(self) -> float:
        """Area enclosed in the plane of the first two shape variables.

        Returns
        -------
        float
            Counter-clockwise positive, shape units squared (rad² or (rad/m)²).
        """
        t, w = self.quadrature(512)
        p, v = self.point(t), self.velocity(t)
        return float(0.5 * np.sum(w * (p[:, 0] * v[:, 1] - p[:, 1] * v[:, 0])))

    def spread(self) -> float:
        """Size of the curve, for tolerances.

        Returns
        -------
        float
            The largest coordinate range of the curve, shape units.
        """
        p = self.point(np.linspace(0.0, 1.0, 257))
        return float(np.max(np.ptp(p, axis=0)))

    def require_area(self) -> None:
        """Raise where the gait encloses no area (no Stokes approximation, no net motion)."""
        t, w = self.quadrature(512)
        p, v = self.point(t), self.velocity(t)
        size = self.spread()
        areas = 0.5 * np.einsum("t,ti,tj->ij", w, p, v)
        if size <= 0 or np.max(np.abs(areas - areas.T)) <= 1e-9 * size**2:
            raise InvalidParameterError("the gait encloses zero area; it produces no net motion")

    def to_dict(self) -> dict[str, Any]:
        """The gait's definition, plain numbers.

        Returns
        -------
        dict
        """
        return {"kind": self.kind}


def _vector(value: ArrayLike, name: str, dim: int | None = None) -> FloatArray:
    return gait_vector(value, name, dim)


class EllipseGait(Gait):
    """An ellipse in the plane of shape variables ``plane = (i, j)`` (other variables fixed).

    ``γ(t) = c + a cos(2πt) u + b sin(±2πt) v`` with ``u, v`` the semi-axis directions rotated by
    ``angle`` from the ``(i, j)`` axes.
    """

    kind = "ellipse"

    def __init__(
        self,
        center: ArrayLike,
        semi_axes: ArrayLike,
        angle: float = 0.0,
        clockwise: bool = False,
        plane: tuple[int, int] = (0, 1),
    ) -> None:
        self.center = _vector(center, "center")
        self.dim = self.center.size
        a, b = (float(v) for v in _vector(semi_axes, "semi-axes", 2))
        if not (a > 0 and b > 0):
            raise InvalidParameterError(f"gait amplitudes must be > 0, got {a}, {b}")
        i, j = plane
        if not (0 <= i < self.dim and 0 <= j < self.dim and i != j):
            raise InvalidParameterError(f"gait plane {plane} is not a pair of shape variables")
        self.semi_axes = (a, b)
        self.angle = gait_angle(angle)
        self.clockwise = gait_flag(clockwise)
        self.plane = (i, j)
        self._u = np.zeros(self.dim)
        self._v = np.zeros(self.dim)
        c, s = np.cos(self.angle), np.sin(self.angle)
        self._u[i], self._u[j] = c, s
        self._v[i], self._v[j] = -s, c

    def point(self, t: ArrayLike) -> FloatArray:
        """The curve ``γ(t)`` of the ellipse.

        Parameters
        ----------
        t : array_like, shape=(...)
            Phases; one cycle is ``t ∈ [0, 1)`` (periodic).

        Returns
        -------
        ndarray, shape=(..., n)
            Shapes ``γ(t)`` (rad, or rad/m for serpenoid amplitudes).
        """
        phase = 2.0 * np.pi * np.asarray(t, dtype=float)[..., None]
        sign = -1.0 if self.clockwise else 1.0
        a, b = self.semi_axes
        return self.center + a * np.cos(phase) * self._u + sign * b * np.sin(phase) * self._v

    def velocity(self, t: ArrayLike) -> FloatArray:
        """The velocity ``dγ/dt`` of the ellipse.

        Parameters
        ----------
        t : array_like, shape=(...)
            Phases; one cycle is ``t ∈ [0, 1)`` (periodic).

        Returns
        -------
        ndarray, shape=(..., n)
            ``dγ/dt`` per unit phase (rad, or rad/m for serpenoid amplitudes).
        """
        phase = 2.0 * np.pi * np.asarray(t, dtype=float)[..., None]
        sign = -1.0 if self.clockwise else 1.0
        a, b = self.semi_axes
        return 2.0 * np.pi * (-a * np.sin(phase) * self._u + sign * b * np.cos(phase) * self._v)

    def acceleration(self, t: ArrayLike) -> FloatArray:
        """The acceleration ``d²γ/dt²`` of the ellipse.

        Parameters
        ----------
        t : array_like, shape=(...)
            Phases; one cycle is ``t ∈ [0, 1)`` (periodic).

        Returns
        -------
        ndarray, shape=(..., n)
            ``d²γ/dt²`` per unit phase squared (rad, or rad/m for serpenoid amplitudes).
        """
        return -((2.0 * np.pi) ** 2) * (self.point(t) - self.center)

    def to_dict(self) -> dict[str, Any]:
        """Definition.

        Returns
        -------
        dict
        """
        return {
            "kind": self.kind,
            "center": self.center.tolist(),
            "semi_axes": list(self.semi_axes),
            "angle": self.angle,
            "clockwise": self.clockwise,
        }


class CircleGait(EllipseGait):
    """A circle of ``radius`` about ``center``, from ``(c1 + R, c2)``, counter-clockwise."""

    kind = "circle"

    def __init__(
        self,
        center: ArrayLike,
        radius: float,
        clockwise: bool = False,
        plane: tuple[int, int] = (0, 1),
    ) -> None:
        super().__init__(center, (radius, radius), 0.0, clockwise, plane)
        self.radius = float(radius)

    def to_dict(self) -> dict[str, Any]:
        """Definition.

        Returns
        -------
        dict
        """
        return {
            "kind": self.kind,
            "center": self.center.tolist(),
            "radius": self.radius,
            "clockwise": self.clockwise,
        }


class FourierGait(Gait):
    """``γ(t) = a_0 + Σ_k a_k cos(2πkt) + b_k sin(2πkt)``; ``cos`` and ``sin`` are ``(K, n)``."""

    kind = "fourier"

    def __init__(self, mean: ArrayLike, cos: ArrayLike, sin: ArrayLike) -> None:
        self.mean = _vector(mean, "mean")
        self.dim = self.mean.size
        self.cos = np.atleast_2d(gait_array(cos, "Fourier cos coefficients"))
        self.sin = np.atleast_2d(gait_array(sin, "Fourier sin coefficients"))
        if self.cos.shape != self.sin.shape or self.cos.shape[-1] != self.dim:
            raise InvalidParameterError(
                f"Fourier coefficients must both be (K, {self.dim}); got "
                f"{self.cos.shape} and {self.sin.shape}"
            )
        if not (np.all(np.isfinite(self.cos)) and np.all(np.isfinite(self.sin))):
            raise InvalidParameterError("Fourier coefficients must be finite")
        self._k = np.arange(1, self.cos.shape[0] + 1)

    def point(self, t: ArrayLike) -> FloatArray:
        """The curve ``γ(t)`` of the series.

        Parameters
        ----------
        t : array_like, shape=(...)
            Phases; one cycle is ``t ∈ [0, 1)`` (periodic).

        Returns
        -------
        ndarray, shape=(..., n)
            Shapes ``γ(t)`` (rad, or rad/m for serpenoid amplitudes).
        """
        phase = 2.0 * np.pi * np.asarray(t, dtype=float)[..., None] * self._k
        return self.mean + np.cos(phase) @ self.cos + np.sin(phase) @ self.sin

    def velocity(self, t: ArrayLike) -> FloatArray:
        """The velocity ``dγ/dt`` of the series.

        Parameters
        ----------
        t : array_like, shape=(...)
            Phases; one cycle is ``t ∈ [0, 1)`` (periodic).

        Returns
        -------
        ndarray, shape=(..., n)
            ``dγ/dt`` per unit phase (rad, or rad/m for serpenoid amplitudes).
        """
        phase = 2.0 * np.pi * np.asarray(t, dtype=float)[..., None] * self._k
        w = 2.0 * np.pi * self._k
        return (-np.sin(phase) * w) @ self.cos + (np.cos(phase) * w) @ self.sin

    def acceleration(self, t: ArrayLike) -> FloatArray:
        """The acceleration ``d²γ/dt²`` of the series.

        Parameters
        ----------
        t : array_like, shape=(...)
            Phases; one cycle is ``t ∈ [0, 1)`` (periodic).

        Returns
        -------
        ndarray, shape=(..., n)
            ``d²γ/dt²`` per unit phase squared (rad, or rad/m for serpenoid amplitudes).
        """
        phase = 2.0 * np.pi * np.asarray(t, dtype=float)[..., None] * self._k
        w2 = (2.0 * np.pi * self._k) ** 2
        return -(np.cos(phase) * w2) @ self.cos - (np.sin(phase) * w2) @ self.sin

    def quadrature(self, count: int = 256) -> tuple[FloatArray, FloatArray]:
        """Trapezoid rule with enough nodes for the highest harmonic.

        Parameters
        ----------
        count : int
            Number of nodes (at least; a method may use more).

        Returns
        -------
        t : ndarray, shape=(m,)
            Phases in ``[0, 1)``.
        w : ndarray, shape=(m,)
            Weights, summing to 1.
        """
        return super().quadrature(max(count, 16 * int(self._k[-1])))

    def to_dict(self) -> dict[str, Any]:
        """Definition.

        Returns
        -------
        dict
        """
        return {
            "kind": self.kind,
            "mean": self.mean.tolist(),
            "cos": self.cos.tolist(),
            "sin": self.sin.tolist(),
        }


def _closed_points(points: ArrayLike, what: str, require_closed: bool) -> FloatArray:
    pts = gait_array(points, f"{what} points")
    if pts.ndim != 2 or pts.shape[1] < 2 or pts.shape[0] < 3:
        raise InvalidParameterError(f"{what} needs at least 3 points of ≥ 2 shape variables")
    if not np.all(np.isfinite(pts)):
        raise InvalidParameterError(f"{what} points must be finite")
    size = float(np.max(np.ptp(pts, axis=0)))
    gap = float(np.linalg.norm(pts[-1] - pts[0]))
    if require_closed:
        if gap > 1e-6 * max(size, 1e-12):
            raise InvalidParameterError(
                f"the {what} is not closed: it ends at {pts[-1].tolist()} but starts at "
                f"{pts[0].tolist()} (repeat the first point at the end)"
            )
        pts = pts[:-1]
    elif gap <= 1e-12 * max(size, 1e-12):
        pts = pts[:-1]
    steps = np.linalg.norm(np.diff(np.vstack([pts, pts[:1]]), axis=0), axis=1)
    if np.any(steps <= 1e-12 * max(size, 1e-12)):
        raise InvalidParameterError(f"the {what} has repeated consecutive points")
    return pts


class PolygonGait(Gait):
    """A closed polygon through waypoints, at constant speed along each edge.

    The phase spent on an edge is proportional to its length; the last waypoint joins the first.
    """

    kind = "polygon"

    def __init__(self, vertices: ArrayLike) -> None:
        self.vertices = _closed_points(vertices, "waypoint polygon", require_closed=False)
        self.dim = self.vertices.shape[1]
        closed = np.vstack([self.vertices, self.vertices[:1]])
        lengths = np.linalg.norm(np.diff(closed, axis=0), axis=1)
        self._edges = np.diff(closed, axis=0)
        self._start = np.concatenate([[0.0], np.cumsum(lengths)])[:-1] / lengths.sum()
        self._span = lengths / lengths.sum()

    def _edge(self, t: FloatArray) -> tuple[NDArray[np.intp], FloatArray]:
        phase = np.mod(t, 1.0)
        index = np.clip(
            np.searchsorted(self._start, phase, side="right") - 1, 0, len(self._span) - 1
        )
        return index, (phase - self._start[index]) / self._span[index]

    def point(self, t: ArrayLike) -> FloatArray:
        """The curve ``γ(t)`` of the polygon.

        Parameters
        ----------
        t : array_like, shape=(...)
            Phases; one cycle is ``t ∈ [0, 1)`` (periodic).

        Returns
        -------
        ndarray, shape=(..., n)
            Shapes ``γ(t)`` (rad, or rad/m for serpenoid amplitudes).
        """
        index, u = self._edge(np.asarray(t, dtype=float))
        return self.vertices[index] + u[..., None] * self._edges[index]

    def velocity(self, t: ArrayLike) -> FloatArray:
        """The velocity ``dγ/dt`` of the polygon (one-sided at the vertices).

        Parameters
        ----------
        t : array_like, shape=(...)
            Phases; one cycle is ``t ∈ [0, 1)`` (periodic).

        Returns
        -------
        ndarray, shape=(..., n)
            ``dγ/dt`` per unit phase (rad, or rad/m for serpenoid amplitudes).
        """
        index, _ = self._edge(np.asarray(t, dtype=float))
        return self._edges[index] / self._span[index][..., None]

    @property
    def breaks(self) -> FloatArray:
        """The vertices' phases."""
        return np.concatenate([self._start, [1.0]])

    def quadrature(self, count: int = 256) -> tuple[FloatArray, FloatArray]:
        """Gauss–Legendre nodes on every edge.

        Parameters
        ----------
        count : int
            Number of nodes (at least; a method may use more).

        Returns
        -------
        t : ndarray, shape=(m,)
            Phases in ``[0, 1)``.
        w : ndarray, shape=(m,)
            Weights, summing to 1.
        """
        per_edge = max(8, count // len(self._span))
        x, w = np.polynomial.legendre.leggauss(per_edge)
        t = (self._start[:, None] + 0.5 * (x + 1.0) * self._span[:, None]).ravel()
        weights = (0.5 * w * self._span[:, None]).ravel()
        return t, weights

    def to_dict(self) -> dict[str, Any]:
        """Definition.

        Returns
        -------
        dict
        """
        return {"kind": self.kind, "vertices": self.vertices.tolist()}


class SplineGait(Gait):
    """A periodic cubic spline through samples (uniform in phase), e.g. from a CSV file."""

    kind = "spline"

    def __init__(self, samples: ArrayLike, require_closed: bool = True) -> None:
        self.samples = _closed_points(samples, "gait", require_closed=require_closed)
        self.dim = self.samples.shape[1]
        count = self.samples.shape[0]
        t = np.arange(count + 1) / count
        from scipy.interpolate import CubicSpline  # on first use: 0.3 s of start-up otherwise

        self._spline = CubicSpline(
            t, np.vstack([self.samples, self.samples[:1]]), bc_type="periodic"
        )

    def point(self, t: ArrayLike) -> FloatArray:
        """The curve ``γ(t)`` of the periodic cubic spline.

        Parameters
        ----------
        t : array_like, shape=(...)
            Phases; one cycle is ``t ∈ [0, 1)`` (periodic).

        Returns
        -------
        ndarray, shape=(..., n)
            Shapes ``γ(t)`` (rad, or rad/m for serpenoid amplitudes).
        """
        return np.asarray(self._spline(np.mod(np.asarray(t, dtype=float), 1.0)))

    def velocity(self, t: ArrayLike) -> FloatArray:
        """The velocity ``dγ/dt`` of the periodic cubic spline.

        Parameters
        ----------
        t : array_like, shape=(...)
            Phases; one cycle is ``t ∈ [0, 1)`` (periodic).

        Returns
        -------
        ndarray, shape=(..., n)
            ``dγ/dt`` per unit phase (rad, or rad/m for serpenoid amplitudes).
        """
        return np.asarray(self._spline(np.mod(np.asarray(t, dtype=float), 1.0), 1))

    def acceleration(self, t: ArrayLike) -> FloatArray:
        """The acceleration ``d²γ/dt²`` of the periodic cubic spline.

        Parameters
        ----------
        t : array_like, shape=(...)
            Phases; one cycle is ``t ∈ [0, 1)`` (periodic).

        Returns
        -------
        ndarray, shape=(..., n)
            ``d²γ/dt²`` per unit phase squared (rad, or rad/m for serpenoid amplitudes).
        """
        return np.asarray(self._spline(np.mod(np.asarray(t, dtype=float), 1.0), 2))

    def quadrature(self, count: int = 256) -> tuple[FloatArray, FloatArray]:
        """Gauss–Legendre on every spline piece (the spline is only C² at the samples).

        Parameters
        ----------
        count : int
            Number of nodes (at least; a method may use more).

        Returns
        -------
        t : ndarray, shape=(m,)
            Phases in ``[0, 1)``.
        w : ndarray, shape=(m,)
            Weights, summing to 1.
        """
        knots = np.arange(self.samples.shape[0] + 1) / self.samples.shape[0]
        x, w = np.polynomial.legendre.leggauss(6)
        span = np.diff(knots)
        t = (knots[:-1, None] + 0.5 * (x + 1.0) * span[:, None]).ravel()
        return t, (0.5 * w * span[:, None]).ravel()

    def to_dict(self) -> dict[str, Any]:
        """Definition.

        Returns
        -------
        dict
        """
        return {"kind": self.kind, "samples": self.samples.tolist()}
