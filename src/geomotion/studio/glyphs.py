"""Figure pieces both studio tabs draw the same way: ellipse glyph data and a legend below.

No physics: :func:`ellipse_glyphs` rescales an :class:`~geomotion.geometry.ellipses.EllipseField`
the library computed into the columns Bokeh's ellipse glyph takes.
"""

from __future__ import annotations

from typing import Any

import numpy as np

__all__ = ["ELLIPSE_FILL", "ellipse_glyphs", "legend_below"]

#: the largest ellipse's semi-major axis as a fraction of a lattice cell
ELLIPSE_FILL = 0.45


def ellipse_glyphs(field: Any, cell: float) -> dict[str, list[float]]:
    """An ellipse field as Bokeh ellipse columns, the largest filling ELLIPSE_FILL of a cell.

    Parameters
    ----------
    field : EllipseField
        Centres ``(..., 2)``, semi-axes and angles (:func:`~geomotion.geometry.ellipse_field`).
    cell : float
        Spacing of the lattice the centres lie on, plot units.

    Returns
    -------
    dict
        ``x``, ``y`` (centres), ``width``, ``height`` (full axes, plot units) and ``angle``
        (rad), one entry per ellipse.
    """
    major = np.ravel(np.asarray(field.semi_major, dtype=float))
    scale = ELLIPSE_FILL * cell / float(np.max(major))
    centres = np.asarray(field.centers, dtype=float).reshape(-1, 2)
    return {
        "x": centres[:, 0].tolist(),
        "y": centres[:, 1].tolist(),
        "width": (2.0 * scale * major).tolist(),
        "height": (2.0 * scale * np.ravel(field.semi_minor)).tolist(),
        "angle": np.ravel(np.asarray(field.angle, dtype=float)).tolist(),
    }


def legend_below(fig: Any, ncols: int | None = None) -> None:
    """Move a figure's legend under the plot, in rows, so that it hides no data.

    Parameters
    ----------
    fig : bokeh.plotting.figure
        A figure with a legend.
    ncols : int, optional
        Entries per row (default: all in one row).
    """
    legend = fig.legend[0]
    if legend in fig.center:
        fig.center.remove(legend)
    legend.orientation = "horizontal"
    legend.location = "center"
    legend.label_text_font_size = "9pt"
    legend.spacing = 12
    if ncols is not None:
        legend.ncols = ncols
    fig.add_layout(legend, "below")
