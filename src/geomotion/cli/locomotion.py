"""Locomotion commands (ch. 4, app. A): connection, displacement, field, gait, pacing."""

from __future__ import annotations

import sys
from collections.abc import Sequence
from dataclasses import replace
from typing import Any

import click
import numpy as np

from geomotion.cli.common import (
    FIGURE_FILE,
    F,
    apply_options,
    echo_summary,
    emit,
    friendly,
    parse_locomotor_params,
    parse_required,
    parse_shape_box,
    save_figure,
)
from geomotion.errors import InvalidParameterError, SolverError
from geomotion.locomotion import defaults as lib  # the options' defaults (a light module)
from geomotion.locomotion._limits import check_optimizer_waypoints

__all__ = ["connection", "displacement", "pacing", "gait", "field"]


def _model(
    system: str,
    params: Sequence[str],
    frame: str | None,
    shape_range: str | None = None,
) -> Any:
    """The :class:`~geomotion.locomotion.models.LocomotionModel` the options name."""
    from geomotion.locomotion.models import locomotion_model

    return locomotion_model(
        system,
        params=parse_locomotor_params(params) if params else None,
        frame=frame,
        shape_range=_shape_box(shape_range),
        progress=sys.stderr.isatty(),
    )


def _shape_box(shape_range: str | None) -> tuple[float, float] | None:
    """``--range LO,HI`` with ``LO < HI`` (the message names the option)."""
    span = parse_shape_box(shape_range)
    if span is not None and not span[0] < span[1]:
        raise InvalidParameterError(f"--range needs LO < HI, got {shape_range!r}")
    return span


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
    return apply_options(options, func)


@click.command()
@_locomotion_options
@click.option("--shape", required=True, help="shape A1,A2,… (rad; serpenoids: rad/m)")
@click.option(
    "--added-mass",
    is_flag=True,
    help="also print the fluid's (added) mass matrix for u = (ξ, ṙ) in the body frame "
    "(ideal-fluid systems; JSON key added_mass)",
)
@click.option("--json", "as_json", is_flag=True, help="print JSON")
@friendly
def connection(
    system: str,
    frame: str | None,
    params: tuple[str, ...],
    shape_range: str | None,
    shape: str,
    added_mass: bool,
    as_json: bool,
) -> None:
    """Local connection A (ξ = −A ṙ), reduced metric and constraint curvature at one shape."""
    from geomotion.locomotion.fields import connection_at

    if added_mass and frame == "minimum-perturbation":
        raise InvalidParameterError(
            "--added-mass is given in a body frame fixed to the body (com, middle, link:K, …), "
            "not with --frame minimum-perturbation"
        )
    model = _model(system, params, frame, shape_range)
    point = parse_required(shape, "--shape")
    result = connection_at(model, point)
    fluid = _added_mass(model, point) if added_mass else None
    if as_json:
        document = result.to_dict()
        if fluid is not None:
            document["added_mass"] = fluid.to_dict()
        emit(document)
        return
    echo_summary(result)
    if fluid is not None:
        click.echo(fluid.summary())


def _added_mass(model: Any, point: Any) -> Any:
    """``connection --added-mass``: the fluid's mass matrix of ``model.body`` at ``point``."""
    from geomotion.mechanics.locomotor_fluid import locomotor_added_mass

    return locomotor_added_mass(model.body, point)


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
    return apply_options(options, func)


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
    """A gait from the ``displacement`` command's options (errors name the options)."""
    try:
        return _build_gait(
            gait_kind,
            center,
            amplitude,
            semi_axes,
            angle_deg,
            points,
            csv_path,
            mean,
            cos,
            sin,
            clockwise,
        )
    except InvalidParameterError as exc:
        options = _GAIT_OPTIONS.get(gait_kind, "")
        if options and not str(exc).startswith("--"):
            raise InvalidParameterError(f"{options}: {exc}") from None
        raise


#: the options that define each gait, named in its errors
_GAIT_OPTIONS = {
    "circle": "--center/--amplitude",
    "ellipse": "--center/--semi-axes/--angle-deg",
    "polygon": "--points",
    "fourier": "--mean/--cos/--sin",
    "csv": "--csv",
}


def _build_gait(
    gait_kind: str,
    center: str | None,
    amplitude: float | None,
    semi_axes: str | None,
    angle_deg: float,
    points: str | None,
    csv_path: str | None,
    mean: str | None,
    cos: str | None,
    sin: str | None,
    clockwise: bool,
) -> Any:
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
        parsed = [parse_required(part, what) for part in text.split(";") if part.strip()]
        if len({p.size for p in parsed}) != 1:
            raise InvalidParameterError(f"{what}: every row needs the same number of values")
        return np.array(parsed)

    if kind in ("circle", "ellipse"):
        c = parse_required(center, "--center")
        if kind == "circle":
            if amplitude is None:
                raise InvalidParameterError("--amplitude (the radius) is required for a circle")
            return CircleGait(c, amplitude, clockwise=clockwise)
        axes = parse_required(semi_axes, "--semi-axes")
        return EllipseGait(c, axes, np.deg2rad(angle_deg), clockwise=clockwise)
    if kind == "polygon":
        vertices = rows(points, "--points")
        return PolygonGait(vertices[::-1] if clockwise else vertices)
    if kind == "fourier":
        a0 = parse_required(mean, "--mean")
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


@click.command()
@_locomotion_options
@_gait_options
@click.option(
    "--waypoints",
    type=int,
    default=lib.COST_WAYPOINTS,
    show_default=True,
    help="waypoints (evenly spaced in time) for the gait costs",
)
@click.option(
    "--motion-cycles",
    "cycles",
    type=int,
    help="add the body frame's world poses over N cycles (JSON key motion)",
)
@click.option("--json", "as_json", is_flag=True, help="print JSON")
@friendly
def displacement(
    system: str,
    frame: str | None,
    params: tuple[str, ...],
    shape_range: str | None,
    waypoints: int,
    cycles: int | None,
    as_json: bool,
    **gait_options: Any,
) -> None:
    """Net displacement of one gait cycle: exact (SE(2) reconstruction) and Stokes (∬ D)."""
    import geomotion.locomotion as loc

    model = _model(system, params, frame, shape_range)
    gait = _gait(**gait_options)
    if waypoints < 3:
        raise InvalidParameterError(f"--waypoints must be at least 3, got {waypoints}")
    result = loc.displacement(model.connection, gait, waypoints=waypoints)
    motion = None if cycles is None else loc.body_motion(model, gait, cycles=cycles)
    if as_json:
        emit({**result.to_dict(), **({"motion": motion.pose_dict()} if motion else {})})
        return
    echo_summary(result)
    if motion is not None:
        click.echo(motion.summary())


@click.command()
@_locomotion_options
@_gait_options
@click.option(
    "--cost",
    type=click.Choice(["pathlength", "inertial"]),
    default="inertial",
    show_default=True,
    help="pathlength: constant metric speed; inertial: minimum ∫‖τ‖² at fixed period",
)
@click.option(
    "--period", type=float, default=lib.PACING_PERIOD, show_default=True, help="gait period T, s"
)
@click.option("--nodes", type=int, default=lib.PACING_NODES, show_default=True, help="pacing nodes")
@click.option(
    "--waypoints",
    type=int,
    default=lib.PACING_WAYPOINTS,
    show_default=True,
    help="waypoints evenly in time",
)
@click.option("--plot", type=FIGURE_FILE, help="write a figure")
@click.option("--json", "as_json", is_flag=True, help="print JSON")
@friendly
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

    model = _model(system, params, frame, shape_range)
    conn = model.connection
    gait = _gait(**gait_options)
    if gait.dim != conn.dim:
        raise InvalidParameterError(
            f"gait has {gait.dim} shape variables but {conn.name} has {conn.dim}"
        )
    result = pace_gait(
        conn, gait, cost=cost, period=period, nodes=nodes, waypoints=waypoints, name=conn.name
    )
    if plot:
        from geomotion.locomotion.fields import cartographic_chart, shape_field
        from geomotion.plots.locomotion import PACING_FIGURE_GRID, pacing_figure, shape_unit

        other = pace_gait(
            conn,
            gait,
            cost="pathlength" if cost == "inertial" else "inertial",
            period=period,
            waypoints=waypoints,
        )
        ccf = shape_field(model, "ccf", "x", grid=PACING_FIGURE_GRID)
        fig = pacing_figure(
            ccf,
            cartographic_chart(ccf),
            gait,
            [result, other],
            shape_unit=shape_unit(model.body),
        )
        save_figure(fig, plot)
    if as_json:
        emit(result.to_dict())
        return
    echo_summary(result)
    if plot:
        click.echo(f"figure written to {plot}")


def _initial_gait(text: str, shape_range: tuple[float, float], count: int) -> Any:
    """``circle:R`` (about the range's centre) or ``circle:R@C1,C2``; clockwise if R < 0."""
    from geomotion.locomotion.paced_gait import circle_start

    if not text.startswith("circle:"):
        raise InvalidParameterError(f"--initial must be circle:R or circle:R@C1,C2, got {text!r}")
    body = text[len("circle:") :]
    radius_text, at, centre_text = body.partition("@")
    radius_values = parse_required(radius_text, "--initial radius")
    if radius_values.size != 1:
        raise InvalidParameterError(f"--initial needs one radius R, got {radius_text!r}")
    centre = parse_required(centre_text, "--initial centre") if at else None
    if centre is not None and centre.size != 2:
        raise InvalidParameterError(f"--initial needs a centre C1,C2, got {centre_text!r}")
    try:
        return circle_start(radius_values[0], count, shape_range=shape_range, centre=centre)
    except InvalidParameterError as exc:
        raise InvalidParameterError(f"--initial {text}: {exc}") from None


@click.command()
@_locomotion_options
@click.option(
    "--objective",
    type=click.Choice(["displacement", "efficiency", "stokes"]),
    default="efficiency",
    show_default=True,
    help="exact |g| or |g|/cost, or the dissertation's Stokes estimate ∬D/cost "
    "(its optimum's exact displacement is reported beside it)",
)
@click.option("--direction", type=click.Choice(["x", "y", "theta"]), default="x", show_default=True)
@click.option(
    "--cost",
    type=click.Choice(["pathlength", "inertial"]),
    default="pathlength",
    show_default=True,
    help="pathlength: metric length; inertial: mean-effort C_ii = T^¾(∫‖τ‖²)^¼",
)
@click.option(
    "--waypoints",
    type=int,
    default=lib.GAIT_WAYPOINTS,
    show_default=True,
    help="waypoints N of the first solve (then doubled until --tol is met)",
)
@click.option(
    "--tol",
    type=float,
    default=lib.GAIT_TOL,
    show_default=True,
    help="stop doubling the waypoints when the objective changes by less than this (relative)",
)
@click.option(
    "--max-waypoints",
    type=int,
    help="most waypoints the refinement may use (default 32, at most 64; = --waypoints: no "
    "refinement)",
)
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
@click.option("--plot", type=FIGURE_FILE, help="write a figure")
@click.option("--json", "as_json", is_flag=True, help="print JSON")
@friendly
def gait(
    system: str,
    frame: str | None,
    params: tuple[str, ...],
    shape_range: str | None,
    objective: str,
    direction: str,
    cost: str,
    waypoints: int,
    tol: float,
    max_waypoints: int | None,
    initial: str,
    method: str,
    max_iterations: int | None,
    plot: str | None,
    as_json: bool,
) -> None:
    """Optimise a gait for maximum displacement or efficiency (§4.6) from the geometry.

    The body frame defaults to minimum-perturbation coordinates.
    """
    from geomotion.locomotion.gait_optimizer import GAIT_FRAME, optimize_gait

    if waypoints < 5:
        raise InvalidParameterError(f"--waypoints must be at least 5, got {waypoints}")
    check_optimizer_waypoints(waypoints, "--waypoints")
    model = _model(system, params, frame or GAIT_FRAME, shape_range)
    conn = model.connection
    start = _initial_gait(initial, conn.shape_range, waypoints)
    result = optimize_gait(
        conn,
        start,
        objective=objective,
        direction=direction,
        cost=cost,
        max_iterations=max_iterations,
        method=method,
        tol=tol,
        max_waypoints=max_waypoints,
    )
    if not result.success:
        raise SolverError(f"the gait optimiser did not converge: {result.status}")
    if plot:
        from geomotion.locomotion.fields import shape_field
        from geomotion.plots.locomotion import (
            GAIT_ELLIPSE_GRID,
            GAIT_FIGURE_GRID,
            gait_figure,
            shape_unit,
        )

        fig = gait_figure(
            shape_field(model, "ccf", result.direction, grid=GAIT_FIGURE_GRID),
            shape_field(model, "metric", "x", grid=GAIT_ELLIPSE_GRID),
            result,
            start,
            shape_unit=shape_unit(model.body),
        )
        save_figure(fig, plot)
    if as_json:
        emit(result.to_dict())
        return
    echo_summary(result)
    if plot:
        click.echo(f"figure written to {plot}")


@click.command()
@_locomotion_options
@click.option(
    "--kind",
    type=click.Choice(["connection", "ccf", "metric", "surface"]),
    default="ccf",
    show_default=True,
    help="connection row A^c (ξ = −A ṙ; --json holds +A^c and says so in its `sign` key, the "
    "figure's arrows are −A^c, the ṙ that give ξ_c > 0), constraint curvature, metric "
    "ellipses, or the metric as a surface in ℝ³ (fig. 4.12b)",
)
@click.option(
    "--component",
    type=click.Choice(["x", "y", "theta"]),
    default="x",
    show_default=True,
    help="body-velocity component (connection, ccf)",
)
@click.option(
    "--grid", type=int, default=lib.FIELD_GRID, show_default=True, help="points per shape axis"
)
@click.option("--plot", type=FIGURE_FILE, help="write a figure")
@click.option("--json", "as_json", is_flag=True, help="print JSON (the grid values)")
@friendly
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
    from geomotion.locomotion.fields import metric_surface_field, shape_field

    if grid < 2:
        raise InvalidParameterError(f"--grid must be at least 2, got {grid}")
    model = _model(system, params, frame, shape_range)
    span = _shape_box(shape_range)
    result: Any
    if kind == "surface":
        result = metric_surface_field(model, grid=grid, shape_range=span)
    else:
        result = shape_field(model, kind, component, grid=grid, shape_range=span)
    if plot:
        save_figure(_field_figure(model, result), plot)
        result = replace(result, plot=plot)
    if as_json:
        emit(result.to_dict())
        return
    echo_summary(result)
    if plot:
        click.echo(f"figure written to {plot}")


def _field_figure(model: Any, result: Any) -> Any:
    """The figure of a field or metric-surface result."""
    from geomotion.locomotion.fields import MetricSurfaceField

    if isinstance(result, MetricSurfaceField):
        from geomotion.plots.locomotion import metric_surface_figure, shape_unit

        title = f"{result.system}: {result.metric_name} metric as a surface in ℝ³ (fig. 4.12b)"
        return metric_surface_figure(
            result.surface,
            [],
            title,
            shape_labels=result.shape_labels,
            shape_unit=shape_unit(model.body),
        )
    from geomotion.plots.locomotion import shape_field_figure

    return shape_field_figure(model.body, result)
