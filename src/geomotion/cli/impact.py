"""Impact commands (ch. 5): ``bounce`` and ``bounce-sweep``."""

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
from geomotion.errors import InvalidParameterError

__all__ = ["bounce", "bounce_sweep"]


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
    return apply_options(options, func)


@click.command()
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
@friendly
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

        save_figure(bounce_figure(result), plot)
    if as_json:
        emit(data)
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


@click.command("bounce-sweep")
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
@friendly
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

        save_figure(sweep_figure(sweep, vary), plot)
    data = {"vary": vary, "values": grid.tolist(), **sweep.to_dict()}
    if as_json:
        emit(data)
        return
    click.echo(
        f"{points} bounces over {vary} {start:g}…{stop:g}: deflection "
        f"{np.min(sweep.deflection_deg):.4g}–{np.max(sweep.deflection_deg):.4g}°, speed ratio "
        f"{np.min(sweep.speed_ratio):.4g}–{np.max(sweep.speed_ratio):.4g}"
    )
