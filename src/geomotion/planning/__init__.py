"""Fixed-base trajectory planning (ch. 2–3): plans, geodesics, ellipses, pacing, tracking.

Front doors: :func:`plan` (start–stop and via-point optimisation), :func:`plan_with_baseline`
(the plan and the independent full-dynamics optimum), :func:`geodesic`, :func:`ellipse_grid`,
:func:`pace_racetrack` / :func:`compare_racetrack_costs` (fig. 2.1), :func:`simulate_tracking` /
:func:`plan_and_track` (§3.4.3). Each returns a result with ``success``, ``message``,
``to_dict()`` and ``summary()``.
"""

from typing import TYPE_CHECKING

from geomotion._deprecation import renamed
from geomotion._lazy import lazy_exports

#: public name → defining module; each loads on first use (geomotion._lazy)
_EXPORTS = {
    "BaselineResult": "geomotion.planning.baseline",
    "PlanComparison": "geomotion.planning.baseline",
    "plan_full_dynamics": "geomotion.planning.baseline",
    "plan_with_baseline": "geomotion.planning.baseline",
    "EllipseGrid": "geomotion.planning.ellipses",
    "ellipse_grid": "geomotion.planning.ellipses",
    "plan_ellipses": "geomotion.planning.ellipses",
    "GeodesicResult": "geomotion.planning.geodesics",
    "geodesic": "geomotion.planning.geodesics",
    "PLAN_COSTS": "geomotion.planning.optimal",
    "PlanResult": "geomotion.planning.optimal",
    "plan": "geomotion.planning.optimal",
    "resolve_waypoints": "geomotion.planning.optimal",
    "RACETRACK_COSTS": "geomotion.planning.racetrack",
    "PacingResult": "geomotion.planning.racetrack",
    "Racetrack": "geomotion.planning.racetrack",
    "RacetrackComparison": "geomotion.planning.racetrack",
    "compare_racetrack_costs": "geomotion.planning.racetrack",
    "pace_racetrack": "geomotion.planning.racetrack",
    "TrackedPlan": "geomotion.planning.tracking",
    "TrackingResult": "geomotion.planning.tracking",
    "plan_and_track": "geomotion.planning.tracking",
    "simulate_tracking": "geomotion.planning.tracking",
}
__getattr__, __dir__ = lazy_exports(
    __name__,
    _EXPORTS,
    renamed("geomotion.planning", {"COSTS": ("geomotion.planning", "PLAN_COSTS")}),
)

if TYPE_CHECKING:  # the static view of the lazy names, for mypy and editors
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
