"""Jumping commands (ch. 6): ``jump`` and ``jump-sweep``.

Each command parses its options, calls the library (``jump``:
:meth:`~geomotion.jumping.Jumper.from_options` then :func:`~geomotion.jumping.jump_report`;
``jump-sweep``: :func:`~geomotion.jumping.run_jump_sweep`) and prints the result's ``to_dict()``
or ``summary()``. Every default is the library's.
"""

from __future__ import annotations

import sys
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
    save_figure,
)
from geomotion.errors import GeomotionError
from geomotion.jumping.model import (
    DEFAULT_KNEE_ANGLE,
    DEFAULT_MASS,
    DEFAULT_SEGMENT_LENGTH,
    DEFAULT_STIFFNESS_RATIO,
    OPTION_FRONT_LEG_ANGLE_DEG,
)
from geomotion.jumping.sweep import DEFAULT_ANGLE_RANGE, DEFAULT_STIFFNESS_RANGE
from geomotion.sweeps import DEFAULT_CONNECT_TIMEOUT

__all__ = ["jump", "jump_sweep"]


def _jumper_options(func: F) -> F:
    options = [
        click.option(
            "--front-leg-length", type=float, help="front leg length L3, m (default L1 + L2)"
        ),
        click.option(
            "--knee-angle",
            type=float,
            default=DEFAULT_KNEE_ANGLE,
            show_default=True,
            help="initial knee compression α2, RADIANS in (0, π)",
        ),
        click.option(
            "--mass", type=float, default=DEFAULT_MASS, show_default=True, help="body mass, kg"
        ),
        click.option(
            "--segment",
            type=float,
            default=DEFAULT_SEGMENT_LENGTH,
            show_default=True,
            help="rear-leg segment length L1 = L2, m",
        ),
    ]
    return apply_options(options, func)


@click.command()
@click.option(
    "--front-leg-angle",
    type=float,
    default=OPTION_FRONT_LEG_ANGLE_DEG,
    show_default=True,
    help="front-leg angle α1 from the spring's line of action, DEGREES",
)
@click.option(
    "--stiffness",
    type=float,
    default=DEFAULT_STIFFNESS_RATIO,
    show_default=True,
    help="non-dimensional stiffness ρ = k / (m g (L1 + L2)) (eq. 6.1)",
)
@_jumper_options
@click.option(
    "--no-front-leg", is_flag=True, help="the hypothetical unsupported jump (front leg removed)"
)
@click.option("--plot", type=FIGURE_FILE, help="write a figure")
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
    from geomotion.jumping import Jumper, jump_report

    jumper = Jumper.from_options(
        front_leg_angle_deg=front_leg_angle,
        stiffness_ratio=stiffness,
        front_leg_length=front_leg_length,
        knee_angle=knee_angle,
        mass=mass,
        segment_length=segment,
    )
    report = jump_report(jumper, front_leg=not no_front_leg)
    if not report.success:
        raise GeomotionError(f"the jump did not take off: {report.message}")
    if plot:
        from geomotion.plots.jumping import jump_figure

        save_figure(jump_figure(report.result), plot)
    if as_json:
        emit(report.to_dict())
    else:
        echo_summary(report)


@click.command("jump-sweep")
@click.option(
    "--front-leg-angle",
    "angles",
    default=DEFAULT_ANGLE_RANGE,
    show_default=True,
    help="α1 sweep START:STOP:N, DEGREES",
)
@click.option(
    "--stiffness",
    "stiffnesses",
    default=DEFAULT_STIFFNESS_RANGE,
    show_default=True,
    help="ρ sweep START:STOP:N (log-spaced when START > 0 and --log)",
)
@click.option("--log/--linear", default=True, show_default=True, help="log-spaced ρ")
@_jumper_options
@click.option("--scheduler", help="Dask scheduler address (tcp://host:8786); default: local pool")
@click.option(
    "--connect-timeout",
    type=float,
    default=DEFAULT_CONNECT_TIMEOUT,
    show_default=True,
    help="seconds to wait for the Dask scheduler",
)
@click.option("--workers", type=int, help="local worker processes (default: CPU count)")
@click.option("--serial", is_flag=True, help="run in this process (no pool)")
@click.option(
    "--out",
    "out_csv",
    type=OutputFile(),
    help="tidy CSV table, kept as points finish; re-running with it resumes",
)
@click.option("--plot", type=FIGURE_FILE, help="write a region map")
@click.option(
    "--no-progress", is_flag=True, help="hide the progress bar (shown only on a terminal)"
)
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
    """Sweep α1 × ρ: jump type and launch angle of the vault and the hypothetical jump.

    With --out every finished point is kept as it completes: Ctrl-C, SIGTERM or a failure
    leaves the rows done, and the same command resumes from them.
    """
    from geomotion.jumping import run_jump_sweep
    from geomotion.sweeps import SweepInterrupted, parse_range

    if serial and scheduler is not None:
        raise GeomotionError("give --serial or --scheduler, not both")
    if workers is not None and (serial or scheduler is not None):
        raise GeomotionError("--workers sizes the local pool: not with --serial or --scheduler")
    executor: Any = "serial" if serial else ("process" if scheduler is None else scheduler)
    if scheduler is not None:  # a lost scheduler is one error line, not Dask's log tracebacks
        from geomotion.sweep_executors import silence_dask_logs

        silence_dask_logs()

    def resuming(done: int, total: int) -> None:
        click.echo(f"resuming: {done} of {total} done in {out_csv}", err=True)

    try:
        result = run_jump_sweep(
            parse_range(angles, "--front-leg-angle"),
            parse_range(stiffnesses, "--stiffness", log=log),
            front_leg_length=front_leg_length,
            knee_angle=knee_angle,
            mass=mass,
            segment_length=segment,
            executor=executor,
            workers=workers,
            out=out_csv,
            progress=not no_progress and sys.stderr.isatty(),
            connect_timeout=connect_timeout,
            on_resume=resuming,
        )
    except SweepInterrupted as exc:
        click.echo(f"error: {exc}", err=True)
        sys.exit(130)
    if plot:
        from geomotion.plots.jumping import sweep_region_figure

        save_figure(sweep_region_figure(result), plot)
    if as_json:
        emit(result.to_dict())
    else:
        echo_summary(result)
