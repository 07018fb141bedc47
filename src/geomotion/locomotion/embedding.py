"""A shape space's metric drawn as a surface in ℝ³ (fig. 4.12b).

The grid nodes of a 2-D shape space become points ``p`` in ℝ³ joined by springs (every grid edge
and both diagonals of every cell) whose rest lengths are the metric lengths

    L_e = √(Δαᵀ M̄ Δα),  M̄ = (M(α_a) + M(α_b)) / 2,

as in the cartographic map of :mod:`geomotion.empirical.cartographic`, but with a third dimension
to move in: curvature that no flat map can show appears as relief. The nodes minimise

    ½ Σ_e (|p_b − p_a| / L_e − 1)² + ½ w² Σ_t (λ_t / ℓ_t)² |Δ_t|²,
    Δ_t = (p_{t+1} − p_t) / L⁺_t − (p_t − p_{t−1}) / L⁻_t,

the strains of the springs plus a weak bending term over every three consecutive nodes along a
grid line or a diagonal. ``Δ_t`` is the change of direction of the triple's two segments
(``L⁻_t``, ``L⁺_t`` their rest lengths, ``ℓ_t`` their mean): it vanishes on any straight line at
rest, and ``|Δ_t| / ℓ_t ≈ κ_t``, the normal curvature in that direction. ``λ_t`` is the square
root of the metric area of the middle node's share of the grid, so that the term sums like an
area integral. Sampling four directions makes it rotation invariant (exactly where the grid is
square in the metric), ``Σ κ² = 6H² − 2K``, and as the Gaussian curvature ``K`` is fixed by the
metric, among isometric surfaces it is the Willmore energy ``∫ H² dA``.

The bending term is needed: springs confined to grid cells leave every straight fold along a grid
line free (a flat metric would crumple like paper), and an open patch of a surface bends
isometrically in many ways (a saddle especially). Of the near-isometric shapes it picks the least
bent one, which makes the problem well posed and well conditioned (strains alone have no
first-order stiffness out of a flat sheet). It does not grow as the grid is refined while the
strain term grows like ``1/h²`` in the spacing ``h``, so refining approaches the least-bent
isometric surface; on a 25 × 25 grid with the default ``w = 0.05`` a round sphere's radius comes
out within 1 % and distances between its nodes within 3 %.

The relaxation is Levenberg–Marquardt with exact derivatives and a banded Cholesky solve
(the Hessian of a grid is banded), coarse to fine: it starts on a grid of about 7 to 12 nodes per
axis from a classical multidimensional scaling of the spring graph's shortest-path distances
(global, so no local fold is built in), and each solution, interpolated by cubic splines, starts
the next finer grid.

The surface is fixed only up to a rigid motion and a reflection; the result is put in a standard
pose: centred on its centroid (the nodes weighted by their shares of the metric area), turned so
that the area-weighted normal ``∂p/∂α1 × ∂p/∂α2`` is +z and the mean ``α1`` grid direction is +x
(viewed from above, the shape axes then read as in a plot of the shape space), and reflected in
the plane ``z = 0`` if needed so that the centre of the grid stands above its rim (for positive
curvature a dome, not a bowl; where centre and rim are level, as on a symmetric saddle, so that
the surface rises along ``α1``, and failing that along the diagonal of increasing ``α1`` and
``α2``).

Distortion is measured scale-free, as in the cartographic map: the RMS over all springs of
``log(ℓ_e / L_e)`` minus its mean, ``ℓ_e`` the spring's length in the coordinates considered (the
surface, or the shape coordinates ``α`` themselves); it is 0 exactly for a uniformly scaled
isometry on the springs.
"""

from __future__ import annotations

import logging
import math
from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np
from numpy.typing import ArrayLike, NDArray
from scipy.interpolate import make_interp_spline
from scipy.linalg import LinAlgError, solveh_banded
from scipy.sparse import coo_matrix
from scipy.sparse.csgraph import shortest_path

from geomotion._typing import FloatArray
from geomotion.empirical.cartographic import check_grid_metric, spring_network
from geomotion.errors import InvalidParameterError
from geomotion.results import ResultMixin

__all__ = ["MetricSurface", "metric_surface"]

IntArray = NDArray[np.intp]

log = logging.getLogger(__name__)

#: default weight ``w`` of the bending term (module docstring)
BENDING = 0.05
#: the coarsest grid of the coarse-to-fine relaxation has at most this many nodes per axis
_COARSEST = 12


@dataclass(frozen=True, eq=False)
class MetricSurface(ResultMixin):
    """Relaxed node positions of a metric surface in ℝ³ and how well it fits the metric.

    Attributes
    ----------
    axes : tuple of ndarray
        The two increasing shape-grid axes (``α1``, ``α2``).
    metric : ndarray, shape=grid + (2, 2)
        The metric at the nodes.
    positions : ndarray, shape=grid + (3,)
        Node positions in metric length units, in the standard pose of the module docstring.
    distortion : float
        Scale-free spring distortion of the surface.
    flat_distortion : float
        The same for the shape coordinates themselves (the grid drawn flat).
    bending : float
        Weight ``w`` of the bending term.
    success : bool
        Whether the relaxation of the finest grid met its tolerance.
    message : str
        How the relaxation of the finest grid ended.
    iterations : int
        Levenberg–Marquardt iterations, all grids together.
    """

    axes: tuple[FloatArray, FloatArray]
    metric: FloatArray
    positions: FloatArray
    distortion: float
    flat_distortion: float
    bending: float
    success: bool
    message: str
    iterations: int

    @property
    def heights(self) -> FloatArray:
        """Relief ``z`` of the nodes, ``shape=grid``, metric length units."""
        return np.asarray(self.positions[..., 2])

    @property
    def local_scale(self) -> FloatArray:
        """``(det M)^¼`` at the nodes, ``shape=grid``: metric length per unit of shape."""
        return np.asarray(np.linalg.det(self.metric) ** 0.25)

    def normals(self) -> FloatArray:
        """Unit normals ``∂p/∂α1 × ∂p/∂α2`` at the nodes.

        Returns
        -------
        ndarray, shape=grid + (3,)
        """
        d0 = np.gradient(self.positions, self.axes[0], axis=0)
        d1 = np.gradient(self.positions, self.axes[1], axis=1)
        n = np.cross(d0, d1)
        return np.asarray(n / np.linalg.norm(n, axis=-1, keepdims=True))

    def at(self, points: ArrayLike) -> FloatArray:
        """Bilinear interpolation of the surface at shapes inside the grid.

        Parameters
        ----------
        points : array_like, shape=(..., 2)
            Shapes ``(α1, α2)`` within the grid's box.

        Returns
        -------
        ndarray, shape=(..., 3)
            Points of the surface; the node positions exactly at the nodes.
        """
        return _bilinear(self.axes, self.positions, points)

    def summary(self) -> str:
        """Extent of the surface and the spring distortion, flat and relaxed.

        Returns
        -------
        str
        """
        extent = np.ptp(self.positions.reshape(-1, 3), axis=0)
        return (
            f"metric surface on a {self.axes[0].size}×{self.axes[1].size} grid: extent "
            f"{extent[0]:.4g} × {extent[1]:.4g} × {extent[2]:.4g}, spring distortion "
            f"{self.flat_distortion:.4f} flat → {self.distortion:.4f} ({self.message})"
        )


def _bilinear(
    axes: tuple[FloatArray, FloatArray], values: FloatArray, points: ArrayLike
) -> FloatArray:
    """Bilinear interpolation of node ``values (n1, n2, d)`` at shapes ``points (..., 2)``."""
    pts = np.asarray(points, dtype=float)
    if pts.ndim == 0 or pts.shape[-1] != 2:
        raise InvalidParameterError(f"points must have shape (..., 2), got {pts.shape}")
    if not np.all(np.isfinite(pts)):
        raise InvalidParameterError("points must be finite")
    cells = []
    for k, a in enumerate(axes):
        slack = 1e-9 * (a[-1] - a[0])
        if np.any(pts[..., k] < a[0] - slack) or np.any(pts[..., k] > a[-1] + slack):
            raise InvalidParameterError(
                f"points[..., {k}] must lie in the grid's range [{a[0]:g}, {a[-1]:g}]"
            )
        i = np.clip(np.searchsorted(a, pts[..., k]) - 1, 0, len(a) - 2)
        t = np.clip((pts[..., k] - a[i]) / (a[i + 1] - a[i]), 0.0, 1.0)[..., None]
        cells.append((i, t))
    (i, u), (j, v) = cells
    return np.asarray(
        (1 - u) * (1 - v) * values[i, j]
        + u * (1 - v) * values[i + 1, j]
        + (1 - u) * v * values[i, j + 1]
        + u * v * values[i + 1, j + 1]
    )


def _rest_lengths(alpha: FloatArray, metric: FloatArray, pairs: IntArray) -> FloatArray:
    """Metric lengths ``(E,)`` of the segments between nodes ``pairs (E, 2)`` (flattened)."""
    step = alpha[pairs[:, 1]] - alpha[pairs[:, 0]]
    mean = 0.5 * (metric[pairs[:, 0]] + metric[pairs[:, 1]])
    return np.asarray(np.sqrt(np.einsum("ei,eij,ej->e", step, mean, step)))


def _distortion(positions: FloatArray, edges: IntArray, rest: FloatArray) -> float:
    length = np.linalg.norm(positions[edges[:, 1]] - positions[edges[:, 0]], axis=-1)
    ratio = np.log(np.maximum(length, 1e-300) / rest)
    return float(np.sqrt(np.mean((ratio - ratio.mean()) ** 2)))


def _grid_lines(shape: tuple[int, int]) -> IntArray:
    """Node index triples ``(T, 3)``: three consecutive nodes along a grid line or diagonal."""
    index = np.arange(shape[0] * shape[1]).reshape(shape)
    lines = [
        (index[:-2], index[1:-1], index[2:]),
        (index[:, :-2], index[:, 1:-1], index[:, 2:]),
        (index[:-2, :-2], index[1:-1, 1:-1], index[2:, 2:]),
        (index[2:, :-2], index[1:-1, 1:-1], index[:-2, 2:]),
    ]
    return np.concatenate(
        [np.stack([a.ravel(), b.ravel(), c.ravel()], axis=-1) for a, b, c in lines]
    )


@dataclass(frozen=True)
class _Network:
    """Springs and bending triples of one grid, with what the relaxation needs of them."""

    edges: IntArray
    rest: FloatArray
    triples: IntArray
    stencil: FloatArray  # (T, 3): the bending residual is Σ_k stencil[t, k] p[triples[t, k]]


def _network(axes: tuple[FloatArray, FloatArray], metric: FloatArray, w: float) -> _Network:
    shape = (len(axes[0]), len(axes[1]))
    alpha = np.stack(np.meshgrid(*axes, indexing="ij"), axis=-1).reshape(-1, 2)
    edges = spring_network(shape, diagonals=True)
    rest = _rest_lengths(alpha, metric, edges)
    triples = _grid_lines(shape)
    before = _rest_lengths(alpha, metric, triples[:, :2])
    after = _rest_lengths(alpha, metric, triples[:, 1:])
    cell = np.multiply.outer(np.gradient(axes[0]), np.gradient(axes[1])).ravel()
    node = np.sqrt(np.sqrt(np.linalg.det(metric)) * cell)  # √(metric area) of each node
    scale = w * node[triples[:, 1]] / (0.5 * (before + after))
    stencil = scale[:, None] * np.stack(
        [1.0 / before, -1.0 / before - 1.0 / after, 1.0 / after], -1
    )
    return _Network(edges, rest, triples, stencil)


class _BandedHessian:
    """Gauss–Newton Hessian of the spring and bending residuals in LAPACK upper band storage."""

    def __init__(self, net: _Network, count: int) -> None:
        size = 3 * count
        xyz = np.arange(3)
        # bending: constant, the same for each of x, y, z
        t_rows = np.repeat(net.triples, 3, axis=1)  # (T, 9) node of row
        t_cols = np.tile(net.triples, 3)  # (T, 9) node of column
        t_vals = (net.stencil[:, :, None] * net.stencil[:, None, :]).reshape(-1, 9)
        rows = (3 * t_rows[:, :, None] + xyz).ravel()
        cols = (3 * t_cols[:, :, None] + xyz).ravel()
        vals = np.repeat(t_vals, 3, axis=1).ravel()
        # springs: the 6 × 6 block [[G, −G], [−G, G]] of G = g gᵀ per spring
        nodes = net.edges[:, [0, 0, 0, 1, 1, 1]]
        dof = 3 * nodes + np.tile(xyz, 2)  # (E, 6)
        s_rows = np.repeat(dof, 6, axis=1)
        s_cols = np.tile(dof, 6)
        self._spring_keep = (s_rows <= s_cols).ravel()
        s_rows, s_cols = s_rows.ravel()[self._spring_keep], s_cols.ravel()[self._spring_keep]
        keep = rows <= cols
        rows, cols, vals = rows[keep], cols[keep], vals[keep]
        self.upper = int(max(np.max(cols - rows), np.max(s_cols - s_rows)))
        self.size = size
        length = (self.upper + 1) * size
        self._bending = np.bincount(self._flat(rows, cols), vals, minlength=length)
        self._spring_index = self._flat(s_rows, s_cols)
        self._sign = np.kron(np.array([[1.0, -1.0], [-1.0, 1.0]]), np.ones((3, 3))).ravel()

    def _flat(self, rows: IntArray, cols: IntArray) -> IntArray:
        return np.asarray((self.upper + rows - cols) * self.size + cols)

    def matrix(self, unit: FloatArray) -> FloatArray:
        """Banded ``(upper + 1, 3N)`` Hessian given each spring's ``∂strain/∂p_b (E, 3)``."""
        block = np.tile((unit[:, :, None] * unit[:, None, :]), (1, 2, 2)).reshape(len(unit), 36)
        vals = (block * self._sign).ravel()[self._spring_keep]
        full = self._bending + np.bincount(self._spring_index, vals, minlength=self._bending.size)
        return np.asarray(full.reshape(self.upper + 1, self.size), dtype=float)


def _relax(
    start: FloatArray, net: _Network, tolerance: float, max_iterations: int
) -> tuple[FloatArray, bool, str, int]:
    """Levenberg–Marquardt on the spring and bending residuals from ``start (N, 3)``."""
    count = len(start)
    a, b = net.edges[:, 0], net.edges[:, 1]
    t0, t1, t2 = net.triples.T
    hessian = _BandedHessian(net, count)
    diag_row = hessian.upper

    def evaluate(p: FloatArray) -> tuple[float, FloatArray, FloatArray, FloatArray]:
        d = p[b] - p[a]
        length = np.linalg.norm(d, axis=1)
        strain = length / net.rest - 1.0
        c = net.stencil
        curve = c[:, 0:1] * p[t0] + c[:, 1:2] * p[t1] + c[:, 2:3] * p[t2]
        cost = 0.5 * (strain @ strain + np.sum(curve * curve))
        unit = d / (np.maximum(length, 1e-300) * net.rest)[:, None]
        return float(cost), strain, curve, unit

    def gradient(strain: FloatArray, curve: FloatArray, unit: FloatArray) -> FloatArray:
        g = np.zeros((count, 3))
        force = unit * strain[:, None]
        np.add.at(g, b, force)
        np.add.at(g, a, -force)
        for k, nodes in enumerate((t0, t1, t2)):
            np.add.at(g, nodes, net.stencil[:, k : k + 1] * curve)
        return g.ravel()

    x = start.ravel().copy()
    cost, strain, curve, unit = evaluate(start)
    damping, growth = 1e-3, 2.0
    for iteration in range(1, max_iterations + 1):
        h = hessian.matrix(unit)
        g = gradient(strain, curve, unit)
        scale = h[diag_row].copy()
        while True:
            damped = h.copy()
            damped[diag_row] += damping * scale
            try:
                step = solveh_banded(damped, -g, check_finite=False)
            except LinAlgError:
                step = None
            if step is not None:
                trial = x + step
                new = evaluate(trial.reshape(count, 3))
                predicted = 0.5 * (damping * (step * scale) @ step - g @ step)
                actual = cost - new[0]
                if predicted > 0 and actual > 0:
                    ratio = actual / predicted
                    damping *= max(1.0 / 3.0, 1.0 - (2.0 * ratio - 1.0) ** 3)
                    growth = 2.0
                    break
            damping *= growth
            growth *= 2.0
            if damping > 1e16:
                return x.reshape(count, 3), True, "no step lowers the cost (converged)", iteration
        x = trial
        cost, strain, curve, unit = new
        if actual <= tolerance * cost and predicted <= tolerance * cost:
            return (
                x.reshape(count, 3),
                True,
                "relative reduction of the cost below tolerance",
                iteration,
            )
        if np.linalg.norm(step) <= tolerance * (np.linalg.norm(x) + tolerance):
            return x.reshape(count, 3), True, "step below tolerance", iteration
    return x.reshape(count, 3), False, f"{max_iterations} iterations reached", max_iterations


def _mds_start(alpha: FloatArray, net: _Network) -> FloatArray:
    """Classical MDS ``(N, 3)`` of the spring graph's shortest-path distances."""
    count = len(alpha)
    graph = coo_matrix((net.rest, (net.edges[:, 0], net.edges[:, 1])), shape=(count, count))
    distance = shortest_path(graph.tocsr(), directed=False)
    square = distance**2
    centred = square - square.mean(axis=0) - square.mean(axis=1)[:, None] + square.mean()
    values, vectors = np.linalg.eigh(-0.5 * centred)
    values, vectors = values[::-1][:3], vectors[:, ::-1][:, :3]
    points = vectors * np.sqrt(np.maximum(values, 0.0))
    # break the mirror symmetry of a flat start, from which the relief could not grow
    centre = alpha.mean(axis=0)
    radius2 = np.sum(((alpha - centre) / (0.5 * np.ptp(alpha, axis=0))) ** 2, axis=1)
    span = float(np.max(np.ptp(points, axis=0)))
    points[:, 2] += 0.01 * span * (1.0 - radius2)
    return np.asarray(points)


def _levels(count: int) -> list[int]:
    """Node counts of one axis from the finest grid to the coarsest."""
    counts = [count]
    while counts[-1] > _COARSEST:
        counts.append((counts[-1] + 1) // 2)
    return counts


def _rotation_to_z(normal: FloatArray) -> FloatArray:
    """A rotation matrix taking the unit vector ``normal`` to +z."""
    z = np.array([0.0, 0.0, 1.0])
    axis = np.cross(normal, z)
    sin, cos = float(np.linalg.norm(axis)), float(normal @ z)
    if sin < 1e-12:
        return np.eye(3) if cos > 0 else np.diag([1.0, -1.0, -1.0])
    k = axis / sin
    cross = np.array([[0.0, -k[2], k[1]], [k[2], 0.0, -k[0]], [-k[1], k[0], 0.0]])
    return np.asarray(np.eye(3) + sin * cross + (1.0 - cos) * cross @ cross)


def _standard_pose(
    positions: FloatArray, axes: tuple[FloatArray, FloatArray], weights: FloatArray
) -> FloatArray:
    """Centre, turn and reflect a surface ``grid + (3,)`` into the module docstring's pose.

    ``weights`` (``shape=grid``) are the nodes' shares of the area, for the centre and for the
    moments that fix the reflection.
    """
    w = weights / weights.sum()
    p = positions - np.einsum("ij,ijk->k", w, positions)
    area = np.cross(p[1:, 1:] - p[:-1, :-1], p[:-1, 1:] - p[1:, :-1]).reshape(-1, 3).sum(axis=0)
    norm = float(np.linalg.norm(area))
    if norm > 0:
        p = p @ _rotation_to_z(area / norm).T
    along = (p[1:, :, :2] - p[:-1, :, :2]).reshape(-1, 2).sum(axis=0)
    turn = math.atan2(float(along[1]), float(along[0]))
    c, s = math.cos(turn), math.sin(turn)
    p = p @ np.array([[c, s, 0.0], [-s, c, 0.0], [0.0, 0.0, 1.0]]).T
    u, v = np.meshgrid(*(2.0 * (a - a[0]) / (a[-1] - a[0]) - 1.0 for a in axes), indexing="ij")
    z = p[..., 2]
    # centre above rim; else rising along α1; else rising along the (+α1, +α2) diagonal
    for pattern in (-(u**2 + v**2), u**2 - v**2, u * v):
        pattern = pattern - np.sum(w * pattern)
        moment = float(np.sum(w * z * pattern))
        if abs(moment) > 1e-6 * float(np.sqrt(np.sum(w * z**2) * np.sum(w * pattern**2))):
            if moment < 0:
                p[..., 2] = -z
            break
    return np.asarray(p)


def metric_surface(
    axes: Sequence[ArrayLike],
    metric: ArrayLike,
    *,
    bending: float = BENDING,
    tolerance: float = 1e-10,
    max_iterations: int = 500,
) -> MetricSurface:
    """Relax the shape grid into a surface in ℝ³ whose distances are the metric's (fig. 4.12b).

    Parameters
    ----------
    axes : sequence of two array_like
        Strictly increasing grid axes ``α1``, ``α2`` ('ij' indexing), at least 3 points each.
    metric : array_like, shape=grid + (2, 2)
        Symmetric positive-definite metric at the nodes (e.g. ``connection.metric(mesh)`` of the
        mesh of :func:`~geomotion.locomotion.shape_grid`).
    bending : float
        Weight ``w > 0`` of the bending term (module docstring).
    tolerance : float
        Relative reduction of the cost, and relative step, at which a relaxation stops.
    max_iterations : int
        Levenberg–Marquardt iterations allowed on each grid.

    Returns
    -------
    MetricSurface
        Node positions in metric length units, in the standard pose of the module docstring.

    Raises
    ------
    InvalidParameterError
        For axes or a metric of the wrong shape, non-finite, non-symmetric or not positive
        definite values, or a non-positive ``bending``, ``tolerance`` or ``max_iterations``.
    """
    (a0, a1), m = check_grid_metric(axes, metric, "a metric surface")
    if not (math.isfinite(bending) and bending > 0):
        raise InvalidParameterError(f"bending must be > 0, got {bending}")
    if not (math.isfinite(tolerance) and 0 < tolerance < 1):
        raise InvalidParameterError(f"tolerance must be in (0, 1), got {tolerance}")
    if max_iterations < 1:
        raise InvalidParameterError(f"max_iterations must be ≥ 1, got {max_iterations}")
    levels0, levels1 = _levels(len(a0)), _levels(len(a1))
    depth = max(len(levels0), len(levels1))
    levels0 += [levels0[-1]] * (depth - len(levels0))
    levels1 += [levels1[-1]] * (depth - len(levels1))
    positions: FloatArray | None = None
    previous: tuple[FloatArray, FloatArray] | None = None
    iterations, success, message = 0, False, ""
    for c0, c1 in reversed(list(zip(levels0, levels1, strict=True))):
        i0 = np.round(np.linspace(0, len(a0) - 1, c0)).astype(int)
        i1 = np.round(np.linspace(0, len(a1) - 1, c1)).astype(int)
        level_axes = (a0[i0], a1[i1])
        alpha = np.stack(np.meshgrid(*level_axes, indexing="ij"), axis=-1).reshape(-1, 2)
        level_metric = m[np.ix_(i0, i1)].reshape(-1, 2, 2)
        net = _network(level_axes, level_metric, bending)
        if positions is None or previous is None:
            start = _mds_start(alpha, net)
        else:
            spline = make_interp_spline(previous[0], positions, k=min(3, len(previous[0]) - 1))
            along0 = np.moveaxis(spline(level_axes[0]), 1, 0)  # (previous c1, c0, 3)
            spline = make_interp_spline(previous[1], along0, k=min(3, len(previous[1]) - 1))
            start = np.moveaxis(spline(level_axes[1]), 0, 1).reshape(-1, 3)
        relaxed, success, message, used = _relax(start, net, tolerance, max_iterations)
        log.debug("metric surface on %d × %d nodes: %d iterations, %s", c0, c1, used, message)
        iterations += used
        positions = relaxed.reshape(c0, c1, 3)
        previous = level_axes
    assert positions is not None
    alpha = np.stack(np.meshgrid(a0, a1, indexing="ij"), axis=-1).reshape(-1, 2)
    edges = spring_network((len(a0), len(a1)), diagonals=True)
    rest = _rest_lengths(alpha, m.reshape(-1, 2, 2), edges)
    flat = np.column_stack([alpha, np.zeros(len(alpha))])
    share = np.multiply.outer(np.gradient(a0), np.gradient(a1)) * np.sqrt(np.linalg.det(m))
    return MetricSurface(
        axes=(a0, a1),
        metric=m,
        positions=_standard_pose(positions, (a0, a1), share),
        distortion=_distortion(positions.reshape(-1, 3), edges, rest),
        flat_distortion=_distortion(flat, edges, rest),
        bending=float(bending),
        success=success,
        message=message,
        iterations=iterations,
    )
