"""Figs. 3.2, 3.4, 3.5: geodesic vs. torque-optimal start–stop motion of the Minitaur leg."""

from __future__ import annotations

import time
from collections.abc import Sequence
from typing import Any

import numpy as np

from geomotion.mechanics import FixedBaseSystem
from geomotion.planning.baseline import BaselineResult, plan_full_dynamics
from geomotion.planning.optimal import plan
from geomotion.planning.result import PlanResult
from geomotion.plots.fixed_base import minitaur_paths_figure, plot_efforts
from geomotion.studies.fixed_base._common import percent, polyline_length
from geomotion.studies.section import Claim, FigureItem, Section, Table
from geomotion.systems import get_system

__all__ = [
    "minitaur_study",
    "minitaur_claims",
    "DISSERTATION_TORQUE_RATIO",
    "DISSERTATION_REDUCTION_FACTOR",
]

DISSERTATION_TORQUE_RATIO = 0.60
"""§3.4: the arched plan costs "about 60 %" of the straight line's ∫‖τ‖² (printed to 1 %)."""
DISSERTATION_REDUCTION_FACTOR = 1.6
"""§3.4: it "reduces the overall torque squared requirement by 1.6" (printed to 0.1)."""

_LABELS = ("geodesic (straight line, min ∫a_t²)", "biased geodesic (min ∫‖τ‖²)")


def _describe(leg: FixedBaseSystem, p: PlanResult, y0: float) -> dict[str, Any]:
    """Costs and shape of one plan: toe path, arch height, closest approach to the hip."""
    _t, q, _qd, _qdd = p.dense(1601)
    x = leg.forward_kinematics(q)
    psi = leg.constraint_values(q)[0][1]
    rho = np.hypot(x[:, 0], x[:, 1])
    return {
        "torque_squared": p.costs.torque_squared,
        "ic_tau": p.costs.ic_tau,
        "inertial_cost": p.costs.inertial_cost,
        "metric_path_length": p.costs.path_length,
        "toe_path_length_m": polyline_length(x),
        "max_elevation_m": p.max_elevation,
        "arch_height_m": float(np.max(x[:, 1]) - y0),
        "max_abs_y_deviation_m": float(np.max(np.abs(x[:, 1] - y0))),
        "min_toe_distance_m": float(np.min(rho)),
        "max_half_spread_rad": float(np.max(psi)),
        "solve_time_s": p.solve_time_s,
        "iterations": p.iterations,
    }


def _main_table(
    leg: FixedBaseSystem,
    d_geo: dict[str, Any],
    d_tq: dict[str, Any],
    start: Sequence[float],
    goal: Sequence[float],
    duration: float,
    knots: int,
) -> Table:
    keys = (
        "torque_squared",
        "ic_tau",
        "inertial_cost",
        "toe_path_length_m",
        "metric_path_length",
        "max_elevation_m",
        "arch_height_m",
        "min_toe_distance_m",
        "solve_time_s",
    )
    rows: list[list[Any]] = [
        [label] + [d[k] for k in keys] for label, d in zip(_LABELS, (d_geo, d_tq), strict=True)
    ]
    ratios = [d_tq[k] / d_geo[k] for k in keys[:4]]
    rows.append(["ratio torque-optimal / geodesic", *ratios, "—", "—", "—", "—", "—"])
    l1, l2 = float(leg.params["L1"]), float(leg.params["L2"])
    return Table(
        f"Toe from ({start[0]:+g}, {start[1]:g}) to ({goal[0]:+g}, {goal[1]:g}) m in "
        f"{duration:g} s, L1 = {l1:g} m, L2 = {l2:g} m, m = {leg.params['m']:g} kg, {knots} "
        "knots. ∫‖u‖² by inverse dynamics; IC_τ through the tangential–normal frame and the "
        "everted metric J W Jᵀ (eq. 3.6) — the two must agree.",
        [
            "plan",
            "∫‖u‖² (N² m² s)",
            "IC_τ (N² m² s)",
            "IC_F (N² s / kg)",
            "toe path (m)",
            "metric length (kg^½ m)",
            "max toe y (m)",
            "arch height (m)",
            "min toe distance (m)",
            "solve time (s)",
        ],
        rows,
    )


def _convergence_table(
    leg: FixedBaseSystem,
    tq: PlanResult,
    d_tq: dict[str, Any],
    knots: int,
    convergence_knots: Sequence[int],
    baseline: BaselineResult | None,
    numbers: dict[str, Any],
    y0: float,
    **problem: Any,
) -> Table:
    """Convergence of the torque plan with the knots (and the baseline's row); fills numbers."""
    rows: list[list[Any]] = []
    conv_numbers = []
    for k in convergence_knots:
        p = tq if k == knots else plan(leg, cost="torque", knots=k, **problem)
        d = d_tq if k == knots else _describe(leg, p, y0)
        rows.append(
            [int(k), p.costs.torque_squared, p.costs.ic_tau, d["arch_height_m"]]
            + [d["max_half_spread_rad"], p.solve_time_s, p.iterations]
        )
        conv_numbers.append(
            {
                "knots": int(k),
                "torque_squared": p.costs.torque_squared,
                "arch_height_m": d["arch_height_m"],
                "solve_time_s": p.solve_time_s,
            }
        )
    numbers["convergence"] = conv_numbers
    title = "Convergence of the torque-optimal plan with the number of knots."
    if baseline is not None:
        bx = leg.forward_kinematics(baseline.q)
        numbers["baseline"] = {
            "knots": int(baseline.t.size),
            "torque_squared": baseline.torque_squared,
            "ic_tau_over_baseline": tq.costs.ic_tau / baseline.torque_squared,
            "arch_height_m": float(np.max(bx[:, 1]) - y0),
            "solve_time_s": baseline.solve_time_s,
        }
        rows.append(
            [f"full-dynamics baseline, {baseline.t.size}", baseline.torque_squared, "—"]
            + [numbers["baseline"]["arch_height_m"], "—", baseline.solve_time_s]
            + [baseline.iterations]
        )
        title += (
            f" Last row: the independent forward-dynamics collocation; IC_τ / baseline = "
            f"{numbers['baseline']['ic_tau_over_baseline']:.6f} at {knots} knots."
        )
    header = ["knots", "∫‖u‖² (N² m² s)", "IC_τ (N² m² s)", "arch height (m)", "max ψ (rad)"]
    return Table(title, header + ["solve time (s)", "iterations"], rows)


def minitaur_claims(numbers: dict[str, Any]) -> list[Claim]:
    """The dissertation's statements about the Minitaur plans, decided by the study's numbers.

    Parameters
    ----------
    numbers : dict
        :attr:`Section.numbers` of :func:`minitaur_study`.

    Returns
    -------
    list of Claim
        The torque ratio (≈ 60 %) and reduction factor (1.6) printed in §3.4, the straightness
        of the geodesic, and IC_τ = ∫‖u‖² (eq. 3.6).
    """
    d_geo, d_tq = numbers["geodesic"], numbers["torque"]
    ic_gap = abs(d_tq["ic_tau"] - d_tq["torque_squared"]) / d_tq["torque_squared"]
    claims = [
        Claim.numeric(
            "the biased geodesic (arch) costs about 60 % of the straight line's ∫‖τ‖²",
            "§3.4, figs. 3.2, 3.5",
            dissertation=DISSERTATION_TORQUE_RATIO,
            ours=numbers["torque_ratio"],
            atol=0.005,
        ),
        Claim.numeric(
            "the arch reduces the overall torque squared requirement by a factor 1.6",
            "§3.4",
            dissertation=DISSERTATION_REDUCTION_FACTOR,
            ours=numbers["cost_reduction_factor"],
            atol=0.05,
            corrected=1.0 / DISSERTATION_TORQUE_RATIO,
            erratum="§3.4, torque reduction factor",
        ),
        Claim.holds(
            "the geodesic of the point-mass-dominated leg is the straight line",
            "§3.4, fig. 3.2b",
            condition=d_geo["max_abs_y_deviation_m"] < 1e-6,
            ours=f"toe within {d_geo['max_abs_y_deviation_m']:.1e} m of the chord",
        ),
        Claim.holds(
            "IC_τ through the everted metric equals ∫‖u‖² from inverse dynamics",
            "eq. (3.6)",
            condition=ic_gap < 1e-8,
            ours=f"relative difference {ic_gap:.1e}",
        ),
    ]
    if "baseline" in numbers:
        ratio = numbers["baseline"]["ic_tau_over_baseline"]
        claims.append(
            Claim.holds(
                "an independent full-dynamics transcription finds the same optimum",
                "§3.3 (biased geodesic, eq. 3.6)",
                condition=abs(ratio - 1.0) < 1e-3,
                ours=f"IC_τ / baseline = {ratio:.6f}",
            )
        )
    return claims


def _figures(
    leg: FixedBaseSystem,
    plans: list[PlanResult],
    baseline: BaselineResult | None,
    numbers: dict[str, Any],
    duration: float,
) -> list[FigureItem]:
    ratio, d_tq = numbers["torque_ratio"], numbers["torque"]
    active, rho_limit = numbers["kite_constraint_active"], numbers["kite_limit_distance_m"]
    labels = ["geodesic: straight line", "biased geodesic: min ∫‖u‖²"]
    styles: list[dict[str, Any]] = [
        {"color": "C0", "ls": "--", "marker": "s"},
        {"color": "C3", "marker": "o"},
    ]
    fig_paths = minitaur_paths_figure(leg, plans, labels, styles, poses_of=1)
    extra = []
    if baseline is not None:
        extra.append(
            (
                "full-dynamics baseline, min ∫‖u‖² (knots)",
                baseline.t,
                baseline.u,
                {"color": "k", "ls": "none", "marker": ".", "markersize": 3},
            )
        )
    fig_tau = plot_efforts(plans, labels, styles, extra=extra)
    cap_paths = (
        "Dissertation figs. 3.2b/3.4b: the geodesic of the point-mass-dominated leg is the "
        "straight line, accelerated along the minor axes of the JJᵀ ellipses; the biased "
        "geodesic is an arch whose accelerations lie along the major axes, and it costs about "
        f"{percent(DISSERTATION_TORQUE_RATIO):.0f} % of the straight line. Reproduced: the arch "
        f"costs {percent(ratio):.1f} % (a factor {1 / ratio:.2f}) and rises "
        f"{100 * d_tq['arch_height_m']:.1f} cm"
        + (
            ", up to the convex-kite limit ψ = π/2 (orange circle, toe distance "
            f"√(L2²−L1²) = {rho_limit:.3f} m), which is active."
            if active
            else "."
        )
        + " Grey: task-space torque ellipses {a : aᵀ Jx⁻ᵀ M M Jx⁻¹ a = 1} (∝ JJᵀ; major axes "
        "are cheap accelerations), drawn to one scale with the largest semi-major axis 0.45 of "
        "the 4 cm grid spacing, and left out near the stretched-kite singularity (toe "
        "distance above 94 % of the outer limit, grey dash-dot). Open markers: equal time "
        f"steps (Δt = {1e3 * duration / 14:.0f} ms); arrows: toe acceleration at six times, "
        "to one scale; the leg (hip at the origin, proximal links L1, distal links L2) is "
        "drawn at t = 0, T/2 and T of the arched plan, darkest at mid-motion."
    )
    cap_tau = (
        "Dissertation figs. 3.2c/3.5: the biased geodesic needs much less torque from motor 1 "
        "at the start and from motor 2 at the end, which outweighs the extra torque needed to "
        "curve the path near the middle; its squared torque is lower overall. Reproduced from "
        "inverse dynamics of both plans: (a), (b) the two motor torques; (c) ‖u‖² against "
        "time; the legend gives each plan's ∫‖u‖² dt"
        + ("; black dots: the independent full-dynamics baseline." if baseline else ".")
    )
    return [
        FigureItem("fig_3_4_minitaur_paths", fig_paths, cap_paths),
        FigureItem("fig_3_5_minitaur_torques", fig_tau, cap_tau),
    ]


def _paragraphs(
    numbers: dict[str, Any], claims: Sequence[Claim], y0: float, baseline: BaselineResult | None
) -> list[str]:
    d_geo, d_tq = numbers["geodesic"], numbers["torque"]
    rho_limit = numbers["kite_limit_distance_m"]
    ratio_claim, factor_claim = claims[0], claims[1]
    paragraphs = [
        "The Minitaur leg is a kite-shaped five-bar with coaxial hip motors and a 0.73 kg "
        "point mass at the toe (§3.4); its massless links make the metric M = m JxᵀJx, so "
        "geodesics are straight lines in the task plane. The geodesic plan (min IC_F, i.e. "
        "minimum ∫a_t² along the line) is exactly straight: the toe stays within "
        f"{d_geo['max_abs_y_deviation_m']:.1e} m of y = {y0:g} m.",
        "The torque-optimal plan (the biased geodesic, eq. 3.6) arches toward the hip. "
        f"It needs {percent(ratio_claim.ours):.1f} % of the geodesic plan's ∫‖u‖² — the "
        f"dissertation reports ≈ {percent(ratio_claim.dissertation):.0f} % ({ratio_claim.verdict}"
        f") and 'reduces the overall torque squared requirement by "
        f"{float(factor_claim.dissertation):g}'; we get a factor {float(factor_claim.ours):.2f} "
        f"({factor_claim.verdict}). IC_τ through the tangential–normal frame equals ∫‖u‖² "
        "from inverse dynamics to machine precision, which checks eq. 3.6.",
        (
            "The arch is limited by the convex-kite constraint ψ ≤ π/2 (toe distance ≥ "
            f"√(L2² − L1²) = {rho_limit:.4f} m): the optimum runs along that boundary "
            f"(minimum toe distance {d_tq['min_toe_distance_m']:.4f} m), so the constraint is "
            "active and the unconstrained biased geodesic would arch further. The dissertation "
            "does not state this limit; its arch may differ in height for this reason."
            if numbers["kite_constraint_active"]
            else "The convex-kite constraint ψ ≤ π/2 is not active at the optimum "
            f"(minimum toe distance {d_tq['min_toe_distance_m']:.4f} m > {rho_limit:.4f} m)."
        ),
    ]
    if baseline is not None:
        paragraphs.append(
            "An independent full-dynamics transcription (Hermite–Simpson collocation of the "
            f"forward dynamics with the torques as controls, {baseline.t.size} knots) reaches "
            f"∫‖u‖² = {baseline.torque_squared:.6f}, against IC_τ = {d_tq['ic_tau']:.6f} of the "
            "geometric planner (ratio "
            f"{numbers['baseline']['ic_tau_over_baseline']:.6f})."
        )
    return paragraphs


def minitaur_study(
    quick: bool = False,
    knots: int = 100,
    convergence_knots: Sequence[int] = (25, 50, 100, 200),
    baseline_knots: int | None = 100,
    start: Sequence[float] = (0.14, -0.24),
    goal: Sequence[float] = (-0.14, -0.24),
    duration: float = 0.42,
) -> Section:
    """Figs. 3.2, 3.4, 3.5: geodesic vs. torque-optimal start–stop motion of the Minitaur leg.

    Parameters
    ----------
    quick : bool
        Use 30 knots, a two-step convergence table and no full-dynamics baseline.
    knots : int
        Knots of the two main plans.
    convergence_knots : sequence of int
        Knot counts of the convergence table of the torque plan.
    baseline_knots : int, optional
        Knots of the full-dynamics baseline (slow: about 4 s at 100 knots); None skips it.
    start, goal : sequence of float
        Toe positions, m.
    duration : float
        Start–stop time, s.

    Returns
    -------
    Section
        With the claims of :func:`minitaur_claims`.
    """
    t0 = time.perf_counter()
    if quick:
        knots = min(knots, 30)
        convergence_knots = (20, 30)
        baseline_knots = None
    leg = get_system("minitaur")
    l1, l2 = float(leg.params["L1"]), float(leg.params["L2"])
    problem: dict[str, Any] = {"start": start, "goal": goal, "duration": duration}
    geo = plan(leg, cost="geodesic", knots=knots, **problem)
    tq = plan(leg, cost="torque", knots=knots, **problem)
    y0 = float(start[1])
    d_geo, d_tq = _describe(leg, geo, y0), _describe(leg, tq, y0)
    ratio = tq.costs.torque_squared / geo.costs.torque_squared
    numbers: dict[str, Any] = {
        "start": list(map(float, start)),
        "goal": list(map(float, goal)),
        "duration_s": duration,
        "knots": knots,
        "geodesic": d_geo,
        "torque": d_tq,
        "torque_ratio": ratio,
        "cost_reduction_factor": 1.0 / ratio,
        "kite_constraint_active": bool(d_tq["max_half_spread_rad"] > np.pi / 2 - 1e-3),
        "kite_limit_distance_m": float(np.sqrt(l2**2 - l1**2)),
    }
    tables = [_main_table(leg, d_geo, d_tq, start, goal, duration, knots)]
    baseline = None
    if baseline_knots is not None:
        baseline = plan_full_dynamics(leg, knots=baseline_knots, **problem)
    tables.append(
        _convergence_table(
            leg, tq, d_tq, knots, convergence_knots, baseline, numbers, y0, **problem
        )
    )
    claims = minitaur_claims(numbers)
    figures = _figures(leg, [geo, tq], baseline, numbers, duration)
    paragraphs = _paragraphs(numbers, claims, y0, baseline)
    numbers["runtime_s"] = time.perf_counter() - t0
    return Section(
        title="Minitaur leg: geodesic vs. biased geodesic (figs. 3.2, 3.4, 3.5)",
        paragraphs=paragraphs,
        tables=tables,
        figures=figures,
        numbers=numbers,
        claims=claims,
    )
