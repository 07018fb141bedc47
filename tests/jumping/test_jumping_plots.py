"""Chapter-6 figures draw given results on given axes and never simulate or solve."""

from __future__ import annotations

import math

import matplotlib

matplotlib.use("Agg")

import numpy as np
import pytest
from matplotlib.figure import Figure

import geomotion.jumping as gj
import geomotion.jumping.regimes as regimes_module
import geomotion.jumping.simulate as simulate_module
from geomotion.plots import jumping as plots


@pytest.fixture(scope="module")
def results() -> tuple[gj.JumpResult, gj.JumpSweepResult]:
    jump = gj.simulate_jump(gj.Jumper.from_stiffness_ratio(5.0))
    sweep = gj.run_jump_sweep([40.0, 100.0], [1.0, 10.0], executor="serial", progress=False)
    return jump, sweep


@pytest.fixture()
def no_solver(monkeypatch: pytest.MonkeyPatch) -> None:
    def refuse(*args: object, **kwargs: object) -> None:
        raise AssertionError("a figure must not simulate or solve")

    monkeypatch.setattr(simulate_module, "solve_ivp", refuse)
    monkeypatch.setattr(simulate_module, "simulate_jump", refuse)
    monkeypatch.setattr(regimes_module, "brentq", refuse)
    monkeypatch.setattr(gj, "simulate_jump", refuse)


@pytest.mark.usefixtures("no_solver")
def test_jump_figures_draw_on_the_given_figure(results) -> None:
    jump, _ = results
    for draw, panels in ((plots.jump_figure, 2), (plots.sample_jump_figure, 3)):
        fig = Figure()
        assert draw(jump, fig=fig) is fig
        assert len(fig.axes) == panels
        assert all(ax.lines for ax in fig.axes)


@pytest.mark.usefixtures("no_solver")
def test_panel_functions_draw_on_the_given_axes(results) -> None:
    jump, sweep = results
    for panel in (plots.jump_path_axes, plots.ground_reaction_axes, plots.phase_path_axes):
        ax = Figure().subplots()
        assert panel(jump, ax) is ax and ax.lines
    ax = Figure().subplots()
    assert plots.stance_axes(jump, ax, instants=3) is ax and ax.lines
    ax = Figure().subplots()
    types = sweep.jump_types()
    alpha, rho = sweep.front_leg_angle_deg, sweep.stiffness_ratio
    assert plots.jump_type_axes(ax, alpha, rho, types) is ax and ax.collections
    ax = Figure().subplots()
    fig = plots.region_map_figure(alpha, rho, types, [1.0, 10.0], [100.0, 95.0], ax=ax)
    assert fig is ax.figure and len(ax.lines) == 2  # boundary and stiff limit


@pytest.mark.usefixtures("no_solver")
def test_sweep_and_launch_figures(results) -> None:
    _, sweep = results
    fig = Figure()
    assert plots.sweep_region_figure(sweep, fig=fig) is fig
    assert fig.axes[0].get_xlabel().startswith("front-leg angle")
    curve = plots.RegimeCurve(
        "t", [1.0, 2.0], [40.0, 50.0], ["vaulting", "aiming"], [41, 49], [45, 46]
    )
    fig = Figure()
    assert plots.regime_figure([curve], xlabel="x", fig=fig) is fig and fig.axes[0].lines
    flat = plots.FlatnessCurve(1.0, [30.0, 60.0], [5.0, -1.0], [2.0, np.nan])
    fig = Figure()
    assert plots.flatness_figure([flat], fig=fig) is fig and len(fig.axes) >= 2


def test_jump_path_uses_the_sampled_flight(results) -> None:
    jump, _ = results
    ax = plots.jump_path_axes(jump, Figure().subplots())
    flight = ax.lines[1].get_xydata()
    assert flight[-1, 1] == 0.0
    assert flight[-1, 0] == pytest.approx(jump.landing_position[0])
    assert math.isclose(flight[0, 1], jump.takeoff_body_position[1])
