"""PD tracking of planned trajectories by the full forward dynamics (dissertation §3.4.3)."""

from __future__ import annotations

import json
import math
from pathlib import Path

import matplotlib
import numpy as np
import pytest
import scipy.linalg
import sympy as sp

import geomotion as gm
from geomotion.errors import InvalidParameterError, NotPositiveDefiniteError, SolverError
from geomotion.planning.tracking import TrackingResult, simulate_tracking

matplotlib.use("Agg")

START, GOAL, T_MINITAUR = [0.14, -0.24], [-0.14, -0.24], 0.42


def min_jerk(q0: list[float], q1: list[float], duration: float) -> gm.Trajectory:
    """Rest-to-rest quintic with zero end accelerations (no effort jump at the ends)."""
    n = len(q0)
    return gm.Trajectory(
        t=np.array([0.0, duration]),
        q=np.array([q0, q1], dtype=float),
        qdot=np.zeros((2, n)),
        qddot=np.zeros((2, n)),
    )


def coasting(q0: list[float], v0: list[float], duration: float) -> gm.Trajectory:
    """A trajectory that starts moving (only its initial state matters with zero gains)."""
    q0a, v0a = np.array(q0), np.array(v0)
    return gm.Trajectory(
        t=np.array([0.0, duration]),
        q=np.array([q0a, q0a + duration * v0a]),
        qdot=np.array([v0a, v0a]),
        qddot=np.zeros((2, q0a.size)),
    )


@pytest.fixture(scope="module")
def point_mass() -> gm.Mechanism:
    return gm.get_system("point-mass")


@pytest.fixture(scope="module")
def leg() -> gm.Mechanism:
    return gm.get_system("minitaur")


@pytest.fixture(scope="module")
def minitaur_plans(leg: gm.Mechanism) -> dict[str, gm.PlanResult]:
    return {
        cost: gm.plan(leg, start=START, goal=GOAL, duration=T_MINITAUR, cost=cost, knots=60)
        for cost in ("geodesic", "torque")
    }


@pytest.fixture(scope="module")
def minitaur_default(
    leg: gm.Mechanism, minitaur_plans: dict[str, gm.PlanResult]
) -> dict[str, TrackingResult]:
    return {cost: simulate_tracking(leg, plan) for cost, plan in minitaur_plans.items()}


# --- (1) stiff tracking reproduces the plan -------------------------------------------------------


def test_high_gains_track_a_smooth_trajectory(point_mass: gm.Mechanism) -> None:
    traj = min_jerk([0.0, 0.0], [1.0, 0.5], 1.0)
    loose = simulate_tracking(point_mass, traj, kp=2.0, kd=1.0, commands=100)
    stiff = simulate_tracking(
        point_mass, traj, kp=30.0, kd=100.0, commands=400, velocity_command="planned"
    )
    distance = math.hypot(1.0, 0.5)
    assert stiff.task_error_max is not None and loose.task_error_max is not None
    assert stiff.task_error_max < 0.02 * distance
    assert loose.task_error_max > 10 * stiff.task_error_max
    assert stiff.planned_torque_squared == pytest.approx(720.0 / 7.0 * 0.25 * 5 / 6, rel=1e-9)
    assert stiff.torque_ratio == pytest.approx(1.0, abs=0.02)
    assert abs(loose.torque_ratio - 1.0) > 0.2


def test_high_gains_track_a_torque_plan(point_mass: gm.Mechanism) -> None:
    plan = gm.plan(point_mass, start=[0, 0], goal=[1, 0.5], duration=1.0, cost="torque", knots=6)
    res = simulate_tracking(
        point_mass,
        plan,
        kp=30.0,
        kd=300.0,
        commands=800,
        velocity_command="planned",
        samples_per_command=1,
    )
    assert res.label == "torque"
    assert res.planned_torque_squared == pytest.approx(plan.costs.torque_squared, rel=1e-9)
    # The plan's effort jumps at both ends; PD without feed-forward starts from u = 0 and loses
    # about 4.5/(K_D T / m) of the cost in that transient (1.5 % here).
    assert res.torque_ratio == pytest.approx(1.0, abs=0.02)
    assert res.joint_error_max < 0.01


def test_high_gains_track_the_minitaur(
    leg: gm.Mechanism, minitaur_plans: dict[str, gm.PlanResult]
) -> None:
    plan = minitaur_plans["torque"]
    res = simulate_tracking(
        leg,
        plan,
        kp=30.0,
        kd=4.0,
        commands=768,
        velocity_command="planned",
        samples_per_command=1,
    )
    assert res.torque_ratio == pytest.approx(1.0, abs=0.04)
    assert res.joint_error_max < 0.02
    assert res.task_error_max is not None and res.task_error_max < 0.004
    assert np.max(np.abs(res.final_error)) < 0.02


# --- (2) rest ------------------------------------------------------------------------------


@pytest.mark.parametrize("velocity_command", ["difference", "planned", "zero"])
@pytest.mark.parametrize(("viscous", "coulomb", "tol"), [(0.0, 0.0, 1e-13), (0.1, 0.2, 1e-8)])
def test_commanded_rest_stays_at_rest(
    point_mass: gm.Mechanism, velocity_command: str, viscous: float, coulomb: float, tol: float
) -> None:
    q0 = [0.3, -0.2]
    traj = gm.Trajectory(
        t=np.array([0.0, 0.5]),
        q=np.array([q0, q0]),
        qdot=np.zeros((2, 2)),
        qddot=np.zeros((2, 2)),
    )
    res = simulate_tracking(
        point_mass,
        traj,
        commands=10,
        kp=5.0,
        kd=1.0,
        viscous_friction=viscous,
        coulomb_friction=coulomb,
        settle_time=0.3,
        velocity_command=velocity_command,  # type: ignore[arg-type]
    )
    # Zero up to the rounding of the Hermite interpolant of a constant (≈ 1e-16 in q); the
    # smoothed Coulomb term (slope c/ε = 200 N·s/m at rest) lets the explicit integrator's
    # error control leave noise of ~1e-9 N.
    assert np.max(np.abs(res.u)) < tol
    assert np.max(np.abs(res.qdot)) < tol
    assert np.max(np.abs(res.q - q0)) < 1e-2 * tol
    assert res.torque_squared < tol**2 and res.torque_squared_total < tol**2
    assert res.planned_torque_squared < 1e-20
    assert res.joint_error_max < tol and np.max(np.abs(res.final_error)) < tol


# --- (3) the plant conserves kinetic energy ------------------------------------------------------


@pytest.mark.parametrize(
    ("name", "q0", "v0"),
    [
        ("two-link-arm", [0.3, 1.1], [2.0, -3.0]),
        ("minitaur", [-0.5, -1.6], [2.0, -1.5]),
    ],
)
def test_free_motion_conserves_kinetic_energy(name: str, q0: list[float], v0: list[float]) -> None:
    system = gm.get_system(name)
    res = simulate_tracking(
        system, coasting(q0, v0, 0.3), commands=12, kp=0.0, kd=0.0, settle_time=0.2
    )
    m = system.metric(res.q)
    energy = 0.5 * np.einsum("ti,tij,tj->t", res.qdot, m, res.qdot)
    assert np.all(res.u == 0.0)
    assert np.max(np.abs(energy / energy[0] - 1.0)) < 1e-8
    # The motion is not trivial: the velocity turns (Coriolis and centripetal forces act).
    assert np.max(np.abs(res.qdot - res.qdot[0])) > 0.1


# --- exact zero-order-hold solution of the linear point mass ------------------------------------


@pytest.mark.parametrize("velocity_command", ["difference", "planned", "zero"])
def test_point_mass_matches_exact_zero_order_hold(
    point_mass: gm.Mechanism, velocity_command: str
) -> None:
    """Point mass (m = 1) with viscous friction is linear: each hold interval has a closed form."""
    kp, kd, b, count, per = 40.0, 3.0, 0.7, 25, 4
    traj = min_jerk([0.0, 0.0], [0.4, -0.3], 0.5)
    res = simulate_tracking(
        point_mass,
        traj,
        kp=kp,
        kd=kd,
        viscous_friction=b,
        commands=count,
        samples_per_command=per,
        velocity_command=velocity_command,  # type: ignore[arg-type]
    )
    h = 0.5 / (count - 1)
    t_cmd = h * np.arange(count)
    q_cmd, v_plan, _ = traj.evaluate(t_cmd)
    if velocity_command == "difference":
        v_cmd = np.vstack([np.zeros((1, 2)), np.diff(q_cmd, axis=0) / h])
    elif velocity_command == "planned":
        v_cmd = v_plan
    else:
        v_cmd = np.zeros_like(q_cmd)
    # Per axis, d/dt (q, v, w) = [[0, 1, 0], [-kp, -(kd + b), 1], [0, 0, 0]] (q, v, w) with the
    # constant drive w = kp q_c + kd v_c: the flow over a fraction s of an interval is expm.
    fine = np.linspace(0.0, 1.0, 33)
    a = np.array([[0.0, 1.0, 0.0], [-kp, -(kd + b), 1.0], [0.0, 0.0, 0.0]])
    flows = np.array([scipy.linalg.expm(a * h * s) for s in fine])  # (33, 3, 3)
    expected_q, expected_v, expected_u2 = [], [], 0.0
    state = np.zeros((2, 2))  # axis, (q, v)
    for k in range(count - 1):
        drive = kp * q_cmd[k] + kd * v_cmd[k]
        x0 = np.column_stack([state, drive])  # (axis, 3)
        path = np.einsum("sij,aj->sai", flows, x0)  # (33, axis, 3)
        u = kp * (q_cmd[k] - path[:, :, 0]) + kd * (v_cmd[k] - path[:, :, 1])
        expected_u2 += float(np.sum(scipy.integrate.simpson(u**2, x=h * fine, axis=0)))
        expected_q.append(path[:-1:8, :, 0])
        expected_v.append(path[:-1:8, :, 1])
        state = path[-1, :, :2]
    expected_q.append(state[None, :, 0])
    expected_v.append(state[None, :, 1])
    assert res.t.shape == ((count - 1) * per + 1,)
    assert np.allclose(res.t, np.linspace(0.0, 0.5, res.t.size), rtol=0, atol=1e-12)
    np.testing.assert_allclose(res.q, np.vstack(expected_q), rtol=0, atol=1e-9)
    np.testing.assert_allclose(res.qdot, np.vstack(expected_v), rtol=0, atol=1e-8)
    assert res.torque_squared == pytest.approx(expected_u2, rel=1e-7)
    # The held commands are the plan sampled at the command instants.
    np.testing.assert_array_equal(res.q_command[::per], q_cmd)
    np.testing.assert_allclose(res.qdot_command[:-1:per], v_cmd[:-1], rtol=0, atol=1e-12)
    assert np.all(res.qdot_command[-1] == 0.0)


def test_radau_agrees_with_dop853(point_mass: gm.Mechanism) -> None:
    traj = min_jerk([0.0, 0.0], [0.4, -0.3], 0.5)
    common = dict(kp=40.0, kd=3.0, coulomb_friction=0.3, commands=30, settle_time=0.1)
    a = simulate_tracking(point_mass, traj, method="DOP853", **common)  # type: ignore[arg-type]
    b = simulate_tracking(point_mass, traj, method="Radau", **common)  # type: ignore[arg-type]
    np.testing.assert_allclose(a.q, b.q, rtol=0, atol=1e-7)
    assert a.torque_squared == pytest.approx(b.torque_squared, rel=1e-6)


# --- (4) friction --------------------------------------------------------------------------------


def test_friction_increases_the_error_and_the_effort(point_mass: gm.Mechanism) -> None:
    traj = min_jerk([0.0, 0.0], [1.0, 0.5], 1.0)
    base = dict(kp=20.0, kd=5.0, commands=50, settle_time=1.0)
    free = simulate_tracking(point_mass, traj, **base)  # type: ignore[arg-type]
    viscous = simulate_tracking(point_mass, traj, viscous_friction=2.0, **base)  # type: ignore[arg-type]
    coulomb = simulate_tracking(point_mass, traj, coulomb_friction=0.5, **base)  # type: ignore[arg-type]
    for rubbing in (viscous, coulomb):
        assert np.all(rubbing.joint_error_max_per_joint > 1.05 * free.joint_error_max_per_joint)
        assert np.all(rubbing.joint_error_rms_per_joint > free.joint_error_rms_per_joint)
        assert rubbing.joint_error_rms > free.joint_error_rms
        assert rubbing.torque_squared > free.torque_squared
    # Friction dissipates: the frictionless mass is still ringing after the settle time.
    assert np.linalg.norm(viscous.final_error) < np.linalg.norm(free.final_error)
    # The point mass with viscous friction is linear: the y error is half the x error, as the
    # y displacement is. Coulomb friction has the same magnitude on both axes, so it holds the
    # short axis back relatively more.
    ratio_v = viscous.joint_error_max_per_joint[1] / viscous.joint_error_max_per_joint[0]
    ratio_c = coulomb.joint_error_max_per_joint[1] / coulomb.joint_error_max_per_joint[0]
    assert ratio_v == pytest.approx(0.5, rel=1e-6)
    assert ratio_c > 0.52


# --- (5) the experiment of §3.4.3 at its gains -------------------------------------------------


def test_minitaur_default_gains(
    minitaur_plans: dict[str, gm.PlanResult], minitaur_default: dict[str, TrackingResult]
) -> None:
    geo, tor = minitaur_default["geodesic"], minitaur_default["torque"]
    for cost, res in minitaur_default.items():
        print(
            f"\n{cost}: achieved ∫‖u‖² = {res.torque_squared:.4f}, planned "
            f"{res.planned_torque_squared:.4f} N²m²s; joint error rms "
            f"{np.round(res.joint_error_rms_per_joint, 4)}, "
            f"max {np.round(res.joint_error_max_per_joint, 4)} rad; "
            f"toe error max {res.task_error_max:.4f} m; final {np.round(res.final_error, 4)} rad;"
            f" constraint excess {res.constraint_violation:.3g}; {res.elapsed_s:.2f} s"
        )
        assert res.parameters["commands"] == 384
        assert res.parameters["kp"] == [0.9, 0.9] and res.parameters["kd"] == [0.025, 0.025]
        assert res.parameters["command_interval"] == pytest.approx(0.42 / 383)
        assert res.t.shape == (383 * 4 + 1,)
        assert res.t[-1] == pytest.approx(T_MINITAUR)
        assert res.planned_torque_squared == pytest.approx(
            minitaur_plans[cost].costs.torque_squared, rel=1e-8
        )
        values = (
            res.torque_squared,
            res.joint_error_rms,
            res.joint_error_max,
            *res.joint_error_rms_per_joint,
            *res.joint_error_max_per_joint,
        )
        for value in values:
            assert math.isfinite(value) and value > 0
        assert res.task_error_max is not None and math.isfinite(res.task_error_max)
        # The sampled effort agrees with its integral (a trapezoid on the samples, blind to the
        # jumps at the command instants, vs the integrated state).
        trapezoid = float(np.trapezoid(np.sum(res.u**2, axis=1), res.t))
        assert trapezoid == pytest.approx(res.torque_squared, rel=1e-2)
    # The biased geodesic is the cheaper plan (fig. 3.5e) ...
    assert tor.planned_torque_squared < 0.7 * geo.planned_torque_squared
    # ... and with K_P = 0.9 N·m/rad the 0.73 kg toe lags far behind the 0.42 s plans: the
    # rotation mode's natural period (2π√(M/K_P) ≈ 1.1 s) is longer than the motion.
    assert geo.task_error_max is not None and geo.task_error_max > 0.03
    assert np.max(np.abs(geo.final_error)) > 0.1


def test_to_dict_is_json(minitaur_default: dict[str, TrackingResult]) -> None:
    res = minitaur_default["geodesic"]
    doc = json.loads(json.dumps(res.to_dict()))
    assert doc["label"] == "geodesic" and doc["system"] == "minitaur"
    assert doc["torque_squared"] == res.torque_squared
    assert len(doc["t"]) == res.t.size and len(doc["u"][0]) == 2
    assert doc["parameters"]["velocity_command"] == "difference"
    summary = json.loads(json.dumps(res.scalars()))
    assert "u" not in summary and summary["joint_error_max"] == res.joint_error_max
    assert summary["joint_error_max_per_joint"] == res.joint_error_max_per_joint.tolist()
    assert res.joint_error_max == max(res.joint_error_max_per_joint)


def test_plot_tracking(minitaur_default: dict[str, TrackingResult], tmp_path: Path) -> None:
    from matplotlib.figure import Figure

    from geomotion.plots.fixed_base.tracking import plot_tracking

    runs = [minitaur_default["geodesic"], minitaur_default["torque"]]
    fig = plot_tracking(runs, labels=["geodesic", "biased geodesic"])
    assert isinstance(fig, Figure)
    axes = fig.get_axes()
    assert len(axes) == 5
    assert axes[0].get_title() == "geodesic" and axes[2].get_title() == "biased geodesic"
    assert "N·m" in axes[0].get_ylabel()
    assert axes[-1].get_xlabel() == "time [s]"
    assert len(axes[-1].get_lines()) == 4
    fig.savefig(tmp_path / "tracking.png", dpi=60)
    assert (tmp_path / "tracking.png").stat().st_size > 10_000
    single = plot_tracking(runs[:1]).get_axes()  # one run: no all-runs panel repeating (b)
    assert len(single) == 2 and single[-1].get_xlabel() == "time [s]"
    with pytest.raises(InvalidParameterError, match="labels"):
        plot_tracking(runs, labels=["only one"])
    with pytest.raises(InvalidParameterError, match="at least one"):
        plot_tracking([])


# --- (6) bad input and failures -----------------------------------------------------------------


@pytest.mark.parametrize(
    ("kwargs", "name"),
    [
        ({"commands": 1}, "commands"),
        ({"commands": 2.5}, "commands"),
        ({"commands": True}, "commands"),
        ({"kp": -1.0}, "kp"),
        ({"kp": math.inf}, "kp"),
        ({"kp": [1.0, 2.0, 3.0]}, "kp"),
        ({"kd": math.nan}, "kd"),
        ({"kd": [0.1, -0.1]}, "kd"),
        ({"viscous_friction": -0.1}, "viscous_friction"),
        ({"coulomb_friction": -1.0}, "coulomb_friction"),
        ({"friction_smoothing": 0.0}, "friction_smoothing"),
        ({"settle_time": -0.1}, "settle_time"),
        ({"settle_time": math.nan}, "settle_time"),
        ({"samples_per_command": 0}, "samples_per_command"),
        ({"velocity_command": "central"}, "velocity_command"),
        ({"method": "RK45"}, "method"),
    ],
)
def test_bad_arguments(point_mass: gm.Mechanism, kwargs: dict[str, object], name: str) -> None:
    traj = min_jerk([0.0, 0.0], [1.0, 0.0], 1.0)
    with pytest.raises(InvalidParameterError, match=name):
        simulate_tracking(point_mass, traj, **kwargs)  # type: ignore[arg-type]


def test_bad_trajectory(point_mass: gm.Mechanism, leg: gm.Mechanism) -> None:
    with pytest.raises(InvalidParameterError, match="trajectory"):
        simulate_tracking(point_mass, np.zeros((3, 2)))  # type: ignore[arg-type]
    three = min_jerk([0.0, 0.0, 0.0], [1.0, 0.0, 0.0], 1.0)
    with pytest.raises(InvalidParameterError, match="coordinates"):
        simulate_tracking(leg, three)


def test_singular_metric_is_reported() -> None:
    x = sp.symbols("x", real=True)
    shrinking = gm.Mechanism(
        name="shrinking",
        description="mass that vanishes at x = 1",
        coordinates=(x,),
        coordinate_names=("x",),
        coordinate_units=("m",),
        mass_matrix=sp.Matrix([[1 - x]]),
    )
    with pytest.raises((SolverError, NotPositiveDefiniteError), match="shrinking|M"):
        simulate_tracking(shrinking, coasting([0.0], [2.0], 1.0), kp=0.0, kd=0.0, commands=5)
