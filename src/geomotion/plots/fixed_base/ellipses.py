"""Drawing ellipse (Tissot) fields computed by :mod:`geomotion.planning.ellipses`."""

from __future__ import annotations

from typing import TYPE_CHECKING, Any

import numpy as np
from matplotlib.axes import Axes
from matplotlib.collections import LineCollection
from matplotlib.figure import Figure

from geomotion.errors import InvalidParameterError
from geomotion.geometry import EllipseField

if TYPE_CHECKING:
    from geomotion.planning.ellipses import EllipseGrid

__all__ = ["ellipse_scale", "plot_ellipse_field", "plot_ellipse_grid"]


_ELLIPSE_STYLE: dict[str, Any] = {"color": "0.62", "linewidth": 0.7, "zorder": 1}


def ellipse_scale(field: EllipseField, spacing: float, fill: float = 0.45) -> float:
    """Drawing scale that makes the largest semi-major axis ``fill · spacing`` long.

    Parameters
    ----------
    field : EllipseField
        The field to draw.
    spacing : float
        Grid spacing in plot units.
    fill : float
        Fraction of the spacing taken by the largest semi-major axis (0.5 makes neighbours
        touch).

    Returns
    -------
    float
        Factor for :meth:`EllipseField.outline` (plot units per unit of the ellipse field).
    """
    largest = float(np.max(field.semi_major))
    if not (np.isfinite(largest) and largest > 0):
        raise InvalidParameterError("ellipse field has no finite semi-major axis")
    return fill * spacing / largest


def plot_ellipse_field(
    ax: Axes, field: EllipseField, scale: float = 1.0, points: int = 60, **style: Any
) -> LineCollection:
    """Draw the outlines of an ellipse field in a 2-D chart.

    Parameters
    ----------
    ax : Axes
        Where to draw.
    field : EllipseField
        The field, centres in the chart's units.
    scale : float
        Drawing scale (see :func:`ellipse_scale`).
    points : int
        Vertices per outline.
    **style
        LineCollection keywords; a light grey thin line by default.

    Returns
    -------
    LineCollection
        The outlines added to ``ax``.
    """
    outlines = field.outline(points, scale).reshape(-1, points, 2)
    lc = LineCollection(list(outlines), **{**_ELLIPSE_STYLE, **style})
    ax.add_collection(lc)
    return lc


def plot_ellipse_grid(grid: EllipseGrid, ax: Axes | None = None) -> Axes:
    """One panel with an ellipse field, labelled with the system's coordinates.

    Parameters
    ----------
    grid : EllipseGrid
        From :func:`geomotion.planning.ellipses.ellipse_grid`.
    ax : Axes, optional
        Where to draw; default a new 5.5 × 5 in figure.

    Returns
    -------
    Axes
        The panel drawn on (``ax.figure`` is the figure to save).
    """
    if ax is None:
        ax = Figure(figsize=(5.5, 5.0), layout="constrained").add_subplot()
    field = grid.field
    spacing = np.min(np.ptp(field.centers, axis=0)) / max(np.sqrt(len(field.centers)) - 1, 1)
    plot_ellipse_field(ax, field, ellipse_scale(field, spacing), color="tab:blue")
    ax.autoscale_view()
    xl, yl = grid.axis_labels
    ax.set(xlabel=xl, ylabel=yl, aspect="equal")
    what = (
        "unit kinetic-energy velocities"
        if grid.kind == "metric"
        else "accelerations per unit actuator effort"
    )
    ax.set_title(f"{grid.system}: {grid.kind} ellipses ({what}),\nscaled to the grid", fontsize=10)
    return ax
