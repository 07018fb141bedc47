"""Generic figures of one plan and of ellipse fields (used by the CLI's ``--plot``)."""

from __future__ import annotations

import numpy as np
from matplotlib.figure import Figure

from geomotion.errors import GeomotionError
from geomotion.geometry import EllipseField
from geomotion.mechanics import Mechanism
from geomotion.planning.optimal import PlanResult
from geomotion.plots.ellipses import ellipse_grid, ellipse_scale, plot_ellipse_field

__all__ = ["plot_ellipse_grid", "plot_plan"]



def _axis_labels(system: Mechanism, space: str) -> tuple[str, str]:
    if space == "task":
        return (f"{system.task_label} x (m)", f"{system.task_label} y (m)")
    names, units = system.coordinate_names, system.coordinate_units
    return (f"{names[0]} ({units[0]})", f"{names[1]} ({units[1]})")


def plot_ellipse_grid(system: Mechanism, field: EllipseField, kind: str, space: str) -> Figure:
    """One panel with an ellipse field, labelled with the system's coordinates."""
    fig = Figure(figsize=(5.5, 5.0), layout="constrained")
    ax = fig.add_subplot()
    spacing = np.min(np.ptp(field.centers, axis=0)) / max(np.sqrt(len(field.centers)) - 1, 1)
    plot_ellipse_field(ax, field, ellipse_scale(field, spacing), color="tab:blue")
    ax.autoscale_view()
    xl, yl = _axis_labels(system, space)
    ax.set(xlabel=xl, ylabel=yl, aspect="equal")
    what = (
        "unit kinetic-energy velocities"
        if kind == "metric"
        else "accelerations per unit actuator effort"
    )
    ax.set_title(f"{system.name}: {kind} ellipses ({what}),\nscaled to the grid", fontsize=10)
    return fig


def plot_plan(result: PlanResult) -> Figure:
    """Path (task space if any, else joint chart) over everted ellipses, and efforts vs time."""
    system = result.system
    fig = Figure(figsize=(11, 4.5), layout="constrained")
    ax_path, ax_u = fig.subplots(1, 2)
    t, q, qd, qdd = result.dense(401)
    space = "task" if system.has_task_space and system.task_dim == 2 else "joint"
    path = system.forward_kinematics(q) if space == "task" else q
    if system.dim == 2:
        lo, hi = path.min(axis=0), path.max(axis=0)
        pad = 0.25 * max(float(np.max(hi - lo)), 1e-3)
        box = np.array([lo[0] - pad, hi[0] + pad, lo[1] - pad, hi[1] + pad])
        try:
            field = ellipse_grid(system, "everted", space, 9, box)
            plot_ellipse_field(ax_path, field, ellipse_scale(field, (box[1] - box[0]) / 8))
        except GeomotionError:
            pass
    ax_path.plot(path[:, 0], path[:, 1], color="tab:red", lw=2, label=f"{result.cost} plan")
    knots = system.forward_kinematics(result.q) if space == "task" else result.q
    ax_path.plot(
        knots[:: max(1, len(knots) // 20), 0],
        knots[:: max(1, len(knots) // 20), 1],
        "o",
        ms=3,
        color="tab:red",
        label="knots (pacing)",
    )
    way = system.forward_kinematics(result.waypoints) if space == "task" else result.waypoints
    ax_path.plot(way[:, 0], way[:, 1], "ks", ms=6, label="waypoints")
    xl, yl = _axis_labels(system, space)
    ax_path.set(xlabel=xl, ylabel=yl, aspect="equal")
    ax_path.legend(loc="best", fontsize=8)
    ax_path.set_title(f"{system.name}: path over everted (unit-effort) ellipses", fontsize=10)
    u = system.actuator_effort(q, qd, qdd)
    units = system.effort_units or ["N·m"] * system.dim
    for i in range(system.dim):
        ax_u.plot(t, u[:, i], label=f"{system.effort_label} {i + 1} ({units[i]})")
    ax_u.plot(t, np.sum(u**2, axis=1), "k--", lw=1, label="‖u‖²")
    ax_u.set(xlabel="time (s)", ylabel="actuator effort")
    ax_u.axhline(0, color="0.8", lw=0.8)
    ax_u.legend(fontsize=8)
    ax_u.set_title(f"∫‖u‖² dt = {result.costs.torque_squared:.4g}", fontsize=10)
    return fig
