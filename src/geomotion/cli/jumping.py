"""Jumping commands (ch. 6): ``jump`` and ``jump-sweep``."""

from __future__ import annotations

import math
from typing import Any

import click
import numpy as np

from geomotion.cli.common import (
    F,
    apply_options,
    emit,
    friendly,
    save_figure,
)
from geomotion.errors import GeomotionError, InvalidParameterError

__all__ = ["jump", "jump_sweep"]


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
    return apply_options(options, func)


@click.command()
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
@friendly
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

        save_figure(jump_figure(result), plot)
    if as_json:
        emit(data)
        return
    click.echo(
        f"{result.jump_type} jump: launch {result.launch_angle_deg:.2f}° "
        f"(aim {result.aim_angle_deg:.2f}°), take-off {result.takeoff_speed:.3f} m/s, "
        f"apex {result.apex_height:.3f} m, distance {result.distance:.3f} m"
    )
    click.echo(
        "  phases: " + ", ".join(f"{p.name} {p.duration * 1e3:.2f} ms" for p in result.phases)
    )


@click.command("jump-sweep")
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
@friendly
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

        save_figure(sweep_region_figure(rows, alpha, rho), plot)
    if as_json:
        emit({"front_leg_angle_deg": alpha.tolist(), "stiffness_ratio": rho.tolist(), "rows": rows})
        return
    types: dict[str, int] = {}
    for row in rows:
        types[str(row["jump_type"])] = types.get(str(row["jump_type"]), 0) + 1
    click.echo(f"{len(rows)} jumps: " + ", ".join(f"{k} {v}" for k, v in sorted(types.items())))
    if out_csv:
        click.echo(f"table written to {out_csv}")
