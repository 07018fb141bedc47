"""Size ceilings of the locomotion front doors (issue 12), each raised by ``GEOMOTION_MAX_<NAME>``.

Measured on one core of the development machine (times and peak memory of the whole command):

* ``FIELD_NODES`` — grid points of a field (``grid ** n``): 250 000 (``--grid 500`` in two shape
  variables: 6 s, 0.7 GB; ``--grid 1001`` took 14 s and 2.5 GB, ``--grid 5000`` exhausts memory);
* ``SURFACE_NODES`` — nodes of the metric surface (``--kind surface``): 2500 (the relaxation
  took 16 s at 41 × 41 and 61 s at 61 × 61);
* ``FRAME_NODES`` — grid points of a minimum-perturbation frame: 100 000 (301 × 301: 4 s,
  0.6 GB); a 5-link chain at the default 41 points per axis would need 2.8 million;
* ``TABULATION_SHAPES`` — shapes at which a coupled-flow model is tabulated: 2500 (the default
  25 × 25 = 625 takes about 40 s at 96 panels, once; a 4-link coupled chain would need 15 625);
* ``WAYPOINTS`` — waypoints of a paced gait (``displacement``/``pacing --waypoints``): 1000
  (its cost matrices grow as N²: 15 s and 0.8 GB at 1000, over 60 s and 2.8 GB at 2000,
  24 GB at 10 000);
* ``GAIT_WAYPOINTS`` — waypoints of the gait optimiser: 64 (each SLSQP iteration is dense in
  them: 64 waypoints took 40 s to converge, 128 over a minute for 30 iterations);
* ``GAIT_ITERATIONS`` — optimiser iterations or flow steps: 100 000;
* ``PACING_NODES`` — nodes of the pacing problem: 8192 (9.5 s, 0.3 GB; 32 768: 24 s, 0.7 GB;
  131 072: 68 s, 2.4 GB);
* ``GAIT_SAMPLES`` — samples of a CSV gait, polygon vertices or Fourier harmonics: 100 000.
"""

from __future__ import annotations

import math
from collections.abc import Sequence

from geomotion.limits import check_size

__all__ = [
    "MAX_FIELD_NODES",
    "MAX_FRAME_NODES",
    "MAX_GAIT_ITERATIONS",
    "MAX_GAIT_SAMPLES",
    "MAX_OPTIMIZER_WAYPOINTS",
    "MAX_PACING_NODES",
    "MAX_SURFACE_NODES",
    "MAX_TABULATION_SHAPES",
    "MAX_WAYPOINTS",
    "check_grid_nodes",
    "check_optimizer_waypoints",
    "check_waypoints",
]

MAX_FIELD_NODES = 250_000
MAX_SURFACE_NODES = 2_500
MAX_FRAME_NODES = 100_000
MAX_TABULATION_SHAPES = 2_500
MAX_WAYPOINTS = 1_000
MAX_OPTIMIZER_WAYPOINTS = 64
MAX_GAIT_ITERATIONS = 100_000
MAX_PACING_NODES = 8_192
MAX_GAIT_SAMPLES = 100_000

_LIMITS = {
    "FIELD_NODES": (MAX_FIELD_NODES, "the field is evaluated and kept at every grid point"),
    "SURFACE_NODES": (MAX_SURFACE_NODES, "the surface relaxation grows as the nodes squared"),
    "FRAME_NODES": (MAX_FRAME_NODES, "the frame is solved on the whole grid at once"),
    "TABULATION_SHAPES": (
        MAX_TABULATION_SHAPES,
        "each shape of a coupled-flow model is a boundary-element solve of about 0.1 s",
    ),
}


def check_grid_nodes(counts: int | Sequence[int], dim: int, what: str, name: str) -> int:
    """Refuse a grid of ``counts`` points per axis in ``dim`` variables above ceiling ``name``.

    Parameters
    ----------
    counts : int or sequence of int
        Points per axis (one for all ``dim`` axes, or one per axis).
    dim : int
        Number of shape variables.
    what : str
        How the user named the grid (``"--grid"``).
    name : str
        ``FIELD_NODES``, ``SURFACE_NODES``, ``FRAME_NODES`` or ``TABULATION_SHAPES``.

    Returns
    -------
    int
        The number of grid points.
    """
    sizes = [int(counts)] * dim if isinstance(counts, int) else [int(c) for c in counts]
    nodes = math.prod(sizes)
    shown = "×".join(str(c) for c in sizes)
    default, why = _LIMITS[name]
    return check_size(nodes, f"{what} = {shown} points", name, default, why)


def check_waypoints(count: int, what: str = "waypoints") -> int:
    """Refuse more waypoints than :data:`MAX_WAYPOINTS` (``GEOMOTION_MAX_WAYPOINTS``).

    Parameters
    ----------
    count : int
        Waypoints of a paced gait.
    what : str
        How the user named them.

    Returns
    -------
    int
        ``count``.
    """
    return check_size(
        int(count),
        what,
        "WAYPOINTS",
        MAX_WAYPOINTS,
        "a paced gait's cost matrices grow as N²: about 0.8 GB at 1000",
    )


def check_optimizer_waypoints(count: int, what: str = "the gait's waypoints") -> int:
    """Refuse more optimiser waypoints than :data:`MAX_OPTIMIZER_WAYPOINTS`.

    Parameters
    ----------
    count : int
        Waypoints of the optimiser's gait.
    what : str
        How the user named them.

    Returns
    -------
    int
        ``count``.
    """
    return check_size(
        int(count),
        what,
        "GAIT_WAYPOINTS",
        MAX_OPTIMIZER_WAYPOINTS,
        "every optimiser iteration is dense in them: 64 took 40 s, 128 over a minute",
    )
