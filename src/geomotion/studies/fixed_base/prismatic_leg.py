"""Fig. 3.3: four interpolations of a prismatic leg's tip through three task points (§3.3.3)."""

from __future__ import annotations

import time
from collections.abc import Sequence
from typing import Any

import numpy as np

from geomotion._typing import FloatArray
from geomotion.mechanics import FixedBaseSystem
from geomotion.planning.optimal import plan
from geomotion.planning.result import PlanResult
from geomotion.plots.fixed_base import prismatic_leg_figure
from geomotion.studies.fixed_base._common import polyline_length, task_curvature
from geomotion.studies.section import Claim, FigureItem, Section, Table
from geomotion.systems import get_system

__all__ = ["prismatic_leg_study", "prismatic_leg_claims"]

_COSTS = ("pathlength", "joint-spline", "geodesic", "torque")
_LABELS = {
    "pathlength": "shortest path (geodesic segments)",
    "joint-spline": "joint-space spline (min ∫‖q̈‖²)",
    "geodesic": "geodesic spline (min IC_F)",
    "torque": "biased geodesic spline (min ∫‖u‖²)",
}
_STYLES: dict[str, dict[str, Any]] = {
    "pathlength": {"color": "C0", "marker": "s"},
    "joint-spline": {"color": "0.5", "marker": "o", "ls": "--"},
    "geodesic": {"color": "C2", "marker": "^", "lw": 3.0, "zorder": 3},
    "torque": {"color": "C3", "marker": "D", "lw": 1.4, "markersize": 3.6},
}
_HEADER = [
    "interpolation",
    "∫‖u‖² (SI)",
    "IC_F (N² s / kg)",
    "∫‖q̈‖² (SI)",
    "metric length (kg^½ m)",
    "tip path (m)",
    "min leg length (m)",
    "tip-path curvature at via (1/m)",
    "via passage (s)",
    "solve time (s)",
]


def _measure(leg: FixedBaseSystem, p: PlanResult) -> tuple[list[Any], dict[str, Any]]:
    """Table row and numbers of one interpolation."""
    _t, q, _qd, _qdd = p.dense(1601)
    x = leg.forward_kinematics(q)
    kappa = task_curvature(p, float(p.passage_times[1]))
    row = [
        p.costs.torque_squared,
        p.costs.inertial_cost,
        p.costs.joint_spline_energy,
        p.costs.path_length,
        polyline_length(x),
        float(np.min(q[:, 1])),
        "corner (at rest)" if kappa is None else abs(kappa),
        float(p.passage_times[1]),
        p.solve_time_s,
    ]
    numbers = {
        "torque_squared": p.costs.torque_squared,
        "inertial_cost": p.costs.inertial_cost,
        "joint_spline_energy": p.costs.joint_spline_energy,
        "path_length": p.costs.path_length,
        "tip_path_length_m": polyline_length(x),
        "min_radius_m": float(np.min(q[:, 1])),
        "max_radius_m": float(np.max(q[:, 1])),
        "via_passage_time_s": float(p.passage_times[1]),
        "solve_time_s": p.solve_time_s,
        "via_curvature_per_m": None if kappa is None else abs(kappa),
    }
    return row, numbers


def _shape_checks(
    leg: FixedBaseSystem, plans: dict[str, PlanResult], points: Sequence[FloatArray]
) -> dict[str, Any]:
    """Straight segments of the shortest path, the joint spline's radius, the winners."""
    pl = plans["pathlength"]
    dev = []
    for k, (p0, p1) in enumerate(((points[0], points[1]), (points[1], points[2]))):
        t_seg = np.linspace(pl.passage_times[k], pl.passage_times[k + 1], 801)
        seg = leg.forward_kinematics(pl.trajectory.evaluate(t_seg)[0])
        d = p1 - p0
        normal = np.array([-d[1], d[0]]) / np.linalg.norm(d)
        dev.append(float(np.max(np.abs((seg - p0) @ normal))))
    r_js = plans["joint-spline"].dense(1601)[1][:, 1]
    return {
        "pathlength_via_speed": float(
            np.linalg.norm(pl.trajectory.evaluate(pl.passage_times[1:2])[1])
        ),
        "pathlength_max_deviation_from_chords_m": max(dev),
        "joint_spline_radius_spread_m": float(np.ptp(r_js)),
        "least_torque_squared": min(_COSTS, key=lambda c: plans[c].costs.torque_squared),
        "least_inertial_cost": min(_COSTS, key=lambda c: plans[c].costs.inertial_cost),
    }


def prismatic_leg_claims(numbers: dict[str, Any]) -> list[Claim]:
    """The dissertation's statements about fig. 3.3, decided by the study's numbers.

    Parameters
    ----------
    numbers : dict
        :attr:`Section.numbers` of :func:`prismatic_leg_study`.

    Returns
    -------
    list of Claim
        Shapes of the four interpolations and which one wins each cost.
    """
    geo, tq = numbers["geodesic"], numbers["torque"]
    dev = numbers["pathlength_max_deviation_from_chords_m"]
    spread = numbers["joint_spline_radius_spread_m"]
    curv_geo, curv_tq = geo["via_curvature_per_m"], tq["via_curvature_per_m"]
    if curv_geo is not None and curv_tq is not None:
        curvatures = f"curvature at the via point {curv_tq:.2f} against {curv_geo:.2f} 1/m"
    else:
        curvatures = "a corner at the via point"
    return [
        Claim.holds(
            "minimising path length gives straight segments with a corner at the via point",
            "§3.3.3, fig. 3.3",
            condition=dev < 1e-6 and numbers["pathlength_via_speed"] < 1e-9,
            ours=f"{dev:.1e} m from the chords, at rest at the via point",
        ),
        Claim.holds(
            "the joint-space spline is a semicircle",
            "§3.3.3, fig. 3.3",
            condition=spread < 1e-6,
            ours=f"leg length spread {spread:.1e} m",
        ),
        Claim.holds(
            "the geodesic spline is pulled in toward the pivot",
            "§3.3.3, fig. 3.3",
            condition=geo["min_radius_m"] < 1.0,
            ours=f"shortest leg {geo['min_radius_m']:.3f} m",
        ),
        Claim.holds(
            "the biased geodesic spline concentrates its curvature near the peak",
            "§3.3.3, fig. 3.3",
            condition=curv_geo is not None and curv_tq is not None and curv_tq > curv_geo,
            ours=curvatures,
        ),
        Claim.holds(
            "each interpolation wins its own measure (torque: ∫‖u‖², geodesic: IC_F)",
            "§3.3.3, eqs. (3.11), (3.12)",
            condition=numbers["least_torque_squared"] == "torque"
            and numbers["least_inertial_cost"] == "geodesic",
            ours=(
                f"least ∫‖u‖²: {numbers['least_torque_squared']}; "
                f"least IC_F: {numbers['least_inertial_cost']}"
            ),
        ),
    ]


def _caption(numbers: dict[str, Any]) -> str:
    return (
        "Dissertation fig. 3.3: minimising path length gives straight segments with a corner "
        "at the via point; the joint-space spline is a semicircle; the geodesic spline is "
        "pulled in toward the pivot; the biased geodesic spline concentrates its curvature "
        "near the peak, where the moment of inertia is smallest and the actuators have the most "
        f"leverage. Reproduced with all four: the shortest path deviates at most "
        f"{numbers['pathlength_max_deviation_from_chords_m']:.1e} m from the two chords and "
        "stops at the corner; the joint spline keeps r = 1 m (spread "
        f"{numbers['joint_spline_radius_spread_m']:.1e} m); the geodesic and biased geodesic "
        f"splines dip to r = {numbers['geodesic']['min_radius_m']:.3f} and "
        f"{numbers['torque']['min_radius_m']:.3f} m, and the biased one is the more sharply "
        f"bent at the top (curvature {numbers['torque']['via_curvature_per_m']:.2f} against "
        f"{numbers['geodesic']['via_curvature_per_m']:.2f} 1/m). Open markers: equal time "
        "steps (T/10). "
        "Grey: task-space torque ellipses {a : aᵀ Jx⁻ᵀ M M Jx⁻¹ a = 1} (tangential semi-axis "
        "1/(m r), radial 1/m), drawn where r ≥ 0.45 m to one scale with the largest semi-major "
        "axis 0.45 of the 0.2 m grid spacing."
    )


def _paragraphs(numbers: dict[str, Any], claims: Sequence[Claim]) -> list[str]:
    wins = claims[-1]
    return [
        "A prismatic leg (rotation θ and extension r, all mass m at the tip) has the metric "
        "M = m diag(r², 1): geodesics are straight lines of the tip, and rotation is cheap "
        "when the leg is short. The tip must pass (1, 0), (0, 1), (−1, 0) m in 1 s, starting "
        "and ending at rest, with the passage time of the via point free (§3.3.3).",
        "The four interpolations minimise (1) path length between consecutive waypoints "
        "(eq. 3.9; each segment paced with minimum ∫a_t², stopping at the via point), (2) the "
        "joint-space spline energy ∫‖q̈‖² (eq. 3.10), (3) the inertial cost IC_F (eq. 3.11) "
        "and (4) the torque cost IC_τ = ∫‖u‖² (eq. 3.12). Each wins its own measure "
        f"({wins.verdict}): the biased geodesic spline has the least ∫‖u‖² "
        f"({numbers['torque']['torque_squared']:.2f}, least: {numbers['least_torque_squared']}) "
        f"and the geodesic spline the least IC_F ({numbers['geodesic']['inertial_cost']:.2f}, "
        f"least: {numbers['least_inertial_cost']}). The two are close: "
        "with W = I the torque integrand is ‖τ‖² = m²(r⁴A_θ² + A_r²) and the IC_F integrand "
        "m(r²A_θ² + A_r²) (A the covariant acceleration), which differ only by a factor r² on "
        "the rotational term, and r stays near 1 m. Weighting rotation by r⁴ rather than r² "
        "makes it still cheaper where the leg is short, so the biased geodesic spline pulls in "
        "a little further and turns more sharply at the top. The corner of the shortest path "
        "costs the most in both measures.",
    ]


def prismatic_leg_study(
    quick: bool = False,
    knots: int = 61,
    points: Sequence[Sequence[float]] = ((1.0, 0.0), (0.0, 1.0), (-1.0, 0.0)),
    duration: float = 1.0,
) -> Section:
    """Fig. 3.3: four interpolations of a prismatic leg's tip through three task points.

    Parameters
    ----------
    quick : bool
        Use 31 knots.
    knots : int
        Knots of each plan (shared by the two segments; the via time is free).
    points : sequence of (float, float)
        Start, via point and goal of the tip, m.
    duration : float
        Total time, s.

    Returns
    -------
    Section
        With the claims of :func:`prismatic_leg_claims`.
    """
    t0 = time.perf_counter()
    if quick:
        knots = min(knots, 31)
    leg = get_system("prismatic-leg")
    start, via, goal = (np.asarray(p, dtype=float) for p in points)
    plans = {
        c: plan(leg, start=start, via=[via], goal=goal, duration=duration, cost=c, knots=knots)
        for c in _COSTS
    }
    rows: list[list[Any]] = []
    numbers: dict[str, Any] = {
        "points": [p.tolist() for p in (start, via, goal)],
        "duration_s": duration,
        "knots": knots,
    }
    for c in _COSTS:
        row, numbers[c] = _measure(leg, plans[c])
        rows.append([_LABELS[c], *row])
    numbers.update(_shape_checks(leg, plans, (start, via, goal)))
    table = Table(
        f"Tip through ({start[0]:g}, {start[1]:g}), ({via[0]:g}, {via[1]:g}), "
        f"({goal[0]:g}, {goal[1]:g}) m in T = {duration:g} s "
        f"(m = {leg.params['m']:g} kg at the tip, pivot at the origin, {knots} knots, free "
        "passage time). ∫‖u‖² mixes N·m (rotation) and N (extension) in SI units.",
        _HEADER,
        rows,
    )
    fig = prismatic_leg_figure(
        leg,
        [plans[c] for c in _COSTS],
        [_LABELS[c] for c in _COSTS],
        [_STYLES[c] for c in _COSTS],
    )
    claims = prismatic_leg_claims(numbers)
    numbers["runtime_s"] = time.perf_counter() - t0
    return Section(
        title="Prismatic leg: four interpolations through three points (fig. 3.3)",
        paragraphs=_paragraphs(numbers, claims),
        tables=[table],
        figures=[FigureItem("fig_3_3_prismatic_leg", fig, _caption(numbers))],
        numbers=numbers,
        claims=claims,
    )
