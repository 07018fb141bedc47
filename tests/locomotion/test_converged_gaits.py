"""Honest bounds, converged optima and the Stokes objective of the gait optimizer (issue 13)."""

from __future__ import annotations

import json

import numpy as np
import pytest
from click.testing import CliRunner

from geomotion.cli import main
from geomotion.errors import InvalidParameterError
from geomotion.locomotion.gait_optimizer import optimize_gait
from geomotion.locomotion.gait_problem import GaitProblem
from geomotion.locomotion.models import locomotion_model
from geomotion.locomotion.paced_gait import PacedGait, circle_start
from geomotion.locomotion.reconstruction import net_displacement, stokes_displacement


@pytest.fixture(scope="module")
def swimmer():  # type: ignore[no-untyped-def]
    return locomotion_model("low-re-swimmer", frame="minimum-perturbation").connection


@pytest.fixture(scope="module")
def turning():  # type: ignore[no-untyped-def]
    """The floating snake's turning gait (fig. 4.8): its optimum presses on the shape bounds."""
    conn = locomotion_model("floating-snake").connection
    start = circle_start(-0.6, 8, shape_range=conn.shape_range, centre=np.array([1.2, 1.2]))
    result = optimize_gait(
        conn, start, direction="theta", cost="inertial", tol=0.0, max_waypoints=32
    )
    return conn, result


def test_bounds_are_the_users_box_also_for_a_table() -> None:
    conn = locomotion_model("high-re-swimmer-coupled").connection
    assert GaitProblem(conn, 8).bounds == conn.shape_range
    assert GaitProblem(conn, 8, shape_range=(-1.0, 1.0)).bounds == (-1.0, 1.0)


def test_an_optimum_on_the_bound_touches_the_value_typed(turning) -> None:  # type: ignore[no-untyped-def]
    conn, result = turning
    lo, hi = conn.shape_range
    assert result.active_bounds
    assert {b["bound"] for b in result.active_bounds} <= {lo, hi}
    dense = result.gait.as_gait().point(np.linspace(0.0, 1.0, 4001))
    reach = max(float(np.max(dense)), -float(np.min(dense)))
    assert reach == pytest.approx(max(abs(lo), abs(hi)), abs=1e-5)
    # inside the box at every phase (not only at the constraint nodes), to the stated excess
    assert reach <= max(abs(lo), abs(hi)) + result.bound_excess + 1e-9
    assert result.to_dict()["bound_excess"] == result.bound_excess
    assert "presses on the shape bounds" in result.summary()
    assert result.to_dict()["bound_active"] is True


def test_a_bound_pressing_optimum_converges_as_the_waypoints_double(turning) -> None:  # type: ignore[no-untyped-def]
    _, result = turning
    steps = result.refinement
    assert [s["waypoints"] for s in steps] == [8, 16, 32]
    values = [s["objective"] for s in steps]
    changes = [abs(b - a) / b for a, b in zip(values, values[1:], strict=False)]
    assert changes[1] < changes[0] / 4  # converging
    assert all(b >= a * (1 - 1e-9) for a, b in zip(values, values[1:], strict=False))
    assert result.discretisation_error == pytest.approx(changes[1])
    assert result.gait.count == 32
    assert result.efficiency == pytest.approx(values[-1], rel=1e-12)


def test_refinement_stops_at_the_tolerance(swimmer) -> None:  # type: ignore[no-untyped-def]
    start = circle_start(-1, 16, shape_range=swimmer.shape_range)
    result = optimize_gait(swimmer, start, tol=1e-3)
    assert result.refined and result.discretisation_error < 1e-3
    assert len(result.refinement) == 2  # a smooth optimum: one doubling meets 1e-3
    off = optimize_gait(swimmer, start, max_waypoints=16)
    assert off.discretisation_error is None and not off.refined
    assert [s["waypoints"] for s in off.refinement] == [16]


@pytest.mark.parametrize(
    ("kwargs", "message"),
    [
        ({"tol": 1.5}, "`tol`"),
        ({"tol": -1e-3}, "`tol`"),
        ({"tol": "1e-4"}, "`tol`"),
        ({"max_waypoints": 8}, "`max_waypoints`"),
        ({"max_waypoints": 1000}, "max_waypoints"),
        ({"objective": "stokes", "method": "soap-bubble"}, "stokes"),
    ],
)
def test_bad_refinement_options_are_refused(swimmer, kwargs, message) -> None:  # type: ignore[no-untyped-def]
    start = circle_start(-1, 16, shape_range=swimmer.shape_range)
    with pytest.raises(InvalidParameterError, match=message):
        optimize_gait(swimmer, start, **kwargs)


def test_the_stokes_gradient_is_that_of_its_value(swimmer) -> None:  # type: ignore[no-untyped-def]
    rng = np.random.default_rng(3)
    w = circle_start(-1, 12, shape_range=swimmer.shape_range).waypoints
    w = w + 0.05 * rng.standard_normal(w.shape)
    problem = GaitProblem(swimmer, 12)
    value, grad = problem.stokes(w)
    np.testing.assert_allclose(
        value, stokes_displacement(swimmer, PacedGait(w, 1.0).as_gait()), rtol=1e-9, atol=1e-13
    )
    step, fd = 1e-6, np.zeros_like(grad)
    for m in range(12):
        for k in range(2):
            dw = np.zeros_like(w)
            dw[m, k] = step
            fd[:, m, k] = (problem.stokes(w + dw)[0] - problem.stokes(w - dw)[0]) / (2 * step)
    np.testing.assert_allclose(grad, fd, atol=1e-6 * np.max(np.abs(grad)))


def test_the_stokes_objective_reports_the_exact_displacement_beside_it(swimmer) -> None:  # type: ignore[no-untyped-def]
    start = circle_start(-1, 16, shape_range=swimmer.shape_range)
    result = optimize_gait(swimmer, start, objective="stokes")
    gait = result.gait.as_gait()
    np.testing.assert_allclose(result.displacement, net_displacement(swimmer, gait), rtol=1e-12)
    np.testing.assert_allclose(
        result.stokes_displacement, stokes_displacement(swimmer, gait), rtol=1e-12
    )
    exact_best = optimize_gait(swimmer, start).efficiency
    assert result.efficiency <= exact_best * (1 + 1e-6)  # the exact optimum is the best one
    data = result.to_dict()
    assert data["stokes_efficiency"] == pytest.approx(
        abs(data["stokes_displacement"][0]) / data["cost"], rel=1e-12
    )


def test_the_gait_command_reports_refinement_and_refuses_bad_options() -> None:
    runner = CliRunner()
    out = runner.invoke(main, ["gait", "low-re-swimmer", "--max-waypoints", "16", "--json"])
    assert out.exit_code == 0, out.output
    data = json.loads(out.output)
    assert data["waypoint_count"] == 16 and data["refinement"][0]["waypoints"] == 16
    assert data["discretisation_error"] is None and data["refined"] is False
    assert data["frame_pose_error_rotation"] > 0
    for args in (["--tol", "2"], ["--max-waypoints", "8"]):
        bad = runner.invoke(main, ["gait", "low-re-swimmer", *args])
        assert bad.exit_code == 2
        assert bad.output.startswith("error: ") and len(bad.output.strip().splitlines()) == 1
