"""Figure of one plan: its path over everted ellipses and its efforts (``plan --plot``)."""

from __future__ import annotations

import numpy as np
from matplotlib.figure import Figure

from geomotion.planning.ellipses import EllipseGrid, chart_axis_labels, plan_space
from geomotion.planning.optimal import PlanResult
from geomotion.plots.fixed_base.ellipses import ellipse_scale, plot_ellipse_field

__all__ = ["plot_plan"]


def plot_plan(
    result: PlanResult, ellipses: EllipseGrid | None = None, fig: Figure | None = None
) -> Figure:
    """Path (task space if any, else joint chart) over everted ellipses, and efforts vs time.

    Parameters
    ----------
    result : PlanResult
        The plan to draw (efforts by inverse dynamics of its trajectory).
    ellipses : EllipseGrid, optional
        Background field (:func:`geomotion.planning.ellipses.plan_ellipses`); none drawn if
        omitted.
    fig : Figure, optional
        Figure to draw two panels into; default a new 11 × 4.5 in figure.

    Returns
    -------
    Figure
    """
    system = result.system
    if fig is None:
        fig = Figure(figsize=(11, 4.5), layout="constrained")
    ax_path, ax_u = fig.subplots(1, 2)
    t, q, qd, qdd = result.dense(401)
    space = plan_space(result)
    path = system.forward_kinematics(q) if space == "task" else q
    if ellipses is not None:
        scale = ellipse_scale(ellipses.field, ellipses.spacing)
        plot_ellipse_field(ax_path, ellipses.field, scale)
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
    xl, yl = chart_axis_labels(system, space)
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
