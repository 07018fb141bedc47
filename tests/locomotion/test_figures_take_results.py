"""The chapter's figures draw given results and solve, optimise or integrate nothing."""

import json

import pytest
from click.testing import CliRunner
from matplotlib.figure import Figure

import geomotion.empirical.cartographic as cartographic
import geomotion.locomotion.build as build
import geomotion.locomotion.gait_optimizer as gait_optimizer
import geomotion.locomotion.pacing as pacing
from geomotion.cli import main
from geomotion.empirical import fit_dataset
from geomotion.empirical.fitted import fit_figure_data
from geomotion.errors import InvalidParameterError
from geomotion.locomotion import (
    CircleGait,
    LocalConnection,
    PacedGait,
    cartographic_chart,
    locomotion_model,
    optimize_gait,
    pace_gait,
    shape_field,
)
from geomotion.plots.empirical import empirical_figure
from geomotion.plots.locomotion import (
    GAIT_ELLIPSE_GRID,
    gait_figure,
    locomotor_field_figure,
    pacing_figure,
)


def _refuse(*args, **kwargs):
    raise AssertionError("a figure tried to compute")


@pytest.fixture(scope="module")
def swimmer():
    return locomotion_model("low-re-swimmer")


def test_pacing_figure_draws_the_given_pacings(swimmer, monkeypatch):
    gait = CircleGait([0.0, 0.0], 1.0, clockwise=True)
    both = [pace_gait(swimmer.connection, gait, cost=c) for c in ("inertial", "pathlength")]
    ccf = shape_field(swimmer, "ccf", "x", grid=21)
    chart = cartographic_chart(ccf)
    monkeypatch.setattr(pacing, "pace_gait", _refuse)
    monkeypatch.setattr(cartographic, "cartographic_map", _refuse)
    monkeypatch.setattr(LocalConnection, "values", _refuse)
    fig = Figure()
    assert pacing_figure(ccf, chart, gait, both, fig=fig) is fig
    assert len(fig.axes) >= 4 and "pacing a fixed circle gait" in fig.get_suptitle()
    with pytest.raises(InvalidParameterError, match="one inertial and one pathlength"):
        pacing_figure(ccf, chart, gait, both[:1])


def test_gait_figure_draws_the_given_gaits(swimmer, monkeypatch):
    start = PacedGait.from_gait(CircleGait([0.0, 0.0], 1.0, clockwise=True), 8)
    result = optimize_gait(swimmer.connection, start, max_iterations=20)
    curvature = shape_field(swimmer, "ccf", "x", grid=15)
    metric = shape_field(swimmer, "metric", "x", grid=GAIT_ELLIPSE_GRID)
    monkeypatch.setattr(gait_optimizer, "optimize_gait", _refuse)
    monkeypatch.setattr(LocalConnection, "values", _refuse)
    fig = Figure()
    assert gait_figure(curvature, metric, result, start, fig=fig) is fig
    assert fig.axes[0].get_xlim() == swimmer.connection.shape_range
    assert "low-re-swimmer" in fig.get_suptitle()


def test_locomotor_field_figure_draws_a_metric_field(swimmer, monkeypatch):
    field = shape_field(swimmer, "metric", "x", grid=11, lattice=3)
    monkeypatch.setattr(LocalConnection, "values", _refuse)
    fig = locomotor_field_figure(swimmer.body, field)
    titles = [ax.get_title(loc="left") for ax in fig.axes if ax.get_title(loc="left")]
    assert [t[:3] for t in titles] == ["(a)", "(b)", "(c)", "(d)"]


def test_empirical_figure_draws_computed_fit_data(monkeypatch):
    run = fit_dataset(grid=9)
    data = fit_figure_data(run.fit)
    assert data.field.frame == "minimum-perturbation" and data.success
    json.dumps(data.to_dict(), allow_nan=False)
    monkeypatch.setattr(cartographic, "cartographic_map", _refuse)
    monkeypatch.setattr(build, "minimum_perturbation_connection", _refuse)
    fig = Figure()
    assert empirical_figure(data, fig=fig) is fig
    assert "SYNTHETIC" in fig.get_suptitle()


def test_fit_run_is_the_cli_document_and_text(tmp_path):
    out = tmp_path / "fit.json"
    run = fit_dataset(grid=9, out=out)
    assert run.success and run.saved == str(out)
    data = run.to_dict()
    assert list(data)[-2:] == ["saved", "plot"]
    cli = CliRunner().invoke(main, ["fit", "--grid", "9", "--out", str(out), "--json"])
    assert cli.exit_code == 0 and json.loads(cli.output) == data
    text = CliRunner().invoke(main, ["fit", "--grid", "9", "--out", str(out)])
    assert text.output == run.summary() + "\n"
    assert "(SYNTHETIC data)" in run.summary()
