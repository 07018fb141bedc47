"""A robot arm's motions side by side: end-effector paths in 3-D and the torque they need.

(a) the end-effector paths of several plans of the same move, the arm drawn at the start and
the goal, and the everted (torque) ellipsoids of the end effector at a few instants of one plan
(scaled to the plot, the scale in the legend); (b) ``‖τ(t)‖`` of every plan; (c) each joint's
speed over its limit for every plan. Figures take results; nothing here solves.
"""

from __future__ import annotations

from collections.abc import Mapping

import numpy as np
from matplotlib.figure import Figure

from geomotion.mechanics import FixedBaseSystem
from geomotion.planning.task_ellipsoids import TaskEllipsoids
from geomotion.trajectory import AnyTrajectory

__all__ = ["plot_robot_motions", "plot_tip_ellipsoids"]

_COLOURS = ("C0", "C3", "C2", "C1", "C4", "C5")


def _sphere(resolution: int = 14) -> np.ndarray:
    u, v = np.meshgrid(np.linspace(0, 2 * np.pi, resolution), np.linspace(0, np.pi, resolution))
    return np.stack([np.cos(u) * np.sin(v), np.sin(u) * np.sin(v), np.cos(v)])


def _draw_ellipsoids(ax: object, ellipsoids: TaskEllipsoids, span: float) -> str:
    """Draw the ellipsoids scaled so the largest semi-axis is 8 % of ``span``; the scale text."""
    longest = float(ellipsoids.semi_axes.max())
    scale = 0.08 * span / longest if longest > 0 else 1.0
    unit = _sphere()
    for centre, axes in zip(ellipsoids.centres, ellipsoids.axes, strict=True):
        surface = np.einsum("ij,jkl->ikl", axes * scale, unit) + centre[:, None, None]
        ax.plot_surface(*surface, color="0.55", alpha=0.25, linewidth=0)  # type: ignore[attr-defined]
    return f"{scale * 1e3:.3g} mm per m/s²"


def plot_robot_motions(
    system: FixedBaseSystem,
    motions: Mapping[str, AnyTrajectory],
    ellipsoids: TaskEllipsoids | None = None,
    title: str = "",
) -> Figure:
    """End-effector paths, torque norms and speed ratios of several motions of one robot.

    Parameters
    ----------
    system : FixedBaseSystem
        The robot (forward kinematics, inverse dynamics, limits, linkage).
    motions : mapping of str to Trajectory
        Label → trajectory (same start, goal and duration).
    ellipsoids : TaskEllipsoids, optional
        Everted ellipsoids to draw along the first motion.
    title : str
        Figure title.

    Returns
    -------
    matplotlib.figure.Figure
    """
    robot = system
    fig = Figure(figsize=(13.0, 4.8), layout="constrained")
    grid = fig.add_gridspec(2, 2, width_ratios=(1.15, 1.0))
    ax3 = fig.add_subplot(grid[:, 0], projection="3d")
    ax_tau = fig.add_subplot(grid[0, 1])
    ax_speed = fig.add_subplot(grid[1, 1])
    first = next(iter(motions.values()))
    t = first.sample(401)
    limits = np.asarray(robot.velocity_limit, dtype=float)
    for (label, traj), colour in zip(motions.items(), _COLOURS, strict=False):
        q, qd, qdd = traj.evaluate(t)
        x = robot.forward_kinematics(q)
        ax3.plot(*x.T, color=colour, lw=2, label=label)
        effort = robot.actuator_effort(q, qd, qdd)
        ax_tau.plot(t, np.linalg.norm(effort, axis=1), color=colour, label=label)
        ratio = np.abs(qd) / np.where(np.isfinite(limits), limits, np.inf)
        ax_speed.plot(t, ratio.max(axis=1), color=colour, label=label)
    q_ends = first.evaluate(np.array([t[0], t[-1]]))[0]
    for q_end, style in zip(q_ends, ("-", "--"), strict=True):
        for line in robot.linkage_points(q_end):
            ax3.plot(*line.T, color="0.2", ls=style, lw=1.2, marker="o", ms=3)
    drawn = np.concatenate([robot.linkage_points(q)[0] for q in q_ends])
    span = float(np.ptp(drawn, axis=0).max())
    if ellipsoids is not None:
        scale = _draw_ellipsoids(ax3, ellipsoids, span)
        ax3.plot([], [], color="0.55", lw=6, alpha=0.4, label=f"torque ellipsoids ({scale})")
    ax3.plot([], [], color="0.2", marker="o", ms=3, label="arm at start (—) and goal (- -)")
    ax3.set_xlabel("x [m]")
    ax3.set_ylabel("y [m]")
    ax3.set_zlabel("z [m]")
    ax3.set_title("(a) end-effector paths", loc="left", fontweight="bold")
    ax3.legend(loc="upper left", fontsize=8, bbox_to_anchor=(0.0, 1.02))
    centre = 0.5 * (drawn.min(axis=0) + drawn.max(axis=0))
    for setter, middle in zip((ax3.set_xlim, ax3.set_ylim, ax3.set_zlim), centre, strict=True):
        setter(middle - 0.55 * span, middle + 0.55 * span)  # equal scales: a true 3-D picture
    ax3.set_box_aspect((1, 1, 1))
    ax_tau.set_ylabel("‖τ‖ [N·m]")
    ax_tau.set_title("(b) joint-torque norm (gravity included)", loc="left", fontweight="bold")
    ax_tau.legend(fontsize=8)
    ax_speed.axhline(1.0, color="0.3", ls=":", lw=1)
    ax_speed.set_xlabel("t [s]")
    ax_speed.set_ylabel(r"$\max_i\,|\dot q_i| / v_{\max,i}$")
    ax_speed.set_title("(c) fastest joint over its URDF limit", loc="left", fontweight="bold")
    for ax in (ax_tau, ax_speed):
        ax.grid(alpha=0.3)
    if title:
        fig.suptitle(title)
    return fig


def plot_tip_ellipsoids(system: FixedBaseSystem, ellipsoids: TaskEllipsoids) -> Figure:
    """The arm at each configuration of ``ellipsoids`` with its end-effector ellipsoid.

    Parameters
    ----------
    system : FixedBaseSystem
        The robot (its linkage).
    ellipsoids : TaskEllipsoids

    Returns
    -------
    matplotlib.figure.Figure
    """
    fig = Figure(figsize=(6.4, 5.6), layout="constrained")
    ax = fig.add_subplot(projection="3d")
    drawn = []
    for q, colour in zip(ellipsoids.q, _COLOURS * len(ellipsoids.q), strict=False):
        for line in system.linkage_points(q):
            ax.plot(*line.T, color=colour, lw=1.5, marker="o", ms=3)
            drawn.append(line)
    points = np.concatenate(drawn)
    span = float(np.ptp(points, axis=0).max())
    scale = _draw_ellipsoids(ax, ellipsoids, span)
    unit = "m/s" if ellipsoids.kind == "metric" else "m/s²"
    ax.plot([], [], color="0.55", lw=6, alpha=0.4,
            label=f"{ellipsoids.kind} ellipsoids ({scale.replace('m/s²', unit)})")  # fmt: skip
    centre = 0.5 * (points.min(axis=0) + points.max(axis=0))
    for setter, middle in zip((ax.set_xlim, ax.set_ylim, ax.set_zlim), centre, strict=True):
        setter(middle - 0.55 * span, middle + 0.55 * span)
    ax.set_box_aspect((1, 1, 1))
    ax.set_xlabel("x [m]")
    ax.set_ylabel("y [m]")
    ax.set_zlabel("z [m]")
    ax.legend(loc="upper left", fontsize=8)
    ax.set_title(f"{system.name}: end-effector {ellipsoids.kind} ellipsoids")
    return fig
