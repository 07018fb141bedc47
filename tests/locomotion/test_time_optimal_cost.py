"""The time-optimal cost under a torque limit, C∞ = T·√max‖τ‖, for gaits and fixed-base plans:
closed forms, a brute-force dense maximum, time-scale invariance and the Hölder order
C_i ≤ C_ii ≤ C∞."""

import json

import numpy as np
import pytest
from click.testing import CliRunner
from hypothesis import example, given, settings
from hypothesis import strategies as st

import geomotion as gm
from geomotion.cli import main
from geomotion.costs import peak_effort, trajectory_costs
from geomotion.geometry import FunctionMetric, inverse_dynamics
from geomotion.geometry.peak import refined_maximum
from geomotion.locomotion import CircleGait, build_connection
from geomotion.locomotion.gait_costs import gait_costs
from geomotion.locomotion.paced_gait import PacedGait
from geomotion.planning import plan
from geomotion.systems.locomotors import get_locomotor
from geomotion.trajectory import Trajectory

ROUNDING = 1e-12


def _flat(n=2, mass=1.0):
    return FunctionMetric(
        n,
        lambda q: mass * np.broadcast_to(np.eye(n), q.shape[:-1] + (n, n)).copy(),
        lambda q: np.zeros(q.shape[:-1] + (n, n, n)),
    )


def _curved():
    """M = diag(1 + x², 2 + sin y): a non-constant metric with an exact derivative."""

    def metric(q):
        out = np.zeros(q.shape[:-1] + (2, 2))
        out[..., 0, 0] = 1 + q[..., 0] ** 2
        out[..., 1, 1] = 2 + np.sin(q[..., 1])
        return out

    def derivative(q):
        out = np.zeros(q.shape[:-1] + (2, 2, 2))
        out[..., 0, 0, 0] = 2 * q[..., 0]
        out[..., 1, 1, 1] = np.cos(q[..., 1])
        return out

    return FunctionMetric(2, metric, derivative)


def _ordered(costs):
    c_i, c_ii, c_inf = costs.cost_pointwise, costs.cost_mean_effort, costs.cost_time_optimal
    assert 0 < c_i <= c_ii * (1 + ROUNDING) and c_ii <= c_inf * (1 + ROUNDING)


def _brute_force_peak(norm, start, end, count):
    """Max of ``norm`` on ``count`` equal steps, then ``count`` more steps around the best one."""
    t = np.linspace(start, end, count)
    values = norm(t)
    k = int(np.argmax(values))
    step = (end - start) / (count - 1)
    fine = np.linspace(max(start, t[k] - step), min(end, t[k] + step), count)
    return float(max(values[k], norm(fine).max()))


def _dense_gait_peak(metric, gait, count=20_001):
    def norm(t):
        r, rd, rdd = gait.evaluate(t)
        return np.linalg.norm(inverse_dynamics(metric, r, rd, rdd), axis=-1)

    return _brute_force_peak(norm, 0.0, gait.period, count)


def _dense_plan_peak(system, traj, count=20_001):
    def norm(t):
        q, qd, qdd = traj.evaluate(t)
        return np.linalg.norm(system.actuator_effort(q, qd, qdd), axis=-1)

    return _brute_force_peak(norm, traj.t[0], traj.t[-1], count)


# --- closed forms -----------------------------------------------------------------------------


def test_refined_maximum_finds_a_peak_between_grid_points():
    value, time = refined_maximum(lambda t: np.cos(t - 0.123456789), np.linspace(-3, 3, 13))
    assert value == pytest.approx(1.0, abs=1e-15) and time == pytest.approx(0.123456789, abs=1e-7)
    periodic, where = refined_maximum(
        lambda t: np.sin(2 * np.pi * t) ** 2 + 0.5 * np.cos(2 * np.pi * t), np.arange(7) / 7, 1.0
    )
    # sin² + ½cos: maximum 1 + 1/16 at cos = 1/4
    assert periodic == pytest.approx(17 / 16, abs=1e-14)
    assert np.cos(2 * np.pi * where) == pytest.approx(0.25, abs=1e-6)


def test_refinement_stops_once_the_brackets_are_flat_to_rounding():
    calls = []

    def peaked(t):
        calls.append(np.size(t))
        return 3.0 + np.cos(2.0 * (t - 0.3))

    value, time = refined_maximum(peaked, np.linspace(-1, 1, 17))
    assert value == 4.0 and time == pytest.approx(0.3, abs=1e-6)
    assert len(calls) < 1 + 8  # the grid, then fewer than eight levels
    constant = []
    refined_maximum(lambda t: constant.append(1) or np.ones_like(t), np.linspace(0, 1, 9))
    assert len(constant) == 2  # the grid and one level: flat at once


def test_constant_speed_circle_has_all_three_costs_equal():
    """Flat metric m·I, radius R, period T: ‖τ‖ = m R ω² is constant, so C_i = C_ii = C∞."""
    m, radius, period = 0.7, 1.3, 2.5
    gait = PacedGait.from_gait(CircleGait([0, 0], radius), 24, period=period)
    costs = gait_costs(_flat(mass=m), gait)
    expected = period * np.sqrt(m * radius * (2 * np.pi / period) ** 2)
    assert costs.peak_torque == pytest.approx(m * radius * (2 * np.pi / period) ** 2, rel=1e-12)
    for value in (costs.cost_pointwise, costs.cost_mean_effort, costs.cost_time_optimal):
        assert value == pytest.approx(expected, rel=1e-12)


def test_ellipse_peak_between_the_nodes_is_found_exactly():
    """r = (a cos(ωt + φ), b sin(ωt + φ)), flat metric: max‖τ‖ = ω² max(a, b), at ωt + φ = 0."""
    a, b, period, count = 1.0, 0.4, 1.0, 16
    phase = 0.37 * 2 * np.pi / 256  # the peak falls between the 256 quadrature nodes
    times = np.arange(count) * period / count
    omega = 2 * np.pi / period
    waypoints = np.column_stack(
        [a * np.cos(omega * times + phase), b * np.sin(omega * times + phase)]
    )
    gait = PacedGait(waypoints, period)
    costs = gait_costs(_flat(), gait)
    nodes = np.arange(256) / 256
    r, rd, rdd = gait.evaluate(nodes)
    node_peak = np.linalg.norm(rdd, axis=-1).max()
    assert node_peak < omega**2 * a * (1 - 1e-5)  # the nodes alone miss the peak
    assert costs.peak_torque == pytest.approx(omega**2 * a, rel=1e-13)
    assert costs.cost_time_optimal == pytest.approx(period * np.sqrt(omega**2 * a), rel=1e-13)
    _ordered(costs)


def test_minimum_jerk_point_mass_peak_is_10_over_root_3():
    """q = Δ(10s³ − 15s⁴ + 6s⁵), s = t/T: peak |q̈| = (10/√3)|Δ|/T² at s = (3 ± √3)/6."""
    m, duration, delta = 2.0, 0.8, np.array([0.3, -0.4])
    system = gm.get_system("point-mass", {"m": m})
    zero = np.zeros((2, 2))
    traj = Trajectory(np.array([0.0, duration]), np.array([[0.0, 0.0], delta]), zero, zero)
    peak, when = peak_effort(system, traj)
    expected = m * 10 / np.sqrt(3) * np.linalg.norm(delta) / duration**2
    assert peak == pytest.approx(expected, rel=1e-13)
    assert when / duration == pytest.approx((3 - np.sqrt(3)) / 6, abs=1e-6) or when / (
        duration
    ) == pytest.approx((3 + np.sqrt(3)) / 6, abs=1e-6)
    costs = trajectory_costs(system, traj)
    assert costs.cost_time_optimal == pytest.approx(np.sqrt(m * 10 / np.sqrt(3) * 0.5), rel=1e-13)
    _ordered(costs)


# --- brute force, time scaling ----------------------------------------------------------------


@pytest.fixture(scope="module")
def plans():
    return [
        plan("minitaur", start=[0.14, -0.24], goal=[-0.14, -0.24], duration=0.42),
        plan("prismatic-leg", start=[1, 0], via=[[0, 1]], goal=[-1, 0], knots=60),
        plan("gimbal", start_q=[-1.4, 0.1], goal_q=[1.4, 0.1], knots=40, cost="geodesic"),
        plan("two-link-arm", start_q=[0.2, 0.4], goal_q=[1.0, -0.3], knots=40, cost="pathlength"),
    ]


def test_plan_time_optimal_cost_equals_a_brute_force_dense_maximum(plans):
    for result in plans:
        dense = _dense_plan_peak(result.system, result.trajectory)
        assert result.costs.peak_torque >= dense * (1 - ROUNDING)
        assert result.costs.peak_torque == pytest.approx(dense, rel=1e-9)
        assert result.costs.cost_time_optimal == pytest.approx(
            result.duration * np.sqrt(dense), rel=1e-9
        )
        _ordered(result.costs)
        data = result.to_dict()
        assert data["cost_time_optimal"] == result.costs.cost_time_optimal
        assert data["cost_mean_effort"] == pytest.approx(
            result.duration**0.75 * data["torque_squared"] ** 0.25, rel=1e-14
        )


def test_gait_time_optimal_cost_equals_a_brute_force_dense_maximum():
    conn = build_connection(get_locomotor("floating-snake"))
    for metric, gait in [
        (conn, PacedGait.from_gait(CircleGait([0.3, -0.2], 0.8), 24, period=1.7)),
        (_curved(), PacedGait(np.random.default_rng(3).normal(size=(11, 2)), 0.9)),
    ]:
        costs = gait_costs(metric, gait)
        dense = _dense_gait_peak(metric, gait)
        assert costs.peak_torque >= dense * (1 - ROUNDING)
        assert costs.peak_torque == pytest.approx(dense, rel=1e-9)
        assert costs.cost_time_optimal == pytest.approx(gait.period * np.sqrt(dense), rel=1e-9)
        _ordered(costs)


def test_time_optimal_cost_is_time_scale_invariant():
    waypoints = np.random.default_rng(5).normal(size=(13, 2))
    slow, fast = (
        gait_costs(_curved(), PacedGait(waypoints, 3.0)),
        gait_costs(_curved(), PacedGait(waypoints, 0.5)),
    )
    assert slow.cost_time_optimal == pytest.approx(fast.cost_time_optimal, rel=1e-10)
    assert slow.peak_torque == pytest.approx(fast.peak_torque * (0.5 / 3.0) ** 2, rel=1e-10)


# --- Hölder order -----------------------------------------------------------------------------


@settings(max_examples=40, deadline=None)
@given(
    seed=st.integers(0, 2**32 - 1),
    count=st.integers(3, 24),
    period=st.floats(0.05, 20.0),
    scale=st.floats(1e-3, 3.0),
)
def test_gait_costs_keep_the_hoelder_order(seed, count, period, scale):
    waypoints = scale * np.random.default_rng(seed).normal(size=(count, 2))
    _ordered(gait_costs(_curved(), PacedGait(waypoints, period)))


@settings(max_examples=15, deadline=None)
@given(
    seed=st.integers(0, 2**32 - 1),
    knots=st.integers(2, 6),
    duration=st.floats(0.05, 10.0),
    name=st.sampled_from(["point-mass", "two-link-arm", "gimbal"]),
)
# one knot interval over 8 s: a peak hid between the 16 grid steps of the interval (now ≥ 256)
@example(seed=282857, knots=2, duration=8.0, name="gimbal")
def test_trajectory_costs_keep_the_hoelder_order(seed, knots, duration, name):
    system = gm.get_system(name)
    rng = np.random.default_rng(seed)
    t = np.linspace(0.0, duration, knots)
    q = 0.5 * rng.normal(size=(knots, 2))
    traj = Trajectory(t, q, rng.normal(size=(knots, 2)), rng.normal(size=(knots, 2)) / duration)
    costs = trajectory_costs(system, traj)
    _ordered(costs)
    assert costs.peak_torque >= _dense_plan_peak(system, traj, 20_001) * (1 - ROUNDING)


def test_plan_and_costs_commands_report_the_time_optimal_cost(tmp_path):
    args = ["plan", "minitaur", "--start", "0.14,-0.24", "--goal", "-0.14,-0.24"]
    args += ["--duration", "0.42"]
    text = CliRunner().invoke(main, args).stdout
    (line,) = [row for row in text.splitlines() if "time optimal" in row]
    data = json.loads(CliRunner().invoke(main, [*args, "--json"]).stdout)
    assert f"{data['cost_time_optimal']:.6g} s" in line
    csv = tmp_path / "motion.csv"
    t = np.linspace(0.0, 1.0, 8)
    csv.write_text("t,q1,q2\n" + "".join(f"{x},{0.6 * x},{0.4 * x**2}\n" for x in t))
    costs = json.loads(
        CliRunner().invoke(main, ["costs", "two-link-arm", "--csv", str(csv), "--json"]).stdout
    )
    assert costs["cost_pointwise"] <= costs["cost_mean_effort"] <= costs["cost_time_optimal"]
