"""Figs. 2.2 and 3.1: geodesics on the sphere, and a mass swung by a yaw–pitch gimbal."""

from __future__ import annotations

import time
from collections.abc import Sequence
from dataclasses import dataclass
from typing import Any

import numpy as np

from geomotion._typing import FloatArray
from geomotion.costs import trajectory_costs
from geomotion.geometry import GeodesicPath, geodesic_bvp, metric_speed
from geomotion.mechanics import FixedBaseSystem
from geomotion.planning.baseline import BaselineResult, plan_full_dynamics
from geomotion.planning.ellipses import embedded_points
from geomotion.planning.optimal import plan
from geomotion.planning.result import PlanResult
from geomotion.plots.fixed_base import Curve, sphere_geodesic_figure, sphere_gimbal_figure
from geomotion.studies.fixed_base._common import percent, trapezoid
from geomotion.studies.section import Claim, FigureItem, Section, Table
from geomotion.systems import get_system

__all__ = ["sphere_geodesic_study", "sphere_gimbal_study"]


# --- fig. 2.2 ----------------------------------------------------------------------------------


def _geodesic_numbers(
    sphere: FixedBaseSystem, a: FloatArray, b: FloatArray, line_len: float, geo: GeodesicPath
) -> dict[str, Any]:
    pa, pb = embedded_points(sphere, a), embedded_points(sphere, b)
    radius = float(np.linalg.norm(pa))
    mass = float(sphere.params["m"])
    angle = float(np.arccos(np.clip(pa @ pb / radius**2, -1.0, 1.0)))
    analytic = np.sqrt(mass) * radius * angle
    same_lat = abs(a[1] - b[1]) < 1e-12
    half = 0.5 * abs(b[0] - a[0])
    analytic_max_lat = float(np.arctan(np.tan(a[1]) / np.cos(half))) if same_lat else None
    return {
        "start": a.tolist(),
        "goal": b.tolist(),
        "chart_line_length": line_len,
        "geodesic_length": float(geo.length),
        "great_circle_length": float(analytic),
        "great_circle_angle_rad": angle,
        "geodesic_relative_error": float(abs(geo.length - analytic) / analytic),
        "length_saving": float(1.0 - geo.length / line_len),
        "geodesic_max_latitude_rad": float(np.max(geo.q[:, 1])),
        "analytic_max_latitude_rad": analytic_max_lat,
        "energy_spread": float(np.ptp(geo.energy) / np.mean(geo.energy)),
    }


def _geodesic_claims(numbers: dict[str, Any], start_latitude: float) -> list[Claim]:
    claims = [
        Claim.numeric(
            "the geodesic between two points of a sphere is the great circle (length)",
            "§2.1, fig. 2.2b",
            dissertation=numbers["great_circle_length"],
            ours=numbers["geodesic_length"],
            rtol=1e-8,
            note="dissertation value: √m·R·(great-circle angle), evaluated in closed form",
        ),
        Claim.holds(
            "the geodesic bows toward the pole in the longitude–latitude chart",
            "§2.1, fig. 2.2a",
            condition=numbers["geodesic_max_latitude_rad"] > start_latitude,
            ours=(
                f"highest latitude {numbers['geodesic_max_latitude_rad']:.4f} rad from "
                f"{start_latitude:g} rad at the ends"
            ),
        ),
        Claim.holds(
            "the geodesic is shorter than the straight chart line",
            "§2.1, fig. 2.2",
            condition=numbers["geodesic_length"] < numbers["chart_line_length"],
            ours=(
                f"{numbers['geodesic_length']:.6f} against {numbers['chart_line_length']:.6f} "
                f"kg^½ m ({percent(numbers['length_saving']):.1f} % shorter)"
            ),
        ),
    ]
    if numbers["analytic_max_latitude_rad"] is not None:
        claims.append(
            Claim.numeric(
                "the geodesic's highest latitude is the great circle's, atan(tan lat / cos Δlon/2)",
                "§2.1, fig. 2.2",
                dissertation=numbers["analytic_max_latitude_rad"],
                ours=numbers["geodesic_max_latitude_rad"],
                atol=1e-6,
            )
        )
    return claims


def sphere_geodesic_study(
    quick: bool = False,
    start: Sequence[float] = (-1.2, 0.5),
    goal: Sequence[float] = (1.2, 0.5),
) -> Section:
    """Fig. 2.2: the straight chart line and the geodesic between two points of a sphere.

    Parameters
    ----------
    quick : bool
        Unused (the study is fast); accepted for the report's interface.
    start, goal : sequence of float
        (longitude, latitude) of the endpoints, rad.

    Returns
    -------
    Section
        With the claims: the geodesic is the great circle, bows poleward and is shorter.
    """
    del quick
    t0 = time.perf_counter()
    sphere = get_system("sphere")
    a, b = np.asarray(start, dtype=float), np.asarray(goal, dtype=float)
    s = np.linspace(0.0, 1.0, 2001)
    line = a + s[:, None] * (b - a)
    line_len = trapezoid(metric_speed(sphere, line, np.broadcast_to(b - a, line.shape)), s)
    t_geo = time.perf_counter()
    geo = geodesic_bvp(sphere, a, b, at=np.linspace(0.0, 1.0, 401))
    geo_time = time.perf_counter() - t_geo
    numbers = _geodesic_numbers(sphere, a, b, line_len, geo)
    numbers["bvp_time_s"] = geo_time
    numbers["runtime_s"] = time.perf_counter() - t0
    max_lat, analytic_max_lat = (
        numbers["geodesic_max_latitude_rad"],
        numbers["analytic_max_latitude_rad"],
    )
    claims = _geodesic_claims(numbers, float(a[1]))
    rows: list[list[Any]] = [
        ["straight chart line (constant latitude)", line_len, float(np.max(line[:, 1])), "—"],
        ["geodesic (boundary-value problem)", float(geo.length), max_lat, geo_time],
        [
            "great circle, analytic √m·R·angle",
            numbers["great_circle_length"],
            analytic_max_lat if analytic_max_lat is not None else "—",
            "—",
        ],
    ]
    table = Table(
        "Metric length ∫√(q̇ᵀ M q̇) dt of the two curves (kg^½ m; m = 1 kg, R = 1 m, so it equals "
        "the arc length in m) and their highest latitude.",
        ["curve", "metric length (kg^½ m)", "max latitude (rad)", "solve time (s)"],
        rows,
    )
    caption = (
        "Dissertation fig. 2.2: (a) in the longitude–latitude chart the geodesic (red) bows "
        "toward the pole, where the metric ellipses are long in longitude (moving along the "
        "major axis is cheaper); (b) on the sphere it is the great circle (dashed red). "
        f"Reproduced between lon = {a[0]:g} and {b[0]:g} rad at lat = {a[1]:g} rad: the geodesic "
        f"rises to lat {max_lat:.3f} rad and is {percent(numbers['length_saving']):.1f} % "
        "shorter than the straight chart line (blue dashed). Ellipses {δq : δqᵀMδq = 1} are "
        "drawn to a common scale, normalised so the largest semi-major axis on the grid is 0.45 "
        "of the grid spacing; they grow as 1/cos(lat) in longitude toward the poles."
    )
    great_circle = claims[0]
    figure = sphere_geodesic_figure(sphere, line, geo.q)
    return Section(
        title="Geodesics on the sphere (fig. 2.2)",
        paragraphs=[
            "A point mass on a sphere of radius R has the metric M = mR² diag(cos² lat, 1) in "
            "longitude–latitude coordinates (eq. 2.11). Its Tissot ellipses δqᵀMδq = 1 are "
            "circles at the equator and stretch in longitude toward the poles, so the shortest "
            "path between two points of equal latitude is not the straight chart line but "
            "bows poleward.",
            "The geodesic is found by solving the two-point boundary-value problem of the "
            "geodesic equation from the straight chart line as initial guess "
            f"(geodesic_bvp). Its length, {float(great_circle.ours):.10f} kg^½ m, matches the "
            "great-circle value √m·R·arccos(p̂_a·p̂_b) = "
            f"{float(great_circle.dissertation):.10f} (relative error "
            f"{numbers['geodesic_relative_error']:.1e}; {great_circle.verdict}); the straight "
            f"chart line is {line_len:.6f}. The energy along the geodesic is constant to "
            f"{numbers['energy_spread']:.1e} (relative spread), as it must be.",
        ],
        tables=[table],
        figures=[FigureItem("fig_2_2_sphere_geodesic", figure, caption)],
        numbers=numbers,
        claims=claims,
    )


# --- fig. 3.1 ----------------------------------------------------------------------------------

_KEYS = ("sphere_thrust", "gimbal_geodesic", "gimbal_torque")
_LABELS = (
    "sphere, min ∫‖F‖² (tangential thrust)",
    "gimbal, geodesic (min IC_F)",
    "gimbal, min ∫‖τ‖² (biased geodesic)",
)


def _start_stop(
    system: FixedBaseSystem, cost: str, qa: FloatArray, qb: FloatArray, duration: float, knots: int
) -> PlanResult:
    return plan(system, start_q=qa, goal_q=qb, duration=duration, cost=cost, knots=knots)


@dataclass(frozen=True)
class _GimbalCase:
    """The three plans of fig. 3.1 and the optional full-dynamics baseline."""

    sphere: FixedBaseSystem
    gimbal: FixedBaseSystem
    duration: float
    knots: int
    plans: tuple[PlanResult, PlanResult, PlanResult]
    baseline: BaselineResult | None

    def run(self, system: FixedBaseSystem, cost: str, qa: FloatArray, qb: FloatArray) -> PlanResult:
        return _start_stop(system, cost, qa, qb, self.duration, self.knots)

    def gimbal_cost(self, p: PlanResult) -> float:
        return trajectory_costs(self.gimbal, p.trajectory).torque_squared

    def thrust_cost(self, p: PlanResult) -> float:
        return trajectory_costs(self.sphere, p.trajectory).torque_squared


def _gimbal_table(
    case: _GimbalCase, a: FloatArray, b: FloatArray, numbers: dict[str, Any]
) -> Table:
    """The main table of fig. 3.1; fills ``numbers`` with each plan's measures."""
    reference = case.gimbal_cost(case.plans[1])
    rows: list[list[Any]] = []
    for key, label, p in zip(_KEYS, _LABELS, case.plans, strict=True):
        g_cost = case.gimbal_cost(p)
        elev = p.max_elevation
        rows.append(
            [label, g_cost, g_cost / reference, case.thrust_cost(p), elev]
            + [p.costs.path_length, p.solve_time_s]
        )
        numbers[key] = {
            "gimbal_torque_squared": g_cost,
            "thrust_squared": case.thrust_cost(p),
            "max_elevation_m": elev,
            "path_length": p.costs.path_length,
            "solve_time_s": p.solve_time_s,
        }
    base = case.baseline
    if base is not None:
        b_elev = float(np.max(np.asarray(case.gimbal.elevation_of(base.q))))
        rows.append(
            ["gimbal, full-dynamics baseline (independent)", base.torque_squared]
            + [base.torque_squared / reference, "—", b_elev, "—", base.solve_time_s]
        )
        numbers["baseline"] = {
            "knots": int(base.t.size),
            "torque_squared": base.torque_squared,
            "max_elevation_m": b_elev,
            "solve_time_s": base.solve_time_s,
            "relative_difference": float(
                (case.plans[2].costs.torque_squared - base.torque_squared) / base.torque_squared
            ),
        }
    numbers["torque_ratio_gimbal_torque_over_geodesic"] = (
        case.plans[2].costs.torque_squared / reference
    )
    numbers["elevation_gain_m"] = float(case.plans[2].max_elevation or 0.0) - float(
        case.plans[0].max_elevation or 0.0
    )
    return Table(
        f"Start–stop from (lon, lat) = ({a[0]:g}, {a[1]:g}) to ({b[0]:g}, {b[1]:g}) rad in "
        f"T = {case.duration:g} s, m = 1 kg, R = 1 m ({case.knots} knots). ∫‖τ‖² is the "
        "gimbal's yaw/pitch torque cost of each path, ∫‖F‖² the thrust cost of the same motion.",
        [
            "plan",
            "gimbal ∫‖τ‖² (N² m² s)",
            "ratio to gimbal geodesic",
            "thrust ∫‖F‖² (N² s)",
            "max elevation (m)",
            "metric length (kg^½ m)",
            "solve time (s)",
        ],
        rows,
    )


def _latitude_sweep(
    case: _GimbalCase, cases: Sequence[tuple[FloatArray, FloatArray]]
) -> tuple[list[list[Any]], list[dict[str, Any]]]:
    """Rows and numbers of the sensitivity table: each endpoint pair's two gimbal plans."""
    rows: list[list[Any]] = []
    numbers = []
    for qa, qb in cases:
        pg = case.run(case.gimbal, "geodesic", qa, qb)
        pt = case.run(case.gimbal, "torque", qa, qb)
        eg, et = float(pg.max_elevation or 0.0), float(pt.max_elevation or 0.0)
        r = pt.costs.torque_squared / pg.costs.torque_squared
        rows.append(
            [f"({qa[0]:g}, {qa[1]:g}) → ({qb[0]:g}, {qb[1]:g})", float(qa[1]), eg, et, et - eg]
            + [r, "toward the pole" if et > eg else "toward the equator"]
        )
        numbers.append(
            {
                "start": qa.tolist(),
                "goal": qb.tolist(),
                "great_circle_elevation_m": eg,
                "gimbal_torque_elevation_m": et,
                "torque_ratio": r,
            }
        )
    return rows, numbers


def _gimbal_figure(case: _GimbalCase, a: FloatArray, b: FloatArray) -> Any:
    styles = {
        "sphere_thrust": {"color": "C3", "lw": 2.6},
        "gimbal_geodesic": {"color": "0.1", "ls": (0, (1, 1.5)), "lw": 1.2},
        "gimbal_torque": {"color": "k", "lw": 1.8},
    }
    names = {
        "sphere_thrust": "sphere thrust-optimal (great circle)",
        "gimbal_geodesic": "gimbal geodesic plan (same path)",
        "gimbal_torque": "gimbal torque-optimal",
    }
    chart_curves, globe_curves, series = [], [], []
    for key, p in zip(_KEYS, case.plans, strict=True):
        t, q, qd, qdd = p.dense(401)
        q_ticks = p.trajectory.evaluate(np.linspace(0.0, case.duration, 11))[0]
        chart_curves.append(
            Curve(names[key], q, styles[key], q_ticks if key != "gimbal_geodesic" else None)
        )
        globe_curves.append(Curve(names[key], embedded_points(case.gimbal, q), styles[key]))
        tau = case.gimbal.actuator_effort(q, qd, qdd)
        series.append((names[key], t, np.sum(tau**2, axis=1), styles[key]))
    lon_lo, lon_hi = min(a[0], b[0]), max(a[0], b[0])
    lat_top = max(float(np.max(c.points[:, 1])) for c in chart_curves)
    step = 0.2
    return sphere_gimbal_figure(
        case.gimbal,
        chart_curves,
        globe_curves,
        series,
        (np.floor(lon_lo / step) * step, np.ceil(lon_hi / step) * step),
        (np.floor((min(a[1], b[1]) - 0.3) / step) * step, np.ceil((lat_top + 0.25) / step) * step),
        view=(0.0, 0.35),
        step=step,
        markers=None if case.baseline is None else case.baseline.q,
    )


def _gimbal_claims(
    numbers: dict[str, Any], sweep_rows: Sequence[Sequence[Any]], n_latitudes: int
) -> list[Claim]:
    thrust, geodesic = numbers["sphere_thrust"], numbers["gimbal_geodesic"]
    ratio = numbers["torque_ratio_gimbal_torque_over_geodesic"]
    sweep = list(sweep_rows[:n_latitudes])
    poleward = [row for row in sweep if row[4] > 0]
    claims = [
        Claim.holds(
            "pushed by tangential thrust, the optimal start–stop path is the great circle",
            "§3.1, fig. 3.1a",
            condition=abs(thrust["max_elevation_m"] - geodesic["max_elevation_m"]) < 1e-6,
            ours=(
                f"thrust-optimal max elevation {thrust['max_elevation_m']:.6f} m, gimbal "
                f"geodesic {geodesic['max_elevation_m']:.6f} m"
            ),
        ),
        Claim.holds(
            "the gimbal's torque-optimal path is drawn away from the great circle toward the pole",
            "§3.1, fig. 3.1a",
            condition=numbers["elevation_gain_m"] > 0 and ratio < 1.0,
            ours=(
                f"{100 * numbers['elevation_gain_m']:.1f} cm higher, "
                f"{percent(1 - ratio):.2f} % less ∫‖τ‖²"
            ),
        ),
        Claim.holds(
            "the poleward bias holds for every endpoint latitude",
            "§3.1",
            condition=len(poleward) == len(sweep),
            ours=f"poleward at {len(poleward)} of {len(sweep)} swept latitudes",
            note="the dissertation shows one near-equatorial case",
        ),
    ]
    if "baseline" in numbers:
        rel = numbers["baseline"]["relative_difference"]
        claims.append(
            Claim.holds(
                "an independent full-dynamics transcription finds the same optimum",
                "§3.3 (biased geodesic, eq. 3.6)",
                condition=abs(rel) < 1e-3,
                ours=f"∫‖τ‖² differs by {rel:.1e} relative",
            )
        )
    return claims


def _gimbal_paragraphs(
    numbers: dict[str, Any],
    sweep_rows: Sequence[Sequence[Any]],
    n_latitudes: int,
    extra: bool,
    claims: Sequence[Claim],
) -> list[str]:
    ratio = numbers["torque_ratio_gimbal_torque_over_geodesic"]
    below = [row for row in sweep_rows[:n_latitudes] if row[4] < 0]
    bias = claims[2]
    paragraphs = [
        "A unit mass on a sphere of radius 1 m has the same metric M = mR² diag(cos² lat, 1) "
        "whether it is pushed by tangential thrusters (sphere, effort ‖F‖² = IC_F) or swung by "
        "yaw and pitch torques at the centre (gimbal, effort ‖τ‖², W = I). The thrust-optimal "
        "start–stop path is the great circle; for the gimbal, yaw accelerations are cheap where "
        "cos lat is small, so its torque-optimal path is biased away from the geodesic (eq. "
        "3.6: the everted form S⁻ᵀMWMS⁻¹ = m²R² diag(cos² lat, 1) in surface coordinates, i.e. "
        "east–west accelerations cost a factor cos² lat less).",
        f"For these endpoints the biased geodesic rises {100 * numbers['elevation_gain_m']:.1f} "
        f"cm above the great circle and saves {percent(1 - ratio):.2f} % of ∫‖τ‖². The saving "
        "is real but small: the path is fixed by the endpoints and a poleward detour costs "
        "normal acceleration. The independent forward-dynamics collocation (plan_full_dynamics) "
        "finds the same optimum"
        + (
            f" (∫‖τ‖² differs by {numbers['baseline']['relative_difference']:.1e} relative)."
            if "baseline" in numbers
            else "."
        ),
        "The poleward bias is not universal. The sweep table keeps the longitudes and moves "
        f"the endpoints' latitude ({bias.ours}; {bias.verdict}): the torque-optimal path rises "
        "above the great circle only while the great circle stays at low latitude"
        + (
            "; from a start latitude of about "
            f"{min(row[1] for row in below):g} rad on it stays below the great circle (which then "
            "already passes near the pole, where pitch motion is as expensive as ever), while "
            "still saving torque. The dissertation's statement holds for paths near the equator."
            if below
            else "."
        ),
    ]
    if extra:
        last = sweep_rows[-1]
        where = "above" if last[4] > 0 else "below"
        paragraphs[-1] += (
            f" For the endpoints {last[0]} rad (last row; by default those of fig. 2.2) the "
            f"gimbal optimum runs {where} the great circle: highest point {last[3]:.3f} m "
            f"against {last[2]:.3f} m, at {percent(1 - last[5]):.1f} % less ∫‖τ‖²."
        )
    return paragraphs


_GIMBAL_CAPTION = (
    "Dissertation fig. 3.1: the geodesic (great circle) is the optimal start–stop path "
    "when the mass is pushed by tangential forces, but a yaw–pitch gimbal at the centre, "
    "whose yaw motor has more leverage at large pitch, is drawn away from the great circle "
    "toward the pole; (d) its everted ellipses on the surface are long east–west near the "
    "poles. Reproduced: (a) chart with metric ellipses δqᵀMδq = 1; the thrust-optimal path "
    "and the gimbal geodesic plan coincide on the great circle (max elevation "
    "{elev_gc:.3f} m); the gimbal torque-optimal path {verb} {elev_tq:.3f} m and costs "
    "{saving:.2f} % less gimbal torque². Dots: equal time steps (T/10); "
    "crosses: knots of the independent full-dynamics baseline (a subset). (b) Orthographic "
    "view with the gimbal's torque ellipses S⁻ᵀMMS⁻¹ in (east, north) surface coordinates "
    "(green, every 30° of longitude and 15° of latitude up to ±60°), drawn to one scale: "
    "the largest semi-major axis on the grid is 0.42 of the 15° graticule spacing. "
    "(c) Squared gimbal torque against time. The chart ellipses are likewise normalised "
    "by the largest semi-major axis on their grid (0.45 of the grid spacing)."
)

_SWEEP_HEADER = [
    "endpoints (lon, lat) (rad)",
    "start/goal latitude (rad)",
    "great circle max elevation (m)",
    "gimbal optimum max elevation (m)",
    "difference (m)",
    "∫‖τ‖² ratio optimum/geodesic",
    "optimum bends",
]


def sphere_gimbal_study(
    quick: bool = False,
    start: Sequence[float] = (-1.4, 0.1),
    goal: Sequence[float] = (1.4, 0.1),
    duration: float = 1.0,
    knots: int = 60,
    sweep_latitudes: Sequence[float] = (0.05, 0.1, 0.2, 0.3, 0.5),
    baseline_knots: int | None = 60,
    extra_cases: Sequence[tuple[Sequence[float], Sequence[float]]] = (((-1.2, 0.5), (1.2, 0.5)),),
) -> Section:
    """Fig. 3.1: start–stop paths of a mass on a sphere, pushed by thrusters or by a gimbal.

    Parameters
    ----------
    quick : bool
        Use 30 knots and a two-point latitude sweep.
    start, goal : sequence of float
        (longitude, latitude) of the endpoints, rad.
    duration : float
        Start–stop time T, s.
    knots : int
        Knots of the trajectory optimiser.
    sweep_latitudes : sequence of float
        Start/goal latitudes (same longitudes) of the sensitivity table, rad.
    baseline_knots : int, optional
        Knots of the independent full-dynamics baseline of the gimbal (None: skip it).
    extra_cases : sequence of (start, goal)
        Further endpoint pairs appended to the sensitivity table (default: those of fig. 2.2).

    Returns
    -------
    Section
        With the claims: great circle under thrust, poleward bias of the gimbal (and whether it
        holds at every swept latitude), agreement with the baseline.
    """
    t0 = time.perf_counter()
    if quick:
        knots = min(knots, 30)
        sweep_latitudes = tuple(sweep_latitudes)[:1] + tuple(sweep_latitudes)[-1:]
        baseline_knots = None if baseline_knots is None else min(baseline_knots, 30)
    sphere, gimbal = get_system("sphere"), get_system("gimbal")
    a, b = np.asarray(start, dtype=float), np.asarray(goal, dtype=float)
    plans = (
        _start_stop(sphere, "torque", a, b, duration, knots),
        _start_stop(gimbal, "geodesic", a, b, duration, knots),
        _start_stop(gimbal, "torque", a, b, duration, knots),
    )
    baseline = None
    if baseline_knots is not None:
        baseline = plan_full_dynamics(
            gimbal, start_q=a, goal_q=b, duration=duration, knots=baseline_knots
        )
    case = _GimbalCase(sphere, gimbal, duration, knots, plans, baseline)
    numbers: dict[str, Any] = {
        "start": a.tolist(),
        "goal": b.tolist(),
        "duration_s": duration,
        "knots": knots,
    }
    main_table = _gimbal_table(case, a, b, numbers)
    cases = [(np.array([a[0], lat]), np.array([b[0], lat])) for lat in sweep_latitudes]
    cases += [(np.asarray(p0, dtype=float), np.asarray(p1, dtype=float)) for p0, p1 in extra_cases]
    sweep_rows, numbers["latitude_sweep"] = _latitude_sweep(case, cases)
    sweep_table = Table(
        f"Sensitivity to the endpoints' latitude (longitudes {a[0]:g} → {b[0]:g} rad; last "
        "row(s): other endpoints, by default those of fig. 2.2): highest point of the great "
        "circle and of the gimbal's torque-optimal path, and the torque saving.",
        _SWEEP_HEADER,
        sweep_rows,
    )
    elev_tq, elev_gc = float(plans[2].max_elevation or 0.0), float(plans[0].max_elevation or 0.0)
    caption = _GIMBAL_CAPTION.format(
        elev_gc=elev_gc,
        elev_tq=elev_tq,
        verb="climbs to" if elev_tq > elev_gc else "stays lower, at",
        saving=percent(1 - numbers["torque_ratio_gimbal_torque_over_geodesic"]),
    )
    claims = _gimbal_claims(numbers, sweep_rows, len(sweep_latitudes))
    paragraphs = _gimbal_paragraphs(
        numbers, sweep_rows, len(sweep_latitudes), bool(extra_cases), claims
    )
    numbers["runtime_s"] = time.perf_counter() - t0
    return Section(
        title="Sphere with thrusters vs. yaw–pitch gimbal (fig. 3.1)",
        paragraphs=paragraphs,
        tables=[main_table, sweep_table],
        figures=[FigureItem("fig_3_1_sphere_gimbal", _gimbal_figure(case, a, b), caption)],
        numbers=numbers,
        claims=claims,
    )
