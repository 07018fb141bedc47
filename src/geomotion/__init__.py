"""geomotion: geometric motion planning of inertial robots.

``import geomotion as gm`` is the one documented convention. Every chapter's front doors live at
the top level; the subpackages hold the rest (``gm.geometry``, ``gm.locomotion``, …). Names load
on first use, so ``import geomotion`` stays light.

Systems
    ``get_system`` (fixed-base mechanisms), ``get_locomotor`` (moving-base locomotors),
    ``list_systems``, ``load_system_file``, ``Mechanism``, ``Body``, ``Link``,
    ``planar_serial_chain``.
Geometry of inertia (ch. 2)
    ``geodesic_bvp``, ``geodesic_ivp``, ``decompose_trajectory``, ``everted_metric``,
    ``ellipse_field``, ``christoffel``; costs of a trajectory: ``trajectory_costs``;
    racetrack pacing: ``pace_racetrack``.
Fixed-base planning (ch. 3)
    ``plan`` (biased geodesics and splines, eq. 3.6), ``plan_full_dynamics`` (the independent
    baseline), ``simulate_tracking`` (PD tracking).
Moving-base locomotion (ch. 4, app. A)
    ``build_connection``, ``constraint_curvature``, ``displacement``, the gaits
    (``CircleGait``, ``EllipseGait``, ``FourierGait``, ``PolygonGait``, ``SplineGait``,
    ``gait_from_csv``), ``optimize_gait``, ``soap_bubble_flow``, ``pace_gait``,
    ``metric_surface``.
Impact (ch. 5)
    ``Puck``, ``Tether``, ``bounce``, ``bounce_sweep``, ``simulate_bounce``, ``energy_ellipse``.
Fast energy release (ch. 6)
    ``Jumper``, ``simulate_jump``, ``classify_jump``.
Empirical models (ch. 7)
    ``fit_from_csv``, ``fit_samples``, ``cartographic_map``.
Sweeps
    ``run_sweep``, ``grid``: a study over a parameter grid on any executor.
Results and errors
    every front door returns a :class:`Result` (``success``, ``message``, ``to_dict()``,
    ``summary()``); bad input raises a :class:`GeomotionError` subclass naming the argument.

Example::

    import geomotion as gm
    leg = gm.get_system("minitaur")
    result = gm.plan(leg, start=[0.14, -0.24], goal=[-0.14, -0.24], duration=0.42)
    print(result.costs.torque_squared)
"""

from __future__ import annotations

import importlib
from typing import TYPE_CHECKING, Any

from geomotion.errors import (
    GeomotionError,
    InvalidParameterError,
    NotPositiveDefiniteError,
    SingularConfigurationError,
    SolverError,
    SpecificationError,
    UnknownSystemError,
    UnreachableError,
)

__version__ = "0.1.0"

_SUBPACKAGES = (
    "geometry",
    "mechanics",
    "systems",
    "planning",
    "locomotion",
    "impact",
    "jumping",
    "empirical",
    "sweeps",
    "studies",
)

# public name -> the module that defines it (imported on first use)
_EXPORTS: dict[str, str] = {
    # systems
    "CATALOGUE": "geomotion.systems",
    "LOCOMOTORS": "geomotion.systems.locomotors",
    "get_system": "geomotion.systems",
    "get_locomotor": "geomotion.systems.locomotors",
    "list_systems": "geomotion.systems",
    "load_system_file": "geomotion.systems",
    "Body": "geomotion.mechanics",
    "Link": "geomotion.mechanics",
    "Mechanism": "geomotion.mechanics",
    "planar_serial_chain": "geomotion.mechanics",
    # geometry of inertia (ch. 2)
    "GeodesicPath": "geomotion.geometry",
    "geodesic_bvp": "geomotion.geometry",
    "geodesic_ivp": "geomotion.geometry",
    "decompose_trajectory": "geomotion.geometry",
    "everted_metric": "geomotion.geometry",
    "ellipse_field": "geomotion.geometry",
    "christoffel": "geomotion.geometry",
    "Trajectory": "geomotion.trajectory",
    "PiecewiseTrajectory": "geomotion.trajectory",
    "TrajectoryCosts": "geomotion.costs",
    "trajectory_costs": "geomotion.costs",
    "pace_racetrack": "geomotion.planning.racetrack",
    # fixed-base planning (ch. 3)
    "PlanResult": "geomotion.planning",
    "plan": "geomotion.planning",
    "plan_full_dynamics": "geomotion.planning.baseline",
    "simulate_tracking": "geomotion.planning.tracking",
    # moving-base locomotion (ch. 4, app. A)
    "build_connection": "geomotion.locomotion",
    "constraint_curvature": "geomotion.locomotion",
    "displacement": "geomotion.locomotion",
    "DisplacementResult": "geomotion.locomotion",
    "CircleGait": "geomotion.locomotion",
    "EllipseGait": "geomotion.locomotion",
    "FourierGait": "geomotion.locomotion",
    "PolygonGait": "geomotion.locomotion",
    "SplineGait": "geomotion.locomotion",
    "gait_from_csv": "geomotion.locomotion",
    "optimize_gait": "geomotion.locomotion.gait_optimizer",
    "soap_bubble_flow": "geomotion.locomotion.gait_optimizer",
    "pace_gait": "geomotion.locomotion.pacing",
    "metric_surface": "geomotion.locomotion.embedding",
    # impact (ch. 5)
    "Puck": "geomotion.impact",
    "Tether": "geomotion.impact",
    "bounce": "geomotion.impact",
    "bounce_sweep": "geomotion.impact",
    "simulate_bounce": "geomotion.impact",
    "energy_ellipse": "geomotion.impact",
    # fast energy release (ch. 6)
    "Jumper": "geomotion.jumping",
    "JumpResult": "geomotion.jumping",
    "simulate_jump": "geomotion.jumping",
    "classify_jump": "geomotion.jumping",
    # empirical models (ch. 7)
    "fit_from_csv": "geomotion.empirical",
    "fit_samples": "geomotion.empirical",
    "cartographic_map": "geomotion.empirical",
    # sweeps
    "run_sweep": "geomotion.sweeps",
    "grid": "geomotion.sweeps",
    # the result protocol
    "Result": "geomotion.results",
}

__all__ = [
    *_SUBPACKAGES,
    *_EXPORTS,
    "GeomotionError",
    "InvalidParameterError",
    "NotPositiveDefiniteError",
    "SingularConfigurationError",
    "SolverError",
    "SpecificationError",
    "UnknownSystemError",
    "UnreachableError",
]


def __getattr__(name: str) -> Any:
    """Import a front door or a subpackage on first use (PEP 562)."""
    if name in _SUBPACKAGES:
        value = importlib.import_module(f"geomotion.{name}")
    elif name in _EXPORTS:
        value = getattr(importlib.import_module(_EXPORTS[name]), name)
    else:
        raise AttributeError(f"module 'geomotion' has no attribute {name!r}")
    globals()[name] = value
    return value


def __dir__() -> list[str]:
    return sorted(set(globals()) | set(__all__))


if TYPE_CHECKING:  # the static view of the lazy names, for mypy and editors
    from geomotion import (
        empirical,
        geometry,
        impact,
        jumping,
        locomotion,
        mechanics,
        planning,
        studies,
        sweeps,
        systems,
    )
    from geomotion.costs import TrajectoryCosts, trajectory_costs
    from geomotion.empirical import cartographic_map, fit_from_csv, fit_samples
    from geomotion.geometry import (
        GeodesicPath,
        christoffel,
        decompose_trajectory,
        ellipse_field,
        everted_metric,
        geodesic_bvp,
        geodesic_ivp,
    )
    from geomotion.impact import Puck, Tether, bounce, bounce_sweep, energy_ellipse, simulate_bounce
    from geomotion.jumping import Jumper, JumpResult, classify_jump, simulate_jump
    from geomotion.locomotion import (
        CircleGait,
        DisplacementResult,
        EllipseGait,
        FourierGait,
        PolygonGait,
        SplineGait,
        build_connection,
        constraint_curvature,
        displacement,
        gait_from_csv,
    )
    from geomotion.locomotion.embedding import metric_surface
    from geomotion.locomotion.gait_optimizer import optimize_gait, soap_bubble_flow
    from geomotion.locomotion.pacing import pace_gait
    from geomotion.mechanics import Body, Link, Mechanism, planar_serial_chain
    from geomotion.planning import PlanResult, plan
    from geomotion.planning.baseline import plan_full_dynamics
    from geomotion.planning.racetrack import pace_racetrack
    from geomotion.planning.tracking import simulate_tracking
    from geomotion.results import Result
    from geomotion.sweeps import grid, run_sweep
    from geomotion.systems import CATALOGUE, get_system, list_systems, load_system_file
    from geomotion.systems.locomotors import LOCOMOTORS, get_locomotor
    from geomotion.trajectory import PiecewiseTrajectory, Trajectory
