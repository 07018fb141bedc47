"""Fixed-base commands (ch. 2–3): plan, geodesic, costs, ellipses, racetrack, track."""

from __future__ import annotations

from collections.abc import Sequence
from typing import Any

import click
import numpy as np

from geomotion.cli.common import (
    F,
    apply_options,
    emit,
    friendly,
    load_system,
    parse_required,
    parse_vector,
    save_figure,
)
from geomotion.errors import InvalidParameterError

__all__ = ["plan_command", "geodesic", "costs", "ellipses", "racetrack", "track"]


def _plan_options(func: F) -> F:
    options = [
        click.argument("system"),
        click.option("--start", help="start in task space, X,Y (m)"),
        click.option("--goal", help="goal in task space, X,Y (m)"),
        click.option("--start-q", help="start in joint space, Q1,Q2,… (rad or m)"),
        click.option("--goal-q", help="goal in joint space, Q1,Q2,…"),
        click.option("--via", multiple=True, help="via point in task space X,Y (repeat, in order)"),
        click.option("--via-q", multiple=True, help="via point in joint space (repeat, in order)"),
        click.option(
            "--via-time",
            multiple=True,
            type=float,
            help="passage time of each via point, s (repeat; omit for free times)",
        ),
        click.option(
            "--duration", type=float, default=1.0, show_default=True, help="total time T, s"
        ),
        click.option(
            "--cost",
            type=click.Choice(["torque", "geodesic", "joint-spline", "pathlength"]),
            default="torque",
            show_default=True,
            help="torque: biased geodesic (∫‖τ‖²); geodesic: IC_F; joint-spline: ∫‖q̈‖²; "
            "pathlength: shortest path",
        ),
        click.option(
            "--knots",
            type=int,
            default=100,
            show_default=True,
            help="time knots of the transcription",
        ),
        click.option("--lower", help="lower joint bounds Q1,Q2,…"),
        click.option("--upper", help="upper joint bounds Q1,Q2,…"),
        click.option("--param", "params", multiple=True, help="system parameter NAME=VALUE (SI)"),
        click.option(
            "--jit",
            is_flag=True,
            help="compile the NLP's functions with the C compiler (cached on disk)",
        ),
    ]
    return apply_options(options, func)


def _run_plan(
    system: str,
    start: str | None,
    goal: str | None,
    start_q: str | None,
    goal_q: str | None,
    via: Sequence[str],
    via_q: Sequence[str],
    via_time: Sequence[float],
    duration: float,
    cost: str,
    knots: int,
    lower: str | None,
    upper: str | None,
    params: Sequence[str],
    jit: bool = False,
) -> Any:
    from geomotion.planning import plan

    mechanism = load_system(system, params)
    return plan(
        mechanism,
        start=parse_vector(start, "--start"),
        goal=parse_vector(goal, "--goal"),
        start_q=parse_vector(start_q, "--start-q"),
        goal_q=parse_vector(goal_q, "--goal-q"),
        via=[parse_required(v, "--via") for v in via],
        via_q=[parse_required(v, "--via-q") for v in via_q],
        via_times=list(via_time) if via_time else None,
        duration=duration,
        cost=cost,
        knots=knots,
        lower=parse_vector(lower, "--lower"),
        upper=parse_vector(upper, "--upper"),
        jit=jit or None,
    )


@click.command("plan")
@_plan_options
@click.option(
    "--baseline",
    is_flag=True,
    help="also solve the independent full-dynamics baseline (torque cost, no vias)",
)
@click.option("--plot", type=click.Path(dir_okay=False), help="write a figure (PNG/PDF/SVG)")
@click.option("--json", "as_json", is_flag=True, help="print JSON")
@friendly
def plan_command(baseline: bool, plot: str | None, as_json: bool, **options: Any) -> None:
    """Optimal start–stop or via-point trajectory of SYSTEM (catalogue name or TOML file)."""
    result = _run_plan(**options)
    via, via_q, duration, knots, cost = (
        options["via"],
        options["via_q"],
        options["duration"],
        options["knots"],
        options["cost"],
    )
    data = result.to_dict()
    if baseline:
        from geomotion.planning.baseline import plan_full_dynamics

        if via or via_q:
            raise InvalidParameterError("--baseline handles start–stop plans without via points")
        base = plan_full_dynamics(
            result.system,
            start_q=result.waypoints[0],
            goal_q=result.waypoints[-1],
            duration=duration,
            knots=knots,
        )
        data["baseline"] = {
            "torque_squared": base.torque_squared,
            "solve_time_s": base.solve_time_s,
            "ratio": result.costs.ic_tau / base.torque_squared,
        }
    if plot:
        from geomotion.plots.plan import plot_plan

        save_figure(plot_plan(result), plot)
    if as_json:
        emit(data)
        return
    click.echo(
        f"{result.system.name}: {cost} plan, T = {duration:g} s, {knots} knots "
        f"({result.iterations} iterations, {result.solve_time_s:.3f} s)"
    )
    for key in ("torque_squared", "ic_tau", "inertial_cost", "path_length", "max_elevation"):
        if data[key] is not None:
            click.echo(f"  {key:<16} {data[key]:.6g}")
    if len(result.passage_times) > 2:
        click.echo("  passage times    " + ", ".join(f"{t:.4g}" for t in result.passage_times))
    if baseline:
        b = data["baseline"]
        click.echo(f"  baseline ∫‖τ‖²   {b['torque_squared']:.6g} (IC_τ/baseline {b['ratio']:.6f})")


@click.command()
@click.argument("system")
@click.option("--start-q", required=True, help="start configuration Q1,Q2,…")
@click.option("--goal-q", help="end configuration (boundary-value problem)")
@click.option("--velocity", help="initial velocity (initial-value problem, the exp map)")
@click.option(
    "--duration",
    type=float,
    default=1.0,
    show_default=True,
    help="integration time for --velocity, s",
)
@click.option("--param", "params", multiple=True, help="system parameter NAME=VALUE (SI)")
@click.option("--json", "as_json", is_flag=True, help="print JSON")
@friendly
def geodesic(
    system: str,
    start_q: str,
    goal_q: str | None,
    velocity: str | None,
    duration: float,
    params: tuple[str, ...],
    as_json: bool,
) -> None:
    """Geodesic of SYSTEM's mass matrix: between two configurations, or from a velocity."""
    from geomotion.geometry import geodesic_bvp, geodesic_ivp

    mech = load_system(system, params)
    q0 = parse_required(start_q, "--start-q")
    if (goal_q is None) == (velocity is None):
        raise InvalidParameterError(
            "give either --goal-q (two-point) or --velocity (initial value)"
        )
    if goal_q is not None:
        path = geodesic_bvp(mech, q0, parse_required(goal_q, "--goal-q"))
    else:
        path = geodesic_ivp(mech, q0, parse_required(velocity, "--velocity"), duration=duration)
    data = {"system": mech.name, **path.to_dict()}
    data["energy_drift"] = float(np.ptp(path.energy) / max(abs(path.energy[0]), 1e-300))
    if as_json:
        emit(data)
        return
    click.echo(
        f"{mech.name}: geodesic length {path.length:.8g}, "
        f"relative energy drift {data['energy_drift']:.2e}"
    )


@click.command()
@click.argument("system")
@click.option(
    "--csv",
    "csv_path",
    required=True,
    type=click.Path(exists=True, dir_okay=False),
    help="samples: columns t, q1, …, qn (header line optional)",
)
@click.option("--at-rest", is_flag=True, help="impose zero velocity and acceleration at both ends")
@click.option("--param", "params", multiple=True, help="system parameter NAME=VALUE (SI)")
@click.option("--json", "as_json", is_flag=True, help="print JSON")
@friendly
def costs(
    system: str, csv_path: str, at_rest: bool, params: tuple[str, ...], as_json: bool
) -> None:
    """Costs (∫‖τ‖², IC_τ, IC_F, path length, ∫‖q̈‖²) of a sampled trajectory of SYSTEM."""
    from geomotion.costs import trajectory_costs
    from geomotion.trajectory import trajectory_from_samples

    mech = load_system(system, params)
    try:
        raw = np.genfromtxt(csv_path, delimiter=",", comments="#")
    except ValueError as exc:
        raise InvalidParameterError(f"cannot read {csv_path}: {exc}") from exc
    if raw.ndim != 2 or raw.shape[1] != mech.dim + 1:
        raise InvalidParameterError(
            f"{csv_path} must have {mech.dim + 1} columns (t and {mech.dim} coordinates)"
        )
    raw = raw[~np.all(np.isnan(raw), axis=1)]
    traj = trajectory_from_samples(raw[:, 0], raw[:, 1:], at_rest_ends=at_rest)
    mech.validate(traj.evaluate(traj.sample(401))[0], what="the sampled trajectory", tol=1e-3)
    result = trajectory_costs(mech, traj)
    data = {"system": mech.name, "duration": traj.duration, **result.to_dict()}
    if as_json:
        emit(data)
        return
    for key, value in data.items():
        click.echo(f"{key:<20} {value}")


@click.command()
@click.argument("system")
@click.option(
    "--kind",
    type=click.Choice(["metric", "everted"]),
    default="metric",
    show_default=True,
    help="metric: unit-energy velocities; everted: unit-effort accelerations",
)
@click.option(
    "--space",
    type=click.Choice(["joint", "task"]),
    default="joint",
    show_default=True,
    help="chart to draw in (task: the end-effector plane)",
)
@click.option("--grid", type=int, default=9, show_default=True, help="points per axis")
@click.option("--range", "ranges", help="X0,X1,Y0,Y1 of the grid (default: around the system)")
@click.option("--param", "params", multiple=True, help="system parameter NAME=VALUE (SI)")
@click.option("--plot", type=click.Path(dir_okay=False), help="write a figure")
@click.option("--json", "as_json", is_flag=True, help="print JSON")
@friendly
def ellipses(
    system: str,
    kind: str,
    space: str,
    grid: int,
    ranges: str | None,
    params: tuple[str, ...],
    plot: str | None,
    as_json: bool,
) -> None:
    """Ellipse (Tissot) field of SYSTEM's metric or everted metric over a grid."""
    from geomotion.plots.ellipses import ellipse_grid
    from geomotion.plots.plan import plot_ellipse_grid

    mech = load_system(system, params)
    field = ellipse_grid(
        mech, kind=kind, space=space, grid=grid, ranges=parse_vector(ranges, "--range")
    )
    if plot:
        save_figure(plot_ellipse_grid(mech, field, kind=kind, space=space), plot)
    data = {
        "system": mech.name,
        "kind": kind,
        "space": space,
        "centers": field.centers.reshape(-1, 2).tolist(),
        "semi_major": field.semi_major.ravel().tolist(),
        "semi_minor": field.semi_minor.ravel().tolist(),
        "angle": field.angle.ravel().tolist(),
    }
    if as_json:
        emit(data)
        return
    click.echo(
        f"{mech.name}: {field.semi_major.size} {kind} ellipses in {space} space; "
        f"axis ratio {np.min(field.semi_minor / field.semi_major):.3g}–"
        f"{np.max(field.semi_minor / field.semi_major):.3g}"
    )


@click.command()
@click.option(
    "--cost",
    type=click.Choice(["pathlength", "linear", "squared"]),
    multiple=True,
    help="pacing cost (repeat; default all three)",
)
@click.option("--radius", type=float, default=1.0, show_default=True, help="curve radius R, m")
@click.option(
    "--straight", type=float, default=10.0, show_default=True, help="straight length L, m"
)
@click.option("--lap-time", type=float, default=10.0, show_default=True, help="lap time T, s")
@click.option("--nodes", type=int, default=400, show_default=True, help="nodes along the lap")
@click.option("--plot", type=click.Path(dir_okay=False), help="write a figure")
@click.option("--json", "as_json", is_flag=True, help="print JSON")
@friendly
def racetrack(
    cost: tuple[str, ...],
    radius: float,
    straight: float,
    lap_time: float,
    nodes: int,
    plot: str | None,
    as_json: bool,
) -> None:
    """Pacing a point mass around a racetrack (fig. 2.1) for each cost."""
    from geomotion.planning.racetrack import Racetrack, pace_racetrack

    track = Racetrack(radius=radius, straight_length=straight)
    results = [
        pace_racetrack(track, lap_time, c, nodes=nodes)
        for c in (cost or ("pathlength", "linear", "squared"))
    ]
    if plot:
        from geomotion.plots.racetrack import plot_racetrack

        save_figure(plot_racetrack(results, track), plot)
    if as_json:
        emit(
            {
                "radius": radius,
                "straight_length": straight,
                "lap_time": lap_time,
                "results": [r.to_dict() for r in results],
            }
        )
        return
    for r in results:
        click.echo(
            f"{r.cost:<11} total {r.total_cost:.6g}  speed {r.speed.min():.4g}–"
            f"{r.speed.max():.4g} m/s"
        )


@click.command()
@_plan_options
@click.option(
    "--commands",
    type=int,
    default=384,
    show_default=True,
    help="joint-angle commands over the duration (zero-order hold)",
)
@click.option("--kp", type=float, default=0.9, show_default=True, help="P gain, N·m/rad")
@click.option("--kd", type=float, default=0.025, show_default=True, help="D gain, N·m·s/rad")
@click.option(
    "--viscous",
    type=float,
    default=0.0,
    show_default=True,
    help="viscous joint friction, N·m·s/rad",
)
@click.option(
    "--coulomb", type=float, default=0.0, show_default=True, help="Coulomb joint friction, N·m"
)
@click.option("--plot", type=click.Path(dir_okay=False), help="write a figure")
@click.option("--json", "as_json", is_flag=True, help="print JSON")
@friendly
def track(
    commands: int,
    kp: float,
    kd: float,
    viscous: float,
    coulomb: float,
    plot: str | None,
    as_json: bool,
    **options: Any,
) -> None:
    """Plan a trajectory, then simulate PD tracking of it without feed-forward (§3.4.3)."""
    from geomotion.planning.tracking import simulate_tracking

    result = _run_plan(**options)
    cost = options["cost"]
    sim = simulate_tracking(
        result.system,
        result,
        commands=commands,
        kp=kp,
        kd=kd,
        viscous_friction=viscous,
        coulomb_friction=coulomb,
    )
    if plot:
        from geomotion.plots.tracking import plot_tracking

        save_figure(plot_tracking([sim]), plot)
    data = {
        "system": result.system.name,
        "cost": cost,
        "plan": {k: v for k, v in result.to_dict().items() if not isinstance(v, list)},
        "tracking": sim.to_dict(),
    }
    if as_json:
        emit(data)
        return
    click.echo(f"{result.system.name}: {cost} plan tracked with Kp={kp:g}, Kd={kd:g}")
    click.echo(f"  planned ∫‖τ‖²   {sim.planned_torque_squared:.6g}")
    click.echo(f"  achieved ∫‖τ‖²  {sim.torque_squared:.6g}")
    click.echo(f"  max joint error {sim.joint_error_max:.4g} (joint units)")
