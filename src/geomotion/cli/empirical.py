"""Empirical-model command (ch. 7): ``fit``."""

from __future__ import annotations

from dataclasses import replace

import click

from geomotion.cli.common import (
    FIGURE_FILE,
    OutputFile,
    echo_summary,
    emit,
    friendly,
    parse_shape_box,
    save_figure,
)
from geomotion.empirical.fitted import FIT_GRID
from geomotion.errors import GeomotionError
from geomotion.locomotion.models import FIT_SUFFIXES

#: ``--out`` of ``fit``: a NumPy archive or a JSON file
FIT_FILE = OutputFile(suffixes=FIT_SUFFIXES)

__all__ = ["fit"]


@click.command()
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
@click.option(
    "--grid", type=int, default=FIT_GRID, show_default=True, help="fit grid points per axis"
)
@click.option("--range", "shape_range", help="fit box LO,HI (default: the samples' extent)")
@click.option("--out", type=FIT_FILE, help="save the fit (.npz or .json) for reuse")
@click.option("--plot", type=FIGURE_FILE, help="write figs. 7.1–7.2")
@click.option("--json", "as_json", is_flag=True, help="print JSON (the fit's summary)")
@friendly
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
    from geomotion.empirical.fitted import fit_dataset

    bounds = parse_shape_box(shape_range)
    if bounds is not None and not bounds[0] < bounds[1]:
        raise GeomotionError(f"--range needs LO < HI, got {shape_range!r}")
    run = fit_dataset(connection_data, metric_data, grid=grid, shape_range=bounds, out=out)
    failures = [f"--out {out}: {run.save_error}"] if run.save_error else []
    if plot:
        from geomotion.empirical.fitted import fit_figure_data
        from geomotion.plots.empirical import empirical_figure

        try:
            save_figure(empirical_figure(fit_figure_data(run.fit)), plot)
            run = replace(run, plot=plot)
        except OSError as exc:  # the fit is still reported below
            failures.append(f"--plot {plot}: {exc.strerror or exc}")
    if as_json:
        emit(run.to_dict())
    else:
        echo_summary(run)
        if run.plot:
            click.echo(f"figure written to {plot}")
    if failures:
        raise GeomotionError(f"the fit was computed but not written: {'; '.join(failures)}")
