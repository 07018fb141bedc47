"""Figure of an optimised gait (figs. 4.8–4.10): over the CCF and over the metric ellipses."""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np
from matplotlib.figure import Figure

from geomotion.locomotion.fields import ShapeField
from geomotion.locomotion.gait_result import GaitResult
from geomotion.locomotion.paced_gait import PacedGait
from geomotion.plots.locomotion.primitives import plot_ccf, plot_metric_ellipses

__all__ = ["GAIT_ELLIPSE_GRID", "GAIT_FIGURE_GRID", "gait_figure"]

_COMPONENT = {"x": 0, "y": 1, "theta": 2}
_OTHERS = ("#d95f02", "#1b9e77", "#7570b3")
#: grid points per axis of the curvature map and of the ellipse grid of :func:`gait_figure`
GAIT_FIGURE_GRID = 41
GAIT_ELLIPSE_GRID = 9


def gait_figure(
    curvature: ShapeField,
    metric: ShapeField,
    result: GaitResult,
    initial: PacedGait,
    *,
    others: Sequence[tuple[str, GaitResult]] = (),
    shape_unit: str = "rad",
    fig: Figure | None = None,
) -> Figure:
    """An optimised gait against its initial guess (figs. 4.8–4.10).

    (a) over the CCF of the optimised direction, waypoints evenly spaced in time; (b) over the
    metric's Tissot ellipses. ``others`` are further optimised gaits drawn with them (label,
    result), e.g. the maximum-displacement gait beside the maximum-efficiency one.

    Parameters
    ----------
    curvature : ShapeField
        ``ccf`` field of the optimised direction
        (:func:`~geomotion.locomotion.fields.shape_field`, ``grid=GAIT_FIGURE_GRID``).
    metric : ShapeField
        ``metric`` field whose grid nodes carry the ellipses (``grid=GAIT_ELLIPSE_GRID``).
    result : GaitResult
        The optimised gait.
    initial : PacedGait
        Its start, waypoints ``(N, 2)``.
    others : sequence of (str, GaitResult)
        Further gaits to draw, with labels.
    shape_unit : str
        Unit of the shape variables (``rad`` or ``rad/m``).
    fig : Figure, optional
        Draw into this (empty) figure; default a new 11 × 4.6 in one.

    Returns
    -------
    Figure
    """
    fig = fig or Figure(figsize=(11.0, 4.6), layout="constrained")
    ax_a, ax_b = fig.subplots(1, 2)
    index = _COMPONENT[result.direction]
    unit = "rad" if index == 2 else "m"
    label = {0: "D_x", 1: "D_y", 2: "D_θ"}[index]
    plot_ccf(ax_a, curvature.axes, curvature.values, label=f"{label} ({unit}/({shape_unit})²)")
    coarse = np.stack(np.meshgrid(*metric.axes, indexing="ij"), axis=-1)
    plot_metric_ellipses(ax_b, coarse.reshape(-1, 2), metric.values.reshape(-1, 2, 2))
    span = curvature.shape_range
    labels = curvature.shape_labels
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
        ax.set_xlabel(f"{labels[0]} ({shape_unit})")
        ax.set_ylabel(f"{labels[1]} ({shape_unit})")
        ax.set_xlim(*span)
        ax.set_ylim(*span)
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
