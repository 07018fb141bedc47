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

from geomotion.cli import empirical, fixed_base, impact, jumping, locomotion, studio
from geomotion.cli.common import OutputFolder, echo_summary, emit, friendly
from geomotion.cli.errors import CommandGroup

__all__ = ["main"]


@click.group(cls=CommandGroup, context_settings={"help_option_names": ["-h", "--help"]})
@click.version_option(package_name="geomotion")
@click.option(
    "--verbose",
    is_flag=True,
    help="show the solvers' own output (IPOPT, CasADi) on stderr; also GEOMOTION_SOLVER_LOG=1",
)
def main(verbose: bool) -> None:
    """Geometric motion planning of inertial robots."""
    if verbose:
        from geomotion.native_output import SOLVER_LOG_VARIABLE

        os.environ[SOLVER_LOG_VARIABLE] = "1"


@main.command()
@click.argument("file", required=False)
@click.option("--json", "as_json", is_flag=True, help="print JSON")
@friendly
def systems(file: str | None, as_json: bool) -> None:
    """List the catalogue of systems with their parameters, or the --param names of a TOML FILE.

    Examples: ``geomotion systems``; ``geomotion systems my_chain.toml --json``.
    """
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
@click.option("--no-progress", is_flag=True, help="hide the progress bar")
@click.option("--json", "as_json", is_flag=True, help="print the report's numbers as JSON")
@friendly
def report(out: str, quick: bool, no_progress: bool, as_json: bool) -> None:
    """Run the dissertation's studies and write a self-contained HTML report."""
    from geomotion.report import build_report

    try:
        path, numbers = build_report(Path(out), quick=quick, progress=not no_progress)
    except KeyboardInterrupt as exc:  # the finished studies are written; say where
        click.echo(f"error: {exc or 'interrupted'}; the finished ones are in {out}", err=True)
        sys.exit(130)
    if as_json:
        emit({"index": str(path), "sections": numbers})
        return
    click.echo(f"report written to {path}")


main.add_command(fixed_base.plan_command)
main.add_command(fixed_base.geodesic)
main.add_command(fixed_base.costs)
main.add_command(fixed_base.ellipses)
main.add_command(fixed_base.racetrack)
main.add_command(fixed_base.track)
main.add_command(impact.bounce)
main.add_command(impact.bounce_sweep)
main.add_command(jumping.jump)
main.add_command(jumping.jump_sweep)
main.add_command(studio.studio)
main.add_command(locomotion.connection)
main.add_command(locomotion.displacement)
main.add_command(locomotion.pacing)
main.add_command(locomotion.gait)
main.add_command(locomotion.field)
main.add_command(empirical.fit)


if __name__ == "__main__":  # pragma: no cover
    main()
