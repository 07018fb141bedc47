"""Locomotion commands (ch. 4, app. A): connection, displacement, field, gait, pacing."""

from __future__ import annotations

import sys
from collections.abc import Sequence
from pathlib import Path
from typing import Any

import click
import numpy as np

from geomotion.cli.common import (
    F,
    apply_options,
    emit,
    friendly,
    parse_locomotor_params,
    parse_required,
    parse_shape_box,
    save_figure,
)
from geomotion.errors import InvalidParameterError, SolverError

__all__ = ["connection", "displacement", "pacing", "gait", "field"]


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
    bounds = parse_shape_box(shape_range)
    if system.endswith((".npz", ".json")):
        return _fitted_connection(system, params, frame, bounds, grid)
    locomotor = get_locomotor(system, parse_locomotor_params(params), None if derived else frame)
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
    return apply_options(options, func)


def _ccf_dict(values: Any) -> dict[str, Any]:
    from geomotion.locomotion import constraint_curvature, shape_pairs

    ccf = constraint_curvature(values)
    n = values.connection.shape[-1]
    if n == 2:
        return {c: float(ccf[k, 0]) for k, c in enumerate(("x", "y", "theta"))}
    out: dict[str, Any] = {c: ccf[k].tolist() for k, c in enumerate(("x", "y", "theta"))}
    out["pairs"] = [list(p) for p in shape_pairs(n)]
    return out


@click.command()
@_locomotion_options
@click.option("--shape", required=True, help="shape A1,A2,… (rad; serpenoids: rad/m)")
@click.option("--json", "as_json", is_flag=True, help="print JSON")
@friendly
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
    point = parse_required(shape, "--shape")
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
        emit(data)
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
    default=64,
    show_default=True,
    help="waypoints (evenly spaced in time) for the gait costs",
)
@click.option("--json", "as_json", is_flag=True, help="print JSON")
@friendly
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
        emit(result.to_dict())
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
@click.option("--period", type=float, default=1.0, show_default=True, help="gait period T, s")
@click.option("--nodes", type=int, default=128, show_default=True, help="pacing nodes")
@click.option(
    "--waypoints", type=int, default=64, show_default=True, help="waypoints evenly in time"
)
@click.option("--plot", type=click.Path(dir_okay=False), help="write a figure")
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

        save_figure(pacing_figure(locomotor, conn, gait, result), plot)
    if as_json:
        emit(result.to_dict())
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
    radius = parse_required(radius_text, "--initial radius")[0]
    centre = (
        parse_required(centre_text, "--initial centre")
        if centre_text
        else np.full(2, 0.5 * (shape_range[0] + shape_range[1]))
    )
    gait = CircleGait(centre, abs(radius), clockwise=radius < 0)
    return PacedGait.from_gait(gait, count)


@click.command()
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

        save_figure(gait_figure(conn, result, start, shape_unit=shape_unit(locomotor)), plot)
    if as_json:
        emit(result.to_dict())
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


@click.command()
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
    from geomotion.locomotion import constraint_curvature, shape_grid

    if grid < 2:
        raise InvalidParameterError(f"--grid must be at least 2, got {grid}")
    locomotor, conn = _connection(system, params, frame, shape_range)
    span = parse_shape_box(shape_range) or conn.shape_range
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
        save_figure(fig, plot)
    if as_json:
        emit(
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
        save_figure(fig, plot)
    if as_json:
        emit(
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
