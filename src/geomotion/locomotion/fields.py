"""Shape-space fields of a locomotion model as results: values at one shape, grids, surfaces.

These are the front doors of ``geomotion connection`` and ``geomotion field``: each evaluates a
:class:`~geomotion.locomotion.models.LocomotionModel`'s connection and returns a frozen result
with ``success``, ``message``, ``to_dict()`` (the command's ``--json``) and ``summary()`` (its
text). The figures of :mod:`geomotion.plots.locomotion` draw these results.

* :func:`connection_at`: A, ∂A, the reduced metric and the constraint curvature at one shape
  (eqs. 4.3–4.7, A.2, A.8);
* :func:`shape_field`: the connection's row ``A^c``, the curvature ``D_c`` or the metric on a
  uniform grid;
* :func:`metric_surface_field`: the metric relaxed into a surface in ℝ³ (fig. 4.12b).
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any, ClassVar

import numpy as np
from numpy.typing import ArrayLike

from geomotion._typing import FloatArray
from geomotion.blas import small_matrix_kernel
from geomotion.errors import InvalidParameterError
from geomotion.locomotion._arguments import checked_array, checked_model, checked_span
from geomotion.locomotion._limits import check_grid_nodes
from geomotion.locomotion.connection import ConnectionValues, shape_grid
from geomotion.locomotion.curvature import constraint_curvature, shape_pairs
from geomotion.locomotion.defaults import FIELD_GRID  # re-exported
from geomotion.locomotion.embedding import MetricSurface, metric_surface
from geomotion.locomotion.models import LocomotionModel
from geomotion.results import ClosedForm, require_finite
from geomotion.serialization import jsonable
from geomotion.validation import whole_number

__all__ = [
    "CONNECTION_FIELD_SIGN",
    "COMPONENTS",
    "FIELD_GRID",
    "FIELD_KINDS",
    "ConnectionAtShape",
    "MetricSurfaceField",
    "ShapeField",
    "cartographic_chart",
    "connection_at",
    "metric_surface_field",
    "shape_field",
]

#: row of ``A`` (and of ``D``) for each body-velocity component
COMPONENTS: dict[str, int] = {"x": 0, "y": 1, "theta": 2}
#: what :func:`shape_field` evaluates
FIELD_KINDS = ("connection", "ccf", "metric")
#: ellipses per axis drawn for a metric field: 7 × 7 from a 21-point grid, else 5 × 5
_LATTICE_FINE, _LATTICE_COARSE, _LATTICE_GRID = 7, 5, 21
#: most ellipses per axis a caller may ask for
_LATTICE_MAX = 200


def _ccf_dict(values: ConnectionValues) -> dict[str, Any]:
    """Constraint curvature at one shape: scalars for two shape variables, else per pair."""
    ccf = constraint_curvature(values)
    n = values.connection.shape[-1]
    if n == 2:
        return {c: float(ccf[k, 0]) for k, c in enumerate(COMPONENTS)}
    out: dict[str, Any] = {c: ccf[k].tolist() for k, c in enumerate(COMPONENTS)}
    out["pairs"] = [list(p) for p in shape_pairs(n)]
    return out


#: ``field --kind connection``'s ``sign``: its ``values`` are the row of ``+A`` (``ξ = −A ṙ``)
CONNECTION_FIELD_SIGN = "+A"


@dataclass(frozen=True)
class ConnectionAtShape(ClosedForm):
    """The local connection, its derivative, the metric and the curvature at one shape.

    Attributes
    ----------
    system, frame, kind, metric_name : str
        Model name, body frame, ``inertial``/``viscous``, ``inertia``/``power``.
    shape : ndarray, shape=(n,)
        The shape (rad, or rad/m for serpenoids).
    values : ConnectionValues
        ``A (3, n)``, ``∂A (3, n, n)``, ``M (n, n)``, ``∂M (n, n, n)`` (eqs. 4.3, 4.7, A.8).
    ccf : dict
        Constraint curvature ``D_x, D_y, D_θ`` (eqs. 4.4–4.5, A.2): scalars for ``n = 2``,
        else one value per shape pair with the pairs listed.
    parameters : dict
        The model's parameters (SI).
    """

    system: str
    frame: str
    kind: str
    metric_name: str
    shape: FloatArray
    values: ConnectionValues
    ccf: dict[str, Any]
    parameters: dict[str, Any]

    _how: ClassVar[str] = "A = 𝓜_gg⁻¹ 𝓜_gr and M = 𝓜_rr − 𝓜_grᵀ A from the Pfaffian (eqs. 4.3, 4.7)"

    def to_dict(self) -> dict[str, Any]:
        """The ``connection --json`` document.

        Returns
        -------
        dict
            ``system``, ``frame``, ``kind``, ``metric_name``, ``shape``, ``A``, ``dA``,
            ``metric``, ``ccf``, ``parameters``.
        """
        return {
            "system": self.system,
            "frame": self.frame,
            "kind": self.kind,
            "metric_name": self.metric_name,
            "shape": jsonable(self.shape),
            "A": jsonable(self.values.connection),
            "dA": jsonable(self.values.connection_derivative),
            "metric": jsonable(self.values.metric),
            "ccf": self.ccf,
            "parameters": self.parameters,
        }

    def summary(self) -> str:
        """The text ``geomotion connection`` prints.

        Returns
        -------
        str
        """
        lines = [f"{self.system} at shape {self.shape.tolist()} (frame {self.frame}, ξ = −A ṙ)"]
        for label, row in zip(("x", "y", "θ"), self.values.connection, strict=True):
            lines.append(f"  A_{label} = " + "  ".join(f"{v: .6g}" for v in row))
        metric = np.array2string(self.values.metric, precision=6)
        lines.append(f"  {self.metric_name} metric = {metric}")
        ccf = self.ccf
        lines.append(f"  CCF  x {ccf['x']}  y {ccf['y']}  θ {ccf['theta']}")
        return "\n".join(lines)


def connection_at(model: LocomotionModel, shape: ArrayLike) -> ConnectionAtShape:
    """Connection, metric and constraint curvature of ``model`` at one shape.

    Parameters
    ----------
    model : LocomotionModel
        Body and connection (:func:`~geomotion.locomotion.models.locomotion_model`).
    shape : array_like, shape=(n,)
        The shape, rad (rad/m for serpenoid curvature amplitudes).

    Returns
    -------
    ConnectionAtShape
    """
    model = checked_model(model)
    conn = model.connection
    point = checked_array(shape, "shape").ravel()
    if point.size != conn.dim:
        raise InvalidParameterError(
            f"{conn.name} has {conn.dim} shape variables; --shape gave {point.size}"
        )
    values = conn.values(point)
    result = ConnectionAtShape(
        system=conn.name,
        frame=conn.frame,
        kind=conn.kind,
        metric_name=model.body.metric_name,
        shape=point,
        values=values,
        ccf=_ccf_dict(values),
        parameters=model.body.parameters(),
    )
    return require_finite(result, "the connection")


@dataclass(frozen=True)
class ShapeField(ClosedForm):
    """One field on a uniform grid over shape space (``geomotion field``).

    Attributes
    ----------
    system, frame, kind, component, metric_name : str
        Model, body frame, ``connection``/``ccf``/``metric``, ``x``/``y``/``theta`` (not used
        by ``metric``), ``inertia``/``power``.
    shape_range : (float, float)
        Range of every shape variable (rad or rad/m).
    axes : tuple of ndarray, each shape=(k,)
        Grid axes.
    values : ndarray
        ``connection``: the row ``A^c``, shape ``grid + (n,)``; ``ccf``: ``D_c``, shape
        ``grid`` for two shape variables, else ``grid + (pairs,)``; ``metric``: shape
        ``grid + (n, n)``.
    grid_values : ConnectionValues
        Everything on the grid (what the figures draw from; :attr:`curvature` derives ``D``).
    lattice : ndarray, shape=(m, n), or None
        Metric fields only: cell centres of the coarse lattice where ellipses are drawn.
    lattice_metric : ndarray, shape=(m, n, n), or None
        The metric there.
    shape_labels : tuple of str
        Labels of the shape variables.
    medium_kind : str
        ``inertial`` or ``viscous`` (the connection's kind).
    plot : str or None
        Figure path, when the caller drew one.
    """

    system: str
    frame: str
    kind: str
    component: str
    metric_name: str
    shape_range: tuple[float, float]
    axes: tuple[FloatArray, ...]
    values: FloatArray
    grid_values: ConnectionValues = field(repr=False)
    lattice: FloatArray | None = None
    lattice_metric: FloatArray | None = None
    shape_labels: tuple[str, ...] = ("α1", "α2")
    medium_kind: str = ""
    plot: str | None = None

    @property
    def message(self) -> str:
        """How the field was obtained.

        Returns
        -------
        str
        """
        return f"{self.kind} evaluated on a {'×'.join(str(a.size) for a in self.axes)} grid"

    @property
    def curvature(self) -> FloatArray:
        """Constraint curvature of every component on the grid (eqs. 4.4–4.5, A.2).

        Returns
        -------
        ndarray, shape=grid + (3, pairs)
            ``D_x, D_y, D_θ`` for each shape pair (one pair for two shape variables).
        """
        return constraint_curvature(self.grid_values)

    @property
    def lattice_spacing(self) -> float:
        """Spacing of the ellipse lattice (metric fields), shape units.

        Returns
        -------
        float
            ``nan`` where there is no lattice.
        """
        if self.lattice is None:
            return float("nan")
        count = round(np.sqrt(self.lattice.shape[0]))
        return float((self.shape_range[1] - self.shape_range[0]) / count)

    def to_dict(self) -> dict[str, Any]:
        """The ``field --json`` document.

        Returns
        -------
        dict
            ``system``, ``frame``, ``kind``, ``component`` (None for the metric),
            ``metric_name``, ``axes``, ``values``, ``plot``; for the connection also ``sign``
            (:data:`CONNECTION_FIELD_SIGN`: the values are the row of ``+A``).
        """
        out = {
            "system": self.system,
            "frame": self.frame,
            "kind": self.kind,
            "component": self.component if self.kind != "metric" else None,
            "metric_name": self.metric_name,
            "axes": [a.tolist() for a in self.axes],
            "values": jsonable(self.values),
            "plot": self.plot,
        }
        if self.kind == "connection":
            out["sign"] = CONNECTION_FIELD_SIGN
        return out

    def summary(self) -> str:
        """The text ``geomotion field`` prints.

        Returns
        -------
        str
        """
        grid = "×".join(str(a.size) for a in self.axes)
        lo, hi = self.shape_range
        what = self.kind if self.kind == "metric" else f"{self.kind} {self.component}"
        text = (
            f"{self.system} {what} on a {grid} grid over [{lo:g}, {hi:g}]: "
            f"min {np.min(self.values):.4g}, max {np.max(self.values):.4g}"
        )
        if self.kind == "connection":
            text += (
                f"\n  values are {CONNECTION_FIELD_SIGN}^{self.component} (ξ = −A ṙ); the figure's "
                f"arrows are −A^{self.component}"
            )
        return text


def cartographic_chart(field: ShapeField, lines: int = 20) -> Any:
    """Coordinates in which the field's metric is as Euclidean as possible (fig. 4.11c, 7.2B).

    Parameters
    ----------
    field : ShapeField
        A field of two shape variables (its grid metric is used).
    lines : int
        At most about this many grid lines per axis (the grid is subsampled).

    Returns
    -------
    CartographicMap
        :func:`~geomotion.empirical.cartographic.cartographic_map` of the subsampled grid.
    """
    from geomotion.empirical.cartographic import cartographic_map

    grid = field.axes[0].size
    coarse = slice(None, None, max(1, (grid - 1) // lines))
    return cartographic_map(
        [a[coarse] for a in field.axes], field.grid_values.metric[coarse, coarse]
    )


def _lattice(shape_range: tuple[float, float], count: int) -> FloatArray:
    """Centres ``(count², 2)`` of a ``count × count`` partition of the square."""
    lo, hi = shape_range
    spacing = (hi - lo) / count
    ticks = lo + spacing * (np.arange(count) + 0.5)
    return np.stack(np.meshgrid(ticks, ticks, indexing="ij"), axis=-1).reshape(-1, 2)


@small_matrix_kernel
def shape_field(
    model: LocomotionModel,
    kind: str,
    component: str,
    *,
    grid: int = FIELD_GRID,
    shape_range: tuple[float, float] | None = None,
    lattice: int | None = None,
) -> ShapeField:
    """The connection row, constraint curvature or metric of ``model`` on a uniform grid.

    Parameters
    ----------
    model : LocomotionModel
        Body and connection.
    kind : {'connection', 'ccf', 'metric'}
        ``connection``: ``A^c`` (``ξ = −A ṙ``); ``ccf``: ``D_c`` (eqs. 4.4–4.5, A.2);
        ``metric``: the reduced metric (eq. 4.7).
    component : {'x', 'y', 'theta'}
        Body-velocity component ``c``.
    grid : int
        Points per shape axis (≥ 2).
    shape_range : (float, float), optional
        Range of every shape variable (default: the connection's).
    lattice : int, optional
        Metric fields of two shape variables: ellipses per axis of the drawing lattice
        (default 7 from a 21-point grid, else 5).

    Returns
    -------
    ShapeField
    """
    if not isinstance(kind, str) or kind not in FIELD_KINDS:
        raise InvalidParameterError(f"kind must be one of {', '.join(FIELD_KINDS)}, got {kind!r}")
    if not isinstance(component, str) or component not in COMPONENTS:
        raise InvalidParameterError(
            f"component must be one of {', '.join(COMPONENTS)}, got {component!r}"
        )
    model = checked_model(model)
    grid = whole_number(grid, "grid", minimum=None)
    if grid < 2:
        raise InvalidParameterError(f"--grid must be at least 2, got {grid}")
    conn = model.connection
    check_grid_nodes(grid, conn.dim, "--grid", "FIELD_NODES")
    span = conn.shape_range if shape_range is None else checked_span(shape_range, "shape_range")
    if (
        lattice is not None
        and not 1 <= (lattice := whole_number(lattice, "lattice", minimum=None)) <= _LATTICE_MAX
    ):
        raise InvalidParameterError(f"`lattice` must be in [1, {_LATTICE_MAX}], got {lattice}")
    axes, mesh = shape_grid([span] * conn.dim, grid)
    values = conn.values(mesh)
    index = COMPONENTS[component]
    centres = lattice_metric = None
    if kind == "ccf":
        data = constraint_curvature(values)[..., index, :]
        data = data[..., 0] if conn.dim == 2 else data
    elif kind == "connection":
        data = values.connection[..., index, :]
    else:
        data = values.metric
        if conn.dim == 2:
            count = lattice or (_LATTICE_FINE if grid >= _LATTICE_GRID else _LATTICE_COARSE)
            centres = _lattice((float(span[0]), float(span[1])), count)
            lattice_metric = conn.values(centres).metric
    result = ShapeField(
        system=conn.name,
        frame=conn.frame,
        kind=kind,
        component=component,
        metric_name=model.body.metric_name,
        shape_range=(float(span[0]), float(span[1])),
        axes=axes,
        values=data,
        grid_values=values,
        lattice=centres,
        lattice_metric=lattice_metric,
        shape_labels=tuple(conn.shape_labels),
        medium_kind=conn.kind,
    )
    return require_finite(result, "the field")


@dataclass(frozen=True)
class MetricSurfaceField:
    """The metric of a two-shape model relaxed into a surface in ℝ³ (fig. 4.12b).

    Attributes
    ----------
    system, metric_name : str
        Model name and ``inertia``/``power``.
    surface : MetricSurface
        Node positions and distortions (:func:`~geomotion.locomotion.embedding.metric_surface`).
    shape_labels : tuple of str
        Labels of the two shape variables.
    plot : str or None
        Figure path, when the caller drew one.
    """

    system: str
    metric_name: str
    surface: MetricSurface
    shape_labels: tuple[str, ...] = ("α1", "α2")
    plot: str | None = None

    @property
    def success(self) -> bool:
        """Whether the relaxation met its tolerance.

        Returns
        -------
        bool
        """
        return bool(self.surface.success)

    @property
    def message(self) -> str:
        """How the relaxation ended.

        Returns
        -------
        str
        """
        return str(self.surface.message)

    def to_dict(self) -> dict[str, Any]:
        """The ``field --kind surface --json`` document.

        Returns
        -------
        dict
            ``system``, ``kind`` (``surface``), ``metric_name``, the surface's entries, ``plot``.
        """
        return {
            "system": self.system,
            "kind": "surface",
            "metric_name": self.metric_name,
            **self.surface.to_dict(),
            "plot": self.plot,
        }

    def summary(self) -> str:
        """The text ``geomotion field --kind surface`` prints.

        Returns
        -------
        str
        """
        surface = self.surface
        extent = np.ptp(surface.positions.reshape(-1, 3), axis=0)
        grid = "×".join(str(a.size) for a in surface.axes)
        return (
            f"{self.system} {self.metric_name} metric as a surface on a {grid} grid: "
            f"extent {extent[0]:.4g} × {extent[1]:.4g} × {extent[2]:.4g}, spring distortion "
            f"{surface.flat_distortion:.4f} flat → {surface.distortion:.4f}"
        )


def metric_surface_field(
    model: LocomotionModel,
    *,
    grid: int = FIELD_GRID,
    shape_range: tuple[float, float] | None = None,
) -> MetricSurfaceField:
    """Relax the metric of a two-shape ``model`` into a surface in ℝ³ (fig. 4.12b).

    Parameters
    ----------
    model : LocomotionModel
        Body and connection (two shape variables).
    grid : int
        Points per shape axis (≥ 3).
    shape_range : (float, float), optional
        Range of both shape variables (default: the connection's).

    Returns
    -------
    MetricSurfaceField
    """
    model = checked_model(model)
    conn = model.connection
    if conn.dim != 2:
        raise InvalidParameterError(
            f"--kind surface needs 2 shape variables, {conn.name} has {conn.dim}"
        )
    grid = whole_number(grid, "grid", minimum=None)
    if grid < 3:
        raise InvalidParameterError(f"--kind surface needs --grid ≥ 3, got {grid}")
    check_grid_nodes(grid, 2, "--grid", "SURFACE_NODES")
    span = conn.shape_range if shape_range is None else checked_span(shape_range, "shape_range")
    axes, mesh = shape_grid([span] * 2, grid)
    surface = metric_surface(axes, conn.metric(mesh))
    result = MetricSurfaceField(
        conn.name, model.body.metric_name, surface, tuple(conn.shape_labels)
    )
    return require_finite(result, "the metric surface")
