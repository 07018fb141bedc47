"""Figure of a paced gait (fig. 4.11): the curve over the CCF, waypoints and speeds."""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np
from matplotlib.collections import LineCollection
from matplotlib.figure import Figure

from geomotion.empirical.cartographic import CartographicMap
from geomotion.errors import InvalidParameterError
from geomotion.locomotion.fields import ShapeField
from geomotion.locomotion.gaits import Gait
from geomotion.locomotion.pacing import GaitPacing
from geomotion.plots.locomotion.primitives import plot_ccf

__all__ = ["PACING_FIGURE_GRID", "pacing_figure"]

#: grid points per axis of the curvature field :func:`pacing_figure` is drawn over
PACING_FIGURE_GRID = 41


def pacing_figure(
    curvature: ShapeField,
    chart: CartographicMap,
    gait: Gait,
    pacings: Sequence[GaitPacing],
    *,
    shape_unit: str = "rad",
    fig: Figure | None = None,
) -> Figure:
    """Fig. 4.11: a fixed gait paced for the path-length and the inertial cost.

    (a) the gait over the x-CCF with waypoints evenly spaced in time for both pacings; (b) the
    gait and its waypoints in coordinates normalised by the metric (the cartographic map, fig.
    4.11c), where distance corresponds closely to metric arc length; (c) the metric speed along
    the gait; (d) the shape velocities over one period.

    Parameters
    ----------
    curvature : ShapeField
        The ``ccf`` field of ``x`` (:func:`~geomotion.locomotion.fields.shape_field`).
    chart : CartographicMap
        Normalised coordinates of the same grid
        (:func:`~geomotion.locomotion.fields.cartographic_chart`).
    gait : Gait
        The fixed curve.
    pacings : sequence of GaitPacing
        One path-length and one inertial pacing of ``gait`` (:func:`pace_gait`), any order.
    shape_unit : str
        Unit of the shape variables (``rad`` or ``rad/m``).
    fig : Figure, optional
        Draw into this (empty) figure; default a new 17 × 4 in one.

    Returns
    -------
    Figure
    """
    by_cost = {p.cost_name: p for p in pacings}
    if set(by_cost) != {"inertial", "pathlength"}:
        raise InvalidParameterError(
            f"pacings must hold one inertial and one pathlength pacing, got {sorted(by_cost)}"
        )
    inertial, pathlength = by_cost["inertial"], by_cost["pathlength"]
    fig = fig or Figure(figsize=(17.0, 4.0), layout="constrained")
    ax_a, ax_n, ax_b, ax_c = fig.subplots(1, 4)
    axes = curvature.axes
    ccf = curvature.values
    pos = chart.normalized_positions
    ax_n.add_collection(
        LineCollection(
            [pos[i] for i in range(pos.shape[0])] + [pos[:, j] for j in range(pos.shape[1])],
            colors="0.85",
            linewidths=0.5,
        )
    )
    curve = chart.map_points(gait.point(np.linspace(0, 1, 400)))
    ax_n.plot(*np.vstack([curve, curve[:1]]).T, color="0.2", lw=1.2)
    unit = shape_unit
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
        mapped = chart.map_points(pts)
        ax_n.plot(mapped[:, 0], mapped[:, 1], marker, ms=4, color=colour, ls="none")
        ax_b.plot(pacing.phase, pacing.metric_speed, color=colour, label=label)
        t = np.linspace(0, pacing.period, 400, endpoint=False)
        _, rd, _ = pacing.paced.evaluate(t)
        ax_c.plot(t, rd[:, 0], color=colour, label=f"α̇1, {label}")
        ax_c.plot(t, rd[:, 1], color=colour, ls="--", label=f"α̇2, {label}")
    ax_a.set_xlabel(f"α1 ({unit})")
    ax_a.set_ylabel(f"α2 ({unit})")
    ax_a.legend(handles=marks, fontsize=7, loc="lower left")
    ax_a.set_title("(a) gait on D_x, points evenly in time", loc="left", fontsize=9)
    ax_n.set_aspect("equal")
    ax_n.autoscale()
    ax_n.set_xlabel(f"φ1 (normalised, {unit})")
    ax_n.set_ylabel(f"φ2 (normalised, {unit})")
    ax_n.set_title(
        f"(b) in normalised coordinates (distortion {chart.distortion_before:.2f} → "
        f"{chart.distortion_after:.2f})",
        loc="left",
        fontsize=9,
    )
    ax_b.set_xlabel("gait phase φ")
    ax_b.set_ylabel("metric speed |ṙ|_M")
    ax_b.set_title("(c) speed along the gait", loc="left", fontsize=9)
    ax_b.legend(fontsize=8)
    ax_b.grid(alpha=0.3)
    ax_c.set_xlabel("time (s)")
    ax_c.set_ylabel(f"shape velocity ({unit}/s)")
    ax_c.set_title("(d) shape velocities over one period", loc="left", fontsize=9)
    ax_c.legend(fontsize=7, ncol=2)
    ax_c.grid(alpha=0.3)
    ratio = inertial.costs.torque_squared / pathlength.costs.torque_squared
    fig.suptitle(
        f"{curvature.system}: pacing a fixed {gait.kind} gait (∫‖τ‖² inertial / path-length "
        f"pacing = {ratio:.3f})"
    )
    return fig
