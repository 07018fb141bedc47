"""Figures of the locomotion chapters (ch. 4, app. A): one topic module each.

* :mod:`~geomotion.plots.locomotion.primitives`: drawing primitives on shape space (curvature
  maps, connection arrows, metric ellipses, bodies);
* :mod:`~geomotion.plots.locomotion.fields`: field figures (figs. 4.4, A.4, ``geomotion field``);
* :mod:`~geomotion.plots.locomotion.gait`: optimised gaits (figs. 4.8–4.10);
* :mod:`~geomotion.plots.locomotion.pacing`: a paced gait (fig. 4.11);
* :mod:`~geomotion.plots.locomotion.embedding`: the metric as a surface in ℝ³ (fig. 4.12b);
* :mod:`~geomotion.plots.locomotion.contact_snake`: the contact snake of app. A.

Every figure takes computed results (and an optional ``ax``/``fig``), returns the Figure, and
never solves, optimises or integrates anything.
"""

from geomotion.plots.locomotion.contact_snake import (
    drag_force_figure,
    height_function_figure,
    sharpness_figure,
    wavelength_figure,
)
from geomotion.plots.locomotion.embedding import metric_surface_figure
from geomotion.plots.locomotion.fields import (
    field_figure,
    locomotor_field_figure,
    locomotor_figure,
    shape_field_figure,
)
from geomotion.plots.locomotion.gait import GAIT_ELLIPSE_GRID, GAIT_FIGURE_GRID, gait_figure
from geomotion.plots.locomotion.pacing import PACING_FIGURE_GRID, pacing_figure
from geomotion.plots.locomotion.primitives import (
    CCF_CMAP,
    COMPONENTS,
    FIELD_KINDS,
    plot_ccf,
    plot_connection_field,
    plot_metric_ellipses,
    plot_shapes,
    shape_unit,
)

__all__ = [
    "CCF_CMAP",
    "COMPONENTS",
    "FIELD_KINDS",
    "GAIT_ELLIPSE_GRID",
    "GAIT_FIGURE_GRID",
    "PACING_FIGURE_GRID",
    "drag_force_figure",
    "field_figure",
    "gait_figure",
    "height_function_figure",
    "locomotor_field_figure",
    "locomotor_figure",
    "metric_surface_figure",
    "pacing_figure",
    "plot_ccf",
    "plot_connection_field",
    "plot_metric_ellipses",
    "plot_shapes",
    "shape_field_figure",
    "shape_unit",
    "sharpness_figure",
    "wavelength_figure",
]
