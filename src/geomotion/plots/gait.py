"""Figure of an optimised gait (figs. 4.8–4.10): over the CCF and over the metric ellipses."""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np
from matplotlib.figure import Figure

from geomotion.locomotion import constraint_curvature, shape_grid
from geomotion.locomotion.connection import Connection
from geomotion.locomotion.gait_optimizer import GaitResult
from geomotion.locomotion.paced_gait import PacedGait
from geomotion.plots.locomotion import plot_ccf, plot_metric_ellipses

__all__ = ["gait_figure"]

_COMPONENT = {"x": 0, "y": 1, "theta": 2}
_OTHERS = ("#d95f02", "#1b9e77", "#7570b3")


def gait_figure(
    connection: Connection,
    result: GaitResult,
    initial: PacedGait,
    grid: int = 41,
    *,
    others: Sequence[tuple[str, GaitResult]] = (),
    shape_unit: str = "rad",
) -> Figure:
    """An optimised gait against its initial guess (figs. 4.8–4.10).

    (a) over the CCF of the optimised direction, waypoints evenly spaced in time; (b) over the
    metric's Tissot ellipses. ``others`` are further optimised gaits drawn with them (label,
    result), e.g. the maximum-displacement gait beside the maximum-efficiency one.
    """
    fig = Figure(figsize=(11.0, 4.6), layout="constrained")
    ax_a, ax_b = fig.subplots(1, 2)
    axes, mesh = shape_grid([connection.shape_range] * 2, grid)
    values = connection.values(mesh)
    index = _COMPONENT[result.direction]
    unit = "rad" if index == 2 else "m"
    label = {0: "D_x", 1: "D_y", 2: "D_θ"}[index]
    plot_ccf(
        ax_a,
        axes,
        constraint_curvature(values)[..., index, 0],
        label=f"{label} ({unit}/({shape_unit})²)",
    )
    coarse_axes, coarse = shape_grid([connection.shape_range] * 2, 9)
    plot_metric_ellipses(
        ax_b, coarse.reshape(-1, 2), connection.values(coarse).metric.reshape(-1, 2, 2)
    )
    t = np.linspace(0, 1, 300)
    drawn = [(f"optimised ({result.objective})", result, "#1f5fbf")]
    drawn += [(name, other, colour) for (name, other), colour in zip(others, _OTHERS, strict=False)]
    for ax in (ax_a, ax_b):
        start, _, _ = initial.evaluate(t)
        ax.plot(start[:, 0], start[:, 1], "--", color="0.35", lw=1.0, label="initial")
        for name, res, colour in drawn:
            curve, _, _ = res.gait.evaluate(t)
            ax.plot(curve[:, 0], curve[:, 1], "-", color=colour, lw=1.8, label=name)
            pts = res.gait.waypoints
            ax.plot(pts[:, 0], pts[:, 1], "o", ms=3.5, color=colour)
        ax.set_xlabel(f"{connection.shape_labels[0]} ({shape_unit})")
        ax.set_ylabel(f"{connection.shape_labels[1]} ({shape_unit})")
        ax.set_xlim(*connection.shape_range)
        ax.set_ylim(*connection.shape_range)
        ax.set_aspect("equal")
    curves = [line for line in ax_a.lines if not str(line.get_label()).startswith("_")]
    ax_a.legend(fontsize=8, loc="lower left", handles=curves)
    ax_a.set_title(f"(a) over the {result.direction} curvature", loc="left", fontsize=10)
    ax_b.set_title(
        "(b) over the metric ellipses; dots evenly spaced in time", loc="left", fontsize=10
    )
    g = result.displacement
    fig.suptitle(
        f"{result.system} ({result.frame} frame): max {result.objective} in {result.direction}, "
        f"{result.cost_name} cost — g = ({g[0]:.3g}, {g[1]:.3g}, {g[2]:.3g}), "
        f"η = {result.efficiency:.4g} (initial {result.initial_efficiency:.4g})"
    )
    return fig
