"""The ``geomotion`` command: every capability from the shell, each with ``--json``.

Errors of the library (:class:`~geomotion.errors.GeomotionError`) are printed on one line and the
command exits with status 2, as click does for usage errors.
"""

from __future__ import annotations

import json
import math
import sys
from collections.abc import Callable, Sequence
from functools import wraps
from pathlib import Path
from typing import Any, TypeVar

import click
import numpy as np

from geomotion.errors import GeomotionError, InvalidParameterError, SolverError

__all__ = ["main"]

F = TypeVar("F", bound=Callable[..., Any])


# --- helpers ---------------------------------------------------------------------------------
def _vector(text: str | None, what: str) -> np.ndarray | None:
    if text is None:
        return None
    try:
        values = [float(part) for part in text.replace(" ", "").split(",") if part != ""]
    except ValueError as exc:
        raise InvalidParameterError(
            f"{what} must be comma-separated numbers, got {text!r}"
        ) from exc
    if not values or not all(math.isfinite(v) for v in values):
        raise InvalidParameterError(f"{what} must be finite numbers, got {text!r}")
    return np.array(values)


def _required(text: str | None, what: str) -> np.ndarray:
    value = _vector(text, what)
    if value is None:
        raise InvalidParameterError(f"{what} is required")
    return value


def _params(items: Sequence[str]) -> dict[str, float]:
    out: dict[str, float] = {}
    for item in items:
        if "=" not in item:
            raise InvalidParameterError(f"--param needs NAME=VALUE, got {item!r}")
        key, value = item.split("=", 1)
        try:
            out[key.strip()] = float(value)
        except ValueError as exc:
            raise InvalidParameterError(f"--param {key}: {value!r} is not a number") from exc
    return out


def _emit(data: dict[str, Any]) -> None:
    try:
        text = json.dumps(data, allow_nan=False)
    except ValueError as exc:  # a NaN must never leave silently
        raise GeomotionError(f"result contains non-finite numbers: {exc}") from exc
    click.echo(text)


def _save(fig: Any, path: str) -> None:
    target = Path(path)
    if target.parent and not target.parent.exists():
        target.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(target, dpi=150, bbox_inches="tight")


def _friendly(func: F) -> F:
    @wraps(func)
    def wrapper(*args: Any, **kwargs: Any) -> Any:
        try:
            return func(*args, **kwargs)
        except GeomotionError as exc:
            message = " ".join(str(exc).split())
            click.echo(f"error: {message}", err=True)
            sys.exit(2)

    return wrapper  # type: ignore[return-value]


def _system(name: str, params: Sequence[str]) -> Any:
    from geomotion.systems import get_system

    return get_system(name, _params(params))


def _apply(options: Sequence[Callable[[F], F]], func: F) -> F:
    """Apply click option decorators in the order they are listed."""
    for option in reversed(options):
        func = option(func)
    return func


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
    return _apply(options, func)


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

    mechanism = _system(system, params)
    return plan(
        mechanism,
        start=_vector(start, "--start"),
        goal=_vector(goal, "--goal"),
        start_q=_vector(start_q, "--start-q"),
        goal_q=_vector(goal_q, "--goal-q"),
        via=[_required(v, "--via") for v in via],
        via_q=[_required(v, "--via-q") for v in via_q],
        via_times=list(via_time) if via_time else None,
        duration=duration,
        cost=cost,
        knots=knots,
        lower=_vector(lower, "--lower"),
        upper=_vector(upper, "--upper"),
        jit=jit or None,
    )


# --- commands --------------------------------------------------------------------------------
@click.group(context_settings={"help_option_names": ["-h", "--help"]})
@click.version_option(package_name="geomotion")
def main() -> None:
    """Geometric motion planning of inertial robots."""


@main.command()
@click.option("--json", "as_json", is_flag=True, help="print JSON")
@_friendly
def systems(as_json: bool) -> None:
    """List the catalogue of systems with their parameters."""
    from geomotion.systems import CATALOGUE

    rows: list[dict[str, Any]] = [
        {
            "name": e.name,
            "description": e.description,
            "parameters": {k: float(v) for k, v in e.defaults.items()},
        }
        for e in CATALOGUE.values()
    ]
    from geomotion.impact import Puck

    puck = Puck()
    rows.append(
        {
            "name": "puck",
            "description": "tethered puck for impact studies (ch. 5; `geomotion bounce`)",
            "parameters": {
                "radius": puck.radius,
                "mass": puck.mass,
                "inertia_ratio": puck.inertia_ratio,
            },
        }
    )
    from geomotion.jumping import Jumper

    jumper = Jumper()
    rows.append(
        {
            "name": "spider-jumper",
            "description": "jumping-spider model for vault/aim studies (ch. 6; `geomotion jump`)",
            "parameters": {
                "mass": jumper.mass,
                "L1": jumper.rear_lower_length,
                "L2": jumper.rear_upper_length,
                "L3": float(jumper.front_leg_length or 0.0),
                "knee_angle": jumper.knee_angle,
                "stiffness_ratio": jumper.stiffness_ratio,
            },
        }
    )
    from geomotion.systems.locomotors import LOCOMOTORS

    for entry in LOCOMOTORS.values():
        rows.append(
            {
                "name": entry.name,
                "description": entry.description + f" (locomotor; frame {entry.frame})",
                "parameters": {
                    k: (v if isinstance(v, str) else float(v)) for k, v in entry.defaults.items()
                },
                "locomotor": True,
                "frame": entry.frame,
            }
        )
    if as_json:
        _emit({"systems": rows})
        return
    for row in rows:
        params = ", ".join(
            f"{k}={v}" if isinstance(v, str) else f"{k}={v:g}" for k, v in row["parameters"].items()
        )
        click.echo(f"{row['name']:<24} {row['description']}  [{params}]")
    click.echo("(or the path of a .toml file describing a planar serial chain or a locomotor)")


@main.command("plan")
@_plan_options
@click.option(
    "--baseline",
    is_flag=True,
    help="also solve the independent full-dynamics baseline (torque cost, no vias)",
)
@click.option("--plot", type=click.Path(dir_okay=False), help="write a figure (PNG/PDF/SVG)")
@click.option("--json", "as_json", is_flag=True, help="print JSON")
@_friendly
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

        _save(plot_plan(result), plot)
    if as_json:
        _emit(data)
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


@main.command()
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
@_friendly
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

    mech = _system(system, params)
    q0 = _required(start_q, "--start-q")
    if (goal_q is None) == (velocity is None):
        raise InvalidParameterError(
            "give either --goal-q (two-point) or --velocity (initial value)"
        )
    if goal_q is not None:
        path = geodesic_bvp(mech, q0, _required(goal_q, "--goal-q"))
    else:
        path = geodesic_ivp(mech, q0, _required(velocity, "--velocity"), duration=duration)
    data = {"system": mech.name, **path.to_dict()}
    data["energy_drift"] = float(np.ptp(path.energy) / max(abs(path.energy[0]), 1e-300))
    if as_json:
        _emit(data)
        return
    click.echo(
        f"{mech.name}: geodesic length {path.length:.8g}, "
        f"relative energy drift {data['energy_drift']:.2e}"
    )


@main.command()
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
@_friendly
def costs(
    system: str, csv_path: str, at_rest: bool, params: tuple[str, ...], as_json: bool
) -> None:
    """Costs (∫‖τ‖², IC_τ, IC_F, path length, ∫‖q̈‖²) of a sampled trajectory of SYSTEM."""
    from geomotion.costs import trajectory_costs
    from geomotion.trajectory import trajectory_from_samples

    mech = _system(system, params)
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
        _emit(data)
        return
    for key, value in data.items():
        click.echo(f"{key:<20} {value}")


@main.command()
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
@_friendly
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

    mech = _system(system, params)
    field = ellipse_grid(mech, kind=kind, space=space, grid=grid, ranges=_vector(ranges, "--range"))
    if plot:
        _save(plot_ellipse_grid(mech, field, kind=kind, space=space), plot)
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
        _emit(data)
        return
    click.echo(
        f"{mech.name}: {field.semi_major.size} {kind} ellipses in {space} space; "
        f"axis ratio {np.min(field.semi_minor / field.semi_major):.3g}–"
        f"{np.max(field.semi_minor / field.semi_major):.3g}"
    )


@main.command()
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
@_friendly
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

        _save(plot_racetrack(results, track), plot)
    if as_json:
        _emit(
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


@main.command()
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
@_friendly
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

        _save(plot_tracking([sim]), plot)
    data = {
        "system": result.system.name,
        "cost": cost,
        "plan": {k: v for k, v in result.to_dict().items() if not isinstance(v, list)},
        "tracking": sim.to_dict(),
    }
    if as_json:
        _emit(data)
        return
    click.echo(f"{result.system.name}: {cost} plan tracked with Kp={kp:g}, Kd={kd:g}")
    click.echo(f"  planned ∫‖τ‖²   {sim.planned_torque_squared:.6g}")
    click.echo(f"  achieved ∫‖τ‖²  {sim.torque_squared:.6g}")
    click.echo(f"  max joint error {sim.joint_error_max:.4g} (joint units)")


# --- impact (ch. 5) ---------------------------------------------------------------------------
def _puck(
    shape: str | None, inertia_ratio: float | None, radius: float, mass: float, centre: bool
) -> Any:
    from geomotion.impact import Puck

    if shape is not None and inertia_ratio is not None:
        raise InvalidParameterError("give either --shape or --inertia-ratio, not both")
    ratio = {"disk": 0.5, "ring": 1.0}[shape or "disk"] if inertia_ratio is None else inertia_ratio
    puck = Puck(radius=radius, mass=mass, inertia_ratio=ratio)
    return puck.at_center() if centre else puck


def _puck_options(func: F) -> F:
    options = [
        click.option(
            "--shape",
            type=click.Choice(["disk", "ring"]),
            help="disk (I = ½mR², default) or ring (I = mR²)",
        ),
        click.option("--inertia-ratio", type=float, help="any I/(mR²) > 0 instead of --shape"),
        click.option(
            "--radius",
            type=float,
            default=0.063,
            show_default=True,
            help="puck radius R, m (default implied by the worked example, §5.6)",
        ),
        click.option("--mass", type=float, default=0.1, show_default=True, help="puck mass, kg"),
        click.option(
            "--centre", is_flag=True, help="tether at the centre of mass instead of the rim"
        ),
        click.option(
            "--speed", type=float, default=1.0, show_default=True, help="pre-impact speed, m/s"
        ),
        click.option(
            "--spin",
            type=float,
            default=0.0,
            show_default=True,
            help="pre-impact spin, rad/s (counter-clockwise)",
        ),
        click.option(
            "--restitution",
            type=float,
            default=1.0,
            show_default=True,
            help="coefficient of restitution e in [0, 1]",
        ),
    ]
    return _apply(options, func)


@main.command()
@click.option(
    "--tether-angle",
    type=float,
    default=45.0,
    show_default=True,
    help="direction of the pre-impact velocity from the tether line, DEGREES "
    "(45: the dissertation's 45° tether; 0: inline tether)",
)
@click.option(
    "--offset",
    type=float,
    default=90.0,
    show_default=True,
    help="offset angle α of the attachment–centre line from the tether, DEGREES",
)
@_puck_options
@click.option(
    "--model",
    type=click.Choice(["impulse", "spring"]),
    default="impulse",
    show_default=True,
    help="instantaneous impulse, or the full spring-tether dynamics",
)
@click.option(
    "--stiffness-ratio",
    type=float,
    default=1000.0,
    show_default=True,
    help="spring model: ρ = √(k/m)·L/v_θ (eq. 5.9; v = speed for an inline tether)",
)
@click.option(
    "--length", type=float, default=1.0, show_default=True, help="spring model: tether length L, m"
)
@click.option("--plot", type=click.Path(dir_okay=False), help="write a figure")
@click.option("--json", "as_json", is_flag=True, help="print JSON")
@_friendly
def bounce(
    tether_angle: float,
    offset: float,
    shape: str | None,
    inertia_ratio: float | None,
    radius: float,
    mass: float,
    centre: bool,
    speed: float,
    spin: float,
    restitution: float,
    model: str,
    stiffness_ratio: float,
    length: float,
    plot: str | None,
    as_json: bool,
) -> None:
    """Post-bounce state of a tethered puck (ch. 5). Angles are typed in degrees."""
    from geomotion import impact

    puck = _puck(shape, inertia_ratio, radius, mass, centre)
    psi, alpha = math.radians(tether_angle), math.radians(offset)
    result = impact.bounce(
        puck, psi, alpha, speed=speed, spin=spin, restitution_coefficient=restitution
    )
    data = result.to_dict()
    data["model"] = model
    if model == "spring":
        if not (math.isfinite(stiffness_ratio) and stiffness_ratio > 0):
            raise InvalidParameterError(f"--stiffness-ratio must be > 0, got {stiffness_ratio}")
        v_theta = abs(speed * math.sin(psi)) or abs(speed)
        stiffness = mass * (stiffness_ratio * v_theta / length) ** 2
        tether = impact.Tether(
            length=length, stiffness=stiffness, restitution=max(restitution, 1e-6)
        )
        run = impact.simulate_bounce(puck, tether, psi, alpha, speed=speed, spin=spin)
        record = run.first_bounce
        impulse_values = {k: data[k] for k in ("v_r", "v_theta", "omega", "deflection_deg")}
        for key in (
            "v_r",
            "v_theta",
            "omega",
            "speed_ratio",
            "deflection_deg",
            "rotational_energy_fraction",
            "kinetic_energy_ratio",
        ):
            data[key] = float(getattr(record, key))
        data["impulse_model"] = impulse_values
        data["stiffness"] = stiffness
        data["stiffness_ratio"] = stiffness_ratio
        data["contact_duration"] = float(record.duration)
        data["simulated_restitution"] = float(record.restitution)
    if plot:
        from geomotion.plots.impact_cli import bounce_figure

        _save(bounce_figure(result), plot)
    if as_json:
        _emit(data)
        return
    click.echo(
        f"{model} bounce: tether {tether_angle:g}°, offset {offset:g}°, "
        f"I/(mR²) = {puck.inertia_ratio:g}, e = {restitution:g}"
    )
    for key in (
        "v_r",
        "v_theta",
        "omega",
        "speed_ratio",
        "deflection_deg",
        "rotational_energy_fraction",
        "kinetic_energy_ratio",
    ):
        click.echo(f"  {key:<27} {data[key]:.6g}")


@main.command("bounce-sweep")
@click.option(
    "--vary",
    type=click.Choice(["offset", "tether-angle", "inertia-ratio"]),
    required=True,
    help="the swept quantity",
)
@click.option("--start", "lo", type=float, help="sweep start (degrees for angles)")
@click.option("--stop", "hi", type=float, help="sweep end (degrees for angles)")
@click.option("--points", type=int, default=181, show_default=True, help="sweep points")
@click.option(
    "--tether-angle",
    type=float,
    default=45.0,
    show_default=True,
    help="fixed tether angle when not swept, DEGREES",
)
@click.option(
    "--offset",
    type=float,
    default=90.0,
    show_default=True,
    help="fixed offset angle when not swept, DEGREES",
)
@_puck_options
@click.option("--plot", type=click.Path(dir_okay=False), help="write a figure")
@click.option("--json", "as_json", is_flag=True, help="print JSON")
@_friendly
def bounce_sweep(
    vary: str,
    lo: float | None,
    hi: float | None,
    points: int,
    tether_angle: float,
    offset: float,
    shape: str | None,
    inertia_ratio: float | None,
    radius: float,
    mass: float,
    centre: bool,
    speed: float,
    spin: float,
    restitution: float,
    plot: str | None,
    as_json: bool,
) -> None:
    """Impulse-model bounces over a range of offset angle, tether angle or inertia ratio."""
    from geomotion import impact

    if points < 2:
        raise InvalidParameterError(f"--points must be at least 2, got {points}")
    defaults = {
        "offset": (-180.0, 180.0),
        "tether-angle": (-89.0, 89.0),
        "inertia-ratio": (0.05, 2.0),
    }
    start = defaults[vary][0] if lo is None else lo
    stop = defaults[vary][1] if hi is None else hi
    if not (math.isfinite(start) and math.isfinite(stop) and start < stop):
        raise InvalidParameterError("--start must be below --stop")
    grid = np.linspace(start, stop, points)
    puck = _puck(shape, inertia_ratio, radius, mass, centre)
    kwargs: dict[str, Any] = {
        "offset_angle": math.radians(offset),
        "tether_angle": math.radians(tether_angle),
    }
    if vary == "offset":
        kwargs["offset_angle"] = np.radians(grid)
    elif vary == "tether-angle":
        kwargs["tether_angle"] = np.radians(grid)
    else:
        kwargs["inertia_ratio"] = grid
    sweep = impact.bounce_sweep(
        puck, speed=speed, spin=spin, restitution_coefficient=restitution, **kwargs
    )
    if plot:
        from geomotion.plots.impact_cli import sweep_figure

        _save(sweep_figure(sweep, vary), plot)
    data = {"vary": vary, "values": grid.tolist(), **sweep.to_dict()}
    if as_json:
        _emit(data)
        return
    click.echo(
        f"{points} bounces over {vary} {start:g}…{stop:g}: deflection "
        f"{np.min(sweep.deflection_deg):.4g}–{np.max(sweep.deflection_deg):.4g}°, speed ratio "
        f"{np.min(sweep.speed_ratio):.4g}–{np.max(sweep.speed_ratio):.4g}"
    )


# --- jumping (ch. 6) --------------------------------------------------------------------------
def _jumper(
    front_leg_angle: float,
    stiffness: float,
    front_leg_length: float | None,
    knee_angle: float,
    mass: float,
    segment: float,
) -> Any:
    from geomotion.jumping import Jumper

    return Jumper.from_stiffness_ratio(
        stiffness,
        front_leg_angle=math.radians(front_leg_angle),
        front_leg_length=front_leg_length,
        knee_angle=knee_angle,
        mass=mass,
        rear_lower_length=segment,
        rear_upper_length=segment,
    )


def _jumper_options(func: F) -> F:
    options = [
        click.option(
            "--front-leg-length", type=float, help="front leg length L3, m (default L1 + L2)"
        ),
        click.option(
            "--knee-angle",
            type=float,
            default=2.2,
            show_default=True,
            help="initial knee compression α2, RADIANS in (0, π)",
        ),
        click.option("--mass", type=float, default=0.1, show_default=True, help="body mass, kg"),
        click.option(
            "--segment",
            type=float,
            default=0.0825,
            show_default=True,
            help="rear-leg segment length L1 = L2, m",
        ),
    ]
    return _apply(options, func)


@main.command()
@click.option(
    "--front-leg-angle",
    type=float,
    default=60.0,
    show_default=True,
    help="front-leg angle α1 from the spring's line of action, DEGREES",
)
@click.option(
    "--stiffness",
    type=float,
    default=10.0,
    show_default=True,
    help="non-dimensional stiffness ρ = k / (m g (L1 + L2)) (eq. 6.1)",
)
@_jumper_options
@click.option(
    "--no-front-leg", is_flag=True, help="the hypothetical unsupported jump (front leg removed)"
)
@click.option("--plot", type=click.Path(dir_okay=False), help="write a figure")
@click.option("--json", "as_json", is_flag=True, help="print JSON")
@_friendly
def jump(
    front_leg_angle: float,
    stiffness: float,
    front_leg_length: float | None,
    knee_angle: float,
    mass: float,
    segment: float,
    no_front_leg: bool,
    plot: str | None,
    as_json: bool,
) -> None:
    """Simulate one jump of the spider model (ch. 6): vault, unsupported phase, flight."""
    from geomotion.jumping import simulate_jump

    jumper = _jumper(front_leg_angle, stiffness, front_leg_length, knee_angle, mass, segment)
    result = simulate_jump(jumper, front_leg=not no_front_leg)
    if not result.success:
        raise GeomotionError(f"the jump did not take off: {result.message}")
    data = result.to_dict(include_trajectory=False)
    data["launch_angle_deg"] = float(result.launch_angle_deg)
    data["aim_angle_deg"] = float(result.aim_angle_deg)
    data["phases"] = [{"name": p.name, "duration": float(p.duration)} for p in result.phases]
    data["mass"] = jumper.mass
    data["g"] = jumper.gravity
    data["lengths"] = {
        "L1": jumper.rear_lower_length,
        "L2": jumper.rear_upper_length,
        "L3": jumper.front_leg_length,
    }
    if plot:
        from geomotion.plots.jumping_cli import jump_figure

        _save(jump_figure(result), plot)
    if as_json:
        _emit(data)
        return
    click.echo(
        f"{result.jump_type} jump: launch {result.launch_angle_deg:.2f}° "
        f"(aim {result.aim_angle_deg:.2f}°), take-off {result.takeoff_speed:.3f} m/s, "
        f"apex {result.apex_height:.3f} m, distance {result.distance:.3f} m"
    )
    click.echo(
        "  phases: " + ", ".join(f"{p.name} {p.duration * 1e3:.2f} ms" for p in result.phases)
    )


@main.command("jump-sweep")
@click.option(
    "--front-leg-angle",
    "angles",
    default="30:120:19",
    show_default=True,
    help="α1 sweep START:STOP:N, DEGREES",
)
@click.option(
    "--stiffness",
    "stiffnesses",
    default="0.5:50:12",
    show_default=True,
    help="ρ sweep START:STOP:N (log-spaced when START > 0 and --log)",
)
@click.option("--log/--linear", default=True, show_default=True, help="log-spaced ρ")
@_jumper_options
@click.option("--scheduler", help="Dask scheduler address (tcp://host:8786); default: local pool")
@click.option(
    "--connect-timeout",
    type=float,
    default=10.0,
    show_default=True,
    help="seconds to wait for the Dask scheduler",
)
@click.option("--workers", type=int, help="local worker processes (default: CPU count)")
@click.option("--serial", is_flag=True, help="run in this process (no pool)")
@click.option(
    "--out",
    "out_csv",
    type=click.Path(dir_okay=False),
    help="tidy CSV table; re-running with it skips finished points",
)
@click.option("--plot", type=click.Path(dir_okay=False), help="write a region map")
@click.option("--no-progress", is_flag=True, help="hide the progress bar")
@click.option("--json", "as_json", is_flag=True, help="print JSON")
@_friendly
def jump_sweep(
    angles: str,
    stiffnesses: str,
    log: bool,
    front_leg_length: float | None,
    knee_angle: float,
    mass: float,
    segment: float,
    scheduler: str | None,
    connect_timeout: float,
    workers: int | None,
    serial: bool,
    out_csv: str | None,
    plot: str | None,
    no_progress: bool,
    as_json: bool,
) -> None:
    """Sweep α1 × ρ: jump type and launch angle of the vault and the hypothetical jump."""
    from geomotion.jumping import jump_sweep_point
    from geomotion.sweeps import grid, parse_range, run_sweep

    alpha = parse_range(angles, "--front-leg-angle")
    rho = parse_range(stiffnesses, "--stiffness")
    if log and rho.size > 1:
        if rho[0] <= 0:
            raise InvalidParameterError("a log-spaced --stiffness needs START > 0")
        rho = np.geomspace(rho[0], rho[-1], rho.size)
    base: dict[str, Any] = {
        "knee_angle": knee_angle,
        "mass": mass,
        "rear_lower_length": segment,
        "rear_upper_length": segment,
    }
    if front_leg_length is not None:
        base["front_leg_length"] = front_leg_length
    configs = [
        {**base, **c}
        for c in grid(stiffness_ratio=rho.tolist(), front_leg_angle_deg=alpha.tolist())
    ]
    executor: Any = "serial" if serial else (scheduler or "process")
    rows = run_sweep(
        jump_sweep_point,
        configs,
        executor=executor,
        workers=workers,
        out=out_csv,
        progress=not no_progress,
        desc="jump sweep",
        connect_timeout=connect_timeout,
    )
    if plot:
        from geomotion.plots.jumping_cli import sweep_region_figure

        _save(sweep_region_figure(rows, alpha, rho), plot)
    if as_json:
        _emit(
            {"front_leg_angle_deg": alpha.tolist(), "stiffness_ratio": rho.tolist(), "rows": rows}
        )
        return
    types: dict[str, int] = {}
    for row in rows:
        types[str(row["jump_type"])] = types.get(str(row["jump_type"]), 0) + 1
    click.echo(f"{len(rows)} jumps: " + ", ".join(f"{k} {v}" for k, v in sorted(types.items())))
    if out_csv:
        click.echo(f"table written to {out_csv}")


# --- locomotion (ch. 4, app. A) --------------------------------------------------------------
def _locomotor_params(items: Sequence[str]) -> dict[str, float | str]:
    out: dict[str, float | str] = {}
    for item in items:
        if "=" not in item:
            raise InvalidParameterError(f"--param needs NAME=VALUE, got {item!r}")
        key, value = (part.strip() for part in item.split("=", 1))
        try:
            out[key] = float(value)
        except ValueError:
            out[key] = value
    return out


def _shape_box(shape_range: str | None) -> tuple[float, float] | None:
    """``--range LO,HI`` as a pair, or ``None`` when not given."""
    span = _vector(shape_range, "--range")
    if span is not None and span.size != 2:
        raise InvalidParameterError(f"--range needs LO,HI, got {shape_range!r}")
    return None if span is None else (float(span[0]), float(span[-1]))


def _connection(
    system: str,
    params: Sequence[str],
    frame: str | None,
    shape_range: str | None = None,
    grid: int | None = None,
) -> tuple[Any, Any]:
    from geomotion.locomotion import MINIMUM_PERTURBATION, build_connection
    from geomotion.systems.locomotors import get_locomotor

    derived = frame == MINIMUM_PERTURBATION
    bounds = _shape_box(shape_range)
    if system.endswith((".npz", ".json")):
        return _fitted_connection(system, params, frame, bounds, grid)
    locomotor = get_locomotor(system, _locomotor_params(params), None if derived else frame)
    connection = build_connection(
        locomotor,
        frame=MINIMUM_PERTURBATION if derived else None,
        shape_range=bounds,
        grid=grid,
        progress=sys.stderr.isatty(),
    )
    return locomotor, connection


class _FittedBody:
    """What the plots need of a body for a fitted (empirical) model: a name, no outline."""

    metric_name = "power"

    def __init__(self, name: str) -> None:
        self.name = name

    def outlines(self, r: Any) -> list[np.ndarray]:
        return [np.array([[-0.05, 0.0], [0.05, 0.0]])]

    def parameters(self) -> dict[str, Any]:
        return {"medium": "empirical"}


def _fitted_connection(
    path: str,
    params: Sequence[str],
    frame: str | None,
    bounds: tuple[float, float] | None,
    grid: int | None,
) -> tuple[Any, Any]:
    from geomotion.empirical import EmpiricalFit
    from geomotion.locomotion import MINIMUM_PERTURBATION
    from geomotion.locomotion.build import FRAME_GRID, minimum_perturbation_connection

    if params:
        raise InvalidParameterError("a fitted model has no parameters to set")
    fit = EmpiricalFit.load(path)
    conn = fit.connection_field(name=Path(path).stem)
    if frame not in (None, "empirical", MINIMUM_PERTURBATION):
        raise InvalidParameterError(
            f"a fitted model is in its measured frame; only {MINIMUM_PERTURBATION!r} can be "
            f"derived, not {frame!r}"
        )
    if frame == MINIMUM_PERTURBATION:
        conn = minimum_perturbation_connection(conn, bounds or conn.shape_range, grid or FRAME_GRID)
    return _FittedBody(conn.name), conn


_FRAME_HELP = (
    "body frame: com, middle, head, tail, link:K, link:K:start, link:K:end (chains), or "
    "minimum-perturbation (default: the system's own)"
)


def _locomotion_options(func: F) -> F:
    options = [
        click.argument("system"),
        click.option("--frame", help=_FRAME_HELP),
        click.option("--param", "params", multiple=True, help="system parameter NAME=VALUE (SI)"),
        click.option(
            "--range",
            "shape_range",
            help="shape range LO,HI used for tabulated fields and the minimum-perturbation "
            "frame (default: the system's)",
        ),
    ]
    return _apply(options, func)


def _ccf_dict(values: Any) -> dict[str, Any]:
    from geomotion.locomotion import constraint_curvature, shape_pairs

    ccf = constraint_curvature(values)
    n = values.connection.shape[-1]
    if n == 2:
        return {c: float(ccf[k, 0]) for k, c in enumerate(("x", "y", "theta"))}
    out: dict[str, Any] = {c: ccf[k].tolist() for k, c in enumerate(("x", "y", "theta"))}
    out["pairs"] = [list(p) for p in shape_pairs(n)]
    return out


@main.command()
@_locomotion_options
@click.option("--shape", required=True, help="shape A1,A2,… (rad; serpenoids: rad/m)")
@click.option("--json", "as_json", is_flag=True, help="print JSON")
@_friendly
def connection(
    system: str,
    frame: str | None,
    params: tuple[str, ...],
    shape_range: str | None,
    shape: str,
    as_json: bool,
) -> None:
    """Local connection A (ξ = −A ṙ), reduced metric and constraint curvature at one shape."""
    locomotor, conn = _connection(system, params, frame, shape_range)
    point = _required(shape, "--shape")
    if point.size != conn.dim:
        raise InvalidParameterError(
            f"{conn.name} has {conn.dim} shape variables; --shape gave {point.size}"
        )
    values = conn.values(point)
    data = {
        "system": conn.name,
        "frame": conn.frame,
        "kind": conn.kind,
        "metric_name": locomotor.metric_name,
        "shape": point.tolist(),
        "A": values.connection.tolist(),
        "dA": values.connection_derivative.tolist(),
        "metric": values.metric.tolist(),
        "ccf": _ccf_dict(values),
        "parameters": locomotor.parameters(),
    }
    if as_json:
        _emit(data)
        return
    click.echo(f"{conn.name} at shape {point.tolist()} (frame {conn.frame}, ξ = −A ṙ)")
    for label, row in zip(("x", "y", "θ"), values.connection, strict=True):
        click.echo(f"  A_{label} = " + "  ".join(f"{v: .6g}" for v in row))
    click.echo(f"  {locomotor.metric_name} metric = {np.array2string(values.metric, precision=6)}")
    ccf = data["ccf"]
    click.echo(f"  CCF  x {ccf['x']}  y {ccf['y']}  θ {ccf['theta']}")


def _gait_options(func: F) -> F:
    options = [
        click.option(
            "--gait",
            "gait_kind",
            type=click.Choice(["circle", "ellipse", "fourier", "polygon", "csv"]),
            default="circle",
            show_default=True,
            help="gait curve in shape space",
        ),
        click.option("--center", help="circle/ellipse centre C1,C2"),
        click.option("--amplitude", type=float, help="circle radius"),
        click.option("--semi-axes", help="ellipse semi-axes A,B"),
        click.option("--angle-deg", type=float, default=0.0, help="ellipse axis angle, degrees"),
        click.option("--points", help='polygon waypoints "X1,Y1;X2,Y2;…" (closed automatically)'),
        click.option("--csv", "csv_path", type=click.Path(dir_okay=False), help="gait samples CSV"),
        click.option("--mean", help="Fourier mean A0_1,A0_2"),
        click.option("--cos", help='Fourier cosine coefficients, one row per harmonic "a1,a2;…"'),
        click.option("--sin", help='Fourier sine coefficients, one row per harmonic "b1,b2;…"'),
        click.option("--clockwise", is_flag=True, help="run the gait clockwise"),
    ]
    return _apply(options, func)


def _gait(
    gait_kind: str,
    center: str | None = None,
    amplitude: float | None = None,
    semi_axes: str | None = None,
    angle_deg: float = 0.0,
    points: str | None = None,
    csv_path: str | None = None,
    mean: str | None = None,
    cos: str | None = None,
    sin: str | None = None,
    clockwise: bool = False,
) -> Any:
    """A gait from the ``displacement`` command's options."""
    kind = gait_kind
    from geomotion.locomotion import (
        CircleGait,
        EllipseGait,
        FourierGait,
        PolygonGait,
        gait_from_csv,
    )

    def rows(text: str | None, what: str) -> np.ndarray:
        if not text:
            raise InvalidParameterError(f"{what} is required for --gait {kind}")
        parsed = [_required(part, what) for part in text.split(";") if part.strip()]
        if len({p.size for p in parsed}) != 1:
            raise InvalidParameterError(f"{what}: every row needs the same number of values")
        return np.array(parsed)

    if kind in ("circle", "ellipse"):
        c = _required(center, "--center")
        if kind == "circle":
            if amplitude is None:
                raise InvalidParameterError("--amplitude (the radius) is required for a circle")
            return CircleGait(c, amplitude, clockwise=clockwise)
        axes = _required(semi_axes, "--semi-axes")
        return EllipseGait(c, axes, np.deg2rad(angle_deg), clockwise=clockwise)
    if kind == "polygon":
        vertices = rows(points, "--points")
        return PolygonGait(vertices[::-1] if clockwise else vertices)
    if kind == "fourier":
        a0 = _required(mean, "--mean")
        cos_rows, sin_rows = rows(cos, "--cos"), rows(sin, "--sin")
        return FourierGait(a0, cos_rows, -sin_rows if clockwise else sin_rows)
    if kind == "csv":
        if not csv_path:
            raise InvalidParameterError("--csv FILE is required for --gait csv")
        gait = gait_from_csv(csv_path)
        if clockwise:
            raise InvalidParameterError("a CSV gait runs as sampled; reverse the file instead")
        return gait
    raise InvalidParameterError(f"unknown gait {kind!r}")


@main.command()
@_locomotion_options
@_gait_options
@click.option(
    "--waypoints",
    type=int,
    default=64,
    show_default=True,
    help="waypoints (evenly spaced in time) for the gait costs",
)
@click.option("--json", "as_json", is_flag=True, help="print JSON")
@_friendly
def displacement(
    system: str,
    frame: str | None,
    params: tuple[str, ...],
    shape_range: str | None,
    waypoints: int,
    as_json: bool,
    **gait_options: Any,
) -> None:
    """Net displacement of one gait cycle: exact (SE(2) reconstruction) and Stokes (∬ D)."""
    from geomotion.locomotion import displacement as net_displacement

    _, conn = _connection(system, params, frame, shape_range)
    gait = _gait(**gait_options)
    if waypoints < 3:
        raise InvalidParameterError(f"--waypoints must be at least 3, got {waypoints}")
    result = net_displacement(conn, gait, waypoints=waypoints)
    if as_json:
        _emit(result.to_dict())
        return
    fmt = "  ".join
    click.echo(f"{conn.name}, {gait.kind} gait, frame {conn.frame}")
    click.echo("  exact  (x, y, θ) = " + fmt(f"{v: .6g}" for v in result.exact))
    click.echo("  stokes (x, y, θ) = " + fmt(f"{v: .6g}" for v in result.stokes))
    click.echo(f"  {result.metric_name} path length = {result.path_length:.6g}")
    if result.costs is not None:
        c = result.costs
        click.echo(
            f"  inertial costs (unit period): C_i = {c['cost_pointwise']:.6g}, "
            f"C_ii = {c['cost_mean_effort']:.6g}, ∫‖τ‖² = {c['torque_squared']:.6g}"
        )


@main.command()
@_locomotion_options
@_gait_options
@click.option(
    "--cost",
    type=click.Choice(["pathlength", "inertial"]),
    default="inertial",
    show_default=True,
    help="pathlength: constant metric speed; inertial: minimum ∫‖τ‖² at fixed period",
)
@click.option("--period", type=float, default=1.0, show_default=True, help="gait period T, s")
@click.option("--nodes", type=int, default=128, show_default=True, help="pacing nodes")
@click.option(
    "--waypoints", type=int, default=64, show_default=True, help="waypoints evenly in time"
)
@click.option("--plot", type=click.Path(dir_okay=False), help="write a figure")
@click.option("--json", "as_json", is_flag=True, help="print JSON")
@_friendly
def pacing(
    system: str,
    frame: str | None,
    params: tuple[str, ...],
    shape_range: str | None,
    cost: str,
    period: float,
    nodes: int,
    waypoints: int,
    plot: str | None,
    as_json: bool,
    **gait_options: Any,
) -> None:
    """Pace a fixed gait curve (fig. 4.11): only the timing along it is optimised."""
    from geomotion.locomotion.pacing import pace_gait

    locomotor, conn = _connection(system, params, frame, shape_range)
    gait = _gait(**gait_options)
    if gait.dim != conn.dim:
        raise InvalidParameterError(
            f"gait has {gait.dim} shape variables but {conn.name} has {conn.dim}"
        )
    result = pace_gait(
        conn, gait, cost=cost, period=period, nodes=nodes, waypoints=waypoints, name=conn.name
    )
    if plot:
        from geomotion.plots.pacing import pacing_figure

        _save(pacing_figure(locomotor, conn, gait, result), plot)
    if as_json:
        _emit(result.to_dict())
        return
    c, u = result.costs, result.uniform_costs
    click.echo(f"{conn.name}: {gait.kind} gait paced for the {cost} cost over T = {period:g} s")
    click.echo(
        f"  ∫‖τ‖² = {c.torque_squared:.6g} (constant phase rate: {u.torque_squared:.6g}), "
        f"C_ii = {c.cost_mean_effort:.6g}, C_i = {c.cost_pointwise:.6g}"
    )
    click.echo(f"  metric speed {result.metric_speed.min():.4g} … {result.metric_speed.max():.4g}")
    if plot:
        click.echo(f"figure written to {plot}")


def _initial_gait(text: str, shape_range: tuple[float, float], count: int) -> Any:
    """``circle:R`` (about the range's centre) or ``circle:R@C1,C2``; clockwise if R < 0."""
    from geomotion.locomotion import CircleGait, PacedGait

    if not text.startswith("circle:"):
        raise InvalidParameterError(f"--initial must be circle:R or circle:R@C1,C2, got {text!r}")
    body = text[len("circle:") :]
    radius_text, _, centre_text = body.partition("@")
    radius = _required(radius_text, "--initial radius")[0]
    centre = (
        _required(centre_text, "--initial centre")
        if centre_text
        else np.full(2, 0.5 * (shape_range[0] + shape_range[1]))
    )
    gait = CircleGait(centre, abs(radius), clockwise=radius < 0)
    return PacedGait.from_gait(gait, count)


@main.command()
@_locomotion_options
@click.option(
    "--objective",
    type=click.Choice(["displacement", "efficiency"]),
    default="efficiency",
    show_default=True,
)
@click.option("--direction", type=click.Choice(["x", "y", "theta"]), default="x", show_default=True)
@click.option(
    "--cost",
    type=click.Choice(["pathlength", "inertial"]),
    default="pathlength",
    show_default=True,
    help="pathlength: metric length; inertial: mean-effort C_ii = T^¾(∫‖τ‖²)^¼",
)
@click.option("--waypoints", type=int, default=16, show_default=True, help="waypoints N")
@click.option(
    "--initial",
    default="circle:-1",
    show_default=True,
    help="initial gait circle:R or circle:R@C1,C2 (R < 0: clockwise)",
)
@click.option(
    "--method",
    type=click.Choice(["nlp", "soap-bubble"]),
    default="nlp",
    show_default=True,
    help="nlp: SLSQP with exact gradients; soap-bubble: the gradient flow of eq. 4.16",
)
@click.option(
    "--max-iterations",
    type=int,
    help="iteration limit (default 500 for nlp, 3000 flow steps for soap-bubble)",
)
@click.option("--plot", type=click.Path(dir_okay=False), help="write a figure")
@click.option("--json", "as_json", is_flag=True, help="print JSON")
@_friendly
def gait(
    system: str,
    frame: str | None,
    params: tuple[str, ...],
    shape_range: str | None,
    objective: str,
    direction: str,
    cost: str,
    waypoints: int,
    initial: str,
    method: str,
    max_iterations: int | None,
    plot: str | None,
    as_json: bool,
) -> None:
    """Optimise a gait for maximum displacement or efficiency (§4.6) from the geometry.

    The body frame defaults to minimum-perturbation coordinates.
    """
    from geomotion.locomotion.gait_optimizer import optimize_gait

    if waypoints < 5:
        raise InvalidParameterError(f"--waypoints must be at least 5, got {waypoints}")
    # minimum-perturbation coordinates by default (the frame the dissertation optimises in)
    locomotor, conn = _connection(system, params, frame or "minimum-perturbation", shape_range)
    start = _initial_gait(initial, conn.shape_range, waypoints)
    result = optimize_gait(
        conn,
        start,
        objective=objective,
        direction=direction,
        cost=cost,
        max_iterations=max_iterations,
        method=method,
    )
    if not result.success:
        raise SolverError(f"the gait optimiser did not converge: {result.status}")
    if plot:
        from geomotion.plots.gait import gait_figure
        from geomotion.plots.locomotion import shape_unit

        _save(gait_figure(conn, result, start, shape_unit=shape_unit(locomotor)), plot)
    if as_json:
        _emit(result.to_dict())
        return
    g = result.displacement
    click.echo(
        f"{conn.name} ({conn.frame}): max {objective} in {direction}, {cost} cost, {method}: "
        f"{result.iterations} iterations in {result.solve_time_s:.2f} s"
    )
    click.echo(f"  displacement (x, y, θ) = ({g[0]:.6g}, {g[1]:.6g}, {g[2]:.6g})")
    click.echo(
        f"  cost {result.cost:.6g}, efficiency {result.efficiency:.6g} "
        f"(initial {result.initial_efficiency:.6g})"
    )
    if result.active_bounds:
        click.echo(f"  active shape bounds: {result.active_bounds}")
    if plot:
        click.echo(f"figure written to {plot}")


@main.command()
@click.option(
    "--connection-data",
    type=click.Path(dir_okay=False),
    help="CSV alpha1,alpha2,dalpha1,dalpha2,xi_x,xi_y,xi_theta (default: the shipped SYNTHETIC "
    "dataset)",
)
@click.option(
    "--metric-data",
    type=click.Path(dir_okay=False),
    help="CSV alpha1,alpha2,dalpha1,dalpha2,dt,power (default with the shipped data: its power "
    "samples)",
)
@click.option("--grid", type=int, default=15, show_default=True, help="fit grid points per axis")
@click.option("--range", "shape_range", help="fit box LO,HI (default: the samples' extent)")
@click.option(
    "--out", type=click.Path(dir_okay=False), help="save the fit (.npz or .json) for reuse"
)
@click.option("--plot", type=click.Path(dir_okay=False), help="write figs. 7.1–7.2")
@click.option("--json", "as_json", is_flag=True, help="print JSON (the fit's summary)")
@_friendly
def fit(
    connection_data: str | None,
    metric_data: str | None,
    grid: int,
    shape_range: str | None,
    out: str | None,
    plot: str | None,
    as_json: bool,
) -> None:
    """Fit a local connection and a power metric to measured test motions (ch. 7).

    The saved fit is a system: pass its file wherever a system name is accepted.
    """
    from geomotion.empirical import fit_from_csv, shipped_dataset

    if connection_data is None:
        connection_data = str(shipped_dataset("connection"))
        metric_data = metric_data or str(shipped_dataset("power"))
    bounds = _shape_box(shape_range)
    result = fit_from_csv(connection_data, metric_data, grid=grid, shape_range=bounds)
    saved = str(result.save(out)) if out else None
    if plot:
        from geomotion.plots.empirical import empirical_figure

        _save(empirical_figure(result), plot)
    if as_json:
        _emit({**result.summary(), "saved": saved, "plot": plot})
        return
    summary = result.summary()
    click.echo(
        f"fitted {summary.get('connection_samples')} connection and "
        f"{summary.get('power_samples')} power samples on a {grid}×{grid} grid"
        + (" (SYNTHETIC data)" if result.synthetic else "")
    )
    if saved:
        click.echo(f"fit saved to {saved}: use it as a system, e.g. geomotion field {saved}")
    if plot:
        click.echo(f"figure written to {plot}")


@main.command()
@_locomotion_options
@click.option(
    "--kind",
    type=click.Choice(["connection", "ccf", "metric", "surface"]),
    default="ccf",
    show_default=True,
    help="connection vector field (−A row), constraint curvature, metric ellipses, or the "
    "metric as a surface in ℝ³ (fig. 4.12b)",
)
@click.option(
    "--component",
    type=click.Choice(["x", "y", "theta"]),
    default="x",
    show_default=True,
    help="body-velocity component (connection, ccf)",
)
@click.option("--grid", type=int, default=41, show_default=True, help="points per shape axis")
@click.option("--plot", type=click.Path(dir_okay=False), help="write a figure")
@click.option("--json", "as_json", is_flag=True, help="print JSON (the grid values)")
@_friendly
def field(
    system: str,
    frame: str | None,
    params: tuple[str, ...],
    shape_range: str | None,
    kind: str,
    component: str,
    grid: int,
    plot: str | None,
    as_json: bool,
) -> None:
    """A field over shape space: connection, constraint curvature (CCF) or metric."""
    from geomotion.locomotion import constraint_curvature, shape_grid

    if grid < 2:
        raise InvalidParameterError(f"--grid must be at least 2, got {grid}")
    locomotor, conn = _connection(system, params, frame, shape_range)
    span = _shape_box(shape_range) or conn.shape_range
    if kind == "surface":
        _metric_surface_field(locomotor, conn, span, grid, plot, as_json)
        return
    axes, mesh = shape_grid([span] * conn.dim, grid)
    values = conn.values(mesh)
    index = {"x": 0, "y": 1, "theta": 2}[component]
    if kind == "ccf":
        data = constraint_curvature(values)[..., index, :]
        data = data[..., 0] if conn.dim == 2 else data
    elif kind == "connection":
        data = values.connection[..., index, :]
    else:
        data = values.metric
    if plot:
        from geomotion.plots.locomotion import field_figure

        fig = field_figure(locomotor, conn, kind, component, grid=grid, shape_range=span)
        _save(fig, plot)
    if as_json:
        _emit(
            {
                "system": conn.name,
                "frame": conn.frame,
                "kind": kind,
                "component": component if kind != "metric" else None,
                "metric_name": locomotor.metric_name,
                "axes": [a.tolist() for a in axes],
                "values": data.tolist(),
                "plot": plot,
            }
        )
        return
    click.echo(
        f"{conn.name} {kind}{'' if kind == 'metric' else ' ' + component} on a "
        f"{'×'.join([str(grid)] * conn.dim)} grid over [{span[0]:g}, {span[1]:g}]: "
        f"min {np.min(data):.4g}, max {np.max(data):.4g}"
    )
    if plot:
        click.echo(f"figure written to {plot}")


def _metric_surface_field(
    locomotor: Any,
    conn: Any,
    span: tuple[float, float],
    grid: int,
    plot: str | None,
    as_json: bool,
) -> None:
    """``geomotion field --kind surface``: the metric relaxed into ℝ³ (fig. 4.12b)."""
    from geomotion.locomotion import shape_grid
    from geomotion.locomotion.embedding import metric_surface

    if conn.dim != 2:
        raise InvalidParameterError(
            f"--kind surface needs 2 shape variables, {conn.name} has {conn.dim}"
        )
    if grid < 3:
        raise InvalidParameterError(f"--kind surface needs --grid ≥ 3, got {grid}")
    axes, mesh = shape_grid([span] * 2, grid)
    surface = metric_surface(axes, conn.metric(mesh))
    if plot:
        from geomotion.plots.embedding import metric_surface_figure
        from geomotion.plots.locomotion import shape_unit

        unit = shape_unit(locomotor)
        title = f"{conn.name}: {locomotor.metric_name} metric as a surface in ℝ³ (fig. 4.12b)"
        fig = metric_surface_figure(
            surface, [], title, shape_labels=conn.shape_labels, shape_unit=unit
        )
        _save(fig, plot)
    if as_json:
        _emit(
            {
                "system": conn.name,
                "kind": "surface",
                "metric_name": locomotor.metric_name,
                **surface.to_dict(),
                "plot": plot,
            }
        )
        return
    extent = np.ptp(surface.positions.reshape(-1, 3), axis=0)
    click.echo(
        f"{conn.name} {locomotor.metric_name} metric as a surface on a {grid}×{grid} grid: "
        f"extent {extent[0]:.4g} × {extent[1]:.4g} × {extent[2]:.4g}, spring distortion "
        f"{surface.flat_distortion:.4f} flat → {surface.distortion:.4f}"
    )
    if plot:
        click.echo(f"figure written to {plot}")


@main.command()
@click.option(
    "--out",
    type=click.Path(file_okay=False),
    default="report",
    show_default=True,
    help="output folder (index.html, figures, report.json)",
)
@click.option("--quick", is_flag=True, help="fewer knots and sweeps (a smoke test)")
@click.option("--no-progress", is_flag=True, help="hide the progress bar")
@click.option("--json", "as_json", is_flag=True, help="print the report's numbers as JSON")
@_friendly
def report(out: str, quick: bool, no_progress: bool, as_json: bool) -> None:
    """Run the dissertation's studies and write a self-contained HTML report."""
    from geomotion.report import build_report

    path, numbers = build_report(Path(out), quick=quick, progress=not no_progress)
    if as_json:
        _emit({"index": str(path), "sections": numbers})
        return
    click.echo(f"report written to {path}")


if __name__ == "__main__":  # pragma: no cover
    main()
