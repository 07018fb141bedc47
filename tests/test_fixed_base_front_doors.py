"""The fixed-base front doors satisfy the result protocol; the figures draw results, not solve."""

from __future__ import annotations

import json

import matplotlib.pyplot as plt
import numpy as np
import pytest
from click.testing import CliRunner

import geomotion.planning.optimal as optimal
from geomotion.cli import main
from geomotion.costs import sampled_trajectory_costs, trajectory_costs
from geomotion.errors import InvalidParameterError
from geomotion.planning import (
    compare_racetrack_costs,
    ellipse_grid,
    geodesic,
    plan,
    plan_and_track,
    plan_ellipses,
    plan_with_baseline,
)
from geomotion.planning.track import Racetrack
from geomotion.plots.fixed_base.ellipses import plot_ellipse_grid
from geomotion.plots.fixed_base.plan import plot_plan
from geomotion.plots.fixed_base.racetrack import plot_racetrack
from geomotion.results import Result
from geomotion.systems import get_system

LEG = dict(start=[0.14, -0.24], goal=[-0.14, -0.24], duration=0.42, knots=30)


def _json_round_trip(data: dict) -> dict:
    return json.loads(json.dumps(data, allow_nan=False))


@pytest.fixture(scope="module")
def leg_plan():
    return plan(get_system("minitaur"), **LEG)


def test_plan_result_protocol_and_cli_text(leg_plan) -> None:
    assert isinstance(leg_plan, Result)
    assert _json_round_trip(leg_plan.to_dict())["system"] == "minitaur"
    assert leg_plan.summary().startswith("minitaur: torque plan, T = 0.42 s, 30 knots")
    out = CliRunner().invoke(
        main,
        ["plan", "minitaur", "--start", "0.14,-0.24", "--goal", "-0.14,-0.24"]
        + ["--duration", "0.42", "--knots", "30"],
    )
    assert out.exit_code == 0
    # the CLI prints the summary (timings aside)
    assert out.output.splitlines()[1:] == leg_plan.summary().splitlines()[1:]
    scalars = leg_plan.scalars()
    assert not any(isinstance(v, list) for v in scalars.values())


def test_plan_with_baseline_block() -> None:
    result = plan_with_baseline(get_system("minitaur"), **LEG)
    assert isinstance(result, Result)
    data = _json_round_trip(result.to_dict())
    assert list(data)[-1] == "baseline"
    assert data["baseline"]["ratio"] == pytest.approx(
        result.plan.costs.ic_tau / result.baseline.torque_squared
    )
    assert result.summary().splitlines()[-1].startswith("  baseline ∫‖τ‖²")
    with pytest.raises(InvalidParameterError, match="without via points"):
        plan_with_baseline(get_system("prismatic-leg"), start=[1, 0], via=[[0, 1]], goal=[-1, 0])


def test_geodesic_result() -> None:
    result = geodesic(get_system("sphere"), [-1.2, 0.5], goal_q=[1.2, 0.5])
    assert isinstance(result, Result) and result.success
    data = _json_round_trip(result.to_dict())
    assert list(data)[:2] == ["system", "t"] and list(data)[-1] == "energy_drift"
    assert result.energy_drift < 1e-6
    assert result.summary().startswith("sphere: geodesic length 1.9156466,")
    with pytest.raises(InvalidParameterError):
        geodesic(get_system("sphere"), [0, 0])


def test_sampled_costs_agree_with_trajectory_costs(leg_plan) -> None:
    leg = get_system("minitaur")
    t = np.linspace(0.0, leg_plan.duration, 41)
    q = leg_plan.trajectory.evaluate(t)[0]
    result = sampled_trajectory_costs(leg, np.column_stack([t, q]), at_rest_ends=True)
    assert isinstance(result, Result)
    data = _json_round_trip(result.to_dict())
    assert list(data)[:2] == ["system", "duration"]
    assert data["torque_squared"] == pytest.approx(leg_plan.costs.torque_squared, rel=0.05)
    assert isinstance(trajectory_costs(leg, leg_plan.trajectory), Result)
    with pytest.raises(InvalidParameterError, match="3 columns"):
        sampled_trajectory_costs(leg, np.zeros((10, 2)))


def test_ellipse_grid_result_and_figure(monkeypatch) -> None:
    result = ellipse_grid(get_system("minitaur"), kind="everted", space="task")
    assert isinstance(result, Result)
    data = _json_round_trip(result.to_dict())
    assert list(data) == ["system", "kind", "space", "centers", "semi_major", "semi_minor", "angle"]
    assert "everted ellipses in task space" in result.summary()
    monkeypatch.setattr(optimal, "_optimal_plan", _no_solving)
    fig, ax = plt.subplots()
    assert plot_ellipse_grid(result, ax=ax) is ax
    assert ax.collections
    plt.close(fig)


def _no_solving(*args, **kwargs):
    raise AssertionError("a figure solved an optimisation")


def test_plan_figure_draws_the_result(leg_plan, monkeypatch) -> None:
    grid = plan_ellipses(leg_plan)
    assert grid is not None and grid.space == "task"
    monkeypatch.setattr(optimal, "_optimal_plan", _no_solving)
    fig = plt.figure()
    assert plot_plan(leg_plan, grid, fig=fig) is fig
    assert len(fig.axes) == 2 and fig.axes[0].collections
    plt.close(fig)


def test_racetrack_comparison_and_figure() -> None:
    result = compare_racetrack_costs(Racetrack(1.0, 10.0), 10.0, nodes=60)
    assert isinstance(result, Result) and result.success
    data = _json_round_trip(result.to_dict())
    assert list(data) == ["radius", "straight_length", "lap_time", "results"]
    assert [r["cost"] for r in data["results"]] == ["pathlength", "linear", "squared"]
    assert len(result.summary().splitlines()) == 3
    assert compare_racetrack_costs(costs=("squared",), nodes=60).results[0].cost == "squared"
    for layout in ("grid", "wide"):
        fig = plot_racetrack(result, layout=layout)
        assert len([a for a in fig.axes if a.get_visible()]) >= 4
        plt.close(fig)


def test_plan_and_track_result() -> None:
    result = plan_and_track(get_system("minitaur"), commands=40, kp=27.0, kd=0.41, **LEG)
    assert isinstance(result, Result)
    data = _json_round_trip(result.to_dict())
    assert list(data) == ["system", "cost", "plan", "tracking"]
    assert "t" not in data["plan"] and "t" in data["tracking"]
    lines = result.summary().splitlines()
    assert lines[0] == "minitaur: torque plan tracked with Kp=27, Kd=0.41"
    assert lines[1].startswith("  planned ∫‖τ‖²")
    assert isinstance(result.tracking.summary(), str)
