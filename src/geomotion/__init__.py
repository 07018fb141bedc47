"""geomotion: geometric motion planning of inertial robots.

``import geomotion as gm`` is the one documented convention. Every chapter's front doors live at
the top level; the subpackages hold the rest (``gm.geometry``, ``gm.locomotion``, …). Names load
on first use, so ``import geomotion`` stays light.

Systems
    ``get_system`` (fixed-base mechanisms), ``get_locomotor`` (moving-base locomotors),
    ``locomotion_model`` (a locomotor name, TOML chain or saved fit with its connection),
    ``list_systems``, ``load_system_file``, ``Mechanism``, ``Body``, ``Link``,
    ``planar_serial_chain``, ``Locomotor`` (the base class a new locomotor subclasses).
Geometry of inertia (ch. 2)
    ``geodesic_bvp``, ``geodesic_ivp``, ``decompose_trajectory``, ``everted_metric``,
    ``ellipse_field``, ``christoffel``; costs of a trajectory: ``trajectory_costs``,
    ``sampled_trajectory_costs``; racetrack pacing (fig. 2.1): ``Racetrack``,
    ``pace_racetrack``, ``compare_racetrack_costs``.
Fixed-base planning (ch. 3)
    ``plan`` (biased geodesics and splines, eq. 3.6; costs in ``PLAN_COSTS``), ``geodesic``,
    ``ellipse_grid`` / ``plan_ellipses``, ``plan_full_dynamics`` and ``plan_with_baseline``
    (the independent baseline), ``simulate_tracking`` / ``plan_and_track`` (PD tracking).
Moving-base locomotion (ch. 4, app. A)
    ``build_connection``, ``connection_at``, ``shape_field``, ``constraint_curvature``,
    ``minimum_perturbation_frame``, ``displacement``, ``body_motion``, the gaits (``CircleGait``,
    ``EllipseGait``, ``FourierGait``, ``PolygonGait``, ``SplineGait``, ``gait_from_csv``),
    ``gait_costs``, ``optimize_gait``, ``soap_bubble_flow``, ``pace_gait``,
    ``metric_surface`` / ``metric_surface_field``.
Impact (ch. 5)
    ``Puck``, ``Tether``, ``bounce`` / ``tether_bounce``, ``bounce_sweep`` / ``bounce_scan``,
    ``simulate_bounce``, ``energy_ellipse``.
Fast energy release (ch. 6)
    ``Jumper``, ``simulate_jump`` / ``jump_report``, ``classify_jump``, ``start_regime``,
    ``run_jump_sweep``.
Empirical models (ch. 7)
    ``fit_dataset``, ``fit_from_csv``, ``fit_samples`` (each an ``EmpiricalFit``),
    ``cartographic_map``.
Sweeps
    ``run_sweep``, ``grid``: a study over a parameter grid on any executor, kept row by row
    in a resumable table (``SweepError``, ``SweepInterrupted``).
Results and errors
    every front door returns a :class:`Result` (``success``, ``message``, ``to_dict()``,
    ``summary()``); bad input raises a :class:`GeomotionError` subclass naming the argument.

Example::

    import geomotion as gm
    leg = gm.get_system("minitaur")
    result = gm.plan(leg, start=[0.14, -0.24], goal=[-0.14, -0.24], duration=0.42)
    print(result.summary())
"""

from __future__ import annotations

import importlib
from typing import TYPE_CHECKING, Any

from geomotion._deprecation import renamed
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

__version__ = "0.2.0.dev0"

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
    "Locomotor": "geomotion.mechanics",
    "locomotion_model": "geomotion.locomotion",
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
    "sampled_trajectory_costs": "geomotion.costs",
    "Racetrack": "geomotion.planning",
    "pace_racetrack": "geomotion.planning",
    "compare_racetrack_costs": "geomotion.planning",
    # fixed-base planning (ch. 3)
    "PLAN_COSTS": "geomotion.planning",
    "PlanResult": "geomotion.planning",
    "plan": "geomotion.planning",
    "geodesic": "geomotion.planning",
    "ellipse_grid": "geomotion.planning",
    "plan_ellipses": "geomotion.planning",
    "plan_full_dynamics": "geomotion.planning",
    "plan_with_baseline": "geomotion.planning",
    "simulate_tracking": "geomotion.planning",
    "plan_and_track": "geomotion.planning",
    # moving-base locomotion (ch. 4, app. A)
    "build_connection": "geomotion.locomotion",
    "connection_at": "geomotion.locomotion",
    "shape_field": "geomotion.locomotion",
    "constraint_curvature": "geomotion.locomotion",
    "minimum_perturbation_frame": "geomotion.locomotion",
    "displacement": "geomotion.locomotion",
    "DisplacementResult": "geomotion.locomotion",
    "body_motion": "geomotion.locomotion",
    "BodyMotion": "geomotion.locomotion",
    "CircleGait": "geomotion.locomotion",
    "EllipseGait": "geomotion.locomotion",
    "FourierGait": "geomotion.locomotion",
    "PolygonGait": "geomotion.locomotion",
    "SplineGait": "geomotion.locomotion",
    "gait_from_csv": "geomotion.locomotion",
    "gait_costs": "geomotion.locomotion",
    "optimize_gait": "geomotion.locomotion",
    "GaitResult": "geomotion.locomotion",
    "soap_bubble_flow": "geomotion.locomotion",
    "pace_gait": "geomotion.locomotion",
    "metric_surface": "geomotion.locomotion.embedding",
    "metric_surface_field": "geomotion.locomotion",
    # impact (ch. 5)
    "Puck": "geomotion.impact",
    "Tether": "geomotion.impact",
    "bounce": "geomotion.impact",
    "tether_bounce": "geomotion.impact",
    "bounce_sweep": "geomotion.impact",
    "bounce_scan": "geomotion.impact",
    "simulate_bounce": "geomotion.impact",
    "energy_ellipse": "geomotion.impact",
    # fast energy release (ch. 6)
    "Jumper": "geomotion.jumping",
    "JumpResult": "geomotion.jumping",
    "simulate_jump": "geomotion.jumping",
    "jump_report": "geomotion.jumping",
    "classify_jump": "geomotion.jumping",
    "start_regime": "geomotion.jumping",
    "run_jump_sweep": "geomotion.jumping",
    # empirical models (ch. 7)
    "fit_dataset": "geomotion.empirical",
    "fit_from_csv": "geomotion.empirical",
    "fit_samples": "geomotion.empirical",
    "EmpiricalFit": "geomotion.empirical",
    "cartographic_map": "geomotion.empirical",
    # sweeps
    "run_sweep": "geomotion.sweeps",
    "grid": "geomotion.sweeps",
    "SweepError": "geomotion.sweeps",
    "SweepInterrupted": "geomotion.sweeps",
    # the result protocol
    "Result": "geomotion.results",
}

_renamed = renamed("geomotion", {"COSTS": ("geomotion.planning", "PLAN_COSTS")})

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
        return _renamed(name)  # a former name (with a DeprecationWarning) or AttributeError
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
    from geomotion.costs import TrajectoryCosts, sampled_trajectory_costs, trajectory_costs
    from geomotion.empirical import (
        EmpiricalFit,
        cartographic_map,
        fit_dataset,
        fit_from_csv,
        fit_samples,
    )
    from geomotion.geometry import (
        GeodesicPath,
        christoffel,
        decompose_trajectory,
        ellipse_field,
        everted_metric,
        geodesic_bvp,
        geodesic_ivp,
    )
    from geomotion.impact import (
        Puck,
        Tether,
        bounce,
        bounce_scan,
        bounce_sweep,
        energy_ellipse,
        simulate_bounce,
        tether_bounce,
    )
    from geomotion.jumping import (
        Jumper,
        JumpResult,
        classify_jump,
        jump_report,
        run_jump_sweep,
        simulate_jump,
        start_regime,
    )
    from geomotion.locomotion import (
        CircleGait,
        DisplacementResult,
        EllipseGait,
        FourierGait,
        GaitResult,
        PolygonGait,
        SplineGait,
        build_connection,
        connection_at,
        constraint_curvature,
        displacement,
        gait_from_csv,
        locomotion_model,
        metric_surface_field,
        minimum_perturbation_frame,
        optimize_gait,
        pace_gait,
        shape_field,
        soap_bubble_flow,
    )
    from geomotion.locomotion.embedding import metric_surface
    from geomotion.locomotion.gait_costs import gait_costs
    from geomotion.mechanics import Body, Link, Locomotor, Mechanism, planar_serial_chain
    from geomotion.planning import (
        PLAN_COSTS,
        PlanResult,
        Racetrack,
        compare_racetrack_costs,
        ellipse_grid,
        geodesic,
        pace_racetrack,
        plan,
        plan_and_track,
        plan_ellipses,
        plan_full_dynamics,
        plan_with_baseline,
        simulate_tracking,
    )
    from geomotion.results import Result
    from geomotion.sweeps import SweepError, SweepInterrupted, grid, run_sweep
    from geomotion.systems import CATALOGUE, get_system, list_systems, load_system_file
    from geomotion.systems.locomotors import LOCOMOTORS, get_locomotor
    from geomotion.trajectory import PiecewiseTrajectory, Trajectory
