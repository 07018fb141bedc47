"""End-effector ellipsoids: support functions of the effort and energy maps, and ch. 3's form."""

import numpy as np
import pytest

pytest.importorskip("adam")

from geomotion.errors import InvalidParameterError  # noqa: E402
from geomotion.planning.ellipses import ellipse_forms  # noqa: E402
from geomotion.planning.task_ellipsoids import task_ellipsoids  # noqa: E402
from geomotion.robots import load_robot  # noqa: E402
from geomotion.systems import get_system  # noqa: E402


@pytest.mark.parametrize("weighted", [False, True])
def test_semi_axes_are_the_reach_of_unit_effort(weighted):
    robot = load_robot("panda", effort_weighted=weighted)
    q = robot.home + np.random.default_rng(0).uniform(-0.3, 0.3, (4, robot.dim))
    ell = task_ellipsoids(robot, q, "everted")
    for k in range(q.shape[0]):
        gain = robot.task_jacobian(q[k]) @ np.linalg.solve(robot.metric(q[k]),
                                                           robot.actuator(q[k]).T)  # fmt: skip
        for axis in ell.axes[k].T:  # max over ‖u‖ = 1 of eᵀ a is ‖Gᵀ e‖ along each axis
            direction = axis / np.linalg.norm(axis)
            assert np.linalg.norm(gain.T @ direction) == pytest.approx(np.linalg.norm(axis))
    assert np.all(np.diff(ell.semi_axes, axis=1) <= 0)  # longest first


def test_metric_ellipsoid_is_the_unit_energy_velocity_set():
    robot = load_robot("ur5")
    q = robot.home[None]
    ell = task_ellipsoids(robot, q, "metric")
    jac, mass = robot.task_jacobian(q[0]), robot.metric(q[0])
    # the task velocity of least energy along e has q̇ᵀMq̇ = 1 at |v| = √(eᵀ Jx M⁻¹ Jxᵀ e)
    for axis in ell.axes[0].T:
        e = axis / np.linalg.norm(axis)
        assert np.sqrt(e @ jac @ np.linalg.solve(mass, jac.T) @ e) == pytest.approx(
            np.linalg.norm(axis)
        )


def test_square_jacobian_gives_the_dissertations_everted_form():
    arm = get_system("two-link-arm")
    q = np.array([[0.3, 1.1], [-0.5, 0.7]])
    ell = task_ellipsoids(arm, q, "everted")
    forms = ellipse_forms(arm, q, "everted", "task")  # Jx⁻ᵀ M W M Jx⁻¹
    shape = ell.axes @ np.swapaxes(ell.axes, -1, -2)  # E
    np.testing.assert_allclose(shape @ forms, np.broadcast_to(np.eye(2), forms.shape), atol=1e-9)


def test_gravity_shift_is_the_uncompensated_acceleration():
    robot = load_robot("panda")
    ell = task_ellipsoids(robot, robot.home[None])
    accel = np.linalg.solve(robot.metric(robot.home), robot.gravity_torque(robot.home))
    np.testing.assert_allclose(ell.gravity_shift[0], -robot.task_jacobian(robot.home) @ accel)
    assert np.abs(task_ellipsoids(load_robot("panda", gravity=0.0), robot.home[None])
                  .gravity_shift).max() == 0.0  # fmt: skip


def test_bad_kind_and_no_task_space():
    with pytest.raises(InvalidParameterError, match="`kind`"):
        task_ellipsoids(load_robot("double-pendulum"), [[0.0, 0.0]], "torque")
