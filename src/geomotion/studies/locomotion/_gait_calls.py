"""The optimal-gaits study's optimisations as shareable calls (:mod:`._shared`).

:func:`optimise_all` hands every optimisation of
:func:`~geomotion.studies.locomotion.gaits.gait_optimizer_study` to the local cores at once,
slowest first; the study's parts then read them back by the same calls.
"""

from __future__ import annotations

from geomotion.locomotion import MINIMUM_PERTURBATION
from geomotion.locomotion.build import FRAME_GRID
from geomotion.studies.locomotion._shared import Call, flow_on_circle, optimum_call, shared_calls

__all__ = ["STOKES_FRAMES", "case_call", "case_runs", "flow_calls", "optimise_all", "stokes_calls"]

#: the body frames in which the Stokes objective is compared with the exact one (app. A.3)
STOKES_FRAMES = ("com", "minimum-perturbation")

Case = tuple[str, str, tuple[float, float], float, str]


def case_runs(case: Case) -> list[tuple[str, str]]:
    """``(objective, cost)`` of a case's optimisations: both costs, and for x the displacement."""
    runs = [("efficiency", "pathlength"), ("efficiency", "inertial")]
    if case[1] != "theta":
        runs.append(("displacement", "pathlength"))
    return runs


def case_call(
    case: Case,
    run: tuple[str, str],
    max_waypoints: int | None,
) -> Call:
    """One optimisation of a case as a shareable call (from its clockwise circle, 16 waypoints)."""
    name, direction, centre, radius, _ = case
    objective, cost = run
    return optimum_call(
        name,
        centre,
        radius,
        objective=objective,
        direction=direction,
        cost=cost,
        max_waypoints=max_waypoints,
    )


def flow_calls() -> list[Call]:
    """The soap-bubble flow and the NLP from the low-Re swimmer's clockwise circle r = 1.

    The NLP is also the com-frame exact optimum of :func:`_stokes_against_exact` in the full
    report (no cap on the waypoints): one shared call.
    """
    return [
        (flow_on_circle, {"system": "low-re-swimmer", "centre": [0.0, 0.0], "radius": 1.0}),
        optimum_call("low-re-swimmer", [0.0, 0.0], 1.0),
    ]


def stokes_calls(max_waypoints: int | None) -> list[Call]:
    """Exact and Stokes optima of the low-Re swimmer in each of :data:`STOKES_FRAMES`.

    The minimum-perturbation frame on its default 41-point grid, named: the body-frames
    study's in the full report.
    """
    calls = []
    for frame in STOKES_FRAMES:
        grid = FRAME_GRID if frame == MINIMUM_PERTURBATION else None
        for objective in ("efficiency", "stokes"):
            calls.append(
                optimum_call(
                    "low-re-swimmer",
                    [0.0, 0.0],
                    1.0,
                    objective=objective,
                    max_waypoints=max_waypoints,
                    frame=frame,
                    grid=grid,
                )
            )
    return calls


#: systems of :data:`GAIT_CASES` by how long their optimisations take, slowest first
_SLOWEST = ("serpenoid-high-re", "floating-snake", "high-re-swimmer-coupled", "high-re-swimmer")


def optimise_all(cases: list[Case], max_waypoints: int | None) -> None:
    """Every optimisation of the study at once, side by side, slowest first (:mod:`._shared`)."""
    ordered = sorted(cases, key=lambda case: _SLOWEST.index(case[0]))
    calls = [
        case_call(case, run, max_waypoints)
        for case in ordered
        for run in sorted(case_runs(case), key=lambda run: run[1] != "inertial")
    ]
    shared_calls([*calls[:2], *flow_calls(), *calls[2:], *stokes_calls(max_waypoints)])
