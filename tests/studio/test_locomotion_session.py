"""The studio's locomotion tab: the numbers on the page are those of the command line."""

from __future__ import annotations

import json
import shlex

import numpy as np
import pytest
from click.testing import CliRunner

from geomotion.cli import main
from geomotion.errors import InvalidParameterError
from geomotion.locomotion.reconstruction import displacement
from geomotion.studio import LocomotionSession


@pytest.fixture(scope="module")
def swimmer() -> LocomotionSession:
    return LocomotionSession("low-re-swimmer")


def _cli_readout(session: LocomotionSession, tmp_path) -> dict:  # type: ignore[no-untyped-def]
    path = tmp_path / "gait.csv"
    path.write_text(session.export_csv())
    words = shlex.split(session.cli_command(str(path)))[1:]
    result = CliRunner().invoke(main, words)
    assert result.exit_code == 0, result.output
    return json.loads(result.output)


@pytest.mark.parametrize(
    ("system", "frame", "direction", "cost"),
    [
        ("low-re-swimmer", None, "x", "pathlength"),
        ("low-re-swimmer", "minimum-perturbation", "x", "inertial"),
        ("floating-snake", None, "theta", "inertial"),
    ],
)
def test_the_readout_is_what_the_cli_prints_for_the_exported_gait(
    system, frame, direction, cost, tmp_path
) -> None:  # type: ignore[no-untyped-def]
    session = LocomotionSession(system, frame=frame, direction=direction, cost=cost)
    session.preset((0.3, -0.2), (-0.8, 0.5), angle=0.4, count=7)
    session.move_point(2, session.points[2] + np.array([0.1, -0.05]))
    readout = session.readout()
    cli = _cli_readout(session, tmp_path)
    np.testing.assert_allclose(readout.exact, cli["exact"], rtol=1e-12, atol=1e-15)
    np.testing.assert_allclose(readout.stokes, cli["stokes"], rtol=1e-12, atol=1e-15)
    assert readout.path_length == pytest.approx(cli["path_length"], rel=1e-12)
    for key in ("cost_pointwise", "cost_mean_effort", "cost_time_optimal", "torque_squared"):
        assert getattr(readout, key) == pytest.approx(cli["costs"][key], rel=1e-12)
    g = np.asarray(cli["exact"])
    moved = abs(g[2]) if direction == "theta" else np.hypot(g[0], g[1])
    divisor = cli["path_length"] if cost == "pathlength" else cli["costs"]["cost_mean_effort"]
    assert readout.efficiency == pytest.approx(moved / divisor, rel=1e-12)


def test_points_can_be_dragged_added_and_removed(swimmer) -> None:  # type: ignore[no-untyped-def]
    swimmer.preset((0.0, 0.0), (0.6, 0.6), count=6)
    before = swimmer.gait()
    swimmer.add_point(1)
    assert swimmer.points.shape == (7, 2)
    # the new point lies on the old curve, halfway in phase between points 1 and 2
    np.testing.assert_allclose(swimmer.points[2], before.point(np.array([1.5 / 6]))[0])
    swimmer.remove_point(2)
    np.testing.assert_allclose(swimmer.points, before.point(np.arange(6) / 6), atol=1e-15)
    swimmer.move_point(-1, (0.5, -0.5))
    np.testing.assert_array_equal(swimmer.points[5], (0.5, -0.5))


@pytest.mark.parametrize(
    ("edit", "message"),
    [
        (lambda s: s.move_point(0, (-0.6, 0.05)), "crosses itself"),
        (lambda s: s.move_point(0, (2.5, 0.0)), "leaves the valid shape range"),
        (lambda s: s.move_point(9, (0.0, 0.0)), "does not exist"),
        (lambda s: s.set_points([[0, 0], [1, 0]]), "k ≥ 3"),
        (lambda s: s.set_points([[0, 0], [1, 0], [np.nan, 1]]), "finite"),
    ],
)
def test_a_bad_edit_is_refused_and_leaves_the_gait(swimmer, edit, message) -> None:  # type: ignore[no-untyped-def]
    swimmer.preset((0.0, 0.0), (0.6, 0.6), count=6)
    kept = swimmer.points.copy()
    with pytest.raises(InvalidParameterError, match=message):
        edit(swimmer)
    np.testing.assert_array_equal(swimmer.points, kept)


def test_the_message_for_a_crossing_gait_is_the_optimizers(swimmer) -> None:  # type: ignore[no-untyped-def]
    swimmer.preset((0.0, 0.0), (0.6, 0.6), count=6)
    points = swimmer.points.copy()
    points[[1, 2]] = points[[2, 1]]
    with pytest.raises(InvalidParameterError) as drawn:
        swimmer.set_points(points)
    assert str(drawn.value) == "the gait crosses itself; start from a simple curve"


def test_optimise_starts_from_the_drawing_and_leaves_it(swimmer) -> None:  # type: ignore[no-untyped-def]
    swimmer.preset((0.0, 0.0), (-0.8, 0.8), count=8)
    kept = swimmer.points.copy()
    result = swimmer.optimise(max_waypoints=16)
    np.testing.assert_array_equal(swimmer.points, kept)
    assert result.success and result.efficiency > swimmer.readout().efficiency
    exact = displacement(swimmer.connection, result.gait.as_gait()).exact
    np.testing.assert_allclose(result.displacement, exact, rtol=1e-12)


def test_a_csv_round_trip_gives_the_same_points(swimmer, tmp_path) -> None:  # type: ignore[no-untyped-def]
    swimmer.preset((0.1, 0.2), (0.5, 0.3), angle=0.3, count=5)
    path = tmp_path / "g.csv"
    path.write_text(swimmer.export_csv())
    points = swimmer.points.copy()
    swimmer.preset((0.0, 0.0), (0.6, 0.6), count=6)
    swimmer.load_csv(str(path))
    np.testing.assert_array_equal(swimmer.points, points)
    assert swimmer.export_json()["readout"]["efficiency"] == swimmer.readout().efficiency
