"""The local connection A(r) and the reduced shape-space metric of a locomotor.

From the Pfaffian 𝓜 (:mod:`geomotion.mechanics.locomotor`): ``A = 𝓜_gg⁻¹ 𝓜_gr`` so that the body
velocity is ``ξ = −A ṙ`` (eqs. 4.1, 4.3, A.8), and the metric ``M = 𝓜_rr − 𝓜_grᵀ A`` (eq. 4.7).
Their exact derivatives follow from ∂𝓜:

    ∂_k A = 𝓜_gg⁻¹ (∂_k 𝓜_gr − ∂_k 𝓜_gg A),
    ∂_k M = ∂_k 𝓜_rr − ∂_k 𝓜_grᵀ A − 𝓜_grᵀ ∂_k A.

A connection is also a :class:`~geomotion.geometry.MetricField` of its reduced metric, so the
geometry layer (geodesics, Christoffel symbols, ellipse fields) applies to shape space unchanged.
Fields with no closed form (the coupled fluid, a minimum-perturbation frame, empirical data) are
:class:`TabulatedConnection` s: cubic tensor-product splines of grid values, differentiated
analytically.
"""

from __future__ import annotations

from collections.abc import Iterator, Sequence
from contextlib import contextmanager
from dataclasses import dataclass
from typing import TYPE_CHECKING, Any, Protocol, runtime_checkable

import numpy as np
from numpy.typing import ArrayLike

from geomotion._typing import FloatArray
from geomotion.errors import InvalidParameterError, SingularConfigurationError
from geomotion.mechanics.locomotor import Locomotor

if TYPE_CHECKING:  # SciPy's splines load with the first table
    from scipy.interpolate import NdBSpline

__all__ = [
    "CHUNK_POINTS",
    "Connection",
    "ConnectionValues",
    "FrameChange",
    "LocalConnection",
    "TABLE_MARGIN",
    "TabulatedConnection",
    "approximation_errors",
    "connection_from_pfaffian",
    "shape_grid",
]

#: shapes per chunk of :meth:`LocalConnection.values` (Pfaffian and connection in one pass)
CHUNK_POINTS = 2048


@dataclass(frozen=True)
class ConnectionValues:
    """A, its derivative, the metric and its derivative at a batch of shapes.

    Attributes
    ----------
    connection : ndarray, shape=(..., 3, n)
        Rows x, y, θ; ``ξ = −A ṙ``.
    connection_derivative : ndarray, shape=(..., 3, n, n)
        ``[..., c, i, k] = ∂A^c_i/∂r_k``.
    metric : ndarray, shape=(..., n, n)
    metric_derivative : ndarray, shape=(..., n, n, n)
        ``[..., i, j, k] = ∂M_ij/∂r_k``.
    """

    connection: FloatArray
    connection_derivative: FloatArray
    metric: FloatArray
    metric_derivative: FloatArray


@runtime_checkable
class Connection(Protocol):
    """What locomotion algorithms need of a system: A, M and their derivatives on shape space."""

    name: str
    frame: str
    kind: str
    shape_labels: tuple[str, ...]
    shape_range: tuple[float, float]
    #: how a derived body frame sits in the model's own frame (``None`` for the model's own)
    frame_change: FrameChange | None

    @property
    def dim(self) -> int:
        """Number of shape variables."""
        ...

    def values(self, r: ArrayLike) -> ConnectionValues:
        """A, ∂A, M and ∂M at a batch of shapes.

        Parameters
        ----------
        r : array_like, shape=(..., n)
            Shapes (rad, or rad/m for serpenoid amplitudes).

        Returns
        -------
        ConnectionValues
            ``A (..., 3, n)``, ``∂A (..., 3, n, n)``, ``M (..., n, n)``, ``∂M (..., n, n, n)``.
        """
        ...

    def metric(self, q: ArrayLike) -> FloatArray:
        """The reduced metric.

        Parameters
        ----------
        q : array_like, shape=(..., n)
            Shapes.

        Returns
        -------
        ndarray, shape=(..., n, n)
            ``M(r)`` (eq. 4.7): kg·m² per rad² (inertia) or W·s per rad² (power).
        """
        ...

    def metric_derivative(self, q: ArrayLike) -> FloatArray:
        """The reduced metric's derivative.

        Parameters
        ----------
        q : array_like, shape=(..., n)
            Shapes.

        Returns
        -------
        ndarray, shape=(..., n, n, n)
            ``[..., i, j, k] = ∂M_ij/∂r_k``.
        """
        ...


def connection_from_pfaffian(m: FloatArray, dm: FloatArray) -> ConnectionValues:
    """A, ∂A, M and ∂M from the Pfaffian (module docstring; eqs. 4.3, 4.7, A.8).

    Parameters
    ----------
    m : ndarray, shape=(..., 3+n, 3+n)
        The Pfaffian ``𝓜``.
    dm : ndarray, shape=(..., 3+n, 3+n, n)
        ``∂𝓜/∂r_k`` in the last axis.

    Returns
    -------
    ConnectionValues
        Raises :class:`SingularConfigurationError` where ``𝓜_gg`` is singular. ``𝓜_gg⁻¹`` is
        its closed-form adjugate over its determinant, evaluated with the batch axis last.
    """
    size = m.shape[-1]  # batch axis last below (a view when the Pfaffian was computed that way)
    mm = np.reshape(m, (-1, size, size)).transpose(1, 2, 0)
    dd = np.reshape(dm, (-1, size, size, size - 3)).transpose(1, 2, 3, 0)
    out = _columns_out(size - 3, mm.shape[-1])
    _connection_columns(mm, dd, out)
    return _values_view(out, m.shape[:-2])


def _columns_out(n: int, count: int) -> tuple[FloatArray, ...]:
    return tuple(np.empty(shape + (count,)) for shape in ((3, n), (3, n, n), (n, n), (n, n, n)))


def _values_view(out: tuple[FloatArray, ...], batch: tuple[int, ...]) -> ConnectionValues:
    """:class:`ConnectionValues` viewing batch-last storage with the batch axes first."""
    views = (x.transpose((x.ndim - 1, *range(x.ndim - 1))) for x in out)
    return ConnectionValues(*(v.reshape(batch + v.shape[1:]) for v in views))


def _connection_columns(mm: FloatArray, dd: FloatArray, out: tuple[FloatArray, ...]) -> None:
    """A, ∂A, M, ∂M from ``𝓜 (s, s, N)`` and ``∂𝓜 (s, s, n, N)`` into ``out``, batch axis last."""
    if not np.isfinite(mm).all():
        raise SingularConfigurationError("the model is not defined at this shape (non-finite)")
    a, da, metric, dmetric = out
    inverse = _inverse_3x3(mm[:3, :3])
    mgr, mrr = mm[:3, 3:], mm[3:, 3:]
    dmgg, dmgr, dmrr = dd[:3, :3], dd[:3, 3:], dd[3:, 3:]  # (…, k, N)
    np.einsum("cdn,din->cin", inverse, mgr, out=a)
    rhs = dmgr - np.einsum("cdkn,din->cikn", dmgg, a)  # (3, i, k, N)
    np.einsum("cdn,dikn->cikn", inverse, rhs, out=da)
    full = mrr - np.einsum("cin,cjn->ijn", mgr, a)
    np.multiply(full + full.swapaxes(0, 1), 0.5, out=metric)
    full = dmrr - np.einsum("cikn,cjn->ijkn", dmgr, a) - np.einsum("cin,cjkn->ijkn", mgr, da)
    np.multiply(full + full.swapaxes(0, 1), 0.5, out=dmetric)


def _inverse_3x3(g: FloatArray) -> FloatArray:
    """Closed-form inverse of ``g (3, 3, N)`` (adjugate over determinant); raises where singular."""
    i1, i2 = [1, 2, 0], [2, 0, 1]
    rows1, rows2 = g[i1], g[i2]
    cofactor = rows1[:, i1] * rows2[:, i2] - rows1[:, i2] * rows2[:, i1]
    det = g[0, 0] * cofactor[0, 0] + g[0, 1] * cofactor[0, 1] + g[0, 2] * cofactor[0, 2]
    scale = np.abs(g[0, 0] * g[1, 1] * g[2, 2])
    if not (np.abs(det) > 1e-12 * np.maximum(scale, 1e-300)).all():
        raise SingularConfigurationError(
            "the locked inertia (or drag) of the body frame is singular at this shape"
        )
    return cofactor.swapaxes(0, 1) / det


class LocalConnection:
    """The connection of a :class:`~geomotion.mechanics.locomotor.Locomotor`, from its Pfaffian."""

    def __init__(self, locomotor: Locomotor) -> None:
        self.locomotor = locomotor
        self.name = locomotor.name
        self.frame = locomotor.frame
        self.kind = locomotor.kind
        self.shape_labels = locomotor.shape_labels
        self.shape_range = locomotor.shape_range
        self.frame_change: FrameChange | None = None

    @property
    def dim(self) -> int:
        """Number of shape variables."""
        return self.locomotor.shape_dim

    def values(self, r: ArrayLike) -> ConnectionValues:
        """A, ∂A, M and ∂M at a batch of shapes, exact (from the Pfaffian).

        Parameters
        ----------
        r : array_like, shape=(..., n)
            Shapes (rad, or rad/m for serpenoid amplitudes).

        Returns
        -------
        ConnectionValues
            ``A (..., 3, n)``, ``∂A (..., 3, n, n)``, ``M (..., n, n)``, ``∂M (..., n, n, n)``.
        """
        pts = self.locomotor.points(r)
        self.locomotor.check_shape(pts)
        flat = pts.reshape(-1, self.dim)
        out = _columns_out(self.dim, flat.shape[0])
        for lo in range(0, flat.shape[0], CHUNK_POINTS):  # chunks keep the temporaries in cache
            part = slice(lo, lo + CHUNK_POINTS)
            m, dm = self.locomotor.pfaffian(flat[part])
            mm, dd = m.transpose(1, 2, 0), dm.transpose(1, 2, 3, 0)  # views when batch-last
            _connection_columns(mm, dd, tuple(x[..., part] for x in out))
        return _values_view(out, pts.shape[:-1])

    def metric(self, q: ArrayLike) -> FloatArray:
        """The reduced metric, exact (from the Pfaffian).

        Parameters
        ----------
        q : array_like, shape=(..., n)
            Shapes.

        Returns
        -------
        ndarray, shape=(..., n, n)
            ``M(r)`` (eq. 4.7): kg·m² per rad² (inertia) or W·s per rad² (power).
        """
        return self.values(q).metric

    def metric_derivative(self, q: ArrayLike) -> FloatArray:
        """The reduced metric's derivative, exact (from the Pfaffian).

        Parameters
        ----------
        q : array_like, shape=(..., n)
            Shapes.

        Returns
        -------
        ndarray, shape=(..., n, n, n)
            ``[..., i, j, k] = ∂M_ij/∂r_k``.
        """
        return self.values(q).metric_derivative


def shape_grid(
    axes_range: Sequence[tuple[float, float]], count: int | Sequence[int]
) -> tuple[tuple[FloatArray, ...], FloatArray]:
    """Uniform axes and the ``'ij'`` mesh of a box in shape space.

    Parameters
    ----------
    axes_range : sequence of (float, float)
        ``(lo, hi)`` per shape variable.
    count : int or sequence of int
        Points per axis (≥ 2).

    Returns
    -------
    axes : tuple of ndarray, each shape=(k_i,)
    mesh : ndarray, shape=(k_1, ..., k_n, n)
    """
    counts = (
        [int(count)] * len(axes_range)
        if isinstance(count, int | np.integer)
        else [int(c) for c in count]
    )
    if any(c < 2 for c in counts):
        raise InvalidParameterError(f"a grid needs at least 2 points per axis, got {counts}")
    axes = []
    for (lo, hi), c in zip(axes_range, counts, strict=True):
        if not (np.isfinite(lo) and np.isfinite(hi)) or hi <= lo:
            raise InvalidParameterError(f"grid range must have lo < hi, got {lo}, {hi}")
        axes.append(np.linspace(lo, hi, c))
    mesh = np.stack(np.meshgrid(*axes, indexing="ij"), axis=-1)
    return tuple(axes), mesh


def _tensor_spline(axes: Sequence[FloatArray], values: FloatArray, degree: int = 3) -> NdBSpline:
    """Interpolating tensor-product spline of ``values (grid..., ...)`` (cubic by default)."""
    from scipy.interpolate import NdBSpline, make_interp_spline  # on first use (start-up)

    coef = values
    knots = []
    for axis, x in enumerate(axes):
        spline = make_interp_spline(x, np.moveaxis(coef, axis, 0), k=degree)
        coef = np.moveaxis(spline.c, 0, axis)
        knots.append(spline.t)
    return NdBSpline(tuple(knots), coef, degree, extrapolate=True)


@dataclass(frozen=True)
class FrameChange:
    """How a derived body frame (minimum perturbation) sits in the model's own frame.

    A connection built in a derived frame keeps this record so that displacements can be
    integrated in the model's own (exact) frame and conjugated into the derived one:
    ``g' = h(r₀)⁻¹ g h(r₀)`` for a closed gait starting at ``r₀``.

    Attributes
    ----------
    base : Connection
        The connection in the model's own frame (``base.frame`` names it).
    shift : FrameShift
        The frame shift found on the grid
        (:class:`~geomotion.locomotion.min_perturbation.FrameShift`).
    pose : NdBSpline
        Quintic interpolant of the derived frame's pose ``h(r) = (x, y, θ)`` (m, m, rad) relative
        to the base frame, on the shift's grid.
    """

    base: Any
    shift: Any
    pose: NdBSpline

    @property
    def base_frame(self) -> str:
        """Name of the model's own body frame."""
        return str(self.base.frame)

    def pose_at(self, r: ArrayLike) -> FloatArray:
        """Pose ``h(r)`` of the derived frame in the base frame.

        Parameters
        ----------
        r : array_like, shape=(..., n)
            Shapes (rad, or rad/m for serpenoids).

        Returns
        -------
        ndarray, shape=(..., 3)
            ``(x, y, θ)`` in m, m, rad.
        """
        pts = np.asarray(r, dtype=float)
        flat = pts.reshape(-1, pts.shape[-1])
        out = np.asarray(self.pose(flat))
        return out.reshape(pts.shape[:-1] + out.shape[1:])

    def pose_derivatives(self, r: ArrayLike) -> tuple[FloatArray, FloatArray, FloatArray]:
        """The pose spline and its own first and second derivatives.

        Parameters
        ----------
        r : array_like, shape=(..., n)
            Shapes.

        Returns
        -------
        pose : ndarray, shape=(..., 3)
            ``h(r) = (x, y, θ)`` (m, m, rad).
        jacobian : ndarray, shape=(..., 3, n)
            ``∂h/∂r_i``.
        hessian : ndarray, shape=(..., 3, n, n)
            ``∂²h/∂r_i∂r_k`` (symmetric in ``i, k``).
        """
        pts = np.asarray(r, dtype=float)
        n = pts.shape[-1]
        flat = pts.reshape(-1, n)
        eye = np.eye(n, dtype=int)
        pose = np.asarray(self.pose(flat))
        jac = np.stack([self.pose(flat, nu=tuple(eye[i])) for i in range(n)], axis=-1)
        hess = np.empty(jac.shape + (n,))
        for i in range(n):
            for k in range(i, n):
                hess[..., i, k] = hess[..., k, i] = self.pose(flat, nu=tuple(eye[i] + eye[k]))
        lead = pts.shape[:-1]
        return pose.reshape(lead + (3,)), jac.reshape(lead + (3, n)), hess.reshape(lead + (3, n, n))


#: how far beyond its box a table is still read (by its splines' end pieces), in grid cells: an
#: optimum pressed on the box may bulge out between the optimizer's constraint nodes by a little
TABLE_MARGIN = 0.01


class TabulatedConnection:
    """A connection and metric given on a uniform shape grid, cubic-spline interpolated.

    Derivatives are those of the interpolant (exact for it, approximate for the model it
    samples). Points more than :data:`TABLE_MARGIN` of a cell outside the grid raise
    :class:`InvalidParameterError`.

    Parameters
    ----------
    axes : sequence of array_like, each shape=(k_i,)
        Uniform grid axes of the ``n`` shape variables (k_i ≥ 4).
    connection : array_like, shape=(k_1, ..., k_n, 3, n)
        A on the grid (rows x, y, θ; ``ξ = −A ṙ``).
    metric : array_like, shape=(k_1, ..., k_n, n, n)
        Reduced metric on the grid.
    name, frame, kind : str
        System name, body-frame name, ``"inertial"`` or ``"viscous"``.
    shape_labels : sequence of str
        Labels of the shape variables.
    provenance : dict, optional
        Descriptive metadata (how the table was made: tabulation grid, empirical fit summary);
        read by people and reports, never by algorithms.
    frame_change : FrameChange, optional
        Set when the table is a derived frame of another connection.
    """

    def __init__(
        self,
        axes: Sequence[ArrayLike],
        connection: ArrayLike,
        metric: ArrayLike,
        *,
        name: str,
        frame: str,
        kind: str,
        shape_labels: Sequence[str],
        provenance: dict[str, Any] | None = None,
        frame_change: FrameChange | None = None,
    ) -> None:
        self.axes = tuple(np.asarray(a, dtype=float) for a in axes)
        n = len(self.axes)
        a = np.asarray(connection, dtype=float)
        m = np.asarray(metric, dtype=float)
        grid = tuple(len(x) for x in self.axes)
        if any(c < 4 for c in grid):
            raise InvalidParameterError("a tabulated connection needs ≥ 4 points per axis")
        if a.shape != grid + (3, n) or m.shape != grid + (n, n):
            raise InvalidParameterError(
                f"tabulated connection must be {grid + (3, n)} and metric {grid + (n, n)}, "
                f"got {a.shape} and {m.shape}"
            )
        if not (np.all(np.isfinite(a)) and np.all(np.isfinite(m))):
            raise InvalidParameterError("tabulated connection and metric must be finite")
        self.name = name
        self.frame = frame
        self.kind = kind
        self.shape_labels = tuple(shape_labels)
        lows = [float(x[0]) for x in self.axes]
        highs = [float(x[-1]) for x in self.axes]
        self.shape_range = (max(lows), min(highs))
        self.grid_connection = a
        self.grid_metric = m
        self.provenance = dict(provenance or {})
        self.frame_change = frame_change
        self._a = _tensor_spline(self.axes, a)
        self._m = _tensor_spline(self.axes, m)
        self._extrapolate = 0

    @property
    def dim(self) -> int:
        """Number of shape variables."""
        return len(self.axes)

    @contextmanager
    def extrapolating(self) -> Iterator[None]:
        """Within this block, shapes outside the table are read from its splines' end pieces.

        For an optimizer's infeasible iterates only: a smooth continuation keeps its gradients
        meaningful; results are never reported there.

        Yields
        ------
        None
        """
        self._extrapolate += 1
        try:
            yield
        finally:
            self._extrapolate -= 1

    def _check(self, r: ArrayLike) -> FloatArray:
        pts = np.asarray(r, dtype=float)
        if pts.ndim == 0 or pts.shape[-1] != self.dim:
            raise InvalidParameterError(f"shape must have {self.dim} entries, got {pts.shape}")
        if not np.all(np.isfinite(pts)):
            raise InvalidParameterError("shape values must be finite")
        if self._extrapolate:
            return pts
        slack = [TABLE_MARGIN * (x[1] - x[0]) for x in self.axes]
        for k, x in enumerate(self.axes):
            if np.any(pts[..., k] < x[0] - slack[k]) or np.any(pts[..., k] > x[-1] + slack[k]):
                raise InvalidParameterError(
                    f"shape {self.shape_labels[k]} outside the tabulated range "
                    f"[{x[0]:g}, {x[-1]:g}] of {self.name}"
                )
        return pts

    def _eval(self, spline: NdBSpline, pts: FloatArray, nu: Sequence[int] | None = None) -> Any:
        flat = pts.reshape(-1, self.dim)
        out = spline(flat) if nu is None else spline(flat, nu=tuple(nu))
        return out.reshape(pts.shape[:-1] + out.shape[1:])

    def values(self, r: ArrayLike) -> ConnectionValues:
        """A, ∂A, M and ∂M at a batch of shapes of the interpolant.

        Parameters
        ----------
        r : array_like, shape=(..., n)
            Shapes (rad, or rad/m for serpenoid amplitudes).

        Returns
        -------
        ConnectionValues
            ``A (..., 3, n)``, ``∂A (..., 3, n, n)``, ``M (..., n, n)``, ``∂M (..., n, n, n)``.
        """
        pts = self._check(r)
        eye = np.eye(self.dim, dtype=int)
        a = self._eval(self._a, pts)
        m = self._eval(self._m, pts)
        da = np.stack([self._eval(self._a, pts, eye[k]) for k in range(self.dim)], axis=-1)
        dm = np.stack([self._eval(self._m, pts, eye[k]) for k in range(self.dim)], axis=-1)
        m = 0.5 * (m + np.swapaxes(m, -1, -2))
        dm = 0.5 * (dm + np.swapaxes(dm, -2, -3))
        return ConnectionValues(a, da, m, dm)

    def metric(self, q: ArrayLike) -> FloatArray:
        """The reduced metric of the interpolant.

        Parameters
        ----------
        q : array_like, shape=(..., n)
            Shapes.

        Returns
        -------
        ndarray, shape=(..., n, n)
            ``M(r)`` (eq. 4.7): kg·m² per rad² (inertia) or W·s per rad² (power).
        """
        return np.asarray(self._eval(self._m, self._check(q)))

    def metric_derivative(self, q: ArrayLike) -> FloatArray:
        """The reduced metric's derivative of the interpolant.

        Parameters
        ----------
        q : array_like, shape=(..., n)
            Shapes.

        Returns
        -------
        ndarray, shape=(..., n, n, n)
            ``[..., i, j, k] = ∂M_ij/∂r_k``.
        """
        return self.values(q).metric_derivative


def approximation_errors(connection: Any) -> dict[str, float]:
    """The stated errors of a connection's approximations, for a result's JSON.

    Parameters
    ----------
    connection : Connection
        Any connection; derived frames and tables record how they were made in ``provenance``.

    Returns
    -------
    dict
        ``frame_pose_error_translation`` (m) and ``frame_pose_error_rotation`` (rad) for a
        derived frame (its estimated distance from the continuum minimum-perturbation frame),
        ``connection_interpolation_error`` (relative) for a tabulated model (its spline against
        the model between the nodes); empty for a closed-form connection in its own frame.
    """
    out: dict[str, float] = {}
    made = getattr(connection, "provenance", {}).get("frame", {})
    for key in ("pose_error_translation", "pose_error_rotation"):
        if key in made:
            out[f"frame_{key}"] = float(made[key])
    base = getattr(connection, "base", connection)
    table = getattr(base, "provenance", {}).get("tabulated", {})
    if table.get("interpolation_error") is not None:
        out["connection_interpolation_error"] = float(table["interpolation_error"])
    return out
