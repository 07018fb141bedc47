"""Planning on URDF robots: gravity in the torque cost, limits, task-space targets, the CLI."""

import json

import numpy as np
import pytest

pytest.importorskip("adam")

from click.testing import CliRunner  # noqa: E402

from geomotion.cli import main  # noqa: E402
from geomotion.costs import trajectory_costs  # noqa: E402
from geomotion.errors import GeomotionError, UnreachableError  # noqa: E402
from geomotion.planning import plan  # noqa: E402
from geomotion.robots import ROBOTS, load_robot  # noqa: E402
from geomotion.robots.kinematics import reach_bound, solve_tip_position  # noqa: E402
from geomotion.systems import get_system, list_systems  # noqa: E402

HOME = np.array([0.0, -0.785, 0.0, -2.356, 0.0, 1.571, 0.785])
GOAL = HOME + np.array([0.8, 0.5, 0.0, 0.7, 0.0, -0.6, 0.0])


@pytest.fixture(scope="module")
def panda_spline():
    return plan("panda", start_q=HOME, goal_q=GOAL, cost="joint-spline", knots=30)


def test_without_gravity_the_torque_cost_is_the_everted_metric_cost(panda_spline):
    weightless = load_robot("panda", gravity=0.0)
    costs = trajectory_costs(weightless, panda_spline.trajectory)
    assert costs.torque_squared == pytest.approx(costs.ic_tau, rel=1e-9)


def test_gravity_adds_the_weight_to_the_torque_cost(panda_spline):
    robot = load_robot("panda")
    t = np.linspace(0.0, 1.0, 2001)
    q, qd, qdd = panda_spline.trajectory.evaluate(t)
    tau = robot.generalized_force(q, qd, qdd) + robot.gravity_torque(q)
    expected = float(np.sum((tau[1:] ** 2 + tau[:-1] ** 2) / 2 * np.diff(t)[:, None]))
    costs = trajectory_costs(robot, panda_spline.trajectory)
    assert costs.torque_squared == pytest.approx(expected, rel=1e-5)  # trapezoid vs Gauss
    assert (
        costs.torque_squared
        > 10
        * trajectory_costs(load_robot("panda", gravity=0.0), panda_spline.trajectory).torque_squared
    )


def test_torque_plan_beats_the_spline_and_keeps_the_speed_limits():
    leg = load_robot("solo-leg")
    start, goal = np.array([0.0, 0.8, -1.6]), np.array([0.3, 0.2, -0.6])
    limit = 4.0
    spline = plan(leg, start_q=start, goal_q=goal, cost="joint-spline", duration=0.5, knots=30)
    best = plan(leg, start_q=start, goal_q=goal, cost="torque", duration=0.5, knots=30,
                max_velocity=limit)  # fmt: skip
    assert best.costs.torque_squared < trajectory_costs(leg, spline.trajectory).torque_squared
    assert np.all(np.abs(best.trajectory.qdot) <= limit + 1e-7)  # enforced at knots and nodes
    assert np.all(best.peak_velocity <= 1.05 * limit)
    assert best.to_dict()["max_velocity"] == [limit] * 3
    free = plan(leg, start_q=start, goal_q=goal, cost="torque", duration=0.5, knots=30,
                max_velocity=np.inf)  # fmt: skip
    assert free.costs.torque_squared <= best.costs.torque_squared * (1 + 1e-6)
    assert free.to_dict()["max_velocity"] is None


def test_a_robots_own_velocity_limits_are_the_default():
    robot = load_robot("panda")
    result = plan(robot, start_q=HOME, goal_q=GOAL, cost="joint-spline", knots=20, duration=0.4)
    np.testing.assert_allclose(result.max_velocity, robot.velocity_limit)
    assert np.all(np.abs(result.trajectory.qdot) <= robot.velocity_limit + 1e-7)


def test_inverse_kinematics_hits_the_target_within_limits():
    robot = load_robot("panda")
    target = robot.forward_kinematics(HOME) + np.array([0.1, 0.2, -0.1])
    q = solve_tip_position(robot, target)
    np.testing.assert_allclose(robot.forward_kinematics(q), target, atol=1e-9)
    lower, upper = robot.position_limits
    assert np.all(q >= lower) and np.all(q <= upper)


def test_reach_bound_holds_on_random_postures():
    robot = load_robot("ur5")
    origin, reach = reach_bound(robot)
    rng = np.random.default_rng(3)
    q = rng.uniform(-np.pi, np.pi, (500, robot.dim))
    assert np.linalg.norm(robot.forward_kinematics(q) - origin, axis=1).max() <= reach


def test_unreachable_targets_say_why():
    robot = load_robot("panda")
    with pytest.raises(UnreachableError, match="beyond panda's reach"):
        solve_tip_position(robot, [2.0, 0.0, 0.0])
    with pytest.raises(UnreachableError, match="not reachable inside its joint limits"):
        solve_tip_position(robot, [0.0, 0.0, -0.5])


def test_systems_lists_the_robots_with_their_joint_counts():
    rows = {s.name: s for s in list_systems().systems}
    for name in ROBOTS:
        assert rows[name].kind == "robot"
        assert int(rows[name].parameters["joints"]) == load_robot(name).dim
    assert get_system("ur5", {"gravity": 0.0}).gravity == 0.0


def test_cli_plans_a_robot_from_task_space(tmp_path):
    out = tmp_path / "plan.csv"
    home = load_robot("panda").forward_kinematics(HOME)
    args = ["plan", "panda", "--start", ",".join(map(str, home)), "--goal", "0.4,0.3,0.3",
            "--cost", "joint-spline", "--knots", "20", "--out", str(out), "--json"]  # fmt: skip
    result = CliRunner().invoke(main, args)
    assert result.exit_code == 0, result.output
    data = json.loads(result.output)
    assert np.allclose(data["waypoints_q"][0], HOME, atol=1e-3)
    robot = load_robot("panda")
    np.testing.assert_allclose(robot.forward_kinematics(data["waypoints_q"][1]), [0.4, 0.3, 0.3],
                               atol=1e-8)  # fmt: skip
    costs = CliRunner().invoke(main, ["costs", "panda", "--csv", str(out), "--at-rest", "--json"])
    assert costs.exit_code == 0, costs.output
    assert json.loads(costs.output)["torque_squared"] == pytest.approx(
        data["torque_squared"], rel=2e-3
    )


@pytest.mark.parametrize(
    ("args", "message"),
    [
        (["plan", "minitaur", "--tip", "x"], "--tip: only for URDF robots"),
        (["plan", "panda", "--param", "m=1", "--start-q", "0"], "--param does not apply to robots"),
        (["plan", "panda", "--gravity", "3", "--no-gravity"], "--gravity or --no-gravity"),
        (["plan", "panda", "--tip", "hand", "--start-q", "0"], "similar: panda_hand"),
        (["plan", "panda", "--start", "3,0,0", "--goal", "0.4,0,0.4"], "beyond panda's reach"),
        (["plan", "panda", "--lock", "panda_joint1", "--start-q", "0"], "NAME=VALUE"),
        (["plan", "panda", "--max-velocity", "1", "--no-velocity-limits"], "not both"),
        (
            [
                "plan",
                "ur5",
                "--max-velocity",
                "0",
                "--start-q",
                "0,0,0,0,0,0",
                "--goal-q",
                "1,0,0,0,0,0",
            ],
            "max-velocity must be one positive number",
        ),  # fmt: skip
        (["plan", "nowhere.urdf"], "does not exist"),
    ],
)
def test_cli_refuses_bad_robot_input_in_one_line(args, message):
    result = CliRunner().invoke(main, args)
    assert result.exit_code == 2
    assert message in result.output
    assert result.output.count("\n") == 1 and result.output.startswith("error: ")


def _pendulum_file(tmp_path, effort):
    from tests.robots._peer_urdfs import pendulum

    path = tmp_path / "pendulum.urdf"
    path.write_text(pendulum().replace('effort="100"', f'effort="{effort}"'))
    return str(path)


def test_effort_limits_bind_where_the_optimum_would_exceed_them(tmp_path):
    free = load_robot(_pendulum_file(tmp_path, 1e6))
    common = {"start_q": [0.0], "goal_q": [2.0], "duration": 0.6, "knots": 30, "cost": "torque"}
    unconstrained = plan(free, **common)
    peak = float(unconstrained.peak_joint_effort[0])
    limit = 0.8 * peak
    bounded_robot = load_robot(_pendulum_file(tmp_path, limit))
    bounded = plan(bounded_robot, **common)
    assert bounded.max_effort.tolist() == [pytest.approx(limit)]
    assert bounded.peak_joint_effort[0] <= limit * 1.01  # enforced at the nodes
    assert bounded.costs.torque_squared > unconstrained.costs.torque_squared
    lifted = plan(bounded_robot, max_effort=np.inf, **common)
    assert lifted.costs.torque_squared == pytest.approx(unconstrained.costs.torque_squared)
    assert lifted.to_dict()["max_effort"] is None


def test_effort_limits_with_free_via_times_are_checked(tmp_path):
    robot = load_robot(_pendulum_file(tmp_path, 2.0))
    with pytest.raises(GeomotionError, match="effort limit"):
        plan(robot, start_q=[0.0], via_q=[[1.0]], goal_q=[2.0], duration=0.6, knots=30)


def test_the_full_dynamics_baseline_agrees_with_gravity():
    from geomotion.planning import plan_with_baseline

    result = plan_with_baseline("double-pendulum", start_q=[0.0, 0.0], goal_q=[1.0, -1.0],
                                knots=30)  # fmt: skip
    assert result.ratio == pytest.approx(1.0, abs=1e-3)  # ∫‖u‖² with g(q), two transcriptions
    with pytest.raises(GeomotionError, match="no speed or effort limits"):
        plan_with_baseline("solo-leg", start_q=[0, 0.8, -1.6], goal_q=[0.3, 0.2, -0.6],
                           max_velocity=4.0, knots=20)  # fmt: skip


def test_ellipses_command_gives_tip_ellipsoids_for_robots(tmp_path):
    result = CliRunner().invoke(main, ["ellipses", "ur5", "--kind", "everted", "--json"])
    assert result.exit_code == 0, result.output
    data = json.loads(result.output)
    assert len(data["semi_axes"][0]) == 3 and data["kind"] == "everted"
    bad = CliRunner().invoke(main, ["ellipses", "minitaur", "--at-q", "0,1"])
    assert bad.exit_code == 2 and "--at-q is for robots" in bad.output
    short = CliRunner().invoke(main, ["ellipses", "ur5", "--at-q", "0,1"])
    assert short.exit_code == 2
    assert short.output.startswith("error: --at-q needs 6 joint values for ur5")


def test_a_paced_pathlength_plan_that_breaks_a_speed_limit_is_refused():
    with pytest.raises(GeomotionError, match="paced, not optimised.*panda_joint1"):
        plan("panda", start_q=HOME, goal_q=GOAL, cost="pathlength", duration=0.3, knots=20)
    slow = plan("panda", start_q=HOME, goal_q=GOAL, cost="pathlength", duration=3.0, knots=20)
    assert np.all(slow.peak_velocity <= load_robot("panda").velocity_limit)
