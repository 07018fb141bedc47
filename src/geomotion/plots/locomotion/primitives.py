"""Drawing primitives of locomotion on shape space: curvature maps, arrows, ellipses, bodies.

Drawn from a :class:`~geomotion.locomotion.Connection` (ch. 4, app. A; figs. 4.4, 7.1, A.4):
heat maps of the constraint curvature functions ``D`` (red, white and black for positive, zero
and negative values), quiver plots of the connection's rows (the direction ``−A^c`` of shape
motion that produces positive ``ξ_c``, since ``ξ = −A ṙ``), Tissot ellipses of the reduced
metric (unit-cost shape velocities) and the robot's body drawn at sample shapes. Nothing here
computes physics: every value comes from ``connection.values`` and
:func:`~geomotion.locomotion.constraint_curvature`. Every function draws on a Matplotlib
``Axes`` or returns a new :class:`~matplotlib.figure.Figure`; nothing is shown or saved.
"""

from __future__ import annotations

from collections.abc import Sequence
from typing import Any, cast

import numpy as np
from contourpy import contour_generator
from matplotlib.axes import Axes
from matplotlib.collections import LineCollection, PolyCollection, QuadMesh
from matplotlib.colors import Colormap, LinearSegmentedColormap, ListedColormap
from matplotlib.quiver import Quiver
from matplotlib.ticker import ScalarFormatter
from numpy.typing import ArrayLike, NDArray
from scipy.interpolate import RectBivariateSpline

from geomotion._typing import FloatArray
from geomotion.errors import InvalidParameterError
from geomotion.geometry import ellipse_field
from geomotion.locomotion.connection import Connection
from geomotion.locomotion.fields import COMPONENTS, FIELD_KINDS
from geomotion.mechanics.locomotor import Locomotor
from geomotion.plots.fixed_base.ellipses import ellipse_scale, plot_ellipse_field

__all__ = [
    "CCF_CMAP",
    "COMPONENTS",
    "FIELD_KINDS",
    "plot_ccf",
    "plot_connection_field",
    "plot_metric_ellipses",
    "plot_shapes",
    "shape_unit",
]


CCF_CMAP = LinearSegmentedColormap.from_list(
    "geomotion_ccf", [(0.0, 0.0, 0.0), (1.0, 1.0, 1.0), (0.84, 0.0, 0.0)], N=255
).with_extremes(bad="0.85")
"""Diverging colormap of constraint curvature: black (< 0), white (0), red (> 0).

As in figs. 4.4, 7.1 and A.4. It has an odd number of colours so that the centre of a norm
symmetric about zero maps exactly to white.
"""

_SYMBOL = {"x": "x", "y": "y", "theta": r"\theta"}
_GAIT_COLOR = "#1f5fbf"
_SHAPE_COLOR = "0.08"
_ELLIPSE_COLOR = "#4a7fb0"
_METRIC_TITLE = {"inertia": "inertia metric", "power": "power metric"}


def _title(ax: Axes, letter: str | None, text: str) -> None:
    prefix = f"({letter}) " if letter else ""
    ax.set_title(f"{prefix}{text}", loc="left", fontsize=10)


def _is_serpenoid(locomotor: Locomotor) -> bool:
    return any(cls.__name__ == "Serpenoid" for cls in type(locomotor).__mro__)


def shape_unit(locomotor: Locomotor) -> str:
    """Unit of the shape variables: joint angles (rad) or curvature amplitudes (rad/m).

    Parameters
    ----------
    locomotor : Locomotor or FittedBody
        The body.

    Returns
    -------
    str
        ``"rad/m"`` for a serpenoid, else ``"rad"``.
    """
    return "rad/m" if _is_serpenoid(locomotor) else "rad"


def _d(component: str) -> str:
    """``D_c`` in mathtext."""
    return f"$D_{{{_SYMBOL[component]}}}$"


def _ccf_label(component: str, shape_unit: str) -> str:
    """Colour-bar label of ``D_c`` with units (displacement per unit shape area)."""
    top = "rad" if component == "theta" else "m"
    area = "rad²" if shape_unit == "rad" else "(rad/m)²"
    return f"{_d(component)} ({top}/{area})"


def _label_shape_axes(ax: Axes, labels: Sequence[str], unit: str) -> None:
    ax.set_xlabel(f"{labels[0]} ({unit})")
    ax.set_ylabel(f"{labels[1]} ({unit})")


def _grid_axes(axes: Sequence[ArrayLike], shape: tuple[int, ...]) -> tuple[FloatArray, FloatArray]:
    if len(axes) != 2:
        raise InvalidParameterError(f"`axes` must hold two grid axes, got {len(axes)}")
    x = np.asarray(axes[0], dtype=float)
    y = np.asarray(axes[1], dtype=float)
    if x.ndim != 1 or y.ndim != 1 or shape[:2] != (x.size, y.size):
        raise InvalidParameterError(
            f"values must be given on the grid, shape ({x.size}, {y.size}, ...); got {shape}"
        )
    return x, y


def _check_two(connection: Connection) -> None:
    if connection.dim != 2:
        raise InvalidParameterError(
            f"shape-space figures need two shape variables; {connection.name} has {connection.dim}"
        )


def _lattice(shape_range: tuple[float, float], count: int) -> tuple[FloatArray, float]:
    """Centres ``(count², 2)`` of a ``count × count`` partition of the square, and its spacing."""
    lo, hi = shape_range
    spacing = (hi - lo) / count
    ticks = lo + spacing * (np.arange(count) + 0.5)
    mesh = np.stack(np.meshgrid(ticks, ticks, indexing="ij"), axis=-1)
    return mesh.reshape(-1, 2), float(spacing)


# --- drawing primitives -------------------------------------------------------------------------


def plot_ccf(
    ax: Axes,
    axes: Sequence[ArrayLike],
    values: ArrayLike,
    *,
    label: str,
    gait_points: ArrayLike | None = None,
    zero_contour: bool = True,
    colorbar: bool = True,
    alpha: float = 1.0,
) -> QuadMesh:
    """Heat map of a constraint curvature function over a 2-D shape grid (figs. 4.4, A.4).

    Colour limits are symmetric about zero, so zero is white (:data:`CCF_CMAP`).

    Parameters
    ----------
    ax : Axes
    axes : sequence of two array_like, shapes=(N1,), (N2,)
        Grid axes; ``axes[0]`` (``α1``) is drawn along x, ``axes[1]`` (``α2``) along y.
    values : array_like, shape=(N1, N2)
        ``D_c`` on the ``'ij'`` grid of ``axes`` (:func:`~geomotion.locomotion.shape_grid`).
    label : str
        Colour-bar label, with units.
    gait_points : array_like, shape=(k, 2), optional
        A gait's points in order of phase; drawn closed, with an arrow for its direction.
    zero_contour : bool
        Draw the zero level set as a thin grey line.
    colorbar : bool
        Add a colour bar labelled ``label`` next to ``ax``.
    alpha : float
        Strength of the colours, in (0, 1]: below 1 the map is blended with white (a faint
        background for arrows).

    Returns
    -------
    QuadMesh
        The heat map (the colour bar's mappable); its label is ``label``.
    """
    z = np.asarray(values, dtype=float)
    if z.ndim != 2:
        raise InvalidParameterError(f"`values` must be a 2-D grid, got shape {z.shape}")
    x, y = _grid_axes(axes, z.shape)
    finite = z[np.isfinite(z)]
    span = float(np.max(np.abs(finite))) if finite.size else 0.0
    if not span > 0.0:
        span = 1.0
    if not 0.0 < alpha <= 1.0:
        raise InvalidParameterError(f"alpha must be in (0, 1], got {alpha}")
    # fade towards white in the colormap itself: a translucent Gouraud mesh shows its triangles
    cmap = CCF_CMAP if alpha == 1.0 else _faded(CCF_CMAP, alpha)
    mesh = ax.pcolormesh(
        x, y, z.T, cmap=cmap, vmin=-span, vmax=span, shading="gouraud", rasterized=True, zorder=0
    )
    mesh.set_label(label)
    if zero_contour and finite.size:
        _zero_contour(ax, x, y, z, span)
    if gait_points is not None:
        _plot_gait(ax, gait_points)
    if colorbar:
        figure = ax.get_figure(root=False)
        assert figure is not None
        bar = figure.colorbar(mesh, ax=ax, label=label)
        formatter = ScalarFormatter(useMathText=True)
        formatter.set_powerlimits((-2, 3))
        bar.formatter = formatter
        bar.update_ticks()
    ax.set_xlim(x[0], x[-1])
    ax.set_ylim(y[0], y[-1])
    ax.set_aspect("equal")
    return mesh


def _sign_field(z: FloatArray, span: float) -> FloatArray:
    """``z`` for contouring its zero set, with round-off zeros given their neighbours' value.

    Where ``D`` only touches zero (a symmetry line with the same sign on both sides) its grid
    values are round-off of either sign: contoured as they are they draw specks and staircases
    along the line. Each value below ``1e-8 · span`` is replaced by the mean of its four
    neighbours, which keeps true sign changes and removes touching ones.
    """
    tiny = np.abs(z) <= 1e-8 * span
    if not np.any(tiny):
        return z
    held = np.where(tiny | ~np.isfinite(z), np.nan, z)
    padded = np.pad(held, 1, constant_values=np.nan)
    neighbours = np.stack(
        [padded[:-2, 1:-1], padded[2:, 1:-1], padded[1:-1, :-2], padded[1:-1, 2:]]
    )
    count = np.sum(np.isfinite(neighbours), axis=0)
    total = np.nansum(neighbours, axis=0)
    mean = np.divide(total, count, out=np.zeros_like(total), where=count > 0)
    return np.where(tiny, mean, z)


def _zero_contour(ax: Axes, x: FloatArray, y: FloatArray, z: FloatArray, span: float) -> None:
    """Thin grey zero level set of ``z``, contoured on a cubic refinement of the grid.

    Contouring the grid values directly (linear interpolation) draws visible zigzags where
    ``z`` is small and strongly curved, as near a symmetry line it touches; pieces smaller than
    two grid cells are dropped.
    """
    level_set = _sign_field(z, span)
    if not (np.all(np.isfinite(level_set)) and np.min(level_set) < 0.0 < np.max(level_set)):
        return
    cell = min(float(np.min(np.diff(x))), float(np.min(np.diff(y))))
    if x.size >= 4 and y.size >= 4:
        fine_x = np.linspace(x[0], x[-1], 4 * x.size - 3)
        fine_y = np.linspace(y[0], y[-1], 4 * y.size - 3)
        level_set = RectBivariateSpline(x, y, level_set)(fine_x, fine_y)
        x, y = fine_x, fine_y
    # LineType.Separate (the default): one (k, 2) array per line
    lines = cast(list[FloatArray], contour_generator(x, y, level_set.T).lines(0.0))
    # loops smaller than the grid resolves are interpolation specks, not level sets
    kept = [line for line in lines if np.max(np.ptp(line, axis=0)) > 2.0 * cell]
    if kept:
        ax.add_collection(LineCollection(kept, colors="0.55", linewidths=0.6, zorder=1))


def _faded(cmap: Colormap, amount: float) -> ListedColormap:
    """``cmap`` blended with white: ``amount`` of the colour, ``1 − amount`` of white."""
    colors = cmap(np.linspace(0.0, 1.0, cmap.N))
    colors[:, :3] = amount * colors[:, :3] + (1.0 - amount)
    return ListedColormap(colors, name=f"{cmap.name}_faded")


def _plot_gait(ax: Axes, gait_points: ArrayLike) -> None:
    """A closed gait curve with an arrowhead at a quarter of its cycle."""
    p = np.asarray(gait_points, dtype=float)
    if p.ndim != 2 or p.shape[1] != 2 or p.shape[0] < 3:
        raise InvalidParameterError(f"`gait_points` must be (k ≥ 3, 2), got {p.shape}")
    closed = np.vstack([p, p[:1]])
    ax.plot(closed[:, 0], closed[:, 1], color=_GAIT_COLOR, lw=1.6, zorder=4)
    i = p.shape[0] // 4
    ax.annotate(
        "",
        xy=tuple(closed[i + 1]),
        xytext=tuple(closed[i]),
        arrowprops={"arrowstyle": "-|>", "color": _GAIT_COLOR, "lw": 1.6, "mutation_scale": 16},
        zorder=5,
    )


def _subsample(count: int, most: int) -> NDArray[np.intp]:
    """At most ``most`` evenly strided interior indices of ``count`` grid points, centred."""
    if count <= 2:
        return np.arange(count, dtype=np.intp)
    interior = count - 2  # leave the frame free: an arrow there would be cut in half
    stride = -(-interior // most)
    kept = -(-interior // stride)
    offset = 1 + (interior - 1 - stride * (kept - 1)) // 2
    return offset + stride * np.arange(kept, dtype=np.intp)


def plot_connection_field(
    ax: Axes, axes: Sequence[ArrayLike], field: ArrayLike, *, max_arrows: int = 15, **style: Any
) -> Quiver:
    """Quiver plot of a vector field over a 2-D shape grid (a row of the connection).

    Pass ``−A^c`` (row ``c`` of ``−A``): as ``ξ_c = −A^c · ṙ``, each arrow is the direction of
    shape motion that produces the largest positive body velocity ``ξ_c`` per unit shape speed
    (fig. 4.4). Arrow lengths are proportional to the field, the longest 0.85 of their spacing;
    arrows are drawn at evenly strided interior grid points, so none is cut by the frame.

    Parameters
    ----------
    ax : Axes
    axes : sequence of two array_like, shapes=(N1,), (N2,)
    field : array_like, shape=(N1, N2, 2)
        On the ``'ij'`` grid of ``axes``.
    max_arrows : int
        Most arrows per axis (the grid is subsampled evenly).
    **style
        Quiver keywords (a dark thin arrow by default).

    Returns
    -------
    Quiver
    """
    v = np.asarray(field, dtype=float)
    if v.ndim != 3 or v.shape[-1] != 2:
        raise InvalidParameterError(f"`field` must be (N1, N2, 2), got shape {v.shape}")
    x, y = _grid_axes(axes, v.shape)
    if max_arrows < 2:
        raise InvalidParameterError(f"max_arrows must be at least 2, got {max_arrows}")
    ix, iy = _subsample(x.size, max_arrows), _subsample(y.size, max_arrows)
    xs, ys = np.meshgrid(x[ix], y[iy], indexing="ij")
    sub = v[np.ix_(ix, iy)]
    spacing = min(np.min(np.diff(x[ix])), np.min(np.diff(y[iy])))
    norm = np.hypot(sub[..., 0], sub[..., 1])
    largest = float(np.nanmax(norm)) if np.any(np.isfinite(norm)) else 0.0
    scale = largest / (0.85 * spacing) if largest > 0 else 1.0
    kwargs: dict[str, Any] = {
        "color": "0.1",
        "pivot": "mid",
        "angles": "xy",
        "scale_units": "xy",
        "scale": scale,
        "width": 0.0045,
        "headwidth": 3.5,
        "headlength": 4.0,
        "headaxislength": 3.6,
        "zorder": 3,
        **style,
    }
    quiver = ax.quiver(xs, ys, sub[..., 0], sub[..., 1], **kwargs)
    ax.set_aspect("equal")
    return quiver


def plot_metric_ellipses(
    ax: Axes,
    centers: ArrayLike,
    metric: ArrayLike,
    *,
    fill: float = 0.45,
    spacing: float | None = None,
    **style: Any,
) -> LineCollection:
    """Tissot ellipses ``{v : vᵀ M v = 1}`` of the reduced metric (eq. 4.7) at shape points.

    Each ellipse is the set of shape velocities of unit cost (kinetic energy for an inertia
    metric, dissipated power for a power metric); all share one drawing scale, set so that the
    largest semi-major axis is ``fill`` times the spacing of the centres.

    Parameters
    ----------
    ax : Axes
    centers : array_like, shape=(k, 2)
        Shape points, usually a lattice.
    metric : array_like, shape=(k, 2, 2)
        The reduced metric at ``centers`` (SPD).
    fill : float
        Fraction of the spacing taken by the largest semi-major axis (0.5: neighbours touch).
    spacing : float, optional
        Spacing of the centres in plot units (default: the smallest distance between two).
    **style
        LineCollection keywords.

    Returns
    -------
    LineCollection
    """
    c = np.asarray(centers, dtype=float).reshape(-1, 2)
    m = np.asarray(metric, dtype=float).reshape(-1, 2, 2)
    if m.shape[0] != c.shape[0]:
        raise InvalidParameterError(
            f"`metric` needs one 2×2 form per centre: {c.shape[0]} centres, {m.shape[0]} forms"
        )
    if spacing is None:
        if c.shape[0] < 2:
            raise InvalidParameterError("give `spacing` to draw a single ellipse")
        gaps = np.linalg.norm(c[:, None, :] - c[None, :, :], axis=-1)
        gaps = gaps[gaps > 0]
        if gaps.size == 0:
            raise InvalidParameterError("ellipse centres must not all coincide")
        spacing = float(np.min(gaps))
    if not (np.isfinite(spacing) and spacing > 0):
        raise InvalidParameterError(f"spacing must be > 0, got {spacing}")
    field = ellipse_field(c, m)
    scale = ellipse_scale(field, spacing, fill)
    kwargs = {"color": _ELLIPSE_COLOR, "linewidth": 1.0, "zorder": 2, **style}
    lc = plot_ellipse_field(ax, field, scale, **kwargs)
    ax.set_aspect("equal")
    return lc


def plot_shapes(
    ax: Axes, locomotor: Locomotor, points: ArrayLike, *, size: float, head: bool = True
) -> list[Any]:
    """Draw the robot's body at each shape-space point (its outline in the body frame).

    All bodies share one scale, set so that the widest of them spans ``size`` plot units; each
    is centred on its point (the centre of its bounding box) and keeps the body frame's
    orientation. Links with a cross-section (ellipses) are filled, thin links are lines; a dot
    marks the head (the end of the last outline).

    Parameters
    ----------
    ax : Axes
    locomotor : Locomotor
        Provides ``outlines(r)``.
    points : array_like, shape=(k, 2)
        Shapes to draw, in plot (shape-space) coordinates.
    size : float
        Span of the widest body, plot units.
    head : bool
        Mark the head with a dot.

    Returns
    -------
    list
        The collections added to ``ax``.
    """
    pts = np.asarray(points, dtype=float).reshape(-1, 2)
    if not (np.isfinite(size) and size > 0):
        raise InvalidParameterError(f"size must be > 0, got {size}")
    bodies = [[np.asarray(o, dtype=float) for o in locomotor.outlines(r)] for r in pts]
    spans = []
    for body in bodies:
        stacked = np.concatenate(body)
        spans.append(float(np.max(np.ptp(stacked, axis=0))))
    widest = max(spans, default=0.0)
    if not widest > 0:
        raise InvalidParameterError(f"{locomotor.name} has an empty outline")
    scale = size / widest
    lines: list[FloatArray] = []
    polygons: list[FloatArray] = []
    heads: list[FloatArray] = []
    for r, body in zip(pts, bodies, strict=True):
        stacked = np.concatenate(body)
        middle = 0.5 * (stacked.min(axis=0) + stacked.max(axis=0))
        for outline in body:
            drawn = r + scale * (outline - middle)
            closed = outline.shape[0] > 2 and np.allclose(outline[0], outline[-1])
            (polygons if closed else lines).append(drawn)
        heads.append(r + scale * (body[-1][-1] - middle))
    added: list[Any] = []
    if lines:
        lc = LineCollection(
            lines,
            colors=_SHAPE_COLOR,
            linewidths=1.5,
            capstyle="round",
            joinstyle="round",
            zorder=6,
        )
        ax.add_collection(lc)
        added.append(lc)
    if polygons:
        pc = PolyCollection(
            polygons, facecolors=_SHAPE_COLOR, edgecolors=_SHAPE_COLOR, linewidths=0.6, zorder=6
        )
        ax.add_collection(pc)
        added.append(pc)
    if head and heads:
        h = np.array(heads)
        added.append(ax.scatter(h[:, 0], h[:, 1], s=9, color="tab:red", zorder=7, linewidths=0))
    return added
