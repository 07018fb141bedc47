"""Empirical-model command (ch. 7): ``fit``."""

from __future__ import annotations

import click

from geomotion.cli.common import (
    emit,
    friendly,
    parse_shape_box,
    save_figure,
)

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
@click.option("--grid", type=int, default=15, show_default=True, help="fit grid points per axis")
@click.option("--range", "shape_range", help="fit box LO,HI (default: the samples' extent)")
@click.option(
    "--out", type=click.Path(dir_okay=False), help="save the fit (.npz or .json) for reuse"
)
@click.option("--plot", type=click.Path(dir_okay=False), help="write figs. 7.1–7.2")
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
    from geomotion.empirical import fit_from_csv, shipped_dataset

    if connection_data is None:
        connection_data = str(shipped_dataset("connection"))
        metric_data = metric_data or str(shipped_dataset("power"))
    bounds = parse_shape_box(shape_range)
    result = fit_from_csv(connection_data, metric_data, grid=grid, shape_range=bounds)
    saved = str(result.save(out)) if out else None
    if plot:
        from geomotion.plots.empirical import empirical_figure

        save_figure(empirical_figure(result), plot)
    if as_json:
        emit({**result.summary(), "saved": saved, "plot": plot})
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
