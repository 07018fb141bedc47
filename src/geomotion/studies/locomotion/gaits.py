"""Ch. 4 studies of gaits: pacing a fixed gait (fig. 4.11) and optimal gaits (figs. 4.8–4.12).

* :func:`pacing_study` — a fixed circle of the low-Re serpenoid paced for the path-length and
  the inertial cost.
* :func:`gait_optimizer_study` — maximum-efficiency gaits for both costs and the
  maximum-displacement gait, the §4.5.1 cost scaling, and the soap-bubble flow against the NLP.
"""

from __future__ import annotations

import time
from typing import Any

import numpy as np

from geomotion.locomotion import CircleGait, build_connection, shape_grid
from geomotion.locomotion.fields import cartographic_chart, shape_field
from geomotion.locomotion.models import LocomotionModel
from geomotion.plots.locomotion import shape_unit
from geomotion.studies.locomotion._gait_calls import (
    STOKES_FRAMES,
    case_call,
    case_runs,
    flow_calls,
    optimise_all,
    stokes_calls,
)
from geomotion.studies.locomotion._shared import shared_calls, shared_connection
from geomotion.studies.section import Claim, FigureItem, Section, Table, rounded
from geomotion.systems.locomotors import get_locomotor

__all__ = [
    "GAIT_CASES",
    "SCALING_RADII",
    "SCALING_SYSTEMS",
    "STOKES_FRAMES",
    "gait_optimizer_study",
    "pacing_study",
]


def _pacing_rows(results: dict[str, Any]) -> tuple[list[list[Any]], dict[str, Any]]:
    """Table rows and numbers of the two pacings and of the constant phase rate."""
    rows: list[list[Any]] = []
    numbers: dict[str, Any] = {}
    for cost, result in results.items():
        c = result.costs
        rows.append(
            [
                cost,
                rounded(c.torque_squared),
                rounded(c.cost_pointwise),
                rounded(c.cost_mean_effort),
                rounded(float(result.metric_speed.min())),
                rounded(float(result.metric_speed.max())),
            ]
        )
        numbers[cost] = {
            "torque_squared": c.torque_squared,
            "cost_pointwise": c.cost_pointwise,
            "cost_mean_effort": c.cost_mean_effort,
            "metric_speed_range": [
                float(result.metric_speed.min()),
                float(result.metric_speed.max()),
            ],
        }
    uniform = results["inertial"].uniform_costs
    rows.append(
        [
            "constant phase rate",
            rounded(uniform.torque_squared),
            rounded(uniform.cost_pointwise),
            rounded(uniform.cost_mean_effort),
            "",
            "",
        ]
    )
    return rows, numbers


def pacing_study(quick: bool = False) -> Section:
    """Fig. 4.11: pacing a fixed circular gait of the low-Re serpenoid for both costs.

    Parameters
    ----------
    quick : bool
        64 pacing nodes instead of 128.

    Returns
    -------
    Section
        With the claims of fig. 4.11 (the inertial pacing varies speed and lowers ∫‖τ‖²).
    """
    from geomotion.locomotion.pacing import pace_gait
    from geomotion.plots.locomotion.pacing import PACING_FIGURE_GRID, pacing_figure

    t0 = time.perf_counter()
    locomotor = get_locomotor("serpenoid-low-re")
    conn = build_connection(locomotor)
    gait = CircleGait([0.0, 0.0], 4.0, clockwise=True)
    nodes = 64 if quick else 128
    results = {
        cost: pace_gait(conn, gait, cost=cost, nodes=nodes) for cost in ("pathlength", "inertial")
    }
    rows, numbers = _pacing_rows(results)
    model = LocomotionModel(locomotor, conn)
    ccf = shape_field(model, "ccf", "x", grid=PACING_FIGURE_GRID)
    fig = pacing_figure(
        ccf,
        cartographic_chart(ccf),
        gait,
        list(results.values()),
        shape_unit=shape_unit(locomotor),
    )
    ratio = results["inertial"].costs.torque_squared / results["pathlength"].costs.torque_squared
    numbers["torque_squared_ratio_inertial_to_pathlength"] = ratio
    speeds = results["inertial"].metric_speed
    spread = 100 * np.ptp(speeds) / (2 * np.mean(speeds))
    claims = [
        Claim.holds(
            "the inertial pacing speeds up and slows down along a fixed gait",
            "§4.6, fig. 4.11",
            condition=bool(spread > 1.0),
            ours=f"metric speed varies by ±{spread:.0f} % (path-length pacing: constant)",
            dissertation="the waypoints show how the speed changes over the path",
        ),
        Claim.holds(
            "pacing for the inertial cost lowers the torque cost of the same curve",
            "§4.6, fig. 4.11",
            condition=bool(ratio < 1.0),
            ours=f"∫‖τ‖² is {100 * (1 - ratio):.0f} % below the constant-metric-speed pacing's",
            dissertation="the pacing effect for inertial systems",
        ),
    ]
    numbers["runtime_s"] = time.perf_counter() - t0
    paragraphs = [
        "Fig. 4.11: the low-Reynolds serpenoid runs a fixed circle in shape space (radius "
        "4 rad/m about the straight shape, clockwise) in a fixed period; only the pacing along "
        "it changes. The path-length cost does not depend on the pacing, and the pacing it "
        "implies is constant metric speed. The inertial cost ∫‖τ‖² (τ = M r̈ + C ṙ in the power "
        "metric, the reduced dynamics) is minimised over the phase rate at fixed period by IPOPT "
        "with the exact Hessian.",
        f"The inertial pacing varies its metric speed by ±{spread:.0f} % "
        "around the gait — speeding up and slowing down where the metric's curvature changes "
        f"({claims[0].verdict}) — and needs "
        f"{100 * (1 - ratio):.0f} % less ∫‖τ‖² than the constant-metric-speed pacing "
        f"({claims[1].verdict}).",
        f"Runtime {numbers['runtime_s']:.1f} s.",
    ]
    return Section(
        title="Pacing a fixed gait: path-length against inertial cost (fig. 4.11)",
        paragraphs=paragraphs,
        tables=[
            Table(
                "Costs of the paced circle (period 1 s)",
                ["pacing", "∫‖τ‖²", "C_i", "C_ii", "min |ṙ|_M", "max |ṙ|_M"],
                rows,
            )
        ],
        figures=[
            FigureItem(
                "fig_4_11_pacing",
                fig,
                "(a) The circular gait over the x constraint curvature with points evenly spaced "
                "in time for the path-length (blue) and inertial (orange) pacings; (b) the same "
                "in coordinates normalised by the power metric (its cartographic map, fig. "
                "4.11c): the circle is not a circle of the metric, so its curvature varies along "
                "it; (c) the metric speed along the gait; (d) the shape velocities over one "
                "period.",
            )
        ],
        numbers=numbers,
        claims=claims,
    )


GAIT_CASES: list[tuple[str, str, tuple[float, float], float, str]] = [
    ("floating-snake", "theta", (1.2, 1.2), 0.6, "fig. 4.8"),
    ("high-re-swimmer", "x", (0.0, 0.0), 1.0, "fig. 4.9"),
    ("high-re-swimmer-coupled", "x", (0.0, 0.0), 1.0, "fig. 4.10"),
    ("serpenoid-high-re", "x", (0.0, 0.0), 3.0, "fig. 4.12"),
]


def _high_re_serpenoid_surface(
    conn: Any, results: dict[tuple[str, str], Any], numbers: dict[str, Any]
) -> FigureItem:
    """Fig. 4.12b: the high-Re serpenoid's metric as a surface in ℝ³, with its optimal gaits."""
    from geomotion.locomotion.embedding import metric_surface
    from geomotion.plots.locomotion.embedding import metric_surface_figure

    runs = {
        "max displacement": results["displacement", "pathlength"],
        "max efficiency, inertial C_ii": results["efficiency", "inertial"],
        "max efficiency, path length": results["efficiency", "pathlength"],
    }
    axes, mesh = shape_grid([conn.shape_range] * 2, 25)
    surface = metric_surface(axes, conn.metric(mesh))
    phase = np.linspace(0.0, 1.0, 129)
    gaits = [(label, res.gait.as_gait().point(phase)) for label, res in runs.items()]
    moved = float(np.hypot(*runs["max displacement"].displacement[:2]))
    numbers["serpenoid-high-re/surface"] = {
        "distortion_flat": surface.flat_distortion,
        "distortion_surface": surface.distortion,
        "extent": np.ptp(surface.positions.reshape(-1, 3), axis=0).tolist(),
    }
    fig = metric_surface_figure(
        surface,
        gaits,
        "serpenoid-high-re: kinetic-energy metric as a surface in ℝ³ with its optimal gaits",
        shape_labels=conn.shape_labels,
        shape_unit="rad/m",
    )
    return FigureItem(
        "fig_4_12b_metric_surface",
        fig,
        "Fig. 4.12b: the high-Re serpenoid's reduced kinetic-energy metric relaxed into a "
        "surface in ℝ³ whose distances are metric distances (spring distortion "
        f"{surface.flat_distortion:.3f} for the flat shape grid, {surface.distortion:.4f} on the "
        f"surface), with the maximum-displacement gait (|g| = {moved:.4f} body lengths per "
        "cycle) and the maximum-efficiency gaits for the inertial and path-length costs; "
        "markers are waypoints, evenly spaced in time.",
    )


SCALING_RADII = (0.05, 0.1, 0.2, 0.4)
#: systems whose cost scaling is measured (§4.5.1)
SCALING_SYSTEMS = ("low-re-swimmer", "high-re-swimmer", "floating-snake")
#: tolerance on a log–log slope: the printed laws are exact exponents (r, √r); at finite radii
#: the metric's variation bends the lines slightly
SLOPE_ATOL = 0.05


def _scaling_rows(numbers: dict[str, Any]) -> list[list[Any]]:
    """§4.5.1: log–log slopes of the two costs of circles of radius r about the straight shape."""
    from geomotion.locomotion import PacedGait, gait_costs

    rows = []
    for name in SCALING_SYSTEMS:
        conn = build_connection(get_locomotor(name))
        costs = [
            gait_costs(conn, PacedGait.from_gait(CircleGait([0.0, 0.0], r), 64))
            for r in SCALING_RADII
        ]
        logr = np.log(SCALING_RADII)
        drag = float(np.polyfit(logr, np.log([c.path_length for c in costs]), 1)[0])
        inertial = float(np.polyfit(logr, np.log([c.cost_mean_effort for c in costs]), 1)[0])
        numbers[f"scaling/{name}"] = {"path_length_slope": drag, "mean_effort_slope": inertial}
        rows.append([name, rounded(drag, 3), rounded(inertial, 3)])
    return rows


def _gait_row(name: str, objective: str, cost: str, res: Any, moved: float) -> list[Any]:
    area = abs(res.gait.as_gait().signed_area())
    return [
        name,
        objective,
        cost,
        rounded(float(moved)),
        rounded(res.cost),
        rounded(res.efficiency),
        rounded(res.initial_efficiency),
        rounded(area),
        rounded(res.costs.cost_time_optimal),
        res.gait.count,
        "—" if res.discretisation_error is None else f"{res.discretisation_error:.1e}",
        res.iterations,
        rounded(res.solve_time_s, 3),
        ", ".join(f"α{b['shape']} {b['side']}" for b in res.active_bounds) or "—",
    ]


def _optimise_case(
    case: tuple[str, str, tuple[float, float], float, str],
    rows: list[list[Any]],
    numbers: dict[str, Any],
    max_waypoints: int | None = None,
) -> list[FigureItem]:
    """Max-efficiency (both costs) and max-displacement gaits of one system, with figures.

    ``max_waypoints`` caps the waypoint refinement (16: none, for the quick report).
    """
    from geomotion.locomotion import PacedGait
    from geomotion.plots.locomotion.gait import GAIT_ELLIPSE_GRID, GAIT_FIGURE_GRID, gait_figure

    name, direction, centre, radius, figure = case
    locomotor = get_locomotor(name)
    conn = shared_connection(name)
    model = LocomotionModel(locomotor, conn)
    start = PacedGait.from_gait(CircleGait(list(centre), radius, clockwise=True), 16)
    runs = case_runs(case)
    optima = shared_calls([case_call(case, run, max_waypoints) for run in runs])
    results = {}
    for (objective, cost), optimum in zip(runs, optima, strict=True):
        res = optimum["result"]
        results[objective, cost] = res
        moved = res.displacement[2] if direction == "theta" else np.hypot(*res.displacement[:2])
        rows.append(_gait_row(name, objective, cost, res, float(moved)))
        key = f"{name}/{cost}" if objective == "efficiency" else f"{name}/max-displacement"
        numbers[key] = {
            "displacement": res.displacement.tolist(),
            "moved": float(moved),
            "efficiency": res.efficiency,
            "path_length": res.costs.path_length,
            "cost": res.cost,
            "area": abs(res.gait.as_gait().signed_area()),
            "cost_time_optimal": res.costs.cost_time_optimal,
            "waypoints": res.gait.count,
            "discretisation_error": res.discretisation_error,
            "success": res.success,
            "active_bounds": len(res.active_bounds),
            "solve_time_s": res.solve_time_s,
        }
    others = []
    if ("displacement", "pathlength") in results:
        others.append(("max displacement", results["displacement", "pathlength"]))
    figures = [
        FigureItem(
            f"fig_4_gait_{name.replace('-', '_')}",
            gait_figure(
                shape_field(model, "ccf", direction, grid=GAIT_FIGURE_GRID),
                shape_field(model, "metric", "x", grid=GAIT_ELLIPSE_GRID),
                results["efficiency", "inertial"],
                start,
                others=others,
                shape_unit=shape_unit(locomotor),
            ),
            f"{name} ({figure}): maximum-efficiency {direction} gait for the inertial cost "
            "C_ii (blue, dots evenly spaced in time) from a clockwise circle (dashed)"
            + (", and the maximum-displacement gait (orange)" if others else "")
            + ", over the curvature (a) and the metric ellipses (b).",
        )
    ]
    if name == "serpenoid-high-re":
        figures.append(_high_re_serpenoid_surface(conn, results, numbers))
    return figures


def _flow_against_nlp(numbers: dict[str, Any]) -> dict[str, Any]:
    """The soap-bubble flow (eq. 4.16) and the NLP on the low-Re swimmer's same problem."""
    flow, nlp = shared_calls(flow_calls())
    out = {
        "flow": flow["result"].value,
        "nlp": nlp["result"].efficiency,
        "flow_iterations": flow["result"].iterations,
        "flow_s": flow["wall_s"],
        "nlp_s": nlp["wall_s"],
    }
    numbers["soap_bubble_vs_nlp"] = out
    return out


def _stokes_against_exact(numbers: dict[str, Any], max_waypoints: int | None = None) -> None:
    """The Stokes objective ∬D/cost (eqs. 4.18–4.19) against the exact one, in two frames.

    The low-Re swimmer's maximum-efficiency gait is optimised twice from the same start, for
    the exact efficiency and for the dissertation's Stokes estimate of it; the shortfall of the
    Stokes gait's *exact* efficiency measures what the approximation costs a designer.
    ``max_waypoints=16`` (the quick report) solves once at 16 waypoints.
    """
    optima = iter(shared_calls(stokes_calls(max_waypoints)))
    for frame in STOKES_FRAMES:
        exact, stokes = (next(optima)["result"] for _ in range(2))
        numbers[f"stokes_objective/{frame}"] = {
            "exact_optimum_efficiency": exact.efficiency,
            "stokes_optimum_efficiency": stokes.efficiency,
            "shortfall": 1.0 - stokes.efficiency / exact.efficiency,
        }


def _stokes_claim(numbers: dict[str, Any]) -> Claim:
    """App. A.3 (after [55]): the approximation is most accurate in minimum perturbation."""
    own, derived = (numbers[f"stokes_objective/{f}"]["shortfall"] for f in STOKES_FRAMES)
    return Claim.holds(
        "the Stokes approximation is most accurate in minimum-perturbation coordinates: "
        "optimising ∬D/cost there loses less exact efficiency",
        "app. A.3, eqs. 4.18–4.19",
        condition=0.0 <= derived < own,
        ours=(
            f"low-Re swimmer, exact efficiency lost by the Stokes optimum: {own:.2e} (com "
            f"frame), {derived:.2e} (minimum perturbation)"
        ),
        dissertation="the noncommutativity approximation is most accurate in minimum "
        "perturbation coordinates",
    )


def _gait_claims(numbers: dict[str, Any], names: list[str]) -> list[Claim]:
    """§4.5.1 scaling slopes (drag ∝ r, inertial ∝ √r) and the larger inertial gaits."""
    claims = []
    for name in SCALING_SYSTEMS:
        slopes = numbers[f"scaling/{name}"]
        claims.append(
            Claim.numeric(
                f"{name}: the path-length (drag) cost of a circle grows like its radius r",
                "§4.5.1",
                dissertation=1.0,
                ours=slopes["path_length_slope"],
                atol=SLOPE_ATOL,
                note="log–log slope over r = " + ", ".join(f"{r:g}" for r in SCALING_RADII),
            )
        )
        claims.append(
            Claim.numeric(
                f"{name}: the inertial cost of a circle grows like √r",
                "§4.5.1",
                dissertation=0.5,
                ours=slopes["mean_effort_slope"],
                atol=SLOPE_ATOL,
                note="log–log slope of C_ii over r = " + ", ".join(f"{r:g}" for r in SCALING_RADII),
            )
        )
    areas = {
        n: (numbers[f"{n}/inertial"]["area"], numbers[f"{n}/pathlength"]["area"]) for n in names
    }
    claims.append(
        Claim.holds(
            "the maximum-efficiency gait for the inertial cost is larger than for the path length",
            "§4.6, ch. 8",
            condition=all(i > p for i, p in areas.values()),
            ours=", ".join(f"{n}: area {i:.3g} against {p:.3g}" for n, (i, p) in areas.items()),
            dissertation="the inertia-based gaits are a little larger",
        )
    )
    claims.append(_stokes_claim(numbers))
    return claims


def _gait_paragraphs(
    numbers: dict[str, Any], names: list[str], claims: list[Claim], flow: dict[str, Any]
) -> list[str]:
    """The study's prose, every number from ``numbers`` and every verdict from ``claims``."""
    slowest = max(
        v["solve_time_s"] for k, v in numbers.items() if isinstance(v, dict) and "solve_time_s" in v
    )
    scaling = [c for c in claims if c.source == "§4.5.1"]
    scaled = sum(c.verdict == "reproduced" for c in scaling)
    larger, stokes = claims[-2], claims[-1]
    refined = any(
        v.get("discretisation_error") is not None for v in numbers.values() if isinstance(v, dict)
    )
    bounded = [n for n in names if numbers[f"{n}/inertial"]["active_bounds"]]
    swimmers = [n for n in names if f"{n}/max-displacement" in numbers]
    further = all(
        numbers[f"{n}/max-displacement"]["moved"] >= numbers[f"{n}/pathlength"]["moved"]
        and numbers[f"{n}/max-displacement"]["efficiency"]
        <= numbers[f"{n}/pathlength"]["efficiency"]
        for n in swimmers
    )
    return [
        "Maximum-efficiency gaits found from the geometry alone (§4.6): the discrete gait's "
        "exact displacement (Magnus integration of the reconstruction) and cost, both with "
        "exact gradients, maximised by SLSQP with the gait kept simple and inside the shape "
        f"range. Each is found in at most {slowest:.2f} s; optimisation by forward simulation "
        "of the same gaits is far slower (benchmarks/gaits.py).",
        f"§4.5.1 predicts that the inertial-cost gait encloses more area than the path-length "
        f"one ({larger.verdict}: {larger.ours}), because for small circles about the straight "
        "shape the drag cost grows like r and the inertial cost like √r: "
        f"{scaled} of {len(scaling)} log–log slopes in the second table reproduce that. "
        + (
            f"The gaits of {', '.join(bounded)} press on the shape bounds (active bounds in the "
            "table): they have no interior optimum. "
            if bounded
            else ""
        )
        + (
            "For the x-swimmers the maximum-displacement gait (orange) moves further than the "
            "maximum-efficiency gaits and is less efficient under the path-length cost."
            if further and swimmers
            else ""
        ),
        "The dissertation's own optimizer, the soap-bubble gradient flow ẇ = ∇η (eq. 4.16, the "
        "Lie-bracket 'pressure' ∇g against the cost's 'stiffness' (g/C)∇C), run to equilibrium "
        f"on the low-Re swimmer reaches η = {flow['flow']:.6f} in {flow['flow_iterations']} steps "
        f"({flow['flow_s']:.1f} s); the constrained NLP on the same discrete objective reaches "
        f"η = {flow['nlp']:.6f} in {flow['nlp_s']:.2f} s.",
        (
            "Every optimum is refined by doubling its waypoints until the objective changes by "
            "less than 1e-4 relative (the table's last doubling change). "
            if refined
            else "Waypoint refinement is off in this quick run (16 waypoints). "
        )
        + "C∞ is the optimum's time-optimal cost at a unit period. Optimising the "
        f"dissertation's Stokes estimate ∬D/cost instead of the exact efficiency "
        f"({stokes.verdict}): {stokes.ours}.",
        f"Runtime {numbers['runtime_s']:.1f} s.",
    ]


_GAIT_HEADER = [
    "system",
    "objective",
    "cost",
    "displacement",
    "cost value",
    "efficiency",
    "initial η",
    "area",
    "C∞",
    "waypoints",
    "last doubling change",
    "iterations",
    "solve s",
    "active bounds",
]


def gait_optimizer_study(quick: bool = False) -> Section:
    """Figs. 4.8–4.10, 4.12: max-efficiency gaits for the inertial and the path-length cost.

    Parameters
    ----------
    quick : bool
        Only the first two systems (floating snake, high-Re swimmer).

    Returns
    -------
    Section
        With the §4.5.1 scaling claims and the claim that inertial gaits are larger.
    """
    t0 = time.perf_counter()
    rows: list[list[Any]] = []
    figures: list[FigureItem] = []
    numbers: dict[str, Any] = {}
    cases = GAIT_CASES[:2] if quick else GAIT_CASES
    optimise_all(cases, 16 if quick else None)
    for case in cases:
        figures += _optimise_case(case, rows, numbers, 16 if quick else None)
    scaling = _scaling_rows(numbers)
    flow = _flow_against_nlp(numbers)
    _stokes_against_exact(numbers, 16 if quick else None)
    names = [case[0] for case in cases]
    claims = _gait_claims(numbers, names)
    numbers["runtime_s"] = time.perf_counter() - t0
    return Section(
        title="Optimal gaits: inertial against path-length cost (figs. 4.8–4.10, 4.12)",
        paragraphs=_gait_paragraphs(numbers, names, claims, flow),
        tables=[
            Table(
                "Optimal gaits (x: |translation| with zero net rotation; θ: rotation)",
                _GAIT_HEADER,
                rows,
            ),
            Table(
                "§4.5.1 scaling: slope of log cost against log r for circles of radius "
                f"{', '.join(f'{r:g}' for r in SCALING_RADII)} rad about the straight shape "
                "(r: 1, √r: 0.5)",
                ["system", "path length (drag)", "mean-effort C_ii (inertial)"],
                scaling,
            ),
        ],
        figures=figures,
        numbers=numbers,
        claims=claims,
    )
