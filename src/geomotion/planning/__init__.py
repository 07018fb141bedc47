"""Fixed-base trajectory planning (ch. 2–3): plans, geodesics, ellipses, pacing, tracking.

Front doors: :func:`plan` (start–stop and via-point optimisation), :func:`plan_with_baseline`
(the plan and the independent full-dynamics optimum), :func:`geodesic`, :func:`ellipse_grid`,
:func:`pace_racetrack` / :func:`compare_racetrack_costs` (fig. 2.1), :func:`simulate_tracking` /
:func:`plan_and_track` (§3.4.3). Each returns a result with ``success``, ``message``,
``to_dict()`` and ``summary()``.
"""

from geomotion._deprecation import renamed
from geomotion.planning.baseline import (
    BaselineResult,
    PlanComparison,
    plan_full_dynamics,
    plan_with_baseline,
)
from geomotion.planning.ellipses import EllipseGrid, ellipse_grid, plan_ellipses
from geomotion.planning.geodesics import GeodesicResult, geodesic
from geomotion.planning.optimal import PLAN_COSTS, PlanResult, plan, resolve_waypoints
from geomotion.planning.racetrack import (
    RACETRACK_COSTS,
    PacingResult,
    Racetrack,
    RacetrackComparison,
    compare_racetrack_costs,
    pace_racetrack,
)
from geomotion.planning.tracking import (
    TrackedPlan,
    TrackingResult,
    plan_and_track,
    simulate_tracking,
)

__getattr__ = renamed("geomotion.planning", {"COSTS": ("geomotion.planning", "PLAN_COSTS")})

__all__ = [
    "PLAN_COSTS",
    "PlanResult",
    "plan",
    "resolve_waypoints",
    "BaselineResult",
    "PlanComparison",
    "plan_full_dynamics",
    "plan_with_baseline",
    "GeodesicResult",
    "geodesic",
    "EllipseGrid",
    "ellipse_grid",
    "plan_ellipses",
    "RACETRACK_COSTS",
    "PacingResult",
    "Racetrack",
    "RacetrackComparison",
    "compare_racetrack_costs",
    "pace_racetrack",
    "TrackedPlan",
    "TrackingResult",
    "plan_and_track",
    "simulate_tracking",
]
