"""Fig. 2.1: three pacing costs for a point mass on a fixed racetrack (§2.2)."""

from __future__ import annotations

import time
from typing import Any

import numpy as np

from geomotion.planning.racetrack import (
    DEFAULT_LAP_TIME,
    DEFAULT_PACING_NODES,
    FIGURE_TRACK,
    RACETRACK_COSTS,
    PacingResult,
    Racetrack,
    RacetrackComparison,
    compare_racetrack_costs,
)
from geomotion.plots.fixed_base.racetrack import plot_racetrack
from geomotion.studies.fixed_base._common import percent
from geomotion.studies.section import Claim, FigureItem, Section, Table

__all__ = ["racetrack_study", "racetrack_claims"]

_SOURCE = "§2.2, fig. 2.1"


def _straight_and_curve_speeds(r: PacingResult) -> tuple[float, float]:
    """Mean node speed on the straights and in the curves, m/s."""
    curve = r.track.curvature(r.s) > 0
    return float(np.mean(r.speed[~curve])), float(np.mean(r.speed[curve]))


def racetrack_claims(comparison: RacetrackComparison) -> list[Claim]:
    """The dissertation's statements about fig. 2.1, decided by the computed profiles.

    Parameters
    ----------
    comparison : RacetrackComparison
        The three profiles (``pathlength``, ``linear``, ``squared``) of one track.

    Returns
    -------
    list of Claim
        Constant speed for path length; each profile minimises its own cost; the linear
        optimum runs the straights faster than the curves.
    """
    pl, lin, sq = (comparison.result(c) for c in ("pathlength", "linear", "squared"))
    spread = float(np.ptp(pl.speed))
    own = {c: getattr(comparison.result(c), f"{c}_cost") for c in ("linear", "squared")}
    others = {
        c: min(getattr(r, f"{c}_cost") for r in comparison.results if r.cost != c)
        for c in ("linear", "squared")
    }
    fast, slow = _straight_and_curve_speeds(lin)
    return [
        Claim.holds(
            "the path-length cost gives constant speed and zero tangential acceleration",
            _SOURCE + "b",
            condition=spread <= 1e-9 * float(np.max(pl.speed)),
            ours=f"speed spread {spread:.1e} m/s at {pl.speed[0]:.4g} m/s",
        ),
        Claim.holds(
            "each profile minimises its own cost",
            _SOURCE,
            condition=all(own[c] <= others[c] for c in own),
            ours="; ".join(f"{c}: own {own[c]:.6g} ≤ others' {others[c]:.6g}" for c in own),
        ),
        Claim.holds(
            "the linear cost runs the straights fast and the curves slowly",
            _SOURCE + "c",
            condition=fast > slow,
            ours=f"mean speed {fast:.4g} m/s on the straights, {slow:.4g} m/s in the curves",
        ),
        Claim.holds(
            "the squared cost spreads the speed changes out (no speed jumps)",
            _SOURCE + "d",
            condition=float(np.max(np.abs(np.diff(sq.speed))))
            < float(np.max(np.abs(np.diff(lin.speed)))),
            ours=(
                f"largest node-to-node speed step {np.max(np.abs(np.diff(sq.speed))):.3g} m/s "
                f"against {np.max(np.abs(np.diff(lin.speed))):.3g} m/s for the linear cost"
            ),
        ),
    ]


def _numbers(comparison: RacetrackComparison, nodes: int) -> dict[str, Any]:
    track = comparison.track
    numbers: dict[str, Any] = {
        "radius_m": float(track.radius),
        "straight_length_m": float(track.straight_length),
        "lap_time_s": float(comparison.lap_time),
        "nodes": int(nodes),
    }
    for r in comparison.results:
        numbers[r.cost] = {
            "pathlength_cost": r.pathlength_cost,
            "linear_cost": r.linear_cost,
            "squared_cost": r.squared_cost,
            "min_speed": float(np.min(r.speed)),
            "max_speed": float(np.max(r.speed)),
            "solve_time_s": r.solve_time_s,
        }
    lin, sq, pl = (comparison.result(c) for c in ("linear", "squared", "pathlength"))
    numbers["linear_saving_vs_constant_speed"] = 1.0 - lin.linear_cost / pl.linear_cost
    numbers["squared_saving_vs_constant_speed"] = 1.0 - sq.squared_cost / pl.squared_cost
    return numbers


def _table(comparison: RacetrackComparison) -> Table:
    rows = [
        [
            r.cost,
            r.pathlength_cost,
            r.linear_cost,
            r.squared_cost,
            float(np.min(r.speed)),
            float(np.max(r.speed)),
            r.solve_time_s,
        ]
        for r in comparison.results
    ]
    return Table(
        "Every speed profile measured by every cost (columns); each profile minimises its own "
        "cost (its row's diagonal entry is the column minimum). Costs for m = 1 kg.",
        [
            "profile (minimised cost)",
            "path length (kg^½ m)",
            "linear ∫(|a_t|+|a_n|) (N s)",
            "squared ∫(a_t²+a_n²) (N² s)",
            "min speed (m/s)",
            "max speed (m/s)",
            "solve time (s)",
        ],
        rows,
    )


def racetrack_study(
    quick: bool = False,
    radius: float = FIGURE_TRACK.radius,
    straight_length: float = FIGURE_TRACK.straight_length,
    lap_time: float = DEFAULT_LAP_TIME,
    nodes: int = DEFAULT_PACING_NODES,
) -> Section:
    """Fig. 2.1: three pacing costs for a point mass on a fixed racetrack.

    Parameters
    ----------
    quick : bool
        Use 120 grid nodes.
    radius, straight_length : float
        Track geometry, m. The linear cost only shows its bang–bang profile on a long track
        (``L/R > 4π/(2π − 4) ≈ 5.5``).
    lap_time : float
        Lap time, s.
    nodes : int
        Grid nodes around the lap.

    Returns
    -------
    Section
        With the claims of :func:`racetrack_claims`.
    """
    t0 = time.perf_counter()
    track = Racetrack(radius=radius, straight_length=straight_length)
    n = 120 if quick else nodes
    comparison = compare_racetrack_costs(track, lap_time, RACETRACK_COSTS, nodes=n)
    numbers = _numbers(comparison, n)
    numbers["runtime_s"] = time.perf_counter() - t0
    lin, pl = comparison.result("linear"), comparison.result("pathlength")
    caption = (
        "Dissertation fig. 2.1: (a) a racetrack; (b) the path-length cost gives constant speed "
        "and zero acceleration; (c) the linear cost ∫(|a_t|+|a_n|) is fast on the straights and "
        "slow in the curves, with cost spikes at the four transitions; (d) the squared cost "
        "spreads the speed changes out. Reproduced on a track with R = "
        f"{radius:g} m and L = {straight_length:g} m (lap time {lap_time:g} s): (b) constant "
        f"{pl.speed[0]:.3g} m/s; (c) piecewise-constant speed {np.min(lin.speed):.3g}–"
        f"{np.max(lin.speed):.3g} m/s, the instantaneous cost spikes at the transitions; (d) "
        "smooth speed changes spread over the straights (the cost rate only jumps where the "
        "curvature does). Shaded: the curves; vertical lines: the transitions."
    )
    return Section(
        title="Pacing a point mass around a racetrack (fig. 2.1)",
        paragraphs=[
            "A point mass runs one lap of a fixed track (two straights joined by two "
            "semicircles) in a fixed lap time; only the speed profile is optimised. The flat "
            "metric makes every cost a function of the tangential acceleration a_t and the "
            "normal acceleration a_n = κv² alone (§2.2, eq. 2.8).",
            "Path length does not depend on the speed profile, so its optimum is the "
            "constant-speed traversal. The linear cost trades the centripetal cost of the curves "
            "against jumps of speed at the transitions: on a long track "
            "(L/R > 4π/(2π−4) ≈ 5.5) it pays to run the straights fast and the curves slowly, "
            "switching abruptly (the spikes of fig. 2.1c). The squared cost (eq. 2.8) "
            "spreads the speed changes over the straights: its cost rate has no impulses, only "
            "finite jumps where the curvature steps from 0 to 1/R. Relative to constant speed "
            "the linear optimum saves "
            f"{percent(numbers['linear_saving_vs_constant_speed']):.1f} % of the linear cost and "
            f"the squared optimum {percent(numbers['squared_saving_vs_constant_speed']):.1f} % "
            "of the squared cost.",
        ],
        tables=[_table(comparison)],
        figures=[
            FigureItem("fig_2_1_racetrack", plot_racetrack(comparison, layout="wide"), caption)
        ],
        numbers=numbers,
        claims=racetrack_claims(comparison),
    )
