"""Geodesics of a mechanism's mass matrix, the ``geodesic`` command's front door (§2.1).

The geometry (:func:`~geomotion.geometry.geodesic_bvp`, :func:`~geomotion.geometry.geodesic_ivp`)
knows metric fields only; this names the mechanism and checks energy conservation.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass
from typing import Any

import numpy as np
from numpy.typing import ArrayLike

from geomotion._typing import FloatArray
from geomotion.errors import InvalidParameterError
from geomotion.geometry import GeodesicPath, geodesic_bvp, geodesic_ivp
from geomotion.mechanics import FixedBaseSystem
from geomotion.planning._arguments import joint_point, require_finite_result
from geomotion.systems import as_mechanism
from geomotion.validation import positive_scalar

__all__ = ["DEFAULT_GEODESIC_DURATION", "GeodesicResult", "geodesic"]

DEFAULT_GEODESIC_DURATION = 1.0
"""Integration time of the initial-value problem, s."""


@dataclass(frozen=True)
class GeodesicResult:
    """A geodesic of a mechanism's metric.

    Attributes
    ----------
    system : str
        Name of the mechanism.
    path : GeodesicPath
        The sampled curve (``q`` ``shape=(m, n)``), its energy and length.
    """

    system: str
    path: GeodesicPath

    @property
    def energy_drift(self) -> float:
        """Relative spread of the kinetic energy along the curve (0 for an exact geodesic)."""
        energy = self.path.energy
        return float(np.ptp(energy) / max(abs(energy[0]), 1e-300))

    @property
    def success(self) -> bool:
        """The solver's success."""
        return self.path.success

    @property
    def message(self) -> str:
        """The solver's message."""
        return self.path.message

    def to_dict(self) -> dict[str, Any]:
        """The JSON document of ``geomotion geodesic --json``.

        Returns
        -------
        dict
            ``system``, the path's fields (:meth:`GeodesicPath.to_dict`), then ``energy_drift``.
        """
        return {"system": self.system, **self.path.to_dict(), "energy_drift": self.energy_drift}

    def summary(self) -> str:
        """One line: the metric length (√kg·m for a point mass, eq. 3.9) and the energy drift.

        Returns
        -------
        str
        """
        return (
            f"{self.system}: geodesic length {self.path.length:.8g}, "
            f"relative energy drift {self.energy_drift:.2e}"
        )


def geodesic(
    system: FixedBaseSystem,
    start_q: ArrayLike,
    *,
    goal_q: ArrayLike | None = None,
    velocity: ArrayLike | None = None,
    duration: float = DEFAULT_GEODESIC_DURATION,
) -> GeodesicResult:
    """Geodesic of ``system``'s mass matrix: between two configurations, or from a velocity.

    Give exactly one of ``goal_q`` (the two-point problem, eq. 2.4) and ``velocity`` (the exp
    map, eq. 2.6).

    Parameters
    ----------
    system : FixedBaseSystem or str
        The mechanism whose mass matrix is the metric, or its name.
    start_q : array_like, shape=(n,)
        Start configuration.
    goal_q : array_like, shape=(n,), optional
        End configuration.
    velocity : array_like, shape=(n,), optional
        Initial velocity, coordinate units per s.
    duration : float
        Integration time of the initial-value problem, s.

    Returns
    -------
    GeodesicResult

    Raises
    ------
    InvalidParameterError
        Neither or both of ``goal_q`` and ``velocity`` given, or a bad argument.
    SingularConfigurationError
        An endpoint or the geodesic itself leaves the chart where the mechanism is valid (the
        path constraints :func:`~geomotion.planning.plan` enforces, e.g. the sphere's poles).
    SolverError
        The integration or collocation failed.
    """
    system = as_mechanism(system)
    if (goal_q is None) == (velocity is None):
        raise InvalidParameterError(
            "give either --goal-q (two-point) or --velocity (initial value)"
        )
    start = joint_point(start_q, "start_q", system.dim)
    system.validate(start, what="the start configuration")
    if goal_q is not None:
        goal = joint_point(goal_q, "goal_q", system.dim)
        system.validate(goal, what="the goal configuration")
        path = geodesic_bvp(system, start, goal)
        system.validate(path.q, what="the geodesic", tol=1e-3)
    else:
        v0 = joint_point(velocity, "velocity", system.dim)
        seconds = positive_scalar(duration, "duration", "s")
        path = geodesic_ivp(
            system, start, v0, duration=seconds,
            boundary=_chart_margin(system), boundary_label=_chart_label(system),
        )  # fmt: skip
        system.validate(path.q, what="the geodesic", tol=1e-3)
    return require_finite_result(GeodesicResult(system.name, path), "the geodesic")


def _chart_margin(system: FixedBaseSystem) -> Callable[[FloatArray], float] | None:
    """``q ->`` the smallest distance to a path-constraint bound (None without constraints).

    The same constraints :func:`~geomotion.planning.plan` enforces (the sphere's poles, the
    Minitaur's convex kite), so an initial-value geodesic obeys the same chart rules.
    """
    if not system.path_constraints:
        return None

    def margin(q: FloatArray) -> float:
        values = system.constraint_values(q)
        return min(min(v - c.lower, c.upper - v) for c, v in ((c, float(v)) for c, v in values))

    return margin


def _chart_label(system: FixedBaseSystem) -> str:
    names = ", ".join(f"'{c.name}'" for c in system.path_constraints)
    return f"the chart of {system.name} ({names})" if names else f"the chart of {system.name}"
