"""Figure of a paced gait (fig. 4.11): the curve over the CCF, waypoints and speeds."""

from __future__ import annotations

import numpy as np
from matplotlib.figure import Figure

from geomotion.locomotion import constraint_curvature, shape_grid
from geomotion.locomotion.connection import Connection
from geomotion.locomotion.gaits import Gait
from geomotion.locomotion.pacing import GaitPacing, pace_gait
from geomotion.mechanics.locomotor import Locomotor
from geomotion.plots.locomotion import plot_ccf

__all__ = ["pacing_figure"]


def pacing_figure(
    locomotor: Locomotor, connection: Connection, gait: Gait, result: GaitPacing, grid: int = 41
) -> Figure:
    """Fig. 4.11: a fixed gait paced for the path-length and the inertial cost.

    (a) the gait over the x-CCF with waypoints evenly spaced in time for both pacings; (b) the
    metric speed along the gait; (c) the shape velocities over one period.
    """
    other = pace_gait(
        connection,
        gait,
        cost="pathlength" if result.cost_name == "inertial" else "inertial",
        period=result.period,
        waypoints=result.paced.count,
    )
    inertial, pathlength = (result, other) if result.cost_name == "inertial" else (other, result)
    fig = Figure(figsize=(13.0, 4.0), layout="constrained")
    ax_a, ax_b, ax_c = fig.subplots(1, 3)
    axes, mesh = shape_grid([connection.shape_range] * 2, grid)
    ccf = constraint_curvature(connection.values(mesh))[..., 0, 0]
    unit = "rad/m" if type(locomotor).__name__.endswith("Serpenoid") else "rad"
    plot_ccf(
        ax_a,
        axes,
        ccf,
        label=f"D_x (m/{unit}²)" if unit == "rad" else "D_x (m/(rad/m)²)",
        gait_points=gait.point(np.linspace(0, 1, 200)),
    )
    marks = []
    for pacing, colour, marker, label in (
        (pathlength, "#2c7fb8", "o", "path-length pacing"),
        (inertial, "#d95f02", "s", "inertial pacing"),
    ):
        pts = pacing.paced.waypoints[:: max(1, pacing.paced.count // 24)]
        marks += ax_a.plot(pts[:, 0], pts[:, 1], marker, ms=4, color=colour, label=label, ls="none")
        ax_b.plot(pacing.phase, pacing.metric_speed, color=colour, label=label)
        t = np.linspace(0, pacing.period, 400, endpoint=False)
        _, rd, _ = pacing.paced.evaluate(t)
        ax_c.plot(t, rd[:, 0], color=colour, label=f"α̇1, {label}")
        ax_c.plot(t, rd[:, 1], color=colour, ls="--", label=f"α̇2, {label}")
    ax_a.set_xlabel(f"α1 ({unit})")
    ax_a.set_ylabel(f"α2 ({unit})")
    ax_a.legend(handles=marks, fontsize=7, loc="lower left")
    ax_a.set_title("(a) gait on D_x, points evenly in time", loc="left", fontsize=9)
    ax_b.set_xlabel("gait phase φ")
    ax_b.set_ylabel("metric speed |ṙ|_M")
    ax_b.set_title("(b) speed along the gait", loc="left", fontsize=9)
    ax_b.legend(fontsize=8)
    ax_b.grid(alpha=0.3)
    ax_c.set_xlabel("time (s)")
    ax_c.set_ylabel(f"shape velocity ({unit}/s)")
    ax_c.set_title("(c) shape velocities over one period", loc="left", fontsize=9)
    ax_c.legend(fontsize=7, ncol=2)
    ax_c.grid(alpha=0.3)
    ratio = inertial.costs.torque_squared / pathlength.costs.torque_squared
    fig.suptitle(
        f"{connection.name}: pacing a fixed {gait.kind} gait (∫‖τ‖² inertial / path-length "
        f"pacing = {ratio:.3f})"
    )
    return fig
