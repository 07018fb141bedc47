"""Figures of the fixed-base studies of chapters 2–3 (figs. 2.2, 3.1–3.5).

Building blocks draw on a given :class:`~matplotlib.axes.Axes`; the ``*_figure`` functions make a
complete :class:`~matplotlib.figure.Figure`. Nothing is shown or saved.

The figures evaluate ellipse fields through :mod:`geomotion.planning.ellipses` and draw plan
results; none solves or optimises anything. Topic modules:

* :mod:`~geomotion.plots.fixed_base.planar` and :mod:`~geomotion.plots.fixed_base.sphere` — the
  study figures of planar arms/legs and of the sphere and gimbal (figs. 2.2, 3.1–3.5);
* :mod:`~geomotion.plots.fixed_base.plan` — one plan (``geomotion plan --plot``);
* :mod:`~geomotion.plots.fixed_base.ellipses` — ellipse fields (``geomotion ellipses --plot``);
* :mod:`~geomotion.plots.fixed_base.racetrack` — fig. 2.1 (``geomotion racetrack --plot``);
* :mod:`~geomotion.plots.fixed_base.tracking` — PD tracking (§3.4.3, ``geomotion track --plot``).

Ellipse conventions
-------------------
*Metric ellipses* in a joint chart are the unit-energy velocities ``{δq : δqᵀ M δq = 1}``.
*Everted (torque) ellipses* are the accelerations reachable with unit actuator effort
``‖u‖² = τᵀ W τ``: in the joint chart ``{A : Aᵀ (M W M) A = 1}``; in a planar task space
``x = FK(q)`` with Jacobian ``Jx`` they are ``{a : aᵀ (Jx⁻ᵀ M W M Jx⁻¹) a = 1}`` (for a point mass
at the end effector ∝ the dissertation's ``J Jᵀ`` ellipses); on a sphere, in orthonormal
(east, north) surface coordinates with ``S = diag(R cos lat, R)``, ``S⁻ᵀ M W M S⁻¹``. Major axes are
the cheap directions. Fields are drawn to scale with each other, normalised so that the largest
semi-major axis on the grid fills a fixed fraction of the grid spacing (:func:`ellipse_scale`).
"""

from geomotion.plots.fixed_base._curve import Curve
from geomotion.plots.fixed_base.planar import (
    draw_minitaur,
    minitaur_paths_figure,
    plot_efforts,
    plot_task_paths,
    prismatic_leg_figure,
)
from geomotion.plots.fixed_base.sphere import (
    orthographic,
    plot_globe,
    plot_sphere_chart,
    sphere_geodesic_figure,
    sphere_gimbal_figure,
)

__all__ = [
    "Curve",
    "orthographic",
    "plot_globe",
    "plot_sphere_chart",
    "draw_minitaur",
    "plot_task_paths",
    "plot_efforts",
    "sphere_geodesic_figure",
    "sphere_gimbal_figure",
    "minitaur_paths_figure",
    "prismatic_leg_figure",
]
