"""Cartographic reparameterisation of a 2-D shape space (fig. 7.2B; Hatton & Choset).

New coordinates ``φ(α)`` of the grid nodes are found in which the metric is as close to
Euclidean as a flat sheet allows ("kinematic cartography", like a conical projection of the
globe): every grid edge, and both diagonals of every cell (against shear), is a spring whose rest
length is its metric length

    L_e = √(Δαᵀ M̄ Δα),  M̄ = (M(α_a) + M(α_b)) / 2,

and the node positions are relaxed by :func:`scipy.optimize.least_squares` on the strains
``|φ_a − φ_b| / L_e − 1`` (vectorised residuals and their exact sparse Jacobian, four entries
per spring, the pattern one would give as ``jac_sparsity``; trust-region steps by LSMR with
tight inner tolerances, without which convergence on a noisy metric slows to thousands of
steps). The gauge is fixed by pinning the centre node at the origin and the edge from it along
+α1 to the +x direction. The start is the uniform scaling ``s (α − α_centre)`` with ``s`` the
geometric mean of ``L_e / |Δα|``, so a flat metric ``M = s² I`` is a fixed point.

Distortion is measured scale-free: the RMS over all springs of ``log(ℓ_e / L_e)`` minus its
mean, with ``ℓ_e`` the spring's length in the coordinates considered (``α`` itself "before",
``φ`` "after"); it is 0 exactly when those coordinates are a uniformly scaled isometry on the
springs.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass
from typing import Any

import numpy as np
from numpy.typing import ArrayLike, NDArray
from scipy.optimize import least_squares
from scipy.sparse import csc_matrix, csr_matrix

from geomotion._typing import FloatArray
from geomotion.errors import InvalidParameterError
from geomotion.serialization import dataclass_dict

__all__ = ["CartographicMap", "cartographic_map", "check_grid_metric", "spring_network"]

IntArray = NDArray[np.intp]


def check_grid_metric(
    axes: Sequence[ArrayLike], metric: ArrayLike, what: str
) -> tuple[tuple[FloatArray, FloatArray], FloatArray]:
    """Two increasing axes of ≥ 3 points and a finite, symmetric, positive-definite metric on them.

    Round-off asymmetry up to 1e-8 of the largest entry is accepted; anything else raises
    :class:`InvalidParameterError` naming ``what`` the metric is for.

    Parameters
    ----------
    axes : sequence of two array_like
        Grid axes ('ij').
    metric : array_like, shape=grid + (2, 2)
        The metric at the nodes.
    what : str
        What the metric is for (in messages).

    Returns
    -------
    axes : tuple of two ndarray
    metric : ndarray, shape=grid + (2, 2)
        Symmetrised.
    """
    grid_axes = tuple(np.asarray(a, dtype=float) for a in axes)
    if len(grid_axes) != 2:
        raise InvalidParameterError(f"{what} is for two shape variables, got {len(grid_axes)} axes")
    for k, a in enumerate(grid_axes):
        if a.ndim != 1 or len(a) < 3 or not np.all(np.isfinite(a)) or np.any(np.diff(a) <= 0):
            raise InvalidParameterError(
                f"grid axis {k + 1} must be ≥ 3 finite strictly increasing values, got shape "
                f"{a.shape}"
            )
    shape = (len(grid_axes[0]), len(grid_axes[1]))
    m = np.asarray(metric, dtype=float)
    if m.shape != shape + (2, 2):
        raise InvalidParameterError(f"metric must be of shape {shape + (2, 2)}, got {m.shape}")
    if not np.all(np.isfinite(m)):
        raise InvalidParameterError("metric must be finite at every node")
    asymmetry = np.abs(m - np.swapaxes(m, -1, -2))
    if np.any(asymmetry > 1e-8 * np.abs(m).max(axis=(-1, -2), keepdims=True)):
        raise InvalidParameterError("metric must be symmetric at every node")
    m = 0.5 * (m + np.swapaxes(m, -1, -2))
    if np.any(np.linalg.eigvalsh(m)[..., 0] <= 0):
        raise InvalidParameterError("metric must be positive definite at every node")
    return (grid_axes[0], grid_axes[1]), m


def spring_network(shape: tuple[int, int], *, diagonals: bool = True) -> IntArray:
    """Node index pairs of the springs of a grid (flattened 'ij' node indices).

    Parameters
    ----------
    shape : (int, int)
        Nodes per axis.
    diagonals : bool
        Add both diagonals of every cell.

    Returns
    -------
    ndarray, shape=(E, 2)
        Integer node pairs.
    """
    n1, n2 = shape
    index = np.arange(n1 * n2).reshape(n1, n2)
    pairs = [
        np.stack([index[:-1, :].ravel(), index[1:, :].ravel()], axis=-1),
        np.stack([index[:, :-1].ravel(), index[:, 1:].ravel()], axis=-1),
    ]
    if diagonals:
        pairs.append(np.stack([index[:-1, :-1].ravel(), index[1:, 1:].ravel()], axis=-1))
        pairs.append(np.stack([index[1:, :-1].ravel(), index[:-1, 1:].ravel()], axis=-1))
    return np.concatenate(pairs, axis=0)


def _distortion(positions: FloatArray, edges: IntArray, rest: FloatArray) -> float:
    length = np.linalg.norm(positions[edges[:, 1]] - positions[edges[:, 0]], axis=-1)
    ratio = np.log(np.maximum(length, 1e-300) / rest)
    return float(np.sqrt(np.mean((ratio - ratio.mean()) ** 2)))


@dataclass(frozen=True, eq=False)
class CartographicMap:
    """Relaxed node coordinates of a cartographic reparameterisation.

    Attributes
    ----------
    axes : tuple of ndarray
        The two shape-grid axes.
    metric : ndarray, shape=grid + (2, 2)
        The metric at the nodes, in the original coordinates.
    positions : ndarray, shape=grid + (2,)
        New coordinates ``φ`` of every node, in metric length units (centre node at the origin,
        its +α1 edge along +x).
    scale : float
        Geometric-mean metric length per unit of ``α`` (the start was ``scale (α − α_c)``).
    distortion_before, distortion_after : float
        Scale-free spring distortion (module docstring) of ``α`` and of ``φ``.
    springs : int
        Number of springs (edges and diagonals).
    success : bool
        Whether the least-squares solver reported convergence.
    evaluations : int
        Residual evaluations used.
    """

    axes: tuple[FloatArray, FloatArray]
    metric: FloatArray
    positions: FloatArray
    scale: float
    distortion_before: float
    distortion_after: float
    springs: int
    success: bool
    evaluations: int

    @property
    def centre(self) -> FloatArray:
        """The pinned centre node's original shape."""
        i, j = (len(a) // 2 for a in self.axes)
        return np.array([self.axes[0][i], self.axes[1][j]])

    @property
    def normalized_positions(self) -> FloatArray:
        """``positions / scale + centre``: the map in units of ``α``, to overlay on the grid."""
        return np.asarray(self.positions / self.scale + self.centre)

    def map_points(self, points: ArrayLike) -> FloatArray:
        """Shape points in normalised coordinates (bilinear between the nodes).

        Points outside the grid are clamped to its edge.

        Parameters
        ----------
        points : array_like, shape=(..., 2)
            Shapes (rad or rad/m).

        Returns
        -------
        ndarray, shape=(..., 2)
            In units of ``α`` (:attr:`normalized_positions`).
        """
        from scipy.interpolate import RegularGridInterpolator

        lo = [a[0] for a in self.axes]
        hi = [a[-1] for a in self.axes]
        pts = np.clip(np.asarray(points, dtype=float), lo, hi)
        pos = self.normalized_positions
        return np.stack(
            [RegularGridInterpolator(self.axes, pos[..., k])(pts) for k in range(2)], axis=-1
        )

    def jacobian(self) -> FloatArray:
        """``∂φ/∂α`` at the nodes (second-order finite differences).

        Returns
        -------
        ndarray, shape=grid + (2, 2)
        """
        d0 = np.gradient(self.positions, self.axes[0], axis=0)
        d1 = np.gradient(self.positions, self.axes[1], axis=1)
        return np.stack([d0, d1], axis=-1)

    def mapped_metric(self) -> FloatArray:
        """The metric in the new coordinates, ``J⁻ᵀ M J⁻¹`` (≈ I where the map is good).

        Returns
        -------
        ndarray, shape=grid + (2, 2)
        """
        inverse = np.linalg.inv(self.jacobian())
        return np.asarray(np.swapaxes(inverse, -1, -2) @ self.metric @ inverse)

    @property
    def message(self) -> str:
        """How the relaxation ended.

        Returns
        -------
        str
        """
        state = "converged" if self.success else "did not converge"
        return f"spring relaxation (least squares) {state} in {self.evaluations} evaluations"

    def to_dict(self) -> dict[str, Any]:
        """Plain lists and numbers (every field but the metric, in field order).

        Returns
        -------
        dict
        """
        return dataclass_dict(self, exclude=("metric",))

    def summary(self) -> str:
        """The distortion before and after, and the springs.

        Returns
        -------
        str
        """
        return (
            f"cartographic map: distortion {self.distortion_before:.4f} → "
            f"{self.distortion_after:.4f} over {self.springs} springs ({self.message})"
        )


def cartographic_map(
    axes: Sequence[ArrayLike],
    metric: ArrayLike,
    *,
    diagonals: bool = True,
    tolerance: float = 1e-10,
    max_evaluations: int | None = None,
) -> CartographicMap:
    """Relax the shape grid's nodes so that springs take their metric lengths (module doc).

    Parameters
    ----------
    axes : sequence of two array_like
        Increasing grid axes ('ij' indexing), at least 3 points each.
    metric : array_like, shape=grid + (2, 2)
        Symmetric positive-definite metric at the nodes (e.g. :attr:`EmpiricalFit.metric`).
    diagonals : bool
        Add both cell diagonals as springs (without them a grid of squares can shear freely).
    tolerance : float
        ``ftol``, ``xtol`` and ``gtol`` of :func:`scipy.optimize.least_squares`.
    max_evaluations : int, optional
        Limit on residual evaluations.

    Returns
    -------
    CartographicMap
    """
    grid_axes, m = check_grid_metric(axes, metric, "the cartographic map")
    shape = (len(grid_axes[0]), len(grid_axes[1]))
    if not (math.isfinite(tolerance) and tolerance > 0):
        raise InvalidParameterError(f"tolerance must be > 0, got {tolerance}")

    alpha = np.stack(np.meshgrid(*grid_axes, indexing="ij"), axis=-1).reshape(-1, 2)
    flat_metric = m.reshape(-1, 2, 2)
    edges = spring_network(shape, diagonals=diagonals)
    step = alpha[edges[:, 1]] - alpha[edges[:, 0]]
    mean_metric = 0.5 * (flat_metric[edges[:, 0]] + flat_metric[edges[:, 1]])
    rest = np.sqrt(np.einsum("ei,eij,ej->e", step, mean_metric, step))
    chord = np.linalg.norm(step, axis=-1)
    scale = float(np.exp(np.mean(np.log(rest / chord))))

    centre = (shape[0] // 2) * shape[1] + shape[1] // 2
    neighbour = centre + shape[1]  # the +α1 neighbour in 'ij' order
    start = scale * (alpha - alpha[centre])
    pinned = np.zeros(alpha.shape, dtype=bool)
    pinned[centre, :] = True
    pinned[neighbour, 1] = True
    free = ~pinned.ravel()

    def positions_of(x: FloatArray) -> FloatArray:
        full = start.ravel().copy()
        full[free] = x
        return full.reshape(-1, 2)

    def residual(x: FloatArray) -> FloatArray:
        p = positions_of(x)
        length = np.linalg.norm(p[edges[:, 1]] - p[edges[:, 0]], axis=-1)
        return np.asarray(length / rest - 1.0)

    rows = np.repeat(np.arange(len(edges)), 4)
    cols = (2 * edges[:, [0, 0, 1, 1]] + np.array([0, 1, 0, 1])).ravel()
    keep = np.flatnonzero(free)

    def jacobian(x: FloatArray) -> csr_matrix:
        p = positions_of(x)
        d = p[edges[:, 1]] - p[edges[:, 0]]
        unit = d / (np.maximum(np.linalg.norm(d, axis=-1), 1e-300) * rest)[:, None]
        data = np.concatenate([-unit, unit], axis=-1).ravel()
        full = csc_matrix((data, (rows, cols)), shape=(len(edges), alpha.size))
        return full[:, keep].tocsr()

    solution = least_squares(
        residual,
        start.ravel()[free],
        jac=jacobian,
        method="trf",
        tr_solver="lsmr",
        tr_options={"atol": 1e-12, "btol": 1e-12},
        ftol=tolerance,
        xtol=tolerance,
        gtol=tolerance,
        max_nfev=max_evaluations,
    )
    relaxed = positions_of(solution.x)
    return CartographicMap(
        axes=(grid_axes[0], grid_axes[1]),
        metric=m,
        positions=relaxed.reshape(shape + (2,)),
        scale=scale,
        distortion_before=_distortion(alpha, edges, rest),
        distortion_after=_distortion(relaxed, edges, rest),
        springs=len(edges),
        success=bool(solution.success),
        evaluations=int(solution.nfev),
    )
