"""Figures of the fixed-base studies of chapters 2–3 (figs. 2.2, 3.1–3.5).

Building blocks draw on a given :class:`~matplotlib.axes.Axes`; the ``*_figure`` functions make a
complete :class:`~matplotlib.figure.Figure`. Nothing is shown or saved.

Ellipse conventions
-------------------
*Metric ellipses* in a joint chart are the unit-energy velocities ``{δq : δqᵀ M δq = 1}``.
*Everted (torque) ellipses* are the accelerations reachable with unit actuator effort
``‖u‖² = τᵀ W τ``: in the joint chart ``{A : Aᵀ (M W M) A = 1}``; in a planar task space
``x = FK(q)`` with Jacobian ``Jx`` they are ``{a : aᵀ (Jx⁻ᵀ M W M Jx⁻¹) a = 1}`` (for a point mass
at the end effector ∝ the dissertation's ``J Jᵀ`` ellipses); on a sphere, in orthonormal
(east, north) surface coordinates with ``S = diag(R cos lat, R)``, ``S⁻ᵀ M W M S⁻¹``. Major axes are
the cheap directions. Fields are drawn to scale with each other, normalised so that the largest
semi-major axis on the grid fills a fixed fraction of the grid spacing (:func:`ellipse_scale`).
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from dataclasses import dataclass, field
from typing import Any

import numpy as np
from matplotlib.axes import Axes
from matplotlib.collections import LineCollection
from matplotlib.figure import Figure
from matplotlib.lines import Line2D
from numpy.typing import ArrayLike

from geomotion._typing import FloatArray
from geomotion.errors import GeomotionError, InvalidParameterError
from geomotion.geometry import EllipseField, ellipse_field
from geomotion.mechanics import Mechanism
from geomotion.planning.ellipses import ellipse_forms
from geomotion.planning.optimal import PlanResult
from geomotion.planning.racetrack import PacingResult, Racetrack
from geomotion.plots.ellipses import ellipse_scale, plot_ellipse_field
from geomotion.plots.racetrack import plot_racetrack

__all__ = [
    "Curve",
    "chart_metric_ellipses",
    "task_everted_ellipses",
    "surface_everted_forms",
    "ellipse_scale",
    "plot_ellipse_field",
    "orthographic",
    "plot_globe",
    "plot_sphere_chart",
    "draw_minitaur",
    "plot_task_paths",
    "plot_efforts",
    "racetrack_figure",
    "sphere_geodesic_figure",
    "sphere_gimbal_figure",
    "minitaur_paths_figure",
    "prismatic_leg_figure",
]


@dataclass(frozen=True)
class Curve:
    """A labelled curve to draw: points plus Matplotlib line style.

    Attributes
    ----------
    label : str
        Legend entry.
    points : ndarray, shape=(m, d)
        Joint-chart points (``d = n``) or task/embedding points, depending on the function.
    style : mapping
        Keyword arguments for :meth:`~matplotlib.axes.Axes.plot` (colour, linestyle, …).
    ticks : ndarray, shape=(k, d), optional
        Points marked along the curve (e.g. equal time steps, to show pacing).
    """

    label: str
    points: FloatArray
    style: Mapping[str, Any] = field(default_factory=dict)
    ticks: FloatArray | None = None


# --- ellipse fields ----------------------------------------------------------------------------


def chart_metric_ellipses(system: Mechanism, q: ArrayLike) -> EllipseField:
    """Metric (unit kinetic-energy velocity) ellipses ``δqᵀ M δq = 1`` at joint points ``q``.

    Parameters
    ----------
    system : Mechanism
        A two-coordinate mechanism.
    q : array_like, shape=(..., 2)
        Chart points, which are also the ellipse centres.

    Returns
    -------
    EllipseField
    """
    pts = np.asarray(q, dtype=float)
    return ellipse_field(pts, ellipse_forms(system, pts, "metric", "joint"))


def task_everted_ellipses(system: Mechanism, q: ArrayLike) -> EllipseField:
    """Task-space torque ellipses ``aᵀ (Jx⁻ᵀ M W M Jx⁻¹) a = 1`` at configurations ``q``.

    Parameters
    ----------
    system : Mechanism
        A two-coordinate mechanism with a planar task space.
    q : array_like, shape=(m, 2)
        Configurations; the ellipses are centred at ``FK(q)``.

    Returns
    -------
    EllipseField
        Semi-axes in m/s² per unit effort (the end-effector accelerations reachable with
        ``‖u‖ = 1``).
    """
    pts = np.asarray(q, dtype=float)
    return ellipse_field(
        system.forward_kinematics(pts), ellipse_forms(system, pts, "everted", "task")
    )


def surface_everted_forms(system: Mechanism, q: ArrayLike) -> FloatArray:
    """Everted forms ``S⁻ᵀ M W M S⁻¹`` of a sphere-like system in (east, north) coordinates.

    ``S = diag(R cos lat, R)`` maps ``(q̇_lon, q̇_lat)`` to the (east, north) velocity of the mass on
    the sphere of radius ``R = ‖embed(q)‖``; the unit ellipse of the returned form is the set of
    surface accelerations (m/s²) reachable with unit actuator effort.

    Parameters
    ----------
    system : Mechanism
        A system with coordinates (longitude, latitude) and an embedding (sphere, gimbal).
    q : array_like, shape=(..., 2)

    Returns
    -------
    ndarray, shape=(..., 2, 2)
    """
    pts = np.asarray(q, dtype=float)
    radius = np.linalg.norm(_embedded(system, pts), axis=-1)
    s_inv = np.zeros(pts.shape[:-1] + (2, 2))
    s_inv[..., 0, 0] = 1.0 / (radius * np.cos(pts[..., 1]))
    s_inv[..., 1, 1] = 1.0 / radius
    form = ellipse_forms(system, pts, "everted", "joint")
    out: FloatArray = np.swapaxes(s_inv, -1, -2) @ form @ s_inv
    return out


# --- the sphere --------------------------------------------------------------------------------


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


def _embedded(system: Mechanism, q: ArrayLike) -> FloatArray:
    """3-D positions of chart points (raises for systems without an embedding)."""
    xyz = system.embed(q)
    if xyz is None:
        raise InvalidParameterError(f"system {system.name!r} has no embedding in 3-D")
    return xyz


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
    system: Mechanism,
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
    system : Mechanism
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


# --- planar mechanisms -------------------------------------------------------------------------


def draw_minitaur(
    ax: Axes,
    system: Mechanism,
    q: ArrayLike,
    alpha: float = 1.0,
    label: str | None = None,
    color: str = "0.15",
) -> None:
    """Draw the Minitaur kite: hip at the origin, two proximal links L1, two distal links L2.

    Parameters
    ----------
    ax : Axes
    system : Mechanism
        The ``minitaur`` catalogue system (parameters ``L1``, ``L2``).
    q : array_like, shape=(2,)
        Motor angles ``(θ1, θ2)``, rad.
    alpha : float
        Opacity.
    label : str, optional
        Legend entry for the linkage.
    color : str
    """
    if "L1" not in system.params:
        raise InvalidParameterError("draw_minitaur needs the minitaur system (parameter L1)")
    qv = np.asarray(q, dtype=float).reshape(2)
    l1 = float(system.params["L1"])
    knees = l1 * np.stack([np.cos(qv), np.sin(qv)], axis=-1)
    toe = system.forward_kinematics(qv)
    for knee in knees:
        ax.plot(
            [0.0, knee[0]],
            [0.0, knee[1]],
            color=color,
            lw=3.0,
            alpha=alpha,
            solid_capstyle="round",
            zorder=5,
        )
        ax.plot([knee[0], toe[0]], [knee[1], toe[1]], color=color, lw=1.6, alpha=alpha, zorder=5)
    ax.plot(
        knees[:, 0],
        knees[:, 1],
        ls="none",
        marker="o",
        ms=4,
        mfc="white",
        mec=color,
        alpha=alpha,
        zorder=6,
    )
    ax.plot(
        [toe[0]],
        [toe[1]],
        ls="none",
        marker="o",
        ms=6,
        color=color,
        alpha=alpha,
        zorder=6,
        label=label,
    )


def _task_acceleration(plan: PlanResult, t: FloatArray) -> FloatArray:
    """End-effector acceleration ``ẍ = Jx q̈ + J̇x q̇`` at times ``t``, ``shape=(len(t), d)``."""
    qt, qd, qdd = plan.trajectory.evaluate(t)
    jac = plan.system.task_jacobian(qt)
    eps = 1e-6 * plan.duration  # J̇x by a central difference in time
    jp = plan.system.task_jacobian(plan.trajectory.evaluate(t + eps)[0])
    jm = plan.system.task_jacobian(plan.trajectory.evaluate(t - eps)[0])
    out: FloatArray = np.einsum("kij,kj->ki", jac, qdd) + np.einsum(
        "kij,kj->ki", (jp - jm) / (2 * eps), qd
    )
    return out


def _dense_task(plan: PlanResult, count: int) -> tuple[FloatArray, FloatArray]:
    _t, q, _qd, _qdd = plan.dense(count)
    return q, plan.system.forward_kinematics(q)


def plot_task_paths(
    ax: Axes,
    plans: Sequence[PlanResult],
    labels: Sequence[str],
    styles: Sequence[Mapping[str, Any]] | None = None,
    ticks: int = 11,
    arrows: int = 0,
    arrow_scale: float = 1.0,
) -> list[Line2D]:
    """End-effector paths of plans in the task plane, with equal-time tick marks.

    Parameters
    ----------
    ax : Axes
    plans : sequence of PlanResult
        Plans of systems with a planar task space.
    labels : sequence of str
        Legend entries, one per plan.
    styles : sequence of mapping, optional
        :meth:`~matplotlib.axes.Axes.plot` keywords per plan (colour, linestyle, marker for the
        ticks).
    ticks : int
        Number of equally spaced times (start and end included) marked on each path with the
        style's ``marker`` (their spacing shows the pacing); 0 or 1 for none.
    arrows : int
        Number of equally spaced interior times at which the end-effector acceleration is drawn
        as an arrow (fig. 3.4b); 0 for none.
    arrow_scale : float
        Arrow length per m/s² of acceleration (plot units).

    Returns
    -------
    list of Line2D
        One path line per plan (for legends).
    """
    if len(labels) != len(plans):
        raise InvalidParameterError("give one label per plan")
    lines: list[Line2D] = []
    for k, (plan, label) in enumerate(zip(plans, labels, strict=True)):
        style = dict(styles[k]) if styles is not None else {}
        marker = style.pop("marker", "o")
        ms = style.pop("markersize", 4.0)
        style.setdefault("lw", 1.8)
        style.setdefault("color", f"C{k}")
        style.setdefault("zorder", 4)
        per_tick = 60
        # dense samples at equal times; every per_tick-th one is a tick (the legend shows it)
        _q, x = _dense_task(plan, per_tick * (ticks - 1) + 1 if ticks > 1 else 801)
        tick_style: dict[str, Any] = (
            {"marker": marker, "markevery": per_tick, "ms": ms, "mfc": "white", "mew": 1.2}
            if ticks > 1
            else {}
        )
        (line,) = ax.plot(x[:, 0], x[:, 1], label=label, **style, **tick_style)
        lines.append(line)
        colour = line.get_color()
        if arrows > 0:
            t = np.linspace(0.0, plan.duration, arrows + 2)[1:-1]
            acc = _task_acceleration(plan, t)
            xt = plan.system.forward_kinematics(plan.trajectory.evaluate(t)[0])
            ax.quiver(
                xt[:, 0],
                xt[:, 1],
                arrow_scale * acc[:, 0],
                arrow_scale * acc[:, 1],
                angles="xy",
                scale_units="xy",
                scale=1.0,
                color=colour,
                width=0.004,
                headwidth=4,
                headlength=5,
                zorder=6,
            )
    return lines


def _task_grid_configs(
    system: Mechanism, xs: FloatArray, ys: FloatArray
) -> tuple[FloatArray, float]:
    """Reachable configurations of a task-space lattice and the lattice spacing."""
    q_list = []
    for y in ys:
        for x in xs:
            try:
                q_list.append(system.solve_inverse_kinematics([x, y]))
            except GeomotionError:
                continue
    spacing = float(min(np.min(np.diff(xs)), np.min(np.diff(ys))))
    return np.array(q_list), spacing


def plot_efforts(
    plans: Sequence[PlanResult],
    labels: Sequence[str],
    styles: Sequence[Mapping[str, Any]] | None = None,
    count: int = 401,
    extra: Sequence[tuple[str, FloatArray, FloatArray, Mapping[str, Any]]] = (),
) -> Figure:
    """Actuator efforts of plans against time: one panel per actuator and one of ``‖u‖²``.

    Parameters
    ----------
    plans : sequence of PlanResult
        Plans of the same system.
    labels : sequence of str
        Legend entries.
    styles : sequence of mapping, optional
        Line keywords per plan.
    count : int
        Samples per curve (efforts by inverse dynamics of the planned trajectory).
    extra : sequence of (label, t, u, style)
        Further effort histories to overlay (e.g. a full-dynamics baseline), ``u`` with
        ``shape=(len(t), n)``.

    Returns
    -------
    Figure
    """
    if not plans:
        raise InvalidParameterError("plot_efforts needs at least one plan")
    if len(labels) != len(plans):
        raise InvalidParameterError("give one label per plan")
    system = plans[0].system
    n = system.dim
    units = list(system.effort_units) if system.effort_units else [""] * n
    fig = Figure(figsize=(4.0 * (n + 1), 3.5), layout="constrained")
    axes = fig.subplots(1, n + 1)
    series: list[tuple[str, FloatArray, FloatArray, dict[str, Any]]] = []
    same = len(set(units)) == 1 and units[0]
    sq_unit = f"({units[0]})²" if same else "SI, mixed units"
    int_unit = f" {sq_unit}·s" if same else ""
    for k, (plan, label) in enumerate(zip(plans, labels, strict=True)):
        t, q, qd, qdd = plan.dense(count)
        u = plan.system.actuator_effort(q, qd, qdd)
        style: dict[str, Any] = dict(styles[k]) if styles is not None else {}
        style.setdefault("color", f"C{k}")
        style.pop("marker", None)
        style.pop("markersize", None)
        series.append(
            (f"{label} (∫‖u‖² dt = {plan.costs.torque_squared:.4g}{int_unit})", t, u, style)
        )
    for extra_label, t_extra, u_extra, extra_style in extra:
        series.append((extra_label, np.asarray(t_extra), np.asarray(u_extra), dict(extra_style)))
    for i in range(n):
        ax = axes[i]
        for label, t, u, style in series:
            ax.plot(t, u[:, i], label=label, **{"lw": 1.6, **style})
        ax.axhline(0.0, color="0.7", lw=0.6, zorder=0)
        unit = units[i]
        ax.set_ylabel(f"{system.effort_label} $u_{i + 1}$ ({unit})")
        ax.set_xlabel("time t (s)")
        ax.set_title(f"({chr(97 + i)}) {system.effort_label} {i + 1}")
    ax = axes[n]
    for label, t, u, style in series:
        ax.plot(t, np.sum(u**2, axis=1), label=label, **{"lw": 1.6, **style})
    ax.set_ylabel(f"‖u‖² ({sq_unit})")
    ax.set_xlabel("time t (s)")
    ax.set_title(f"({chr(97 + n)}) squared effort")
    ax.set_ylim(bottom=0.0)
    handles, leg_labels = axes[0].get_legend_handles_labels()
    fig.legend(
        handles,
        leg_labels,
        loc="outside lower center",
        ncols=min(len(series), 3),
        fontsize=9,
        frameon=False,
    )
    for a in axes:
        a.set_xlim(0.0, max(p.duration for p in plans))
        a.grid(alpha=0.3)
    return fig


# --- complete figures --------------------------------------------------------------------------


def racetrack_figure(results: Sequence[PacingResult], track: Racetrack | None = None) -> Figure:
    """Fig. 2.1 laid out for a long track: the track across the top, one profile per column.

    Parameters
    ----------
    results : sequence of PacingResult
        One speed profile per cost, on the same track.
    track : Racetrack, optional
        Default ``results[0].track``.

    Returns
    -------
    Figure
        Drawn by :func:`geomotion.plots.racetrack.plot_racetrack` into this layout.
    """
    n = len(results)
    if n == 0:
        raise InvalidParameterError("racetrack_figure needs at least one PacingResult")
    fig = Figure(figsize=(4.6 * n, 8.0), layout="constrained")
    grid = fig.add_gridspec(2, n, height_ratios=[1.0, 1.25])
    axes = [fig.add_subplot(grid[0, :])] + [fig.add_subplot(grid[1, k]) for k in range(n)]
    return plot_racetrack(results, track, axes=axes)


def sphere_geodesic_figure(
    system: Mechanism,
    chart_line: FloatArray,
    geodesic: FloatArray,
    view: tuple[float, float] = (0.0, 0.45),
    step: float = 0.25,
) -> Figure:
    """Fig. 2.2: a straight chart line and the geodesic, in the chart and on the sphere.

    Parameters
    ----------
    system : Mechanism
        The ``sphere`` system.
    chart_line, geodesic : ndarray, shape=(m, 2)
        The two curves in (longitude, latitude), rad.
    view : (float, float)
        Viewer direction of the orthographic panel, rad.
    step : float
        Spacing of the metric-ellipse grid, rad.

    Returns
    -------
    Figure
    """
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
    radius = float(np.linalg.norm(_embedded(system, chart_line[0])))
    xyz_line = _embedded(system, chart_line)
    xyz_geo = _embedded(system, geodesic)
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
    gimbal: Mechanism,
    curves: Sequence[Curve],
    curves_3d: Sequence[Curve],
    effort_series: Sequence[tuple[str, FloatArray, FloatArray, Mapping[str, Any]]],
    lon_range: tuple[float, float],
    lat_range: tuple[float, float],
    view: tuple[float, float] = (0.0, 0.35),
    step: float = 0.2,
    markers: FloatArray | None = None,
) -> Figure:
    """Fig. 3.1: thrust-optimal (great circle) and gimbal-torque-optimal paths.

    Parameters
    ----------
    gimbal : Mechanism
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

    Returns
    -------
    Figure
    """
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
    radius = float(np.linalg.norm(_embedded(gimbal, curves[0].points[0])))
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


def _workspace_circle(ax: Axes, radius: float, **style: Any) -> None:
    phi = np.linspace(0.0, 2.0 * np.pi, 361)
    ax.plot(radius * np.cos(phi), radius * np.sin(phi), **style)


def minitaur_paths_figure(
    system: Mechanism,
    plans: Sequence[PlanResult],
    labels: Sequence[str],
    styles: Sequence[Mapping[str, Any]],
    poses_of: int = 0,
    pose_times: Sequence[float] = (0.0, 0.5, 1.0),
    step: float = 0.04,
    rho_max_ellipses: float = 0.94,
    arrow_length: float = 0.045,
) -> Figure:
    """Figs. 3.2b/3.4b: toe paths over the task-space torque ellipses, with the leg drawn.

    Parameters
    ----------
    system : Mechanism
        The ``minitaur`` system.
    plans : sequence of PlanResult
    labels, styles : sequence
        Legend entries and line keywords per plan.
    poses_of : int
        Index of the plan whose poses are drawn.
    pose_times : sequence of float
        Fractions of the duration at which the leg is drawn.
    step : float
        Ellipse grid spacing, m.
    rho_max_ellipses : float
        Ellipses are drawn where the toe distance is at most this fraction of the outer
        workspace radius (they blow up at the stretched-kite singularity).
    arrow_length : float
        Length of the longest acceleration arrow, m (all arrows share one scale).

    Returns
    -------
    Figure
    """
    fig = Figure(figsize=(9.0, 6.0), layout="constrained")
    ax = fig.subplots()
    l1, l2 = float(system.params["L1"]), float(system.params["L2"])
    psi_min = float(system.params["psi_min"])
    rho_in = float(np.sqrt(l2**2 - l1**2))
    rho_out = float(l1 * np.cos(psi_min) + np.sqrt(l2**2 - (l1 * np.sin(psi_min)) ** 2))
    xs = np.arange(-0.28, 0.28 + 1e-9, step)
    ys = np.arange(-0.30, -0.02 + 1e-9, step)
    q_grid, spacing = _task_grid_configs(system, xs, ys)
    # leave out the near-singular rim of the workspace (the kite stretched straight)
    rho_grid = np.linalg.norm(system.forward_kinematics(q_grid), axis=-1)
    q_grid = q_grid[rho_grid <= rho_max_ellipses * rho_out]
    fld = task_everted_ellipses(system, q_grid)
    plot_ellipse_field(ax, fld, ellipse_scale(fld, spacing, 0.45), linewidth=0.8)
    _workspace_circle(ax, rho_in, color="C1", ls="-.", lw=1.0, zorder=2)
    _workspace_circle(ax, rho_out, color="0.45", ls="-.", lw=0.8, zorder=2)
    plan = plans[poses_of]
    for k, frac in enumerate(pose_times):
        qk, _qd, _qdd = plan.trajectory.evaluate(np.array([frac * plan.duration]))
        alpha = 0.35 + 0.55 * (1.0 - abs(2.0 * frac - 1.0))
        draw_minitaur(
            ax,
            system,
            qk[0],
            alpha=alpha,
            label="leg at t = 0, T/2, T (torque-optimal plan)" if k == 0 else None,
        )
    ax.plot(
        [0.0], [0.0], marker="P", color="k", ms=10, ls="none", zorder=7, label="hip (both motors)"
    )
    arrows = 6
    peak = 0.0
    for p in plans:
        t = np.linspace(0.0, p.duration, arrows + 2)[1:-1]
        peak = max(peak, float(np.max(np.linalg.norm(_task_acceleration(p, t), axis=-1))))
    plot_task_paths(
        ax,
        plans,
        labels,
        styles,
        ticks=15,
        arrows=arrows,
        arrow_scale=arrow_length / peak if peak > 0 else 1.0,
    )
    extra = [
        Line2D([], [], color="C1", ls="-.", lw=1.0),
        Line2D([], [], color="0.45", ls="-.", lw=0.8),
        Line2D([], [], color="0.62", lw=0.7),
        Line2D([], [], ls="none", marker="o", mfc="white", mec="0.3"),
    ]
    extra_labels = [
        f"ψ = π/2 limit (ρ = {rho_in:.3f} m)",
        f"ψ = ψ_min limit (ρ = {rho_out:.3f} m)",
        "torque ellipses $a^T J_x^{-T} M M J_x^{-1} a = 1$",
        f"equal time steps (Δt = {plan.duration / 14 * 1e3:.0f} ms)",
    ]
    handles, names = ax.get_legend_handles_labels()
    keep = [i for i, n in enumerate(names) if not n.startswith("_")]
    all_handles: list[Any] = [handles[i] for i in keep] + extra
    ax.legend(
        all_handles,
        [names[i] for i in keep] + extra_labels,
        loc="upper left",
        bbox_to_anchor=(1.01, 1.0),
        fontsize=8,
        framealpha=0.95,
    )
    ax.set_aspect("equal")
    ax.set_xlim(-0.32, 0.32)
    ax.set_ylim(-0.32, 0.035)
    ax.set_xlabel("toe x (m)")
    ax.set_ylabel("toe y (m)")
    ax.set_title("Minitaur toe paths (arrows: toe acceleration)")
    return fig


def prismatic_leg_figure(
    system: Mechanism,
    plans: Sequence[PlanResult],
    labels: Sequence[str],
    styles: Sequence[Mapping[str, Any]],
    step: float = 0.2,
    r_min_grid: float = 0.45,
    zoom: tuple[float, float, float, float] | None = (-0.7, -0.5, 0.5, 0.7),
) -> Figure:
    """Fig. 3.3: four interpolations of a prismatic leg's tip through three points.

    Parameters
    ----------
    system : Mechanism
        The ``prismatic-leg`` system.
    plans : sequence of PlanResult
        Via-point plans through the same waypoints.
    labels, styles : sequence
        Legend entries and line keywords (colour, linestyle, marker) per plan.
    step : float
        Ellipse grid spacing, m.
    r_min_grid : float
        Ellipses are drawn only where the leg is at least this long, m (they grow as 1/r).
    zoom : (float, float, float, float), optional
        ``(x0, x1, y0, y1)`` of an inset that magnifies the paths, m (None: no inset).

    Returns
    -------
    Figure
    """
    fig = Figure(figsize=(9.5, 6.0), layout="constrained")
    ax = fig.subplots()
    xs = np.arange(-1.4, 1.4 + 1e-9, step)
    ys = np.arange(-0.2, 1.4 + 1e-9, step)
    q_grid, spacing = _task_grid_configs(system, xs, ys)
    keep = q_grid[:, 1] >= r_min_grid
    fld = task_everted_ellipses(system, q_grid[keep])
    plot_ellipse_field(ax, fld, ellipse_scale(fld, spacing, 0.45))
    plot_task_paths(ax, plans, labels, styles, ticks=11)
    if zoom is not None:
        inset = ax.inset_axes((0.075, 0.56, 0.2, 0.38), zorder=10)
        plot_task_paths(inset, plans, labels, styles, ticks=11)
        inset.set_xlim(zoom[0], zoom[1])
        inset.set_ylim(zoom[2], zoom[3])
        inset.set_aspect("equal")
        inset.tick_params(labelsize=7)
        inset.locator_params(nbins=3)
        inset.text(
            0.96,
            0.04,
            "zoom",
            transform=inset.transAxes,
            ha="right",
            va="bottom",
            fontsize=8,
            color="0.3",
        )
        inset.set_facecolor("white")
        ax.indicate_inset_zoom(inset, edgecolor="0.3")
    wp = system.forward_kinematics(plans[0].waypoints)
    ax.plot(
        wp[:, 0], wp[:, 1], ls="none", marker="*", ms=13, color="k", zorder=7, label="waypoints"
    )
    ax.plot([0.0], [0.0], marker="P", color="k", ms=10, ls="none", zorder=7, label="pivot")
    handles, names = ax.get_legend_handles_labels()
    handles += [
        Line2D([], [], color="0.62", lw=0.7),
        Line2D([], [], ls="none", marker="o", mfc="white", mec="0.3"),
    ]
    names += ["torque ellipses (unit effort)", "equal time steps (Δt = T/10)"]
    ax.legend(
        handles, names, loc="upper left", bbox_to_anchor=(1.01, 1.0), fontsize=8, framealpha=0.95
    )
    ax.set_aspect("equal")
    ax.set_xlim(-1.5, 1.5)
    ax.set_ylim(-0.3, 1.5)
    ax.set_xlabel("tip x (m)")
    ax.set_ylabel("tip y (m)")
    ax.set_title("Prismatic leg: interpolations through three points")
    return fig
