"""Figures of chapter 5 (the tethered puck), by topic; each takes results and draws them.

Every function takes result objects of :mod:`geomotion.impact` (and an optional ``fig``), returns
the :class:`~matplotlib.figure.Figure` and never solves or simulates anything. Angles are drawn
in degrees, velocities in m/s, spins in rad/s; frame conventions are those of
:mod:`geomotion.impact.puck`.

* :mod:`~geomotion.plots.impact.sweeps` — fig. 5.7 a–f, the hodograph, ``bounce-sweep --plot``;
* :mod:`~geomotion.plots.impact.ellipse` — figs. 5.9–5.11 and ``bounce --plot``;
* :mod:`~geomotion.plots.impact.trajectory` — one full hybrid bounce;
* :mod:`~geomotion.plots.impact.spring` — figs. 5.5, 5.12, 5.14;
* :mod:`~geomotion.plots.impact.experiment` — figs. 5.15–5.16.
"""

from geomotion.plots.impact.ellipse import bounce_figure, energy_ellipse_figure
from geomotion.plots.impact.experiment import DeflectionCurve, experiment_comparison_figure
from geomotion.plots.impact.spring import (
    convergence_figure,
    restitution_figure,
    tether_error_figure,
)
from geomotion.plots.impact.sweeps import (
    LocusPanel,
    OffsetMark,
    SweepPanel,
    bounce_hodograph_figure,
    offset_locus_figure,
    offset_sweep_figure,
    sweep_figure,
)
from geomotion.plots.impact.trajectory import hybrid_trajectory_figure

__all__ = [
    "DeflectionCurve",
    "LocusPanel",
    "OffsetMark",
    "SweepPanel",
    "bounce_figure",
    "bounce_hodograph_figure",
    "convergence_figure",
    "energy_ellipse_figure",
    "experiment_comparison_figure",
    "hybrid_trajectory_figure",
    "offset_locus_figure",
    "offset_sweep_figure",
    "restitution_figure",
    "sweep_figure",
    "tether_error_figure",
]
