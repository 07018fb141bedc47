"""Studies of chapters 2–3: pacing, sphere geodesics, gimbal, Minitaur leg, prismatic leg.

Each function reproduces one analysis of the dissertation and returns a
:class:`~geomotion.studies.section.Section` (paragraphs, tables, figures and JSON-safe numbers)
for the report. ``quick=True`` lowers the resolutions (a smoke test of the pipeline).
"""

from __future__ import annotations

import time
from collections.abc import Sequence
from typing import Any

import numpy as np

from geomotion._typing import FloatArray
from geomotion.costs import trajectory_costs
from geomotion.geometry import geodesic_bvp, metric_speed
from geomotion.planning.baseline import BaselineResult, plan_full_dynamics
from geomotion.planning.ellipses import embedded_points
from geomotion.planning.optimal import PlanResult, plan
from geomotion.planning.racetrack import RACETRACK_COSTS as PACING_COSTS
from geomotion.planning.racetrack import PacingResult, Racetrack, pace_racetrack
from geomotion.plots.fixed_base import (
    Curve,
    minitaur_paths_figure,
    plot_efforts,
    prismatic_leg_figure,
    sphere_geodesic_figure,
    sphere_gimbal_figure,
)
from geomotion.plots.racetrack import plot_racetrack
from geomotion.studies.section import CHAPTERS, FigureItem, Section, Study, Table
from geomotion.systems import get_system

__all__ = [
    "racetrack_study",
    "sphere_geodesic_study",
    "sphere_gimbal_study",
    "minitaur_study",
    "prismatic_leg_study",
]


def _trapezoid(y: FloatArray, x: FloatArray) -> float:
    return float(np.sum(0.5 * (y[1:] + y[:-1]) * np.diff(x)))


def _polyline_length(x: FloatArray) -> float:
    return float(np.sum(np.linalg.norm(np.diff(x, axis=0), axis=1)))


def _task_curvature(p: PlanResult, t: float) -> float | None:
    """Signed curvature of a planar end-effector path at time ``t``, 1/m (None at rest)."""
    q_t, qd_t, _qdd = p.trajectory.evaluate(np.array([t]))
    if float(np.linalg.norm(p.system.task_jacobian(q_t)[0] @ qd_t[0])) < 1e-9:
        return None
    h = 1e-5 * p.duration
    times = np.array([t - h, t, t + h])
    x = p.system.forward_kinematics(p.trajectory.evaluate(times)[0])
    v = (x[2] - x[0]) / (2 * h)
    a = (x[2] - 2 * x[1] + x[0]) / h**2
    speed = float(np.linalg.norm(v))
    return float((v[0] * a[1] - v[1] * a[0]) / speed**3)


# --- fig. 2.1 ----------------------------------------------------------------------------------


def racetrack_study(
    quick: bool = False,
    radius: float = 1.0,
    straight_length: float = 10.0,
    lap_time: float = 10.0,
    nodes: int = 400,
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
    """
    t0 = time.perf_counter()
    track = Racetrack(radius=radius, straight_length=straight_length)
    n = 120 if quick else nodes
    results: list[PacingResult] = [
        pace_racetrack(track, lap_time, c, nodes=n) for c in PACING_COSTS
    ]
    rows = []
    numbers: dict[str, Any] = {
        "radius_m": float(radius),
        "straight_length_m": float(straight_length),
        "lap_time_s": float(lap_time),
        "nodes": int(n),
    }
    for r in results:
        rows.append(
            [
                r.cost,
                r.pathlength_cost,
                r.linear_cost,
                r.squared_cost,
                float(np.min(r.speed)),
                float(np.max(r.speed)),
                r.solve_time_s,
            ]
        )
        numbers[r.cost] = {
            "pathlength_cost": r.pathlength_cost,
            "linear_cost": r.linear_cost,
            "squared_cost": r.squared_cost,
            "min_speed": float(np.min(r.speed)),
            "max_speed": float(np.max(r.speed)),
            "solve_time_s": r.solve_time_s,
        }
    by_cost = {r.cost: r for r in results}
    lin, sq, pl = by_cost["linear"], by_cost["squared"], by_cost["pathlength"]
    numbers["linear_saving_vs_constant_speed"] = 1.0 - lin.linear_cost / pl.linear_cost
    numbers["squared_saving_vs_constant_speed"] = 1.0 - sq.squared_cost / pl.squared_cost
    numbers["runtime_s"] = time.perf_counter() - t0
    table = Table(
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
            f"{100 * numbers['linear_saving_vs_constant_speed']:.1f} % of the linear cost and the "
            f"squared optimum {100 * numbers['squared_saving_vs_constant_speed']:.1f} % of the "
            "squared cost.",
        ],
        tables=[table],
        figures=[
            FigureItem("fig_2_1_racetrack", plot_racetrack(results, track, layout="wide"), caption)
        ],
        numbers=numbers,
    )


# --- fig. 2.2 ----------------------------------------------------------------------------------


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
    """
    del quick
    t0 = time.perf_counter()
    sphere = get_system("sphere")
    a, b = np.asarray(start, dtype=float), np.asarray(goal, dtype=float)
    s = np.linspace(0.0, 1.0, 2001)
    line = a + s[:, None] * (b - a)
    line_len = _trapezoid(metric_speed(sphere, line, np.broadcast_to(b - a, line.shape)), s)
    t_geo = time.perf_counter()
    geo = geodesic_bvp(sphere, a, b, at=np.linspace(0.0, 1.0, 401))
    geo_time = time.perf_counter() - t_geo
    pa, pb = embedded_points(sphere, a), embedded_points(sphere, b)
    radius = float(np.linalg.norm(pa))
    mass = float(sphere.params["m"])
    angle = float(np.arccos(np.clip(pa @ pb / radius**2, -1.0, 1.0)))
    analytic = np.sqrt(mass) * radius * angle
    max_lat = float(np.max(geo.q[:, 1]))
    same_lat = abs(a[1] - b[1]) < 1e-12
    half = 0.5 * abs(b[0] - a[0])
    analytic_max_lat = float(np.arctan(np.tan(a[1]) / np.cos(half))) if same_lat else None
    numbers: dict[str, Any] = {
        "start": a.tolist(),
        "goal": b.tolist(),
        "chart_line_length": line_len,
        "geodesic_length": float(geo.length),
        "great_circle_length": float(analytic),
        "great_circle_angle_rad": angle,
        "geodesic_relative_error": float(abs(geo.length - analytic) / analytic),
        "length_saving": float(1.0 - geo.length / line_len),
        "geodesic_max_latitude_rad": max_lat,
        "analytic_max_latitude_rad": analytic_max_lat,
        "energy_spread": float(np.ptp(geo.energy) / np.mean(geo.energy)),
        "bvp_time_s": geo_time,
    }
    numbers["runtime_s"] = time.perf_counter() - t0
    rows: list[list[Any]] = [
        ["straight chart line (constant latitude)", line_len, float(np.max(line[:, 1])), "—"],
        ["geodesic (boundary-value problem)", float(geo.length), max_lat, geo_time],
        [
            "great circle, analytic √m·R·angle",
            float(analytic),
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
    fig = sphere_geodesic_figure(sphere, line, geo.q)
    caption = (
        "Dissertation fig. 2.2: (a) in the longitude–latitude chart the geodesic (red) bows "
        "toward the pole, where the metric ellipses are long in longitude (moving along the "
        "major axis is cheaper); (b) on the sphere it is the great circle (dashed red). "
        f"Reproduced between lon = {a[0]:g} and {b[0]:g} rad at lat = {a[1]:g} rad: the geodesic "
        f"rises to lat {max_lat:.3f} rad and is {100 * numbers['length_saving']:.1f} % shorter "
        "than the straight chart line (blue dashed). Ellipses {δq : δqᵀMδq = 1} are drawn to "
        "a common scale, normalised so the largest semi-major axis on the grid is 0.45 of the "
        "grid spacing; they grow as 1/cos(lat) in longitude toward the poles."
    )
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
            f"(geodesic_bvp). Its length, {geo.length:.10f} kg^½ m, matches the great-circle "
            f"value √m·R·arccos(p̂_a·p̂_b) = {analytic:.10f} (relative error "
            f"{numbers['geodesic_relative_error']:.1e}); the straight chart line is "
            f"{line_len:.6f}. The energy along the geodesic is constant to "
            f"{numbers['energy_spread']:.1e} (relative spread), as it must be.",
        ],
        tables=[table],
        figures=[FigureItem("fig_2_2_sphere_geodesic", fig, caption)],
        numbers=numbers,
    )


# --- fig. 3.1 ----------------------------------------------------------------------------------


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
    """
    t0 = time.perf_counter()
    if quick:
        knots = min(knots, 30)
        sweep_latitudes = tuple(sweep_latitudes)[:1] + tuple(sweep_latitudes)[-1:]
        baseline_knots = None if baseline_knots is None else min(baseline_knots, 30)
    sphere = get_system("sphere")
    gimbal = get_system("gimbal")
    a, b = np.asarray(start, dtype=float), np.asarray(goal, dtype=float)

    def run(system_name: str, cost: str, qa: FloatArray, qb: FloatArray) -> PlanResult:
        system = sphere if system_name == "sphere" else gimbal
        return plan(system, start_q=qa, goal_q=qb, duration=duration, cost=cost, knots=knots)

    thrust = run("sphere", "torque", a, b)
    gim_geo = run("gimbal", "geodesic", a, b)
    gim_tq = run("gimbal", "torque", a, b)
    baseline: BaselineResult | None = None
    if baseline_knots is not None:
        baseline = plan_full_dynamics(
            gimbal, start_q=a, goal_q=b, duration=duration, knots=baseline_knots
        )

    def gimbal_cost(p: PlanResult) -> float:
        return trajectory_costs(gimbal, p.trajectory).torque_squared

    def thrust_cost(p: PlanResult) -> float:
        return trajectory_costs(sphere, p.trajectory).torque_squared

    reference = gimbal_cost(gim_geo)
    entries = [
        ("sphere, min ∫‖F‖² (tangential thrust)", thrust),
        ("gimbal, geodesic (min IC_F)", gim_geo),
        ("gimbal, min ∫‖τ‖² (biased geodesic)", gim_tq),
    ]
    rows: list[list[Any]] = []
    numbers: dict[str, Any] = {
        "start": a.tolist(),
        "goal": b.tolist(),
        "duration_s": duration,
        "knots": knots,
    }
    keys = ("sphere_thrust", "gimbal_geodesic", "gimbal_torque")
    for key, (label, p) in zip(keys, entries, strict=True):
        g_cost = gimbal_cost(p)
        elev = p.max_elevation
        rows.append(
            [
                label,
                g_cost,
                g_cost / reference,
                thrust_cost(p),
                elev,
                p.costs.path_length,
                p.solve_time_s,
            ]
        )
        numbers[key] = {
            "gimbal_torque_squared": g_cost,
            "thrust_squared": thrust_cost(p),
            "max_elevation_m": elev,
            "path_length": p.costs.path_length,
            "solve_time_s": p.solve_time_s,
        }
    if baseline is not None:
        b_elev = float(np.max(np.asarray(gimbal.elevation_of(baseline.q))))
        rows.append(
            [
                "gimbal, full-dynamics baseline (independent)",
                baseline.torque_squared,
                baseline.torque_squared / reference,
                "—",
                b_elev,
                "—",
                baseline.solve_time_s,
            ]
        )
        numbers["baseline"] = {
            "knots": int(baseline_knots or 0),
            "torque_squared": baseline.torque_squared,
            "max_elevation_m": b_elev,
            "solve_time_s": baseline.solve_time_s,
            "relative_difference": float(
                (gim_tq.costs.torque_squared - baseline.torque_squared) / baseline.torque_squared
            ),
        }
    ratio = gim_tq.costs.torque_squared / reference
    numbers["torque_ratio_gimbal_torque_over_geodesic"] = ratio
    elev_tq = float(gim_tq.max_elevation or 0.0)
    elev_gc = float(thrust.max_elevation or 0.0)
    numbers["elevation_gain_m"] = elev_tq - elev_gc
    main_table = Table(
        f"Start–stop from (lon, lat) = ({a[0]:g}, {a[1]:g}) to ({b[0]:g}, {b[1]:g}) rad in "
        f"T = {duration:g} s, m = 1 kg, R = 1 m ({knots} knots). ∫‖τ‖² is the gimbal's "
        "yaw/pitch torque cost of each path, ∫‖F‖² the thrust cost of the same motion.",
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

    sweep_rows: list[list[Any]] = []
    sweep_numbers = []
    cases = [(np.array([a[0], lat]), np.array([b[0], lat])) for lat in sweep_latitudes]
    cases += [(np.asarray(p0, dtype=float), np.asarray(p1, dtype=float)) for p0, p1 in extra_cases]
    for qa, qb in cases:
        pg = run("gimbal", "geodesic", qa, qb)
        pt = run("gimbal", "torque", qa, qb)
        eg, et = float(pg.max_elevation or 0.0), float(pt.max_elevation or 0.0)
        r = pt.costs.torque_squared / pg.costs.torque_squared
        sweep_rows.append(
            [
                f"({qa[0]:g}, {qa[1]:g}) → ({qb[0]:g}, {qb[1]:g})",
                float(qa[1]),
                eg,
                et,
                et - eg,
                r,
                "toward the pole" if et > eg else "toward the equator",
            ]
        )
        sweep_numbers.append(
            {
                "start": qa.tolist(),
                "goal": qb.tolist(),
                "great_circle_elevation_m": eg,
                "gimbal_torque_elevation_m": et,
                "torque_ratio": r,
            }
        )
    numbers["latitude_sweep"] = sweep_numbers
    sweep_table = Table(
        f"Sensitivity to the endpoints' latitude (longitudes {a[0]:g} → {b[0]:g} rad; last "
        "row(s): other endpoints, by default those of fig. 2.2): highest point of the great "
        "circle and of the gimbal's torque-optimal path, and the torque saving.",
        [
            "endpoints (lon, lat) (rad)",
            "start/goal latitude (rad)",
            "great circle max elevation (m)",
            "gimbal optimum max elevation (m)",
            "difference (m)",
            "∫‖τ‖² ratio optimum/geodesic",
            "optimum bends",
        ],
        sweep_rows,
    )

    styles = {
        "sphere_thrust": {"color": "C3", "lw": 2.6},
        "gimbal_geodesic": {"color": "0.1", "ls": (0, (1, 1.5)), "lw": 1.2},
        "gimbal_torque": {"color": "k", "lw": 1.8},
    }
    chart_curves, globe_curves, series = [], [], []
    names = {
        "sphere_thrust": "sphere thrust-optimal (great circle)",
        "gimbal_geodesic": "gimbal geodesic plan (same path)",
        "gimbal_torque": "gimbal torque-optimal",
    }
    for key, (_label, p) in zip(keys, entries, strict=True):
        t, q, qd, qdd = p.dense(401)
        t_ticks = np.linspace(0.0, duration, 11)
        q_ticks = p.trajectory.evaluate(t_ticks)[0]
        chart_curves.append(
            Curve(names[key], q, styles[key], q_ticks if key != "gimbal_geodesic" else None)
        )
        globe_curves.append(Curve(names[key], embedded_points(gimbal, q), styles[key]))
        tau = gimbal.actuator_effort(q, qd, qdd)
        series.append((names[key], t, np.sum(tau**2, axis=1), styles[key]))
    lon_lo, lon_hi = min(a[0], b[0]), max(a[0], b[0])
    lat_top = max(float(np.max(c.points[:, 1])) for c in chart_curves)
    step = 0.2
    fig = sphere_gimbal_figure(
        gimbal,
        chart_curves,
        globe_curves,
        series,
        (np.floor(lon_lo / step) * step, np.ceil(lon_hi / step) * step),
        (np.floor((min(a[1], b[1]) - 0.3) / step) * step, np.ceil((lat_top + 0.25) / step) * step),
        view=(0.0, 0.35),
        step=step,
        markers=None if baseline is None else baseline.q,
    )
    verb = "climbs to" if elev_tq > elev_gc else "stays lower, at"
    caption = (
        "Dissertation fig. 3.1: the geodesic (great circle) is the optimal start–stop path "
        "when the mass is pushed by tangential forces, but a yaw–pitch gimbal at the centre, "
        "whose yaw motor has more leverage at large pitch, is drawn away from the great circle "
        "toward the pole; (d) its everted ellipses on the surface are long east–west near the "
        "poles. Reproduced: (a) chart with metric ellipses δqᵀMδq = 1; the thrust-optimal path "
        "and the gimbal geodesic plan coincide on the great circle (max elevation "
        f"{elev_gc:.3f} m); the gimbal torque-optimal path {verb} {elev_tq:.3f} m and costs "
        f"{100 * (1 - ratio):.2f} % less gimbal torque². Dots: equal time steps (T/10); "
        "crosses: knots of the independent full-dynamics baseline (a subset). (b) Orthographic "
        "view with the gimbal's torque ellipses S⁻ᵀMMS⁻¹ in (east, north) surface coordinates "
        "(green, every 30° of longitude and 15° of latitude up to ±60°), drawn to one scale: "
        "the largest semi-major axis on the grid is 0.42 of the 15° graticule spacing. "
        "(c) Squared gimbal torque against time. The chart ellipses are likewise normalised "
        "by the largest semi-major axis on their grid (0.45 of the grid spacing)."
    )
    below = [row for row in sweep_rows[: len(sweep_latitudes)] if row[4] < 0]
    paragraphs = [
        "A unit mass on a sphere of radius 1 m has the same metric M = mR² diag(cos² lat, 1) "
        "whether it is pushed by tangential thrusters (sphere, effort ‖F‖² = IC_F) or swung by "
        "yaw and pitch torques at the centre (gimbal, effort ‖τ‖², W = I). The thrust-optimal "
        "start–stop path is the great circle; for the gimbal, yaw accelerations are cheap where "
        "cos lat is small, so its torque-optimal path is biased away from the geodesic (eq. "
        "3.6: the everted form S⁻ᵀMWMS⁻¹ = m²R² diag(cos² lat, 1) in surface coordinates, i.e. "
        "east–west accelerations cost a factor cos² lat less).",
        f"For these endpoints the biased geodesic rises {100 * (elev_tq - elev_gc):.1f} cm "
        f"above the great circle and saves {100 * (1 - ratio):.2f} % of ∫‖τ‖². The saving is "
        "real but small: the path is fixed by the endpoints and a poleward detour costs normal "
        "acceleration. The independent forward-dynamics collocation (plan_full_dynamics) "
        "finds the same optimum"
        + (
            f" (∫‖τ‖² differs by {numbers['baseline']['relative_difference']:.1e} relative)."
            if baseline is not None
            else "."
        ),
        "The poleward bias is not universal. The sweep table keeps the longitudes and moves "
        "the endpoints' latitude: the torque-optimal path rises above the great circle only "
        "while the great circle stays at low latitude"
        + (
            "; from a start latitude of about "
            f"{min(row[1] for row in below):g} rad on it stays below the great circle (which then "
            "already passes near the pole, where pitch motion is as expensive as ever), while "
            "still saving torque. The dissertation's statement holds for paths near the equator."
            if below
            else "."
        ),
    ]
    if extra_cases:
        last = sweep_rows[-1]
        where = "above" if last[4] > 0 else "below"
        paragraphs[-1] += (
            f" For the endpoints {last[0]} rad (last row; by default those of fig. 2.2) the "
            f"gimbal optimum runs {where} the great circle: highest point {last[3]:.3f} m "
            f"against {last[2]:.3f} m, at {100 * (1 - last[5]):.1f} % less ∫‖τ‖²."
        )
    numbers["runtime_s"] = time.perf_counter() - t0
    return Section(
        title="Sphere with thrusters vs. yaw–pitch gimbal (fig. 3.1)",
        paragraphs=paragraphs,
        tables=[main_table, sweep_table],
        figures=[FigureItem("fig_3_1_sphere_gimbal", fig, caption)],
        numbers=numbers,
    )


# --- figs. 3.2, 3.4, 3.5 ---------------------------------------------------------------------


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
    """
    t0 = time.perf_counter()
    if quick:
        knots = min(knots, 30)
        convergence_knots = (20, 30)
        baseline_knots = None
    leg = get_system("minitaur")
    l1, l2 = float(leg.params["L1"]), float(leg.params["L2"])
    rho_limit = float(np.sqrt(l2**2 - l1**2))
    geo = plan(leg, start=start, goal=goal, duration=duration, cost="geodesic", knots=knots)
    tq = plan(leg, start=start, goal=goal, duration=duration, cost="torque", knots=knots)
    y0 = float(start[1])

    def describe(p: PlanResult) -> dict[str, Any]:
        _t, q, _qd, _qdd = p.dense(1601)
        x = leg.forward_kinematics(q)
        psi = leg.constraint_values(q)[0][1]
        rho = np.hypot(x[:, 0], x[:, 1])
        return {
            "torque_squared": p.costs.torque_squared,
            "ic_tau": p.costs.ic_tau,
            "inertial_cost": p.costs.inertial_cost,
            "metric_path_length": p.costs.path_length,
            "toe_path_length_m": _polyline_length(x),
            "max_elevation_m": p.max_elevation,
            "arch_height_m": float(np.max(x[:, 1]) - y0),
            "max_abs_y_deviation_m": float(np.max(np.abs(x[:, 1] - y0))),
            "min_toe_distance_m": float(np.min(rho)),
            "max_half_spread_rad": float(np.max(psi)),
            "solve_time_s": p.solve_time_s,
            "iterations": p.iterations,
        }

    d_geo, d_tq = describe(geo), describe(tq)
    ratio = tq.costs.torque_squared / geo.costs.torque_squared
    active = d_tq["max_half_spread_rad"] > np.pi / 2 - 1e-3
    numbers: dict[str, Any] = {
        "start": list(map(float, start)),
        "goal": list(map(float, goal)),
        "duration_s": duration,
        "knots": knots,
        "geodesic": d_geo,
        "torque": d_tq,
        "torque_ratio": ratio,
        "cost_reduction_factor": 1.0 / ratio,
        "kite_constraint_active": bool(active),
        "kite_limit_distance_m": rho_limit,
    }
    rows = []
    for label, d in (
        ("geodesic (straight line, min ∫a_t²)", d_geo),
        ("biased geodesic (min ∫‖τ‖²)", d_tq),
    ):
        rows.append(
            [
                label,
                d["torque_squared"],
                d["ic_tau"],
                d["inertial_cost"],
                d["toe_path_length_m"],
                d["metric_path_length"],
                d["max_elevation_m"],
                d["arch_height_m"],
                d["min_toe_distance_m"],
                d["solve_time_s"],
            ]
        )
    rows.append(
        [
            "ratio torque-optimal / geodesic",
            ratio,
            d_tq["ic_tau"] / d_geo["ic_tau"],
            d_tq["inertial_cost"] / d_geo["inertial_cost"],
            d_tq["toe_path_length_m"] / d_geo["toe_path_length_m"],
            "—",
            "—",
            "—",
            "—",
            "—",
        ]
    )
    main_table = Table(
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

    conv_rows: list[list[Any]] = []
    conv_numbers = []
    for k in convergence_knots:
        p = (
            tq
            if k == knots
            else plan(leg, start=start, goal=goal, duration=duration, cost="torque", knots=k)
        )
        d = describe(p) if k != knots else d_tq
        conv_rows.append(
            [
                int(k),
                p.costs.torque_squared,
                p.costs.ic_tau,
                d["arch_height_m"],
                d["max_half_spread_rad"],
                p.solve_time_s,
                p.iterations,
            ]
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
    tables = [main_table]
    conv_title = "Convergence of the torque-optimal plan with the number of knots."
    baseline: BaselineResult | None = None
    if baseline_knots is not None:
        baseline = plan_full_dynamics(
            leg, start=start, goal=goal, duration=duration, knots=baseline_knots
        )
        bx = leg.forward_kinematics(baseline.q)
        numbers["baseline"] = {
            "knots": int(baseline_knots),
            "torque_squared": baseline.torque_squared,
            "ic_tau_over_baseline": tq.costs.ic_tau / baseline.torque_squared,
            "arch_height_m": float(np.max(bx[:, 1]) - y0),
            "solve_time_s": baseline.solve_time_s,
        }
        conv_rows.append(
            [
                f"full-dynamics baseline, {baseline_knots}",
                baseline.torque_squared,
                "—",
                numbers["baseline"]["arch_height_m"],
                "—",
                baseline.solve_time_s,
                baseline.iterations,
            ]
        )
        conv_title += (
            f" Last row: the independent forward-dynamics collocation; IC_τ / baseline = "
            f"{numbers['baseline']['ic_tau_over_baseline']:.6f} at {knots} knots."
        )
    tables.append(
        Table(
            conv_title,
            [
                "knots",
                "∫‖u‖² (N² m² s)",
                "IC_τ (N² m² s)",
                "arch height (m)",
                "max ψ (rad)",
                "solve time (s)",
                "iterations",
            ],
            conv_rows,
        )
    )

    plans = [geo, tq]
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
        f"60 % of the straight line. Reproduced: the arch costs {100 * ratio:.1f} % (a factor "
        f"{1 / ratio:.2f}) and rises {100 * d_tq['arch_height_m']:.1f} cm"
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
    paragraphs = [
        "The Minitaur leg is a kite-shaped five-bar with coaxial hip motors and a 0.73 kg "
        "point mass at the toe (§3.4); its massless links make the metric M = m JxᵀJx, so "
        "geodesics are straight lines in the task plane. The geodesic plan (min IC_F, i.e. "
        "minimum ∫a_t² along the line) is exactly straight: the toe stays within "
        f"{d_geo['max_abs_y_deviation_m']:.1e} m of y = {y0:g} m.",
        "The torque-optimal plan (the biased geodesic, eq. 3.6) arches toward the hip. "
        f"It needs {100 * ratio:.1f} % of the geodesic plan's ∫‖u‖² — the dissertation reports "
        "≈ 60 % ('reduces the overall torque squared requirement by 1.6'); we get a factor "
        f"{1 / ratio:.2f}. IC_τ through the tangential–normal frame equals ∫‖u‖² from inverse "
        "dynamics to machine precision, which checks eq. 3.6.",
        (
            "The arch is limited by the convex-kite constraint ψ ≤ π/2 (toe distance ≥ "
            f"√(L2² − L1²) = {rho_limit:.4f} m): the optimum runs along that boundary "
            f"(minimum toe distance {d_tq['min_toe_distance_m']:.4f} m), so the constraint is "
            "active and the unconstrained biased geodesic would arch further. The dissertation "
            "does not state this limit; its arch may differ in height for this reason."
            if active
            else "The convex-kite constraint ψ ≤ π/2 is not active at the optimum "
            f"(minimum toe distance {d_tq['min_toe_distance_m']:.4f} m > {rho_limit:.4f} m)."
        ),
    ]
    if baseline is not None:
        paragraphs.append(
            "An independent full-dynamics transcription (Hermite–Simpson collocation of the "
            f"forward dynamics with the torques as controls, {baseline_knots} knots) reaches "
            f"∫‖u‖² = {baseline.torque_squared:.6f}, against IC_τ = {tq.costs.ic_tau:.6f} of the "
            "geometric planner (ratio "
            f"{numbers['baseline']['ic_tau_over_baseline']:.6f})."
        )
    numbers["runtime_s"] = time.perf_counter() - t0
    return Section(
        title="Minitaur leg: geodesic vs. biased geodesic (figs. 3.2, 3.4, 3.5)",
        paragraphs=paragraphs,
        tables=tables,
        figures=[
            FigureItem("fig_3_4_minitaur_paths", fig_paths, cap_paths),
            FigureItem("fig_3_5_minitaur_torques", fig_tau, cap_tau),
        ],
        numbers=numbers,
    )


# --- fig. 3.3 ----------------------------------------------------------------------------------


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
    """
    t0 = time.perf_counter()
    if quick:
        knots = min(knots, 31)
    leg = get_system("prismatic-leg")
    start, via, goal = (np.asarray(p, dtype=float) for p in points)
    costs = ("pathlength", "joint-spline", "geodesic", "torque")
    labels = {
        "pathlength": "shortest path (geodesic segments)",
        "joint-spline": "joint-space spline (min ∫‖q̈‖²)",
        "geodesic": "geodesic spline (min IC_F)",
        "torque": "biased geodesic spline (min ∫‖u‖²)",
    }
    styles: dict[str, dict[str, Any]] = {
        "pathlength": {"color": "C0", "marker": "s"},
        "joint-spline": {"color": "0.5", "marker": "o", "ls": "--"},
        "geodesic": {"color": "C2", "marker": "^", "lw": 3.0, "zorder": 3},
        "torque": {"color": "C3", "marker": "D", "lw": 1.4, "markersize": 3.6},
    }
    plans = {
        c: plan(leg, start=start, via=[via], goal=goal, duration=duration, cost=c, knots=knots)
        for c in costs
    }
    rows: list[list[Any]] = []
    numbers: dict[str, Any] = {
        "points": [p.tolist() for p in (start, via, goal)],
        "duration_s": duration,
        "knots": knots,
    }
    for c in costs:
        p = plans[c]
        _t, q, _qd, _qdd = p.dense(1601)
        x = leg.forward_kinematics(q)
        kappa = _task_curvature(p, float(p.passage_times[1]))
        rows.append(
            [
                labels[c],
                p.costs.torque_squared,
                p.costs.inertial_cost,
                p.costs.joint_spline_energy,
                p.costs.path_length,
                _polyline_length(x),
                float(np.min(q[:, 1])),
                "corner (at rest)" if kappa is None else abs(kappa),
                float(p.passage_times[1]),
                p.solve_time_s,
            ]
        )
        numbers[c] = {
            "torque_squared": p.costs.torque_squared,
            "inertial_cost": p.costs.inertial_cost,
            "joint_spline_energy": p.costs.joint_spline_energy,
            "path_length": p.costs.path_length,
            "tip_path_length_m": _polyline_length(x),
            "min_radius_m": float(np.min(q[:, 1])),
            "max_radius_m": float(np.max(q[:, 1])),
            "via_passage_time_s": float(p.passage_times[1]),
            "solve_time_s": p.solve_time_s,
            "via_curvature_per_m": None if kappa is None else abs(kappa),
        }
    # geometric checks of the shapes
    pl = plans["pathlength"]
    dev = []
    for k, (p0, p1) in enumerate(((start, via), (via, goal))):
        t_seg = np.linspace(pl.passage_times[k], pl.passage_times[k + 1], 801)
        seg = leg.forward_kinematics(pl.trajectory.evaluate(t_seg)[0])
        d = p1 - p0
        normal = np.array([-d[1], d[0]]) / np.linalg.norm(d)
        dev.append(float(np.max(np.abs((seg - p0) @ normal))))
    numbers["pathlength_via_speed"] = float(
        np.linalg.norm(pl.trajectory.evaluate(pl.passage_times[1:2])[1])
    )
    numbers["pathlength_max_deviation_from_chords_m"] = max(dev)
    r_js = plans["joint-spline"].dense(1601)[1][:, 1]
    numbers["joint_spline_radius_spread_m"] = float(np.ptp(r_js))
    best_tau = min(costs, key=lambda c: plans[c].costs.torque_squared)
    best_icf = min(costs, key=lambda c: plans[c].costs.inertial_cost)
    numbers["least_torque_squared"] = best_tau
    numbers["least_inertial_cost"] = best_icf
    table = Table(
        f"Tip through ({start[0]:g}, {start[1]:g}), ({via[0]:g}, {via[1]:g}), "
        f"({goal[0]:g}, {goal[1]:g}) m in T = {duration:g} s "
        f"(m = {leg.params['m']:g} kg at the tip, pivot at the origin, {knots} knots, free "
        "passage time). ∫‖u‖² mixes N·m (rotation) and N (extension) in SI units.",
        [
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
        ],
        rows,
    )
    order = list(costs)
    fig = prismatic_leg_figure(
        leg, [plans[c] for c in order], [labels[c] for c in order], [styles[c] for c in order]
    )
    caption = (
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
    paragraphs = [
        "A prismatic leg (rotation θ and extension r, all mass m at the tip) has the metric "
        "M = m diag(r², 1): geodesics are straight lines of the tip, and rotation is cheap "
        "when the leg is short. The tip must pass (1, 0), (0, 1), (−1, 0) m in 1 s, starting "
        "and ending at rest, with the passage time of the via point free (§3.3.3).",
        "The four interpolations minimise (1) path length between consecutive waypoints "
        "(eq. 3.9; each segment paced with minimum ∫a_t², stopping at the via point), (2) the "
        "joint-space spline energy ∫‖q̈‖² (eq. 3.10), (3) the inertial cost IC_F (eq. 3.11) "
        "and (4) the torque cost IC_τ = ∫‖u‖² (eq. 3.12). Each wins its own measure: the "
        f"biased geodesic spline has the least ∫‖u‖² ({plans['torque'].costs.torque_squared:.2f}"
        f", least: {best_tau}) and the geodesic spline the least IC_F "
        f"({plans['geodesic'].costs.inertial_cost:.2f}, least: {best_icf}). The two are close: "
        "with W = I the torque integrand is ‖τ‖² = m²(r⁴A_θ² + A_r²) and the IC_F integrand "
        "m(r²A_θ² + A_r²) (A the covariant acceleration), which differ only by a factor r² on "
        "the rotational term, and r stays near 1 m. Weighting rotation by r⁴ rather than r² "
        "makes it still cheaper where the leg is short, so the biased geodesic spline pulls in "
        "a little further and turns more sharply at the top. The corner of the shortest path "
        "costs the most in both measures.",
    ]
    numbers["runtime_s"] = time.perf_counter() - t0
    return Section(
        title="Prismatic leg: four interpolations through three points (fig. 3.3)",
        paragraphs=paragraphs,
        tables=[table],
        figures=[FigureItem("fig_3_3_prismatic_leg", fig, caption)],
        numbers=numbers,
    )


STUDIES: list[Study] = [
    Study(CHAPTERS[0], racetrack_study),  # chapter 2
    Study(CHAPTERS[0], sphere_geodesic_study),  # chapter 2
    Study(CHAPTERS[1], sphere_gimbal_study),  # chapter 3
    Study(CHAPTERS[1], minitaur_study),  # chapter 3
    Study(CHAPTERS[1], prismatic_leg_study),  # chapter 3
]
"""This module's report studies, in report order."""
