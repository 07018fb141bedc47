"""Figures of the spider-jumper chapter (ch. 6, figs. 6.4–6.8), by topic.

* :mod:`~geomotion.plots.jumping.jump`: one simulated jump (fig. 6.4; ``geomotion jump --plot``);
* :mod:`~geomotion.plots.jumping.launch`: launch angle against ``α₁``, ``ρ`` and ``L₃``
  (figs. 6.5–6.7) and against the aim direction (§6.7);
* :mod:`~geomotion.plots.jumping.regions`: jump types over ``(α₁, ρ)`` (fig. 6.8;
  ``geomotion jump-sweep --plot``).

Every function takes results of :mod:`geomotion.jumping` (or curves the studies computed from
them) and an optional ``fig`` or ``ax``, returns what it drew on and never simulates or solves.
Conventions are those of :mod:`geomotion.jumping.model`: the rear foot is the origin, the jump
goes towards ``+x``, ``α₁`` is the front-leg angle measured at the hip from the spring's line of
action, ``ρ`` the non-dimensional stiffness (eq. 6.1). Angles are drawn in degrees.
"""

from geomotion.plots.jumping import _style, jump, launch, regions
from geomotion.plots.jumping._style import *  # noqa: F403
from geomotion.plots.jumping.jump import *  # noqa: F403
from geomotion.plots.jumping.launch import *  # noqa: F403
from geomotion.plots.jumping.regions import *  # noqa: F403

__all__ = sorted(
    {
        *_style.__all__,
        *jump.__all__,
        *launch.__all__,
        *regions.__all__,
    }
)
