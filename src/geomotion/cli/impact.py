"""Impact commands (ch. 5): ``bounce`` and ``bounce-sweep``.

Each command parses its options, calls one library function
(:func:`geomotion.impact.tether_bounce`, :func:`geomotion.impact.bounce_scan`) and prints the
result's ``to_dict()`` (``--json``) or ``summary()``; the defaults shown are the library's.
"""

from __future__ import annotations

import math
from collections.abc import Callable

import click

from geomotion.cli.common import (
    FIGURE_FILE,
    F,
    apply_options,
    echo_summary,
    emit,
    friendly,
    save_figure,
)
from geomotion.impact import commands as lib
from geomotion.impact.puck import (
    DEFAULT_PUCK_MASS,
    DEFAULT_PUCK_RADIUS,
    DEFAULT_TETHER_LENGTH,
    PUCK_SHAPES,
)

__all__ = ["bounce", "bounce_sweep"]


_NUMBERS = (
    (
        "--radius",
        DEFAULT_PUCK_RADIUS,
        "puck radius R, m (default implied by the worked example, §5.6)",
    ),
    ("--mass", DEFAULT_PUCK_MASS, "puck mass, kg"),
    ("--speed", lib.DEFAULT_SPEED, "pre-impact speed, m/s"),
    ("--spin", lib.DEFAULT_SPIN, "pre-impact spin, rad/s (counter-clockwise)"),
    ("--restitution", lib.DEFAULT_RESTITUTION, "coefficient of restitution e in [0, 1]"),
)
"""The puck and pre-impact options with a library default: (name, default, help)."""


def _output(result: lib.TetherBounce | lib.BounceScan, plot: str | None, as_json: bool) -> None:
    """Draw ``result`` if asked (its figure of :mod:`geomotion.plots.impact`), then print it."""
    if plot:
        from geomotion.plots.impact import bounce_figure, sweep_figure

        if isinstance(result, lib.BounceScan):
            save_figure(sweep_figure(result), plot)
        else:
            save_figure(bounce_figure(result), plot)
    if as_json:
        emit(result.to_dict())
    else:
        echo_summary(result)


def _number(name: str, default: float, text: str) -> Callable[[F], F]:
    return click.option(name, type=float, default=default, show_default=True, help=text)


def _puck_options(func: F) -> F:
    numbers = {name: _number(name, default, text) for name, default, text in _NUMBERS}
    options = [
        click.option(
            "--shape",
            type=click.Choice(list(PUCK_SHAPES)),
            help="disk (I = ½mR², default) or ring (I = mR²)",
        ),
        click.option("--inertia-ratio", type=float, help="any I/(mR²) > 0 instead of --shape"),
        numbers["--radius"],
        numbers["--mass"],
        click.option(
            "--centre", is_flag=True, help="tether at the centre of mass instead of the rim"
        ),
        numbers["--speed"],
        numbers["--spin"],
        numbers["--restitution"],
    ]
    return apply_options(options, func)


@click.command()
@click.option(
    "--tether-angle",
    type=float,
    default=math.degrees(lib.DEFAULT_TETHER_ANGLE),
    show_default=True,
    help="direction of the pre-impact velocity from the tether line, DEGREES "
    "(45: the dissertation's 45° tether; 0: inline tether)",
)
@click.option(
    "--offset",
    type=float,
    default=math.degrees(lib.DEFAULT_OFFSET_ANGLE),
    show_default=True,
    help="offset angle α of the attachment–centre line from the tether, DEGREES",
)
@_puck_options
@click.option(
    "--model",
    type=click.Choice(list(lib.MODELS)),
    default="impulse",
    show_default=True,
    help="instantaneous impulse, or the full spring-tether dynamics",
)
@click.option(
    "--stiffness-ratio",
    type=float,
    default=lib.DEFAULT_TETHER_STIFFNESS_RATIO,
    show_default=True,
    help="spring model: ρ = √(k/m)·L/v_θ (eq. 5.9; v = speed for an inline tether)",
)
@click.option(
    "--length",
    type=float,
    default=DEFAULT_TETHER_LENGTH,
    show_default=True,
    help="spring model: tether length L, m",
)
@click.option("--plot", type=FIGURE_FILE, help="write a figure")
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
    model: lib.Model,
    stiffness_ratio: float,
    length: float,
    plot: str | None,
    as_json: bool,
) -> None:
    """Post-bounce state of a tethered puck (ch. 5). Angles are typed in degrees."""
    from geomotion.impact import make_puck

    _degrees_in_range(tether_angle, "--tether-angle")
    _degrees_in_range(offset, "--offset")
    puck = make_puck(shape, inertia_ratio, radius=radius, mass=mass, at_center=centre)
    result = lib.tether_bounce(
        puck,
        math.radians(tether_angle),
        math.radians(offset),
        speed=speed,
        spin=spin,
        restitution_coefficient=restitution,
        model=model,
        stiffness_ratio=stiffness_ratio,
        length=length,
    )
    _output(result, plot, as_json)


def _degrees_in_range(value: float, option: str) -> None:
    """Refuse an angle beyond a thousand turns (its sine would mean nothing), in degrees."""
    from geomotion.errors import InvalidParameterError
    from geomotion.impact._validation import ANGLE_LIMIT

    limit = math.degrees(ANGLE_LIMIT)
    if not abs(value) <= limit:
        raise InvalidParameterError(
            f"{option} must be within ±{limit:g} degrees (a thousand turns), got {value:g}"
        )


@click.command("bounce-sweep")
@click.option(
    "--vary",
    type=click.Choice(list(lib.SWEEP_SPANS)),
    required=True,
    help="the swept quantity",
)
@click.option("--start", "lo", type=float, help="sweep start (degrees for angles)")
@click.option("--stop", "hi", type=float, help="sweep end (degrees for angles)")
@click.option(
    "--points", type=int, default=lib.DEFAULT_SWEEP_POINTS, show_default=True, help="sweep points"
)
@click.option(
    "--tether-angle",
    type=float,
    default=math.degrees(lib.DEFAULT_TETHER_ANGLE),
    show_default=True,
    help="fixed tether angle when not swept, DEGREES",
)
@click.option(
    "--offset",
    type=float,
    default=math.degrees(lib.DEFAULT_OFFSET_ANGLE),
    show_default=True,
    help="fixed offset angle when not swept, DEGREES",
)
@_puck_options
@click.option("--plot", type=FIGURE_FILE, help="write a figure")
@click.option("--json", "as_json", is_flag=True, help="print JSON")
@friendly
def bounce_sweep(
    vary: lib.Varied,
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
    from geomotion.impact import make_puck

    puck = make_puck(shape, inertia_ratio, radius=radius, mass=mass, at_center=centre)
    scan = lib.bounce_scan(
        vary,
        puck,
        start=lo,
        stop=hi,
        points=points,
        tether_angle=math.radians(tether_angle),
        offset_angle=math.radians(offset),
        speed=speed,
        spin=spin,
        restitution_coefficient=restitution,
    )
    _output(scan, plot, as_json)
