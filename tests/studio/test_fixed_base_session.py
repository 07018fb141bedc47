"""The studio's fixed-base tab: the plans on the page are those of ``geomotion plan``."""

from __future__ import annotations

import json
import shlex

import numpy as np
import pytest
from click.testing import CliRunner

from geomotion.cli import main
from geomotion.errors import InvalidParameterError
from geomotion.planning import PLAN_COSTS, ellipse_grid, plan
from geomotion.studio.fixed_base_session import FixedBaseSession
from geomotion.systems import get_system


def _cli(session: FixedBaseSession) -> dict:  # type: ignore[type-arg]
    """``geomotion plan … --json`` of the session's command line, through the CLI runner."""
    words = shlex.split(session.cli_command())
    assert words[:2] == ["geomotion", "plan"]
    result = CliRunner().invoke(main, words[1:])
    assert result.exit_code == 0, result.output
    return json.loads(result.output)  # type: ignore[no-any-return]


@pytest.fixture(scope="module")
def minitaur() -> FixedBaseSession:
    return FixedBaseSession("minitaur")


def test_the_default_minitaur_plan_is_the_cli_s(minitaur) -> None:  # type: ignore[no-untyped-def]
    assert minitaur.space == "task"
    assert minitaur.cli_command() == (
        "geomotion plan minitaur --start 0.1,-0.2 --goal -0.1,-0.22 --duration 1.0 "
        "--cost torque --knots 100 --json"
    )
    cli = _cli(minitaur)
    r = minitaur.result
    assert r.costs.torque_squared == pytest.approx(cli["torque_squared"], rel=1e-9)
    np.testing.assert_allclose(r.q, cli["q"], rtol=1e-7, atol=1e-9)
    np.testing.assert_allclose(r.tau, cli["tau"], rtol=1e-6, atol=1e-9)
    np.testing.assert_allclose(r.task, cli["task"], rtol=1e-7, atol=1e-9)


@pytest.mark.parametrize(
    ("system", "edit"),
    [
        ("minitaur", {"goal": (-0.05, -0.25), "via": [(0.02, -0.19)], "cost": "geodesic"}),
        ("two-link-arm", {"goal": (0.3, 1.5), "duration": 1.5, "cost": "joint-spline"}),
        ("prismatic-leg", {"start": (1.0, 0.3), "knots": 60}),
        ("gimbal", {"goal": (1.0, 0.9), "via": [(0.0, 0.7)]}),
    ],
)
def test_an_edited_plan_is_what_the_cli_prints_for_its_command(system, edit) -> None:  # type: ignore[no-untyped-def]
    session = FixedBaseSession(system)
    assert session.edit(**edit), session.message
    cli = _cli(session)
    r = session.result
    assert r.cost == cli["cost"] and r.knots == cli["knots"] and r.duration == cli["duration"]
    for key in ("torque_squared", "inertial_cost", "path_length", "joint_spline_energy"):
        assert getattr(r.costs, key) == pytest.approx(cli[key], rel=1e-7), key
    np.testing.assert_allclose(r.passage_times, cli["passage_times"], rtol=1e-6, atol=1e-9)
    np.testing.assert_allclose(r.waypoints, cli["waypoints_q"], rtol=1e-12, atol=1e-12)


def test_the_gimbal_has_no_task_plane_and_plans_in_joint_space() -> None:
    session = FixedBaseSession("gimbal")
    assert session.space == "joint"
    assert "--start-q" in session.cli_command() and "--start " not in session.cli_command()
    assert session.linkage(session.result.q) == []
    with pytest.raises(InvalidParameterError, match="no planar task space"):
        FixedBaseSession("gimbal", space="task")


def test_an_unreachable_goal_is_refused_with_the_cli_s_message_and_the_plan_kept(minitaur) -> None:  # type: ignore[no-untyped-def]
    kept, goal = minitaur.result, minitaur.goal.copy()
    assert not minitaur.edit(goal=(0.0, -0.05))
    assert "outside the reachable annulus" in minitaur.message
    assert minitaur.result is kept
    np.testing.assert_array_equal(minitaur.goal, goal)
    words = shlex.split(minitaur.cli_command())[1:]
    words[words.index("--goal") + 1] = "0.0,-0.05"
    cli = CliRunner().invoke(main, words)
    assert cli.exit_code != 0 and cli.output.strip() == f"error: {minitaur.message}"
    # the session goes on working
    assert minitaur.edit(goal=(-0.1, -0.22)) and minitaur.message == ""


@pytest.mark.parametrize(
    ("edit", "words"),
    [
        ({"duration": -1.0}, "duration"),
        ({"knots": 2}, "knots"),
        ({"cost": "fastest"}, "cost"),
        ({"via": [(0.0, -0.31)]}, "toe point (0, -0.31)"),
        ({"via": [(0.0, -0.29)]}, "the planned path violates 'convex kite"),
    ],
)
def test_bad_settings_are_refused_with_the_library_s_message(edit, words) -> None:  # type: ignore[no-untyped-def]
    session = FixedBaseSession("minitaur")
    kept = session.result
    assert not session.edit(**edit)
    assert words in session.message and session.result is kept
    assert session.via == [] and session.duration == 1.0 and session.cost == "torque"


def test_compare_plans_every_cost_of_the_same_points(minitaur) -> None:  # type: ignore[no-untyped-def]
    plans = minitaur.compare()
    assert list(plans) == list(PLAN_COSTS) and plans[minitaur.cost] is minitaur.result
    for cost, result in plans.items():
        alone = plan(get_system("minitaur"), **{**minitaur.keywords(), "cost": cost})
        assert result.costs.torque_squared == pytest.approx(alone.costs.torque_squared, rel=1e-9)
    # the torque plan minimises ∫‖u‖² among them; the geodesic minimises IC_F
    torque = {cost: r.costs.torque_squared for cost, r in plans.items()}
    assert min(torque, key=torque.__getitem__) == "torque"
    inertial = {cost: r.costs.inertial_cost for cost, r in plans.items()}
    assert inertial["geodesic"] <= min(inertial.values()) * (1 + 1e-6)


def test_via_points_are_added_on_the_plan_and_removed() -> None:
    session = FixedBaseSession("two-link-arm")
    assert session.add_via()
    assert len(session.via) == 1 and len(session.result.passage_times) == 3
    # the new via point lies on the previous plan, where the plan now passes
    np.testing.assert_allclose(
        session.mechanism.forward_kinematics(session.result.waypoints[1]), session.via[0]
    )
    assert session.remove_via() and session.via == []


def test_the_links_and_ellipses_are_the_library_s(minitaur) -> None:  # type: ignore[no-untyped-def]
    q = minitaur.result.q[[0, -1]]
    lines = minitaur.linkage(q)
    assert len(lines) == 2  # the two sides of the kite, meeting at the toe
    for line in lines:
        np.testing.assert_allclose(line[:, -1], minitaur.result.task[[0, -1]], atol=1e-12)
    field = minitaur.ellipses("metric").field
    expected = ellipse_grid(get_system("minitaur"), "metric", "task").field
    np.testing.assert_array_equal(field.semi_major, expected.semi_major)
    t, q_dense, u = minitaur.samples(11)
    assert t[0] == 0.0 and t[-1] == pytest.approx(1.0) and u.shape == (11, 2)
    np.testing.assert_allclose(u[0], minitaur.result.tau[0], rtol=1e-6, atol=1e-9)


def test_a_toml_chain_is_planned_in_its_task_plane(tmp_path) -> None:  # type: ignore[no-untyped-def]
    path = tmp_path / "arm.toml"
    path.write_text(
        'name = "arm"\n[[links]]\nlength = 0.5\nmass = 1.0\n[[links]]\nlength = 0.4\nmass = 0.5\n'
    )
    session = FixedBaseSession(str(path))
    assert session.space == "task" and session.result.success
    assert session.cli_command().startswith(f"geomotion plan {path} --start ")
    cli = _cli(session)
    assert session.result.costs.torque_squared == pytest.approx(cli["torque_squared"], rel=1e-9)


def test_a_chain_of_three_links_is_refused_in_one_line(tmp_path) -> None:  # type: ignore[no-untyped-def]
    path = tmp_path / "arm3.toml"
    path.write_text("[[links]]\nlength = 0.5\nmass = 1.0\n" * 3)
    with pytest.raises(InvalidParameterError, match="two-coordinate"):
        FixedBaseSession(str(path))
