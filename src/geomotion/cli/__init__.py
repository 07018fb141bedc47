"""The ``geomotion`` command: every capability from the shell, each with ``--json``.

One module per chapter registers its commands on :func:`main`; :mod:`geomotion.cli.common`
holds the shared parsers and output. The commands parse, call one library function and print its
result (``to_dict()`` with ``--json``). Errors of the library
(:class:`~geomotion.errors.GeomotionError`) are printed on one line and the command exits with
status 2, as click does for usage errors.
"""

from __future__ import annotations

import os
import sys
from pathlib import Path

import click

from geomotion.cli.common import OutputFolder, echo_summary, emit, friendly
from geomotion.cli.errors import CommandGroup

__all__ = ["COMMANDS", "main"]

#: the chapters' commands: module, attribute and the first line of its help. A command's module
#: (and the library it needs) is imported only when that command runs, so ``geomotion --help``
#: and every command load no other chapter; ``tests/cli`` keep each summary equal to the
#: command's own first line.
COMMANDS: dict[str, tuple[str, str, str]] = {
    "bounce": (
        "geomotion.cli.impact",
        "bounce",
        "Post-bounce state of a tethered puck (ch. 5). Angles are typed in degrees.",
    ),
    "bounce-sweep": (
        "geomotion.cli.impact",
        "bounce_sweep",
        "Impulse-model bounces over a range of offset angle, tether angle or inertia ratio.",
    ),
    "connection": (
        "geomotion.cli.locomotion",
        "connection",
        "Local connection A (ξ = −A ṙ), reduced metric and constraint curvature at one shape.",
    ),
    "costs": (
        "geomotion.cli.fixed_base",
        "costs",
        "Costs (∫‖τ‖², IC_τ, IC_F, path length, ∫‖q̈‖²) of a sampled trajectory of SYSTEM.",
    ),
    "displacement": (
        "geomotion.cli.locomotion",
        "displacement",
        "Net displacement of one gait cycle: exact (SE(2) reconstruction) and Stokes (∬ D).",
    ),
    "ellipses": (
        "geomotion.cli.fixed_base",
        "ellipses",
        "Ellipse (Tissot) field of SYSTEM's metric or everted metric over a grid.",
    ),
    "field": (
        "geomotion.cli.locomotion",
        "field",
        "A field over shape space: connection, constraint curvature (CCF) or metric.",
    ),
    "fit": (
        "geomotion.cli.empirical",
        "fit",
        "Fit a local connection and a power metric to measured test motions (ch. 7).",
    ),
    "gait": (
        "geomotion.cli.locomotion",
        "gait",
        "Optimise a gait for maximum displacement or efficiency (§4.6) from the geometry.",
    ),
    "geodesic": (
        "geomotion.cli.fixed_base",
        "geodesic",
        "Geodesic of SYSTEM's mass matrix: between two configurations, or from a velocity.",
    ),
    "jump": (
        "geomotion.cli.jumping",
        "jump",
        "Simulate one jump of the spider model (ch. 6): vault, unsupported phase, flight.",
    ),
    "jump-sweep": (
        "geomotion.cli.jumping",
        "jump_sweep",
        "Sweep α1 × ρ: jump type and launch angle of the vault and the hypothetical jump.",
    ),
    "pacing": (
        "geomotion.cli.locomotion",
        "pacing",
        "Pace a fixed gait curve (fig. 4.11): only the timing along it is optimised.",
    ),
    "plan": (
        "geomotion.cli.fixed_base",
        "plan_command",
        "Optimal start–stop or via-point trajectory of SYSTEM (catalogue name or TOML file).",
    ),
    "racetrack": (
        "geomotion.cli.fixed_base",
        "racetrack",
        "Pacing a point mass around a racetrack (fig. 2.1) for each cost.",
    ),
    "studio": (
        "geomotion.cli.studio",
        "studio",
        "Design gaits and plans in the browser (a locomotion tab and a fixed-base tab).",
    ),
    "track": (
        "geomotion.cli.fixed_base",
        "track",
        "Plan a trajectory, then simulate PD tracking of it without feed-forward (§3.4.3).",
    ),
}


@click.group(
    cls=CommandGroup,
    lazy_commands=COMMANDS,
    context_settings={"help_option_names": ["-h", "--help"]},
)
@click.version_option(package_name="geomotion")
@click.option(
    "--verbose",
    is_flag=True,
    help="show the solvers' own output (IPOPT, CasADi) on stderr; also GEOMOTION_SOLVER_LOG=1",
)
def main(verbose: bool) -> None:
    """Geometric motion planning of inertial robots."""
    from geomotion.blas import limit_blas_threads

    limit_blas_threads()  # one BLAS thread unless GEOMOTION_BLAS_THREADS says otherwise
    if verbose:
        from geomotion.native_output import SOLVER_LOG_VARIABLE

        os.environ[SOLVER_LOG_VARIABLE] = "1"


@main.command()
@click.argument("file", required=False)
@click.option("--json", "as_json", is_flag=True, help="print JSON")
@friendly
def systems(file: str | None, as_json: bool) -> None:
    """List the catalogue of systems with their parameters, or the --param names of a TOML FILE."""
    from geomotion.systems import list_systems

    if file is not None:
        from geomotion.systems.overrides import toml_parameters

        names = toml_parameters(file)
        if as_json:
            emit({"file": file, "parameters": names})
            return
        click.echo(f"{file}: --param NAME=VALUE for")
        for name, value in names.items():
            click.echo(f"  {name} = {'(default)' if value is None else f'{value:g}'}")
        return
    listing = list_systems()
    if as_json:
        emit(listing.to_dict())
        return
    echo_summary(listing)


@main.command()
@click.option(
    "--out",
    type=OutputFolder(),
    default="report",
    show_default=True,
    help="output folder (index.html, figures, report.json)",
)
@click.option("--quick", is_flag=True, help="fewer knots and sweeps (a smoke test)")
@click.option(
    "--vector",
    type=click.Choice(["pdf", "svg"]),
    multiple=True,
    help="also write each figure as PDF or SVG beside its PNG (repeat for both)",
)
@click.option("--no-progress", is_flag=True, help="hide the progress bar")
@click.option("--json", "as_json", is_flag=True, help="print the report's numbers as JSON")
@friendly
def report(
    out: str, quick: bool, vector: tuple[str, ...], no_progress: bool, as_json: bool
) -> None:
    """Run the dissertation's studies and write a self-contained HTML report."""
    from geomotion.report import build_report

    try:
        path, numbers = build_report(
            Path(out), quick=quick, progress=not no_progress, vector=tuple(vector)
        )
    except KeyboardInterrupt as exc:  # the finished studies are written; say where
        click.echo(f"error: {exc or 'interrupted'}; the finished ones are in {out}", err=True)
        sys.exit(130)
    if as_json:
        emit({"index": str(path), "sections": numbers})
        return
    click.echo(f"report written to {path}")


if __name__ == "__main__":  # pragma: no cover
    main()
