"""The drawn links of a fixed-base mechanism: polylines of its joints in the task plane.

A :class:`~geomotion.mechanics.mechanism.Mechanism` may declare ``linkage``: polylines whose
points (base, joints, tip) are functions of the coordinates — a serial chain's base, joints and
tip, the Minitaur's hip, knees and toe, the prismatic leg's pivot and tip. The studio draws the
mechanism from these points instead of recomputing its kinematics.
"""

from __future__ import annotations

import numpy as np
from numpy.typing import ArrayLike

from geomotion._typing import FloatArray
from geomotion.geometry import as_points
from geomotion.mechanics.fixed_base import FixedBaseSystem

__all__ = ["has_linkage", "linkage_points"]


def has_linkage(system: FixedBaseSystem) -> bool:
    """Whether a mechanism declares links to draw.

    Parameters
    ----------
    system : FixedBaseSystem
        The mechanism or robot.

    Returns
    -------
    bool
    """
    return bool(system.linkage_points(np.zeros(system.dim)))


def linkage_points(system: FixedBaseSystem, q: ArrayLike) -> list[FloatArray]:
    """Positions of a mechanism's drawn polylines at configurations ``q``.

    Parameters
    ----------
    system : FixedBaseSystem
        The mechanism (its ``linkage``) or robot (its joint chain).
    q : array_like, shape=(..., n)
        Configurations (rad or m per coordinate).

    Returns
    -------
    list of ndarray, each shape=(..., k, d)
        One polyline per entry of ``linkage``, its ``k`` points in order, m; empty for a
        mechanism without links.
    """
    return system.linkage_points(as_points(q, system.dim))
