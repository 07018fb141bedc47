"""Figures of planar legs (figs. 3.2–3.5): toe paths over torque ellipses, efforts over time.

Ellipse fields come from :mod:`geomotion.planning.ellipses`; see there for their conventions.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from typing import Any

import numpy as np
from matplotlib.axes import Axes
from matplotlib.figure import Figure
from matplotlib.lines import Line2D
from numpy.typing import ArrayLike

from geomotion._typing import FloatArray
from geomotion.errors import InvalidParameterError
from geomotion.mechanics import FixedBaseSystem
from geomotion.planning.ellipses import (
    task_everted_ellipses,
    task_lattice_configurations,
)
from geomotion.planning.result import PlanResult
from geomotion.plots.fixed_base.ellipses import ellipse_scale, plot_ellipse_field
from geomotion.systems.catalogue import minitaur_toe_radius

__all__ = [
    "draw_minitaur",
    "plot_task_paths",
    "plot_efforts",
    "minitaur_paths_figure",
    "prismatic_leg_figure",
]


def draw_minitaur(
    ax: Axes,
    system: FixedBaseSystem,
    q: ArrayLike,
    alpha: float = 1.0,
    label: str | None = None,
    color: str = "0.15",
) -> None:
    """Draw the Minitaur kite: hip at the origin, two proximal links L1, two distal links L2.

    Parameters
    ----------
    ax : Axes
    system : FixedBaseSystem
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


def plot_efforts(
    plans: Sequence[PlanResult],
    labels: Sequence[str],
    styles: Sequence[Mapping[str, Any]] | None = None,
    count: int = 401,
    extra: Sequence[tuple[str, FloatArray, FloatArray, Mapping[str, Any]]] = (),
    fig: Figure | None = None,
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

    fig : Figure, optional
        Figure to draw into (its panels are added); default a new one.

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
    if fig is None:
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


def _workspace_circle(ax: Axes, radius: float, **style: Any) -> None:
    phi = np.linspace(0.0, 2.0 * np.pi, 361)
    ax.plot(radius * np.cos(phi), radius * np.sin(phi), **style)


def minitaur_paths_figure(
    system: FixedBaseSystem,
    plans: Sequence[PlanResult],
    labels: Sequence[str],
    styles: Sequence[Mapping[str, Any]],
    poses_of: int = 0,
    pose_times: Sequence[float] = (0.0, 0.5, 1.0),
    step: float = 0.04,
    rho_max_ellipses: float = 0.94,
    arrow_length: float = 0.045,
    fig: Figure | None = None,
) -> Figure:
    """Figs. 3.2b/3.4b: toe paths over the task-space torque ellipses, with the leg drawn.

    Parameters
    ----------
    system : FixedBaseSystem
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

    fig : Figure, optional
        Figure to draw into (its panels are added); default a new one.

    Returns
    -------
    Figure
    """
    if fig is None:
        fig = Figure(figsize=(9.0, 6.0), layout="constrained")
    ax = fig.subplots()
    l1, l2 = float(system.params["L1"]), float(system.params["L2"])
    psi_min = float(system.params["psi_min"])
    psi_max = float(system.params.get("psi_max", np.pi / 2))
    rho_in = minitaur_toe_radius(psi_max, l1, l2)
    rho_out = minitaur_toe_radius(psi_min, l1, l2)
    xs = np.arange(-0.28, 0.28 + 1e-9, step)
    ys = np.arange(-0.30, -0.02 + 1e-9, step)
    q_grid, spacing = task_lattice_configurations(system, xs, ys)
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
    system: FixedBaseSystem,
    plans: Sequence[PlanResult],
    labels: Sequence[str],
    styles: Sequence[Mapping[str, Any]],
    step: float = 0.2,
    r_min_grid: float = 0.45,
    zoom: tuple[float, float, float, float] | None = (-0.7, -0.5, 0.5, 0.7),
    fig: Figure | None = None,
) -> Figure:
    """Fig. 3.3: four interpolations of a prismatic leg's tip through three points.

    Parameters
    ----------
    system : FixedBaseSystem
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

    fig : Figure, optional
        Figure to draw into (its panels are added); default a new one.

    Returns
    -------
    Figure
    """
    if fig is None:
        fig = Figure(figsize=(9.5, 6.0), layout="constrained")
    ax = fig.subplots()
    xs = np.arange(-1.4, 1.4 + 1e-9, step)
    ys = np.arange(-0.2, 1.4 + 1e-9, step)
    q_grid, spacing = task_lattice_configurations(system, xs, ys)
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
