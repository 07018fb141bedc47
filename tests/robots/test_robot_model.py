"""The URDF robot model against Pinocchio, an independent rigid-body library.

Pinocchio loads the *original* URDF and locks joints itself (``buildReducedModel``), so the
reduction geomotion writes (locked joints folded into fixed origins) is checked too.
"""

import numpy as np
import pytest

pin = pytest.importorskip("pinocchio")
pytest.importorskip("adam")

from geomotion.robots import ROBOTS, example_robot_data_folder, load_robot  # noqa: E402

TOL = 1e-10


def _pinocchio(path, joint_names, locked, gravity=9.81):
    """Pinocchio's fixed-base model of ``path`` moving ``joint_names`` (others at ``locked``)."""
    full = pin.buildModelFromUrdf(str(path))
    reference = pin.neutral(full)
    lock_ids = []
    for jid in range(1, full.njoints):
        name = full.names[jid]
        if name not in joint_names:
            lock_ids.append(jid)
            reference[full.idx_qs[jid]] = locked.get(name, 0.0)
    model = pin.buildReducedModel(full, lock_ids, reference) if lock_ids else full
    model.gravity.linear = np.array([0.0, 0.0, -gravity])
    order = [model.getJointId(name) for name in joint_names]
    index = np.array([model.idx_vs[j] for j in order])
    return model, model.createData(), index


def _states(robot, count=6, seed=0):
    rng = np.random.default_rng(seed)
    lo, hi = robot.position_limits
    lo = np.where(np.isfinite(lo), lo, -np.pi)
    hi = np.where(np.isfinite(hi), hi, np.pi)
    q = lo + (hi - lo) * rng.random((count, robot.dim))
    return q, rng.uniform(-2, 2, q.shape), rng.uniform(-3, 3, q.shape)


def _compare(robot, path, locked, gravity=9.81):
    model, data, index = _pinocchio(path, robot.joint_names, locked, gravity)
    q, v, a = _states(robot)
    mass, tau = robot.metric(q), robot.generalized_force(q, v, a) + robot.gravity_torque(q)
    x = robot.forward_kinematics(q)
    frame = model.getFrameId(robot.tip)
    for k in range(q.shape[0]):
        qp, vp, ap = (np.empty(model.nq) for _ in range(3))
        qp[index], vp[index], ap[index] = q[k], v[k], a[k]
        mp = pin.crba(model, data, qp)
        mp = np.triu(mp) + np.triu(mp, 1).T
        np.testing.assert_allclose(mass[k], mp[np.ix_(index, index)], atol=TOL, rtol=0)
        np.testing.assert_allclose(tau[k], pin.rnea(model, data, qp, vp, ap)[index], atol=TOL)
        np.testing.assert_allclose(
            robot.gravity_torque(q[k]),
            pin.computeGeneralizedGravity(model, data, qp)[index],
            atol=TOL,
        )
        pin.framesForwardKinematics(model, data, qp)
        np.testing.assert_allclose(x[k], data.oMf[frame].translation, atol=TOL)
        np.testing.assert_allclose(robot.tip_rotation(q[k]), data.oMf[frame].rotation, atol=TOL)


@pytest.mark.parametrize("name", sorted(ROBOTS))
def test_catalogue_robot_matches_pinocchio(name):
    robot = load_robot(name)
    _compare(robot, example_robot_data_folder() / ROBOTS[name].urdf, robot.locked)


def test_panda_is_seven_arm_joints_in_tree_order():
    robot = load_robot("panda")
    assert robot.joint_names == tuple(f"panda_joint{i}" for i in range(1, 8))
    assert robot.gravity == 9.81
    np.testing.assert_allclose(robot.velocity_limit, [2.175] * 4 + [2.61] * 3)


def test_locked_joints_at_nonzero_values_match_pinocchio():
    # a revolute joint and a (massive) prismatic finger locked away from 0
    locked = {"panda_joint7": 0.6, "panda_finger_joint1": 0.03, "panda_finger_joint2": 0.01}
    robot = load_robot("panda", lock=locked)
    assert robot.dim == 6
    _compare(robot, example_robot_data_folder() / ROBOTS["panda"].urdf, locked)


def test_joint_order_is_the_callers():
    order = ["panda_joint3", "panda_joint1", "panda_joint2", "panda_joint4", "panda_joint7",
             "panda_joint5", "panda_joint6"]  # fmt: skip
    robot = load_robot("panda", joints=order)
    assert robot.joint_names == tuple(order)
    _compare(robot, example_robot_data_folder() / ROBOTS["panda"].urdf, {})


def test_gravity_is_explicit():
    path = example_robot_data_folder() / ROBOTS["ur5"].urdf
    robot = load_robot("ur5", gravity=9.80665)
    _compare(robot, path, {}, gravity=9.80665)
    weightless = load_robot("ur5", gravity=0.0)
    q, _v, _a = _states(weightless)
    assert not weightless.has_gravity
    np.testing.assert_array_equal(weightless.gravity_torque(q), 0.0)


def test_metric_derivative_is_exact():
    robot = load_robot("ur5")
    q = _states(robot, 2)[0]
    step = 1e-6
    fd = np.stack(
        [(robot.metric(q + step * e) - robot.metric(q - step * e)) / (2 * step)
         for e in np.eye(robot.dim)], axis=-1,
    )  # fmt: skip
    np.testing.assert_allclose(robot.metric_derivative(q), fd, atol=1e-7)


def test_effort_weighting_divides_by_the_limits():
    robot = load_robot("panda", effort_weighted=True)
    plain = load_robot("panda")
    q, v, a = _states(robot)
    np.testing.assert_allclose(
        robot.actuator_effort(q, v, a),
        plain.actuator_effort(q, v, a) / plain.effort_limit,
        rtol=1e-12,
    )
    np.testing.assert_allclose(robot.effort_weight(q[0]), np.diag(plain.effort_limit**-2.0))


def test_linkage_runs_from_root_to_tip():
    robot = load_robot("panda")
    q = _states(robot, 3)[0]
    (line,) = robot.linkage_points(q)
    assert line.shape == (3, robot.dim + 2, 3)
    np.testing.assert_array_equal(line[:, 0], 0.0)
    np.testing.assert_allclose(line[:, -1], robot.forward_kinematics(q))


def test_summary_is_json_safe():
    import json

    data = load_robot("double-pendulum").summary()
    json.dumps(data, allow_nan=False)
    assert data["velocity_limit"] == [None, None]  # exporters' 0 means "not given"
    assert data["tip"] == "link2"


def test_joints_without_origin_or_axis_take_the_urdf_defaults(tmp_path):
    inertia = '<inertia ixx="0.02" iyy="0.03" izz="0.01" ixy="0" ixz="0" iyz="0"/>'
    text = f"""<robot name="bare"><link name="base"/>
      <link name="a"><inertial><origin xyz="0 0.1 -0.2"/><mass value="1.2"/>{inertia}
      </inertial></link>
      <link name="b"><inertial><mass value="0.7"/>{inertia}</inertial></link>
      <joint name="j1" type="revolute"><parent link="base"/><child link="a"/>
        <limit lower="-2" upper="2" effort="9" velocity="3"/></joint>
      <joint name="j2" type="continuous"><parent link="a"/><child link="b"/>
        <origin xyz="0 0 -0.4" rpy="0.3 0 0"/><axis xyz="0 1 0"/></joint>
    </robot>"""
    path = tmp_path / "bare.urdf"
    path.write_text(text)
    robot = load_robot(str(path))  # j1 rotates about x at the base origin (URDF defaults)
    model = pin.buildModelFromXML(text.replace('type="continuous"', 'type="revolute"').replace(
        '<axis xyz="0 1 0"/></joint>', '<axis xyz="0 1 0"/><limit lower="-9" upper="9" '
        'effort="1" velocity="1"/></joint>'))  # fmt: skip
    model.gravity.linear = np.array([0.0, 0.0, -9.81])
    data = model.createData()
    for q in ([0.3, -0.8], [1.1, 2.0]):
        mp = pin.crba(model, data, np.array(q))
        np.testing.assert_allclose(robot.metric(q), np.triu(mp) + np.triu(mp, 1).T, atol=TOL)
        np.testing.assert_allclose(
            robot.gravity_torque(q),
            pin.computeGeneralizedGravity(model, data, np.array(q)),
            atol=TOL,
        )
