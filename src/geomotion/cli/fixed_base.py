"""Fixed-base commands (ch. 2–3): plan, geodesic, costs, ellipses, racetrack, track."""

from __future__ import annotations

from collections.abc import Sequence
from typing import Any

import click

from geomotion.cli.common import (
    FIGURE_FILE,
    F,
    OutputFile,
    apply_options,
    echo_summary,
    emit,
    friendly,
    parse_required,
    parse_vector,
    save_figure,
)
from geomotion.cli.robots import load_fixed_base, robot_options
from geomotion.planning.ellipses import DEFAULT_ELLIPSE_GRID, ELLIPSE_KINDS, ELLIPSE_SPACES
from geomotion.planning.geodesics import DEFAULT_GEODESIC_DURATION
from geomotion.planning.racetrack import (
    DEFAULT_LAP_TIME,
    DEFAULT_PACING_NODES,
    FIGURE_TRACK,
    RACETRACK_COSTS,
)
from geomotion.planning.result import (
    DEFAULT_DURATION,
    DEFAULT_KNOTS,
    DEFAULT_PLAN_COST,
    PLAN_COSTS,
)
from geomotion.planning.tracking import DEFAULT_COMMANDS, DEFAULT_KD, DEFAULT_KP
from geomotion.results import Result

__all__ = ["plan_command", "geodesic", "costs", "ellipses", "racetrack", "track"]


def _plan_options(func: F) -> F:
    options = [
        click.argument("system"),
        click.option("--start", help="start in task space, X,Y (m; X,Y,Z for a robot)"),
        click.option("--goal", help="goal in task space, X,Y (m; X,Y,Z for a robot)"),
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
            "--duration",
            type=float,
            default=DEFAULT_DURATION,
            show_default=True,
            help="total time T, s",
        ),
        click.option(
            "--cost",
            type=click.Choice(list(PLAN_COSTS)),
            default=DEFAULT_PLAN_COST,
            show_default=True,
            help="torque: biased geodesic (∫‖τ‖²); geodesic: IC_F; joint-spline: ∫‖q̈‖²; "
            "pathlength: shortest path",
        ),
        click.option(
            "--knots",
            type=int,
            default=DEFAULT_KNOTS,
            show_default=True,
            help="time knots of the transcription",
        ),
        click.option("--lower", help="lower joint bounds Q1,Q2,…"),
        click.option("--upper", help="upper joint bounds Q1,Q2,…"),
        click.option(
            "--max-velocity",
            help="joint speed limits V or V1,V2,… (rad/s or m/s) [default: a robot's URDF limits]",
        ),
        click.option(
            "--no-velocity-limits", is_flag=True, help="lift every joint speed limit (robots)"
        ),
        click.option(
            "--no-effort-limits",
            is_flag=True,
            help="lift the URDF effort limits (robots; enforced where the optimum reaches them)",
        ),
        click.option("--param", "params", multiple=True, help="system parameter NAME=VALUE (SI)"),
        click.option(
            "--jit",
            is_flag=True,
            help="compile the NLP's functions with the C compiler (cached on disk)",
        ),
    ]
    return robot_options(apply_options(options, func))


#: samples of a plan or a tracked motion written by ``--out`` (start and end included)
OUT_SAMPLES = 401
CSV_FILE = OutputFile(suffixes=(".csv",))


def _write_samples(path: str, t: Any, q: Any) -> None:
    """Write ``t, q1, …, qn`` as ``costs --csv`` reads them, atomically."""
    from geomotion.costs import samples_csv
    from geomotion.outputs import atomic_write

    with atomic_write(path) as handle:
        handle.write(samples_csv(t, q))


def _print(result: Result, as_json: bool) -> None:
    """Print ``result.to_dict()`` as JSON, or its ``summary()``."""
    if as_json:
        emit(result.to_dict())
    else:
        echo_summary(result)


def _plan_keywords(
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
    max_velocity: str | None = None,
    no_velocity_limits: bool = False,
    no_effort_limits: bool = False,
    jit: bool = False,
) -> dict[str, Any]:
    """The keywords of :func:`geomotion.planning.plan` from the parsed plan options."""
    from geomotion.errors import InvalidParameterError

    if max_velocity is not None and no_velocity_limits:
        raise InvalidParameterError("give --max-velocity or --no-velocity-limits, not both")
    speeds = parse_vector(max_velocity, "--max-velocity")
    return {
        "max_velocity": float("inf") if no_velocity_limits else speeds,
        "max_effort": float("inf") if no_effort_limits else None,
        "start": parse_vector(start, "--start"),
        "goal": parse_vector(goal, "--goal"),
        "start_q": parse_vector(start_q, "--start-q"),
        "goal_q": parse_vector(goal_q, "--goal-q"),
        "via": [parse_required(v, "--via") for v in via],
        "via_q": [parse_required(v, "--via-q") for v in via_q],
        "via_times": list(via_time) if via_time else None,
        "duration": duration,
        "cost": cost,
        "knots": knots,
        "lower": parse_vector(lower, "--lower"),
        "upper": parse_vector(upper, "--upper"),
        "jit": jit or None,
    }


@click.command("plan")
@_plan_options
@click.option(
    "--baseline",
    is_flag=True,
    help="also solve the independent full-dynamics baseline (torque cost, no vias)",
)
@click.option(
    "--out",
    type=CSV_FILE,
    help=f"write the trajectory as CSV t,q1,…,qn ({OUT_SAMPLES} samples; costs --csv reads it)",
)
@click.option("--plot", type=FIGURE_FILE, help="write a figure (PNG/PDF/SVG)")
@click.option("--json", "as_json", is_flag=True, help="print JSON")
@friendly
def plan_command(
    system: str,
    params: Sequence[str],
    baseline: bool,
    out: str | None,
    plot: str | None,
    as_json: bool,
    **options: Any,
) -> None:
    """Optimal start–stop or via-point trajectory of SYSTEM (catalogue name or TOML file)."""
    from geomotion.planning import PlanComparison, PlanResult, plan, plan_with_baseline

    mechanism = load_fixed_base(system, params, options)
    keywords = _plan_keywords(**options)
    result: PlanResult | PlanComparison = (
        plan_with_baseline(mechanism, **keywords) if baseline else plan(mechanism, **keywords)
    )
    planned = result.plan if isinstance(result, PlanComparison) else result
    if out:
        t, q, _, _ = planned.dense(OUT_SAMPLES)
        _write_samples(out, t, q)
    if plot:
        save_figure(_plan_figure(planned), plot)
    _print(result, as_json)


def _plan_figure(planned: Any) -> Any:
    """The plan's figure: planar (ch. 3's) or, for a 3-D end effector, the robot's."""
    if planned.system.task_dim == 3:
        from geomotion.planning.task_ellipsoids import task_ellipsoids
        from geomotion.plots.fixed_base.robot import plot_robot_motions

        instants = planned.trajectory.evaluate(planned.trajectory.sample(7))[0]
        ellipsoids = task_ellipsoids(planned.system, instants, "everted")
        title = f"{planned.system.name}: {planned.cost} plan, T = {planned.duration:g} s"
        return plot_robot_motions(planned.system, {planned.cost: planned.trajectory}, ellipsoids,
                                  title)  # fmt: skip
    from geomotion.planning.ellipses import plan_ellipses
    from geomotion.plots.fixed_base.plan import plot_plan

    return plot_plan(planned, plan_ellipses(planned))


@click.command()
@click.argument("system")
@click.option("--start-q", required=True, help="start configuration Q1,Q2,…")
@click.option("--goal-q", help="end configuration (boundary-value problem)")
@click.option("--velocity", help="initial velocity (initial-value problem, the exp map)")
@click.option(
    "--duration",
    type=float,
    default=DEFAULT_GEODESIC_DURATION,
    show_default=True,
    help="integration time for --velocity, s",
)
@click.option("--param", "params", multiple=True, help="system parameter NAME=VALUE (SI)")
@robot_options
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
    **robot: Any,
) -> None:
    """Geodesic of SYSTEM's mass matrix: between two configurations, or from a velocity."""
    from geomotion.planning import geodesic as geodesic_of

    result = geodesic_of(
        load_fixed_base(system, params, robot),
        parse_required(start_q, "--start-q"),
        goal_q=None if goal_q is None else parse_required(goal_q, "--goal-q"),
        velocity=None if velocity is None else parse_required(velocity, "--velocity"),
        duration=duration,
    )
    _print(result, as_json)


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
@robot_options
@click.option("--json", "as_json", is_flag=True, help="print JSON")
@friendly
def costs(
    system: str,
    csv_path: str,
    at_rest: bool,
    params: tuple[str, ...],
    as_json: bool,
    **robot: Any,
) -> None:
    """Costs (∫‖τ‖², IC_τ, IC_F, path length, ∫‖q̈‖²) of a sampled trajectory of SYSTEM."""
    from geomotion.costs import read_samples_csv, sampled_trajectory_costs

    mech = load_fixed_base(system, params, robot)
    raw = read_samples_csv(csv_path)
    result = sampled_trajectory_costs(mech, raw, at_rest_ends=at_rest, source=csv_path)
    _print(result, as_json)


@click.command()
@click.argument("system")
@click.option(
    "--kind",
    type=click.Choice(list(ELLIPSE_KINDS)),
    default=ELLIPSE_KINDS[0],
    show_default=True,
    help="metric: unit-energy velocities; everted: unit-effort accelerations",
)
@click.option(
    "--space",
    type=click.Choice(list(ELLIPSE_SPACES)),
    default=ELLIPSE_SPACES[0],
    show_default=True,
    help="chart to draw in (task: the end-effector plane)",
)
@click.option(
    "--grid", type=int, default=DEFAULT_ELLIPSE_GRID, show_default=True, help="points per axis"
)
@click.option("--range", "ranges", help="X0,X1,Y0,Y1 of the grid (default: around the system)")
@click.option(
    "--at-q",
    multiple=True,
    help="robot: end-effector ellipsoids at joint positions Q1,Q2,… (repeat; default: home)",
)
@click.option("--param", "params", multiple=True, help="system parameter NAME=VALUE (SI)")
@robot_options
@click.option("--plot", type=FIGURE_FILE, help="write a figure")
@click.option("--json", "as_json", is_flag=True, help="print JSON")
@friendly
def ellipses(
    system: str,
    kind: str,
    space: str,
    grid: int,
    ranges: str | None,
    at_q: tuple[str, ...],
    params: tuple[str, ...],
    plot: str | None,
    as_json: bool,
    **robot: Any,
) -> None:
    """Ellipse (Tissot) field of SYSTEM's metric or everted metric over a grid.

    For a robot (a 3-D end effector): the end-effector ellipsoids at --at-q configurations.
    """
    from geomotion.planning import ellipse_grid

    mechanism = load_fixed_base(system, params, robot)
    if mechanism.task_dim == 3:
        _tip_ellipsoids(mechanism, kind, at_q, plot, as_json)
        return
    if at_q:
        from geomotion.errors import InvalidParameterError

        raise InvalidParameterError("--at-q is for robots (a 3-D end effector)")
    result = ellipse_grid(
        mechanism,
        kind=kind,
        space=space,
        grid=grid,
        ranges=parse_vector(ranges, "--range"),
    )
    if plot:
        from geomotion.plots.fixed_base.ellipses import plot_ellipse_grid

        save_figure(plot_ellipse_grid(result).figure, plot)
    _print(result, as_json)


def _tip_ellipsoids(
    mechanism: Any, kind: str, at_q: Sequence[str], plot: str | None, as_json: bool
) -> None:
    """The robot branch of ``ellipses``: tip ellipsoids at the given configurations."""
    from geomotion.errors import InvalidParameterError
    from geomotion.planning.task_ellipsoids import task_ellipsoids

    poses = [parse_required(q, "--at-q") for q in at_q] or [mechanism.home]
    for pose in poses:
        if len(pose) != mechanism.dim:
            raise InvalidParameterError(
                f"--at-q needs {mechanism.dim} joint values for {mechanism.name} "
                f"({', '.join(mechanism.coordinate_names)}), got {len(pose)}"
            )
    result = task_ellipsoids(mechanism, poses, kind)
    if plot:
        from geomotion.plots.fixed_base.robot import plot_tip_ellipsoids

        save_figure(plot_tip_ellipsoids(mechanism, result), plot)
    _print(result, as_json)


@click.command()
@click.option(
    "--cost",
    type=click.Choice(list(RACETRACK_COSTS)),
    multiple=True,
    help="pacing cost (repeat; default all three)",
)
@click.option(
    "--radius",
    type=float,
    default=FIGURE_TRACK.radius,
    show_default=True,
    help="curve radius R, m",
)
@click.option(
    "--straight",
    type=float,
    default=FIGURE_TRACK.straight_length,
    show_default=True,
    help="straight length L, m",
)
@click.option(
    "--lap-time", type=float, default=DEFAULT_LAP_TIME, show_default=True, help="lap time T, s"
)
@click.option(
    "--nodes",
    type=int,
    default=DEFAULT_PACING_NODES,
    show_default=True,
    help="nodes along the lap",
)
@click.option("--plot", type=FIGURE_FILE, help="write a figure")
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
    from geomotion.planning import Racetrack, compare_racetrack_costs

    result = compare_racetrack_costs(
        Racetrack(radius=radius, straight_length=straight), lap_time, cost, nodes=nodes
    )
    if plot:
        from geomotion.plots.fixed_base.racetrack import plot_racetrack

        save_figure(plot_racetrack(result), plot)
    _print(result, as_json)


@click.command()
@_plan_options
@click.option(
    "--commands",
    type=int,
    default=DEFAULT_COMMANDS,
    show_default=True,
    help="joint-angle commands over the duration (zero-order hold)",
)
@click.option("--kp", type=float, default=DEFAULT_KP, show_default=True, help="P gain, N·m/rad")
@click.option("--kd", type=float, default=DEFAULT_KD, show_default=True, help="D gain, N·m·s/rad")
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
@click.option(
    "--out",
    type=CSV_FILE,
    help="write the tracked motion as CSV t,q1,…,qn (the simulation's samples; costs --csv "
    "reads it)",
)
@click.option("--plot", type=FIGURE_FILE, help="write a figure")
@click.option("--json", "as_json", is_flag=True, help="print JSON")
@friendly
def track(
    system: str,
    params: Sequence[str],
    commands: int,
    kp: float,
    kd: float,
    viscous: float,
    coulomb: float,
    out: str | None,
    plot: str | None,
    as_json: bool,
    **options: Any,
) -> None:
    """Plan a trajectory, then simulate PD tracking of it without feed-forward (§3.4.3)."""
    from geomotion.planning import plan_and_track

    result = plan_and_track(
        load_fixed_base(system, params, options),
        commands=commands,
        kp=kp,
        kd=kd,
        viscous_friction=viscous,
        coulomb_friction=coulomb,
        **_plan_keywords(**options),
    )
    if out:
        _write_samples(out, result.tracking.t, result.tracking.q)
    if plot:
        from geomotion.plots.fixed_base.tracking import plot_tracking

        save_figure(plot_tracking([result.tracking]), plot)
    _print(result, as_json)
