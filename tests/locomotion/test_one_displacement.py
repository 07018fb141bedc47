"""One displacement (issue 13): the optimizer's numbers are those ``displacement`` reports.

A derived body frame is a :class:`ShiftedConnection`: the base connection seen from the spline
``h(r)`` of the frame's pose, with the spline's own derivatives. These tests pin

* its derivative against finite differences and its displacement against the conjugated one
  (``h(r₀)⁻¹ g h(r₀)``, exact for any frame);
* that the optimizer's own fixed-step objective converges to that displacement (before, a
  tabulated ``A_new`` with finite-difference pose Jacobians left an ``O(h²)`` gap of 4e-4);
* for every catalogue locomotor and frame, that ``gait`` reports what ``displacement`` gives
  for the returned gait.
"""

from __future__ import annotations

import numpy as np
import pytest

from geomotion.errors import InvalidParameterError
from geomotion.locomotion.build import minimum_perturbation_connection
from geomotion.locomotion.gait_optimizer import optimize_gait
from geomotion.locomotion.gait_problem import GaitProblem
from geomotion.locomotion.models import locomotion_model
from geomotion.locomotion.paced_gait import PacedGait, circle_start
from geomotion.locomotion.reconstruction import (
    displacement,
    exact_displacement,
    net_displacement,
)
from geomotion.locomotion.shifted_connection import ShiftedConnection
from geomotion.systems.locomotors import LOCOMOTORS


def _frame(name: str = "low-re-swimmer", grid: int = 21) -> ShiftedConnection:
    base = locomotion_model(name).connection
    return minimum_perturbation_connection(base, base.shape_range, grid)


def _wobbly_gait(seed: int, count: int = 12) -> PacedGait:
    rng = np.random.default_rng(seed)
    t = np.arange(count) / count
    radius = 0.8 + 0.15 * rng.uniform(-1, 1, count)
    centre = rng.uniform(-0.3, 0.3, 2)
    points = centre + radius[:, None] * np.stack([np.cos(2 * np.pi * t), np.sin(2 * np.pi * t)], 1)
    return PacedGait(points, 1.0)


def test_the_shifted_connection_derivative_is_that_of_its_values() -> None:
    conn = _frame()
    rng = np.random.default_rng(0)
    r = rng.uniform(-1.2, 1.2, (6, 2))
    exact = conn.values(r).connection_derivative
    step = 1e-6
    for k in range(2):
        dr = np.zeros(2)
        dr[k] = step
        fd = (conn.values(r + dr).connection - conn.values(r - dr).connection) / (2 * step)
        np.testing.assert_allclose(exact[..., k], fd, atol=2e-8 * np.max(np.abs(fd)))


def test_the_metric_is_the_base_metric() -> None:
    conn = _frame()
    r = np.array([[0.3, -0.4], [1.0, 0.2]])
    np.testing.assert_array_equal(conn.values(r).metric, conn.base.values(r).metric)


@pytest.mark.parametrize("seed", [1, 2, 3])
def test_integrating_the_new_connection_equals_conjugating_the_old_displacement(seed: int) -> None:
    conn = _frame()
    gait = _wobbly_gait(seed).as_gait()
    direct = exact_displacement(conn, gait)
    conjugated = net_displacement(conn, gait)
    np.testing.assert_allclose(direct, conjugated, rtol=1e-8, atol=1e-11)


def test_the_optimizer_objective_converges_to_the_reported_displacement() -> None:
    conn = _frame("low-re-swimmer", 41)
    paced = _wobbly_gait(4, 16)
    exact = net_displacement(conn, paced.as_gait())
    gaps = []
    for steps in (2, 4, 8, 16):
        g, _ = GaitProblem(conn, paced.count, steps_per_waypoint=steps).displacement(
            paced.waypoints
        )
        gaps.append(float(np.max(np.abs(g - exact))))
    # fourth-order Magnus on a smooth (quintic-spline) frame: each doubling divides by ~16
    assert all(fine < coarse / 10 for coarse, fine in zip(gaps, gaps[1:], strict=False))
    assert gaps[1] < 1e-6 * np.max(np.abs(exact))  # the optimizer's default 4 steps


def test_the_frame_error_is_stated_and_shrinks_with_the_grid() -> None:
    coarse, fine = _frame(grid=21), _frame(grid=41)
    errors = [c.provenance["frame"]["pose_error_rotation"] for c in (coarse, fine)]
    assert 0 < errors[1] < errors[0] / 2.5


_SETTINGS = {
    "floating-snake": {
        "direction": "theta",
        "cost": "inertial",
        "initial": (-0.6, (1.2, 1.2)),
    },
}


@pytest.mark.parametrize("frame", [None, "minimum-perturbation"])
@pytest.mark.parametrize("name", list(LOCOMOTORS))
def test_gait_reports_what_displacement_gives_for_its_gait(name: str, frame: str | None) -> None:
    model = locomotion_model(name, frame=frame)
    conn = model.connection
    settings = dict(_SETTINGS.get(name, {}))
    radius, centre = settings.pop("initial", (-1.0, None))
    start = circle_start(
        radius, 8, shape_range=conn.shape_range, centre=None if centre is None else np.array(centre)
    )
    result = optimize_gait(conn, start, max_iterations=3, max_waypoints=8, **settings)
    exact = displacement(conn, result.gait.as_gait()).exact
    np.testing.assert_allclose(result.displacement, exact, rtol=1e-8, atol=1e-12)
    moved = abs(exact[2]) if settings.get("direction") == "theta" else np.hypot(*exact[:2])
    assert result.efficiency == pytest.approx(moved / result.cost, rel=1e-12)


def test_a_tables_interpolation_error_is_stated_and_shrinks_at_fourth_order() -> None:
    from geomotion.locomotion.build import tabulate
    from geomotion.locomotion.connection import approximation_errors, shape_grid
    from geomotion.systems.locomotors import get_locomotor

    swimmer = get_locomotor("low-re-swimmer")  # closed form: the table can be checked anywhere
    errors = []
    for count in (9, 17):
        axes, _ = shape_grid([swimmer.shape_range] * 2, count)
        table = tabulate(swimmer, axes, cache=False)
        errors.append(approximation_errors(table)["connection_interpolation_error"])
        # the stated error is of the size of the spline's actual error between the nodes
        r = np.random.default_rng(count).uniform(-1.9, 1.9, (200, 2))
        exact = locomotion_model("low-re-swimmer").connection.values(r).connection
        actual = np.max(np.abs(table.values(r).connection - exact)) / np.max(
            np.abs(table.grid_connection)
        )
        assert errors[-1] / 10 < actual < errors[-1] * 10
    assert errors[1] < errors[0] / 8  # cubic splines: ~h⁴


def test_progress_callable_reports_every_tabulated_shape_and_the_frame_solve() -> None:
    from geomotion.locomotion.build import build_connection, tabulate
    from geomotion.locomotion.connection import shape_grid
    from geomotion.systems.locomotors import get_locomotor

    swimmer = get_locomotor("low-re-swimmer")
    axes, _ = shape_grid([swimmer.shape_range] * 2, 5)
    seen: list[tuple[str, int, int]] = []
    tabulate(swimmer, axes, cache=False, progress=lambda *step: seen.append(step))
    assert [done for _, done, _ in seen] == list(range(26))
    assert {total for _, _, total in seen} == {25} and "tabulating" in seen[0][0]
    frames: list[tuple[str, int, int]] = []
    build_connection(
        swimmer, frame="minimum-perturbation", grid=11, progress=lambda *step: frames.append(step)
    )
    assert [(done, total) for _, done, total in frames] == [(0, 1), (1, 1)]
    assert "minimum-perturbation" in frames[0][0]
    with pytest.raises(InvalidParameterError, match="progress"):
        build_connection(swimmer, progress="yes")


@pytest.mark.parametrize("grid", [4, 7, 10])
def test_a_frame_grid_too_coarse_for_its_pose_spline_is_refused_by_name(grid) -> None:
    from geomotion.locomotion.build import build_connection
    from geomotion.systems.locomotors import get_locomotor

    with pytest.raises(InvalidParameterError, match="at least 11 points per axis"):
        build_connection(get_locomotor("low-re-swimmer"), frame="minimum-perturbation", grid=grid)
