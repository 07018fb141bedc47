"""A metric drawn as a surface in ℝ³ with gaits on it (fig. 4.12b).

The left panel is the relaxed :class:`~geomotion.locomotion.embedding.MetricSurface` seen from a
moderate elevation, lit, at its true proportions (equal scales on x, y and z), coloured by the
local metric scale ``(det M)^¼`` and ruled with every few lines of the shape grid (solid: constant
``α1``, dashed: constant ``α2``; the grid's visible edges are named) so that the distortion of the
shape coordinates can be read; the gaits run on it with their waypoints marked. Lines are drawn
over the surface and a depth buffer of the view hides what lies behind it (a gait's hidden part is
dotted). The right panel is the shape space itself with the same colours, grid lines and gaits.
The surface is drawn through cubic splines of the node positions (exact at the nodes). Nothing is
shown or saved.
"""

from __future__ import annotations

from collections.abc import Sequence
from typing import Any

import numpy as np
from matplotlib import colormaps
from matplotlib import patheffects as pe
from matplotlib.artist import Artist
from matplotlib.axes import Axes
from matplotlib.cm import ScalarMappable
from matplotlib.colors import Normalize
from matplotlib.figure import Figure
from matplotlib.lines import Line2D
from mpl_toolkits.mplot3d import proj3d
from numpy.typing import ArrayLike, NDArray
from scipy.interpolate import RectBivariateSpline
from scipy.ndimage import minimum_filter

from geomotion._typing import FloatArray
from geomotion.errors import InvalidParameterError
from geomotion.locomotion.embedding import MetricSurface

__all__ = ["metric_surface_figure"]


_CMAP = "viridis"
_GAIT_COLOURS = ("#e4572e", "#ffffff", "#ff9f1c", "#e84393", "#17becf")
_GRID_COLOUR = "0.1"
#: at most this many waypoint markers per gait (more points are thinned evenly)
_MARKERS = 16
#: about this many shape-grid lines per axis
_GRID_LINES = 7
#: display resolution of the surface: cells drawn per grid cell
_REFINE = 3
#: samples per axis of the surface, and pixels across the view, of the hidden-line depth buffer
_VISIBILITY_SAMPLES = 600
_VISIBILITY_PIXELS = 400
#: depth (a fraction of the surface's depth range) by which a point must lie behind it to hide
_VISIBILITY_TOLERANCE = 0.05
#: fewest consecutive visible points of a line that are drawn
_SHORTEST_RUN = 4
_SURFACE_STYLE: dict[str, Any] = {
    "rstride": 1,
    "cstride": 1,
    "linewidth": 0.0,
    "antialiased": False,
    "zorder": 1,
}


def _every(count: int, lines: int) -> NDArray[np.intp]:
    """Indices of about ``lines`` evenly spaced grid lines out of ``count``, ends included."""
    step = max(1, round((count - 1) / max(lines - 1, 1)))
    index = np.arange(0, count, step)
    if count - 1 - index[-1] < 0.5 * step:
        index = index[:-1]
    return np.append(index, count - 1)


def _densify(points: FloatArray, per_segment: int) -> FloatArray:
    """Points ``(k, d)`` with ``per_segment - 1`` more evenly spaced on every segment."""
    t = np.linspace(0.0, 1.0, per_segment, endpoint=False)[:, None]
    segments = points[:-1, None, :] + t * (points[1:] - points[:-1])[:, None, :]
    return np.concatenate([segments.reshape(-1, points.shape[1]), points[-1:]])


def _refined(axis: FloatArray) -> FloatArray:
    """``axis`` with ``_REFINE - 1`` more points evenly spaced in each interval."""
    return _densify(axis[:, None], _REFINE)[:, 0]


def _check_gaits(
    surface: MetricSurface, gaits: Sequence[tuple[str, ArrayLike]]
) -> list[tuple[str, FloatArray]]:
    checked = []
    for k, (label, points) in enumerate(gaits):
        pts = np.asarray(points, dtype=float)
        if pts.ndim != 2 or pts.shape[1] != 2 or len(pts) < 2:
            raise InvalidParameterError(
                f"gait {k} ({label!r}) must be points of shape (k ≥ 2, 2), got {pts.shape}"
            )
        try:
            surface.at(pts)
        except InvalidParameterError as error:
            raise InvalidParameterError(f"gait {k} ({label!r}) leaves the grid: {error}") from None
        checked.append((str(label), pts))
    return checked


class _Smooth:
    """Cubic interpolating splines of node positions (and a node field), for drawing."""

    def __init__(self, surface: MetricSurface) -> None:
        a0, a1 = surface.axes
        self._k = (min(3, len(a0) - 1), min(3, len(a1) - 1))
        self._xyz = [self._spline(surface, surface.positions[..., c]) for c in range(3)]
        self._scale = self._spline(surface, surface.local_scale)

    def _spline(self, surface: MetricSurface, values: FloatArray) -> RectBivariateSpline:
        a0, a1 = surface.axes
        return RectBivariateSpline(a0, a1, values, kx=self._k[0], ky=self._k[1], s=0)

    def _eval(self, shapes: FloatArray, dx: int = 0, dy: int = 0) -> FloatArray:
        x, y = shapes[..., 0].ravel(), shapes[..., 1].ravel()
        out = np.stack([s(x, y, dx=dx, dy=dy, grid=False) for s in self._xyz], axis=-1)
        return out.reshape(shapes.shape[:-1] + (3,))

    def grid(self, a0: FloatArray, a1: FloatArray) -> FloatArray:
        """Surface points ``(len(a0), len(a1), 3)`` on the grid ``a0 × a1``."""
        return np.stack([s(a0, a1) for s in self._xyz], axis=-1)

    def points(self, shapes: FloatArray) -> FloatArray:
        """Surface points ``(..., 3)`` at shapes ``(..., 2)``."""
        return self._eval(shapes)

    def normals(self, shapes: FloatArray) -> FloatArray:
        """Unit normals ``(..., 3)`` at shapes ``(..., 2)``."""
        n = np.cross(self._eval(shapes, dx=1), self._eval(shapes, dy=1))
        return np.asarray(n / np.linalg.norm(n, axis=-1, keepdims=True))

    def scale(self, shapes: FloatArray) -> FloatArray:
        """Local metric scale ``(...)`` at shapes ``(..., 2)``."""
        x, y = shapes[..., 0].ravel(), shapes[..., 1].ravel()
        return np.asarray(self._scale(x, y, grid=False).reshape(shapes.shape[:-1]))


class _Visibility:
    """Which points of the 3-D panel the surface hides, from a depth buffer of the view.

    The surface is sampled finely, projected with the axes' view and splatted into a raster
    keeping the nearest depth of each pixel (empty pixels take their neighbours' nearest); a
    point is hidden when it lies farther than that by more than a tolerance, which is large
    enough for a surface seen at a grazing angle (its depth changes quickly across a pixel) not
    to hide itself. Lines and markers are drawn over the surface, so without this the grid lines
    and gaits on its far side would show through.
    """

    def __init__(self, ax: Any, smooth: _Smooth, surface: MetricSurface) -> None:
        a0, a1 = surface.axes
        count = _VISIBILITY_SAMPLES
        sample0, sample1 = np.linspace(a0[0], a0[-1], count), np.linspace(a1[0], a1[-1], count)
        self._proj = ax.get_proj()
        x, y, depth = self._project(smooth.grid(sample0, sample1).reshape(-1, 3))
        self._low = np.array([x.min(), y.min()])
        self._pixel = max(float(np.ptp(x)), float(np.ptp(y))) / _VISIBILITY_PIXELS
        i, j = self._cells(x, y)
        nearest = np.full((int(i.max()) + 1, int(j.max()) + 1), np.inf)
        np.minimum.at(nearest, (i, j), depth)
        self._nearest = np.where(
            np.isinf(nearest), minimum_filter(nearest, size=3, mode="nearest"), nearest
        )
        self._tolerance = _VISIBILITY_TOLERANCE * float(np.ptp(depth))

    def _project(self, points: FloatArray) -> tuple[FloatArray, FloatArray, FloatArray]:
        x, y, z = proj3d.proj_transform(points[:, 0], points[:, 1], points[:, 2], self._proj)
        return np.asarray(x), np.asarray(y), np.asarray(z)

    def _cells(self, x: FloatArray, y: FloatArray) -> tuple[NDArray[np.intp], NDArray[np.intp]]:
        i = np.floor((x - self._low[0]) / self._pixel).astype(np.intp)
        j = np.floor((y - self._low[1]) / self._pixel).astype(np.intp)
        return i, j

    def visible(self, points: FloatArray) -> NDArray[np.bool_]:
        """Whether each point ``(k, 3)`` is in front of (or on) the surface's nearest layer."""
        x, y, depth = self._project(points)
        i, j = self._cells(x, y)
        inside = (i >= 0) & (j >= 0) & (i < self._nearest.shape[0]) & (j < self._nearest.shape[1])
        front = np.ones(len(points), dtype=bool)
        ii, jj = i[inside], j[inside]
        front[inside] = depth[inside] <= self._nearest[ii, jj] + self._tolerance
        return front


def _split(points: FloatArray, shown: NDArray[np.bool_]) -> tuple[FloatArray, FloatArray]:
    """Copies of a polyline ``(k, 3)`` with NaN gaps: its shown part and its hidden part.

    Shown runs of fewer than ``_SHORTEST_RUN`` points (specks where the depth test flickers)
    count as hidden.
    """
    shown = shown.copy()
    edges = np.flatnonzero(np.diff(np.concatenate([[0], shown.astype(np.int8), [0]])))
    for start, stop in zip(edges[::2], edges[1::2], strict=True):
        if stop - start < _SHORTEST_RUN:
            shown[start:stop] = False
    segment = shown[:-1] & shown[1:]
    front, back = points.copy(), points.copy()
    on_front = np.zeros(len(points), dtype=bool)
    on_front[:-1] |= segment
    on_front[1:] |= segment
    on_back = np.zeros(len(points), dtype=bool)
    on_back[:-1] |= ~segment
    on_back[1:] |= ~segment
    front[~on_front] = np.nan
    back[~on_back] = np.nan
    return front, back


def _shaded_faces(
    values: FloatArray, normals: FloatArray, norm: Normalize, azimuth: float, elevation: float
) -> FloatArray:
    """Face colours ``(n1, n2, 4)`` (last row and column unused): colour map of the cell, lit."""
    cells = 0.25 * (values[:-1, :-1] + values[1:, :-1] + values[:-1, 1:] + values[1:, 1:])
    n = normals[:-1, :-1] + normals[1:, :-1] + normals[:-1, 1:] + normals[1:, 1:]
    n /= np.linalg.norm(n, axis=-1, keepdims=True)
    # light from above the viewer's left shoulder; both sides of the sheet are lit alike
    az, alt = np.radians(azimuth - 40.0), np.radians(min(elevation + 25.0, 85.0))
    light = np.array([np.cos(alt) * np.cos(az), np.cos(alt) * np.sin(az), np.sin(alt)])
    rgba = np.zeros(values.shape + (4,))
    rgba[:-1, :-1] = colormaps[_CMAP](norm(cells))
    rgba[:-1, :-1, :3] *= (0.6 + 0.4 * np.abs(n @ light))[..., None]
    return rgba


def _gait_style(index: int) -> dict[str, Any]:
    colour = _GAIT_COLOURS[index % len(_GAIT_COLOURS)]
    halo = "0.1" if colour == "#ffffff" else "white"
    return {
        "color": colour,
        "lw": 2.4,
        "path_effects": [pe.Stroke(linewidth=4.6, foreground=halo), pe.Normal()],
        "solid_capstyle": "round",
    }


def _hidden_style(index: int) -> dict[str, Any]:
    colour = _GAIT_COLOURS[index % len(_GAIT_COLOURS)]
    return {"color": "0.3" if colour == "#ffffff" else colour, "lw": 1.2, "ls": ":", "alpha": 0.8}


def _marker_style(index: int) -> dict[str, Any]:
    colour = _GAIT_COLOURS[index % len(_GAIT_COLOURS)]
    edge = "0.1" if colour == "#ffffff" else "white"
    return {"ls": "none", "marker": "o", "ms": 5.0, "mfc": colour, "mec": edge, "mew": 1.0}


_START_STYLE: dict[str, Any] = {
    "ls": "none",
    "marker": "D",
    "ms": 7.0,
    "mfc": "black",
    "mec": "white",
    "mew": 1.2,
}
#: lines of constant α1 (solid) and of constant α2 (dashed)
_LINE_STYLES: tuple[dict[str, Any], dict[str, Any]] = (
    {"color": _GRID_COLOUR, "lw": 0.7, "alpha": 0.8},
    {"color": _GRID_COLOUR, "lw": 0.7, "alpha": 0.8, "ls": (0, (4, 2))},
)
_LABEL_STYLE: dict[str, Any] = {
    "fontsize": 7.5,
    "color": "0.1",
    "ha": "center",
    "va": "center",
    "zorder": 8,
    "bbox": {"boxstyle": "round,pad=0.15", "fc": "white", "ec": "none", "alpha": 0.75},
}


def _waypoints(points: FloatArray) -> FloatArray:
    closed = len(points) > 2 and np.allclose(points[0], points[-1])
    pts = points[:-1] if closed else points
    if len(pts) > _MARKERS:
        pts = pts[np.round(np.linspace(0, len(pts), _MARKERS, endpoint=False)).astype(int)]
    return pts


def _grid_line_handles(labels: Sequence[str]) -> list[Line2D]:
    return [
        Line2D([], [], label=f"constant {labels[0]} (grid line)", **_LINE_STYLES[0]),
        Line2D([], [], label=f"constant {labels[1]}", **_LINE_STYLES[1]),
        Line2D([], [], label="gait start", **_START_STYLE),
        Line2D([], [], label="gait behind the surface", **_hidden_style(0)),
    ]


def _draw_surface(
    ax: Any,
    surface: MetricSurface,
    gaits: list[tuple[str, FloatArray]],
    norm: Normalize,
    view: tuple[float, float],
    labels: Sequence[str],
    unit: str,
) -> None:
    elevation, azimuth = view
    smooth = _Smooth(surface)
    a0, a1 = surface.axes
    fine = np.stack(np.meshgrid(_refined(a0), _refined(a1), indexing="ij"), axis=-1)
    p = smooth.points(fine)
    flat = p.reshape(-1, 3)
    low, high = flat.min(axis=0), flat.max(axis=0)
    extent = high - low
    span = float(np.max(extent))
    faces = _shaded_faces(smooth.scale(fine), smooth.normals(fine), norm, azimuth, elevation)
    ax.plot_surface(*np.moveaxis(p, -1, 0), facecolors=faces, shade=False, **_SURFACE_STYLE)
    # fix the view (after plot_surface, which rescales the axes): the hidden-line test uses it
    depth = max(float(extent[2]), 0.05 * span)  # a flat surface still gets a z axis
    middle = 0.5 * float(low[2] + high[2])
    limits = ((low[0], high[0]), (low[1], high[1]), (middle - 0.5 * depth, middle + 0.5 * depth))
    ax.set_xlim(*limits[0], auto=False)
    ax.set_ylim(*limits[1], auto=False)
    ax.set_zlim(*limits[2], auto=False)
    ax.set_box_aspect((float(extent[0]), float(extent[1]), depth))
    ax.view_init(elev=elevation, azim=azimuth)
    visibility = _Visibility(ax, smooth, surface)
    along0 = _densify(a0[:, None], 4 * _REFINE)[:, 0]
    along1 = _densify(a1[:, None], 4 * _REFINE)[:, 0]
    for i in _every(len(a0), _GRID_LINES):
        line = smooth.points(np.column_stack([np.full(len(along1), a0[i]), along1]))
        ax.plot(*_split(line, visibility.visible(line))[0].T, zorder=2, **_LINE_STYLES[0])
    for j in _every(len(a1), _GRID_LINES):
        line = smooth.points(np.column_stack([along0, np.full(len(along0), a1[j])]))
        ax.plot(*_split(line, visibility.visible(line))[0].T, zorder=2, **_LINE_STYLES[1])
    _edge_labels(ax, surface, smooth, visibility, labels, span)
    for k, (label, points) in enumerate(gaits):
        curve = smooth.points(_densify(points, 8))
        front, back = _split(curve, visibility.visible(curve))
        ax.plot(*back.T, zorder=4, **_hidden_style(k))
        ax.plot(*front.T, label=label, zorder=5, **_gait_style(k))
        for marks, style, order in (
            (smooth.points(_waypoints(points)), _marker_style(k), 6),
            (smooth.points(points[:1]), _START_STYLE, 7),
        ):
            shown = visibility.visible(marks)
            ax.plot(*marks[shown].T, zorder=order, **style)
            ax.plot(*marks[~shown].T, zorder=order - 3, alpha=0.35, **style)
    ax.set_xlabel(f"x ({unit})", fontsize=8, labelpad=2)
    ax.set_ylabel(f"y ({unit})", fontsize=8, labelpad=2)
    ax.set_zlabel(f"relief z ({unit})", fontsize=8, labelpad=2)
    ax.tick_params(labelsize=6.5, pad=2)
    ax.locator_params(nbins=4)
    if depth < 0.2 * span:  # too little height for a scale: mark its middle only
        ax.set_zticks([middle])
    for axis in (ax.xaxis, ax.yaxis, ax.zaxis):
        axis.set_pane_color((0.95, 0.95, 0.95, 1.0))


def _number(value: float) -> str:
    return f"{value:.3g}".replace("-", "−")


def _edge_labels(
    ax: Any,
    surface: MetricSurface,
    smooth: _Smooth,
    visibility: _Visibility,
    labels: Sequence[str],
    span: float,
) -> None:
    """Name the four edges of the grid (``α₁ = −8``) beyond their midpoints, where visible."""
    a0, a1 = surface.axes
    m0, m1 = 0.5 * (a0[0] + a0[-1]), 0.5 * (a1[0] + a1[-1])
    inset0, inset1 = 0.1 * (a0[-1] - a0[0]), 0.1 * (a1[-1] - a1[0])
    edges = [
        ((a0[0], m1), (a0[0] + inset0, m1), f"{labels[0]} = {_number(a0[0])}"),
        ((a0[-1], m1), (a0[-1] - inset0, m1), f"{labels[0]} = {_number(a0[-1])}"),
        ((m0, a1[0]), (m0, a1[0] + inset1), f"{labels[1]} = {_number(a1[0])}"),
        ((m0, a1[-1]), (m0, a1[-1] - inset1), f"{labels[1]} = {_number(a1[-1])}"),
    ]
    for edge, inner, text in edges:
        tip, before = smooth.points(np.array([edge, inner]))
        if visibility.visible(tip[None])[0]:
            outward = (tip - before) / np.linalg.norm(tip - before)
            ax.text(*(tip + 0.07 * span * outward), text, **_LABEL_STYLE)


def _draw_shape_space(
    ax: Axes,
    surface: MetricSurface,
    gaits: list[tuple[str, FloatArray]],
    norm: Normalize,
    labels: Sequence[str],
    shape_unit: str,
) -> None:
    a0, a1 = surface.axes
    scale = surface.local_scale
    ax.pcolormesh(a0, a1, scale.T, cmap=_CMAP, norm=norm, shading="gouraud", zorder=0)
    low, high = float(scale.min()), float(scale.max())
    if high - low > 1e-6 * high:  # no contours of a constant scale
        levels = np.linspace(low, high, 9)[1:-1]
        contours = ax.contour(a0, a1, scale.T, levels=levels, colors="white", linewidths=0.6)
        ax.clabel(contours, fontsize=6, fmt="%.3g", inline=True)
    for i in _every(len(a0), _GRID_LINES):
        ax.axvline(a0[i], zorder=2, **_LINE_STYLES[0])
    for j in _every(len(a1), _GRID_LINES):
        ax.axhline(a1[j], zorder=2, **_LINE_STYLES[1])
    for k, (label, points) in enumerate(gaits):
        ax.plot(*points.T, zorder=5, label=label, **_gait_style(k))
        ax.plot(*_waypoints(points).T, zorder=6, **_marker_style(k))
        ax.plot(*points[0], zorder=7, **_START_STYLE)
    ax.set_xlim(a0[0], a0[-1])
    ax.set_ylim(a1[0], a1[-1])
    ax.set_aspect("equal")
    suffix = f" ({shape_unit})" if shape_unit else ""
    ax.set_xlabel(f"{labels[0]}{suffix}")
    ax.set_ylabel(f"{labels[1]}{suffix}")
    ax.tick_params(labelsize=8)


def metric_surface_figure(
    surface: MetricSurface,
    gaits: Sequence[tuple[str, ArrayLike]],
    title: str,
    *,
    shape_labels: Sequence[str] = ("α₁", "α₂"),
    shape_unit: str = "",
    length_unit: str = "metric units",
    elevation: float = 38.0,
    azimuth: float = -60.0,
    fig: Figure | None = None,
) -> Figure:
    """The metric surface in ℝ³ with gaits on it, beside the shape space (fig. 4.12b).

    Parameters
    ----------
    surface : MetricSurface
        From :func:`~geomotion.locomotion.embedding.metric_surface`.
    gaits : sequence of (str, array_like)
        Label and points ``(k, 2)`` in shape space of each gait (a closed gait repeats its
        first point last); the points are marked as waypoints, the first with a diamond.
    title : str
        Figure title (e.g. the system and its metric).
    shape_labels : sequence of two str
        Names of the shape variables.
    shape_unit : str
        Unit of the shape variables (e.g. ``"rad"``), or empty.
    length_unit : str
        Unit of metric length, for the 3-D axes and the colour bar.
    elevation, azimuth : float
        View of the 3-D panel, degrees.
    fig : Figure, optional
        Draw into this (empty) figure; default a new 12 × 6 in one.

    Returns
    -------
    Figure
        The figure: the lit surface (left), the shape space (right) and a shared colour bar
        of the local metric scale ``(det M)^¼``.
    """
    if len(shape_labels) != 2:
        raise InvalidParameterError(f"shape_labels must name 2 variables, got {shape_labels!r}")
    checked = _check_gaits(surface, gaits)
    scale = surface.local_scale
    low, high = float(scale.min()), float(scale.max())
    if high - low <= 1e-6 * high:
        low, high = 0.95 * low, 1.05 * high
    norm = Normalize(low, high)
    fig = fig or Figure(figsize=(12.0, 6.0), layout="constrained")
    grid = fig.add_gridspec(1, 2, width_ratios=(1.3, 1.0))
    ax3: Any = fig.add_subplot(grid[0, 0], projection="3d", computed_zorder=False)
    ax2 = fig.add_subplot(grid[0, 1])
    _draw_surface(ax3, surface, checked, norm, (elevation, azimuth), shape_labels, length_unit)
    _draw_shape_space(ax2, surface, checked, norm, shape_labels, shape_unit)
    per = f"{length_unit} per {shape_unit}" if shape_unit else f"{length_unit} per unit shape"
    fig.colorbar(
        ScalarMappable(norm=norm, cmap=_CMAP),
        ax=ax2,
        shrink=0.8,
        label=f"local metric scale (det M)$^{{1/4}}$ ({per})",
    )
    handles, labels = ax2.get_legend_handles_labels()
    extra = _grid_line_handles(shape_labels)
    everything: list[Artist] = [*handles, *extra]
    fig.legend(
        everything,
        [*labels, *(str(h.get_label()) for h in extra)],
        loc="outside lower center",
        ncols=len(everything),
        fontsize=8,
        frameon=False,
    )
    ax3.set_title(
        "metric surface in ℝ³, true proportions\n"
        f"spring distortion: shape grid drawn flat {surface.flat_distortion:.3f}, "
        f"surface {surface.distortion:.4f}",
        fontsize=9,
    )
    ax2.set_title("shape space, same grid lines and gaits", fontsize=9)
    fig.suptitle(title, fontsize=12)
    return fig
