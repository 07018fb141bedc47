"""Hostile URDFs and arguments: one clear GeomotionError naming the joint, link or argument."""

import numpy as np
import pytest

pytest.importorskip("adam")

from geomotion.errors import (  # noqa: E402
    GeomotionError,
    InvalidParameterError,
    SingularConfigurationError,
    SpecificationError,
    UnknownSystemError,
)
from geomotion.planning import plan  # noqa: E402
from geomotion.robots import load_robot  # noqa: E402

LINK = '<link name="{name}"><inertial><mass value="1"/><inertia ixx="0.01" iyy="0.01" izz="0.01" ixy="0" ixz="0" iyz="0"/></inertial></link>'  # noqa: E501


def _urdf(tmp_path, body, name="robot.urdf"):
    path = tmp_path / name
    path.write_text(f'<?xml version="1.0"?><robot name="r">{body}</robot>')
    return str(path)


def _joint(name, parent, child, kind="revolute", extra=""):
    limit = '<limit lower="-2" upper="2" effort="10" velocity="3"/>' if kind == "revolute" else ""
    return (
        f'<joint name="{name}" type="{kind}"><parent link="{parent}"/><child link="{child}"/>'
        f'<origin xyz="0 0 0.5"/><axis xyz="0 1 0"/>{limit}{extra}</joint>'
    )


def _arm(tmp_path, second_kind="revolute", second_link=None, extra=""):
    body = '<link name="base"/>' + LINK.format(name="a") + (second_link or LINK.format(name="b"))
    body += _joint("j1", "base", "a") + _joint("j2", "a", "b", second_kind, extra)
    return _urdf(tmp_path, body)


def _refused(error, match, *args, **kwargs):
    with pytest.raises(error, match=match):
        load_robot(*args, **kwargs)


def test_a_two_joint_arm_loads(tmp_path):
    robot = load_robot(_arm(tmp_path))
    assert robot.joint_names == ("j1", "j2") and robot.tip == "b"


def test_malformed_xml(tmp_path):
    path = tmp_path / "bad.urdf"
    path.write_text("<robot><link name='a'>")
    _refused(SpecificationError, "not valid XML", str(path))


def test_not_a_robot(tmp_path):
    path = tmp_path / "x.urdf"
    path.write_text("<sdf/>")
    _refused(SpecificationError, "root element is not <robot>", str(path))


def test_missing_file():
    _refused(UnknownSystemError, "does not exist", "/nonexistent/arm.urdf")


def test_unknown_name():
    _refused(UnknownSystemError, "known robots: panda", "pandaa")


def test_inertial_without_mass(tmp_path):
    bad = '<link name="b"><inertial><inertia ixx="1" iyy="1" izz="1" ixy="0" ixz="0" iyz="0"/></inertial></link>'  # noqa: E501
    _refused(
        SpecificationError,
        "link 'b' has an <inertial> without <mass>",
        _arm(tmp_path, second_link=bad),
    )


def test_negative_mass(tmp_path):
    bad = LINK.format(name="b").replace('value="1"', 'value="-1"')
    _refused(SpecificationError, "link 'b' has a negative mass", _arm(tmp_path, second_link=bad))


def test_joint_moving_no_mass(tmp_path):
    _refused(
        SpecificationError,
        "joint 'j2' moves no mass",
        _arm(tmp_path, second_link='<link name="b"/>'),
    )


def test_mimic_joint(tmp_path):
    _refused(
        SpecificationError, "joint 'j2' mimics 'j1'", _arm(tmp_path, extra='<mimic joint="j1"/>')
    )


def test_mimic_joint_may_be_locked(tmp_path):
    robot = load_robot(_arm(tmp_path, extra='<mimic joint="j1"/>'), lock={"j2": 0.3})
    assert robot.joint_names == ("j1",)


def test_floating_joint_on_the_chain(tmp_path):
    _refused(
        SpecificationError, "joint 'j2' .* is floating", _arm(tmp_path, second_kind="floating")
    )


def test_unknown_joint_type(tmp_path):
    _refused(SpecificationError, "unknown type 'hinge'", _arm(tmp_path, second_kind="hinge"))


def test_unknown_tip_lists_similar(tmp_path):
    _refused(
        InvalidParameterError,
        "`tip` frame 'panda_hand_tc' is not a link.*similar: panda_hand_tcp",
        "panda",
        tip="panda_hand_tc",
    )  # noqa: E501


def test_root_not_above_tip():
    _refused(
        InvalidParameterError, "is not above link", "panda", root="panda_link5", tip="panda_link2"
    )  # noqa: E501


def test_unknown_locked_joint():
    _refused(
        InvalidParameterError,
        "`lock`: 'panda_joint9' is not a joint",
        "panda",
        lock={"panda_joint9": 0},
    )  # noqa: E501


def test_lock_outside_limits():
    _refused(
        InvalidParameterError,
        "panda_joint4 = 0.5 is outside its limits",
        "panda",
        lock={"panda_joint4": 0.5},
    )  # noqa: E501


def test_joint_not_on_the_chain():
    _refused(InvalidParameterError, "does not move the tip", "solo-leg", joints=["FR_HAA"])


@pytest.mark.parametrize("gravity", [-1.0, float("nan"), "9.81", 1e3])
def test_bad_gravity(gravity):
    with pytest.raises(GeomotionError, match="gravity"):
        load_robot("double-pendulum", gravity=gravity)


def test_start_outside_the_limits_is_refused():
    robot = load_robot("panda")
    start = np.array([0, -0.785, 0, -2.356, 0, 1.571, 0.785])
    goal = start.copy()
    goal[3] = 0.2  # above panda_joint4's upper limit −0.0698
    with pytest.raises(SingularConfigurationError, match="panda_joint4 position limit"):
        plan(robot, start_q=start, goal_q=goal, cost="joint-spline", knots=10)


def test_bad_velocity_limit():
    robot = load_robot("double-pendulum")
    with pytest.raises(InvalidParameterError, match="`max_velocity`"):
        plan(robot, start_q=[0, 0], goal_q=[1, 1], max_velocity=[1.0, -1.0], knots=10)
