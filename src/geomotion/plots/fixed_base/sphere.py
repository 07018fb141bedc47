"""Figures on the sphere (figs. 2.2, 3.1): orthographic globe, chart over metric ellipses.

Ellipse fields come from :mod:`geomotion.planning.ellipses`; see there for their conventions.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from typing import Any

import numpy as np
from matplotlib.axes import Axes
from matplotlib.collections import LineCollection
from matplotlib.figure import Figure
from numpy.typing import ArrayLike

from geomotion._typing import FloatArray
from geomotion.geometry import ellipse_field
from geomotion.mechanics import FixedBaseSystem
from geomotion.planning.ellipses import (
    chart_metric_ellipses,
    embedded_points,
    surface_everted_forms,
)
from geomotion.plots.fixed_base._curve import Curve
from geomotion.plots.fixed_base.ellipses import ellipse_scale, plot_ellipse_field

__all__ = [
    "orthographic",
    "plot_globe",
    "plot_sphere_chart",
    "sphere_geodesic_figure",
    "sphere_gimbal_figure",
]


def _view_basis(view_lon: float, view_lat: float) -> FloatArray:
    """Rows: screen-right, screen-up and towards-viewer unit vectors of an orthographic view."""
    cl, sl = np.cos(view_lat), np.sin(view_lat)
    toward = np.array([cl * np.cos(view_lon), cl * np.sin(view_lon), sl])
    right = np.array([-np.sin(view_lon), np.cos(view_lon), 0.0])
    up = np.cross(toward, right)
    return np.stack([right, up, toward])


def orthographic(xyz: ArrayLike, view_lon: float, view_lat: float) -> tuple[FloatArray, FloatArray]:
    """Orthographic projection of 3-D points seen from direction (``view_lon``, ``view_lat``).

    Parameters
    ----------
    xyz : array_like, shape=(..., 3)
    view_lon, view_lat : float
        Direction of the viewer from the sphere centre, rad.

    Returns
    -------
    xy : ndarray, shape=(..., 2)
        Screen coordinates (same units as ``xyz``).
    depth : ndarray, shape=(...)
        Component towards the viewer; points of a centred sphere with ``depth ≥ 0`` are visible.
    """
    basis = _view_basis(view_lon, view_lat)
    p = np.asarray(xyz, dtype=float) @ basis.T
    return p[..., :2], p[..., 2]


def _split_visible(xy: FloatArray, depth: FloatArray) -> tuple[FloatArray, FloatArray]:
    """Copies of ``xy`` with hidden (``depth < 0``) resp. visible points replaced by NaN."""
    front, back = xy.copy(), xy.copy()
    hidden = depth < 0
    front[hidden] = np.nan
    back[~hidden] = np.nan
    return front, back


def _sphere_points(radius: float, lon: FloatArray, lat: FloatArray) -> FloatArray:
    return radius * np.stack(
        [np.cos(lat) * np.cos(lon), np.cos(lat) * np.sin(lon), np.sin(lat)], axis=-1
    )


def plot_globe(
    ax: Axes,
    radius: float,
    curves: Sequence[Curve] = (),
    view: tuple[float, float] = (0.0, 0.5),
    ellipse_centres: ArrayLike | None = None,
    ellipse_forms: ArrayLike | None = None,
    ellipse_fill: float = 0.42,
    graticule_step: float = np.pi / 12,
) -> None:
    """Orthographic picture of a sphere with a graticule, curves and surface ellipses.

    Parameters
    ----------
    ax : Axes
    radius : float
        Sphere radius, m.
    curves : sequence of Curve
        Points as 3-D positions ``shape=(m, 3)``; the far side is drawn dotted and faint.
    view : (float, float)
        Viewer direction (longitude, latitude), rad.
    ellipse_centres : array_like, shape=(k, 2), optional
        (lon, lat) of ellipse centres.
    ellipse_forms : array_like, shape=(k, 2, 2), optional
        Forms in (east, north) surface coordinates (:func:`surface_everted_forms`); each ellipse is
        drawn in the tangent plane at its centre, scaled so that the largest semi-major axis
        is ``ellipse_fill`` times the graticule spacing on the sphere.
    ellipse_fill : float
    graticule_step : float
        Graticule spacing, rad.
    """
    vl, vb = view
    phi = np.linspace(0.0, 2.0 * np.pi, 361)
    ax.plot(radius * np.cos(phi), radius * np.sin(phi), color="0.3", lw=1.0, zorder=2)
    fine = np.linspace(-np.pi, np.pi, 361)
    grat_style: dict[str, Any] = {"color": "0.82", "lw": 0.6, "zorder": 1}
    for lat in np.arange(-np.pi / 2 + graticule_step, np.pi / 2 - 1e-9, graticule_step):
        xy, d = orthographic(_sphere_points(radius, fine, np.full_like(fine, lat)), vl, vb)
        front, _back = _split_visible(xy, d)
        ax.plot(front[:, 0], front[:, 1], **grat_style)
    merid = np.linspace(-np.pi / 2, np.pi / 2, 181)
    for lon in np.arange(-np.pi, np.pi - 1e-9, graticule_step):
        xy, d = orthographic(_sphere_points(radius, np.full_like(merid, lon), merid), vl, vb)
        front, _back = _split_visible(xy, d)
        ax.plot(front[:, 0], front[:, 1], **grat_style)
    # The equator a little darker, as a reference.
    xy, d = orthographic(_sphere_points(radius, fine, np.zeros_like(fine)), vl, vb)
    front, _back = _split_visible(xy, d)
    ax.plot(front[:, 0], front[:, 1], color="0.6", lw=0.8, zorder=1)
    pole_xy, pole_d = orthographic(np.array([0.0, 0.0, radius]), vl, vb)
    if pole_d >= 0:
        ax.plot(*pole_xy, marker="+", color="0.35", ms=7, zorder=2)
        ax.annotate(
            "N",
            (float(pole_xy[0]), float(pole_xy[1])),
            xytext=(4, 3),
            textcoords="offset points",
            fontsize=8,
            color="0.35",
        )

    if ellipse_centres is not None and ellipse_forms is not None:
        centres = np.asarray(ellipse_centres, dtype=float).reshape(-1, 2)
        forms = np.asarray(ellipse_forms, dtype=float).reshape(-1, 2, 2)
        fld = ellipse_field(np.zeros_like(centres), forms)
        scale = ellipse_scale(fld, radius * graticule_step, ellipse_fill)
        local = fld.outline(60, scale)  # (k, 60, 2) in (east, north)
        lon, lat = centres[:, 0], centres[:, 1]
        east = np.stack([-np.sin(lon), np.cos(lon), np.zeros_like(lon)], axis=-1)
        north = np.stack(
            [-np.sin(lat) * np.cos(lon), -np.sin(lat) * np.sin(lon), np.cos(lat)], axis=-1
        )
        base = _sphere_points(radius, lon, lat)
        rings = (
            base[:, None, :]
            + local[..., 0, None] * east[:, None, :]
            + local[..., 1, None] * north[:, None, :]
        )
        xy, d = orthographic(rings, vl, vb)
        _c_xy, c_d = orthographic(base, vl, vb)
        visible = c_d > 0.15 * radius
        segs = [xy[k] for k in range(len(xy)) if visible[k]]
        ax.add_collection(LineCollection(segs, color="C2", lw=0.8, alpha=0.85, zorder=3))

    for curve in curves:
        xy, d = orthographic(curve.points, vl, vb)
        front, back = _split_visible(xy, d)
        style = {"lw": 1.8, "zorder": 4, **dict(curve.style)}
        (line,) = ax.plot(front[:, 0], front[:, 1], label=curve.label, **style)
        back_style = {**style, "ls": ":", "alpha": 0.5, "lw": 1.0}
        ax.plot(back[:, 0], back[:, 1], **{**back_style, "label": None})
        if curve.ticks is not None:
            txy, td = orthographic(curve.ticks, vl, vb)
            keep = td >= 0
            ax.plot(
                txy[keep, 0],
                txy[keep, 1],
                ls="none",
                marker="o",
                ms=3.2,
                color=line.get_color(),
                zorder=5,
            )
    ax.set_aspect("equal")
    lim = 1.06 * radius
    ax.set_xlim(-lim, lim)
    ax.set_ylim(-lim, lim)
    ax.set_xticks([])
    ax.set_yticks([])
    for spine in ax.spines.values():
        spine.set_visible(False)


def plot_sphere_chart(
    ax: Axes,
    system: FixedBaseSystem,
    curves: Sequence[Curve],
    lon_range: tuple[float, float],
    lat_range: tuple[float, float],
    step: float = 0.25,
    fill: float = 0.45,
) -> float:
    """Curves in the (longitude, latitude) chart over a field of metric ellipses.

    Parameters
    ----------
    ax : Axes
    system : FixedBaseSystem
        The sphere-like system whose metric is drawn.
    curves : sequence of Curve
        Chart points ``shape=(m, 2)``.
    lon_range, lat_range : (float, float)
        Chart window, rad; the ellipse grid covers it with spacing ``step``.
    step : float
        Grid spacing, rad.
    fill : float
        See :func:`ellipse_scale`.

    Returns
    -------
    float
        The ellipse drawing scale (chart rad per unit of ``√(δqᵀMδq)``).
    """
    lons = np.arange(lon_range[0], lon_range[1] + 1e-9, step)
    lats = np.arange(lat_range[0], lat_range[1] + 1e-9, step)
    grid = np.stack(np.meshgrid(lons, lats), axis=-1).reshape(-1, 2)
    fld = chart_metric_ellipses(system, grid)
    scale = ellipse_scale(fld, step, fill)
    plot_ellipse_field(ax, fld, scale)
    for curve in curves:
        style = {"lw": 1.8, "zorder": 3, **dict(curve.style)}
        (line,) = ax.plot(curve.points[:, 0], curve.points[:, 1], label=curve.label, **style)
        if curve.ticks is not None:
            ax.plot(
                curve.ticks[:, 0],
                curve.ticks[:, 1],
                ls="none",
                marker="o",
                ms=3.2,
                color=line.get_color(),
                zorder=4,
            )
    pad = 0.6 * step
    ax.set_xlim(lon_range[0] - pad, lon_range[1] + pad)
    ax.set_ylim(lat_range[0] - pad, lat_range[1] + pad)
    ax.set_aspect("equal")
    names = list(system.coordinate_names)
    units = list(system.coordinate_units)
    ax.set_xlabel(f"{names[0]} (rad)" if units[0] == "rad" else f"{names[0]} ({units[0]})")
    ax.set_ylabel(f"{names[1]} (rad)" if units[1] == "rad" else f"{names[1]} ({units[1]})")
    return scale


def sphere_geodesic_figure(
    system: FixedBaseSystem,
    chart_line: FloatArray,
    geodesic: FloatArray,
    view: tuple[float, float] = (0.0, 0.45),
    step: float = 0.25,
    fig: Figure | None = None,
) -> Figure:
    """Fig. 2.2: a straight chart line and the geodesic, in the chart and on the sphere.

    Parameters
    ----------
    system : FixedBaseSystem
        The ``sphere`` system.
    chart_line, geodesic : ndarray, shape=(m, 2)
        The two curves in (longitude, latitude), rad.
    view : (float, float)
        Viewer direction of the orthographic panel, rad.
    step : float
        Spacing of the metric-ellipse grid, rad.

    fig : Figure, optional
        Figure to draw into (its panels are added); default a new one.

    Returns
    -------
    Figure
    """
    if fig is None:
        fig = Figure(figsize=(12.0, 5.0), layout="constrained")
    ax_chart, ax_globe = fig.subplots(1, 2, gridspec_kw={"width_ratios": [1.45, 1.0]})
    lo = min(chart_line[:, 0].min(), geodesic[:, 0].min())
    hi = max(chart_line[:, 0].max(), geodesic[:, 0].max())
    top = max(chart_line[:, 1].max(), geodesic[:, 1].max())
    bottom = min(chart_line[:, 1].min(), geodesic[:, 1].min())
    curves = [
        Curve("straight chart line", chart_line, {"color": "C0", "ls": "--"}),
        Curve("geodesic (shortest path)", geodesic, {"color": "C3"}),
    ]
    lat_lo = np.floor((bottom - 0.3) / step) * step
    lat_hi = min(np.ceil((top + 0.2) / step) * step, 1.3)
    plot_sphere_chart(
        ax_chart,
        system,
        curves,
        (np.floor(lo / step) * step, np.ceil(hi / step) * step),
        (lat_lo, lat_hi),
        step=step,
    )
    for q, name in ((chart_line[0], "start"), (chart_line[-1], "goal")):
        ax_chart.plot(*q, marker="s", color="k", ms=5, zorder=5)
        ax_chart.annotate(
            name, q, xytext=(0, -12), textcoords="offset points", ha="center", fontsize=8
        )
    ax_chart.legend(
        loc="upper center", bbox_to_anchor=(0.5, -0.13), ncols=2, fontsize=8, frameon=False
    )
    ax_chart.set_title(
        "(a) longitude–latitude chart, metric ellipses $\\delta q^T M \\delta q = 1$"
    )
    radius = float(np.linalg.norm(embedded_points(system, chart_line[0])))
    xyz_line = embedded_points(system, chart_line)
    xyz_geo = embedded_points(system, geodesic)
    # the whole great circle through both endpoints, dashed (fig. 2.2b)
    pa, pb = xyz_geo[0] / radius, xyz_geo[-1] / radius
    normal = np.cross(pa, pb)
    normal /= np.linalg.norm(normal)
    other = np.cross(normal, pa)
    phi = np.linspace(0.0, 2.0 * np.pi, 721)
    circle = radius * (np.cos(phi)[:, None] * pa + np.sin(phi)[:, None] * other)
    plot_globe(
        ax_globe,
        radius,
        [
            Curve("great circle", circle, {"color": "C3", "ls": "--", "lw": 0.9}),
            Curve("straight chart line", xyz_line, {"color": "C0", "ls": "--"}),
            Curve("geodesic", xyz_geo, {"color": "C3", "lw": 2.2}),
        ],
        view=view,
    )
    sxy, _d = orthographic(xyz_geo[[0, -1]], *view)
    ax_globe.plot(sxy[:, 0], sxy[:, 1], ls="none", marker="s", color="k", ms=5, zorder=6)
    ax_globe.legend(
        loc="upper center", bbox_to_anchor=(0.5, -0.01), fontsize=8, ncols=3, frameon=False
    )
    ax_globe.set_title(f"(b) on the sphere (R = {radius:g} m), orthographic view")
    return fig


def sphere_gimbal_figure(
    gimbal: FixedBaseSystem,
    curves: Sequence[Curve],
    curves_3d: Sequence[Curve],
    effort_series: Sequence[tuple[str, FloatArray, FloatArray, Mapping[str, Any]]],
    lon_range: tuple[float, float],
    lat_range: tuple[float, float],
    view: tuple[float, float] = (0.0, 0.35),
    step: float = 0.2,
    markers: FloatArray | None = None,
    fig: Figure | None = None,
) -> Figure:
    """Fig. 3.1: thrust-optimal (great circle) and gimbal-torque-optimal paths.

    Parameters
    ----------
    gimbal : FixedBaseSystem
        The ``gimbal`` system (its metric and everted ellipses are drawn).
    curves : sequence of Curve
        Paths in the (yaw, pitch) = (longitude, latitude) chart.
    curves_3d : sequence of Curve
        The same paths as 3-D points for the surface panel.
    effort_series : sequence of (label, t, rate, style)
        Gimbal ``‖τ‖²`` against time for panel (c).
    lon_range, lat_range : (float, float)
        Chart window, rad.
    view : (float, float)
        Viewer direction of the surface panel, rad.
    step : float
        Ellipse grid spacing in the chart, rad.
    markers : ndarray, shape=(k, 2), optional
        Extra chart points to mark (the full-dynamics baseline's knots).

    fig : Figure, optional
        Figure to draw into (its panels are added); default a new one.

    Returns
    -------
    Figure
    """
    if fig is None:
        fig = Figure(figsize=(15.5, 5.0), layout="constrained")
    ax_chart, ax_globe, ax_rate = fig.subplots(
        1, 3, gridspec_kw={"width_ratios": [1.45, 1.0, 0.95]}
    )
    plot_sphere_chart(ax_chart, gimbal, curves, lon_range, lat_range, step=step)
    if markers is not None:
        every = max(1, len(markers) // 15)
        ax_chart.plot(
            markers[::every, 0],
            markers[::every, 1],
            ls="none",
            marker="x",
            ms=5,
            color="C1",
            zorder=6,
            label=(
                "full-dynamics baseline (knots)"
                if every == 1
                else f"full-dynamics baseline (every {every}th knot)"
            ),
        )
    ax_chart.legend(
        loc="upper center", bbox_to_anchor=(0.5, -0.13), ncols=2, fontsize=8, frameon=False
    )
    ax_chart.set_title("(a) yaw–pitch chart, metric ellipses $\\delta q^T M \\delta q = 1$")
    radius = float(np.linalg.norm(embedded_points(gimbal, curves[0].points[0])))
    lons = np.arange(-np.pi, np.pi - 1e-9, np.pi / 6)
    lats = np.arange(-4, 5) * np.pi / 12
    grid = np.stack(np.meshgrid(lons, lats), axis=-1).reshape(-1, 2)
    plot_globe(
        ax_globe,
        radius,
        curves_3d,
        view=view,
        ellipse_centres=grid,
        ellipse_forms=surface_everted_forms(gimbal, grid),
    )
    ax_globe.plot([], [], color="C2", lw=0.8, label="gimbal torque ellipses")
    ax_globe.legend(
        loc="upper center", bbox_to_anchor=(0.5, -0.01), fontsize=8, ncols=2, frameon=False
    )
    ax_globe.set_title(f"(b) on the sphere (R = {radius:g} m) with everted ellipses")
    for label, t, rate, style in effort_series:
        ax_rate.plot(t, rate, label=label, **{"lw": 1.6, **dict(style)})
    ax_rate.set_xlabel("time t (s)")
    units = list(gimbal.effort_units or ["N·m"])
    ax_rate.set_ylabel(f"gimbal ‖τ‖² (({units[0]})²)")
    ax_rate.set_ylim(bottom=0.0)
    ax_rate.set_xlim(left=0.0)
    ax_rate.grid(alpha=0.3)
    ax_rate.legend(fontsize=8, loc="upper center")
    ax_rate.set_title("(c) squared gimbal torque")
    return fig
