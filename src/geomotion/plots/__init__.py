"""Figures, one package (or module) per chapter; each draws results and never solves anything.

* :mod:`geomotion.plots.fixed_base` — geometry of inertia and fixed-base planning (ch. 2–3);
* :mod:`geomotion.plots.locomotion` — moving-base locomotion and gaits (ch. 4, app. A);
* :mod:`geomotion.plots.impact` — the tethered puck (ch. 5);
* :mod:`geomotion.plots.jumping` — the jumping spider (ch. 6);
* :mod:`geomotion.plots.empirical` — empirical models (ch. 7).

Every figure function takes result objects and an optional ``ax`` or ``fig``, draws on it (or on a
new :class:`~matplotlib.figure.Figure`) and returns it; nothing is shown or saved here.
"""

__all__: list[str] = []
