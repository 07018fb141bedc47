"""Paced gaits and gait costs: Fourier round trips, invariances, scaling, the C_i pathology."""

import numpy as np
import pytest

from geomotion.geometry import FunctionMetric
from geomotion.locomotion import CircleGait, FourierGait, build_connection
from geomotion.locomotion.gait_costs import gait_costs, gait_trajectory_costs
from geomotion.locomotion.paced_gait import PacedGait, trig_matrices
from geomotion.systems.locomotors import get_locomotor


def flat(n=2):
    return FunctionMetric(
        n,
        lambda q: np.broadcast_to(np.eye(n), q.shape[:-1] + (n, n)).copy(),
        lambda q: np.zeros(q.shape[:-1] + (n, n, n)),
    )


@pytest.mark.parametrize("count", [9, 10, 16, 17])
def test_waypoints_and_fourier_are_the_same_curve(count):
    rng = np.random.default_rng(count)
    gait = PacedGait(rng.normal(size=(count, 2)))
    t = rng.uniform(0, 1, 40)
    r, rd, _ = gait.evaluate(t)
    fourier = gait.to_fourier()
    np.testing.assert_allclose(fourier.point(t), r, atol=1e-12)
    np.testing.assert_allclose(fourier.velocity(t), rd, atol=1e-10)
    np.testing.assert_allclose(gait.evaluate(gait.times)[0], gait.waypoints, atol=1e-12)
    back = PacedGait.from_fourier(fourier, count)
    np.testing.assert_allclose(back.waypoints, gait.waypoints, atol=1e-12)


def test_trig_derivatives_match_finite_differences():
    w = np.random.default_rng(1).normal(size=(12, 3))
    e0, e1, e2 = trig_matrices(12, np.array([0.3 - 1e-5, 0.3, 0.3 + 1e-5]), period=2.0)
    r, rd, rdd = e0 @ w, e1 @ w, e2 @ w
    np.testing.assert_allclose((r[2] - r[0]) / 2e-5, rd[1], rtol=1e-6)
    np.testing.assert_allclose((rd[2] - rd[0]) / 2e-5, rdd[1], rtol=1e-6)


def test_circle_costs_in_a_flat_metric_are_closed_form():
    """Unit circle at constant speed over period T: L = 2π, τ = centripetal, ‖τ‖ = 4π²/T²."""
    gait = PacedGait.from_gait(CircleGait([0, 0], 1.0), 32, period=2.0)
    costs = gait_costs(flat(), gait)
    assert costs.path_length == pytest.approx(2 * np.pi, rel=1e-10)
    tau = 4 * np.pi**2 / 4.0
    assert costs.torque_squared == pytest.approx(tau**2 * 2.0, rel=1e-10)
    assert costs.cost_pointwise == pytest.approx(np.sqrt(tau) * 2.0, rel=1e-10)
    assert costs.cost_mean_effort == pytest.approx(2.0**0.75 * (tau**2 * 2.0) ** 0.25, rel=1e-10)


@pytest.mark.parametrize("name", ["floating-snake", "low-re-swimmer"])
def test_inertial_costs_are_time_scale_invariant_and_torque_is_not(name):
    conn = build_connection(get_locomotor(name))
    waypoints = CircleGait([0.3, -0.2], 0.8).point(np.arange(24) / 24)
    slow, fast = PacedGait(waypoints, 3.0), PacedGait(waypoints, 0.5)
    a, b = gait_costs(conn, slow), gait_costs(conn, fast)
    for key in ("path_length", "cost_pointwise", "cost_mean_effort"):
        assert getattr(a, key) == pytest.approx(getattr(b, key), rel=1e-10)
    assert a.torque_squared == pytest.approx(b.torque_squared * (0.5 / 3.0) ** 3, rel=1e-10)


def test_scaling_effect_drag_cost_linear_inertial_cost_square_root():
    """§4.5.1: circles of radius r — path length ∝ r, inertial cost ∝ √r (flat metric)."""
    radii = np.array([0.25, 0.5, 1.0, 2.0])
    costs = [gait_costs(flat(), PacedGait.from_gait(CircleGait([0, 0], r), 32)) for r in radii]
    lengths = np.array([c.path_length for c in costs])
    inertial = np.array([c.cost_mean_effort for c in costs])
    np.testing.assert_allclose(np.diff(np.log(lengths)) / np.diff(np.log(radii)), 1.0, atol=1e-9)
    np.testing.assert_allclose(np.diff(np.log(inertial)) / np.diff(np.log(radii)), 0.5, atol=1e-9)


def test_scaling_effect_on_a_real_metric_is_close_to_the_flat_law():
    conn = build_connection(get_locomotor("high-re-swimmer"))
    radii = np.array([0.05, 0.1, 0.2])
    costs = [gait_costs(conn, PacedGait.from_gait(CircleGait([0, 0], r), 32)) for r in radii]
    slope_l = np.diff(np.log([c.path_length for c in costs])) / np.diff(np.log(radii))
    slope_i = np.diff(np.log([c.cost_mean_effort for c in costs])) / np.diff(np.log(radii))
    np.testing.assert_allclose(slope_l, 1.0, atol=0.02)
    np.testing.assert_allclose(slope_i, 0.5, atol=0.02)


def coast_and_kick(eps, samples=20000):
    """A unit square at unit speed, coasting on straight (geodesic) edges and turning each corner
    by a smooth kick of duration eps; returns costs in the flat metric (period 4 + 4 eps)."""
    edge_time = 1.0
    period = 4 * (edge_time + eps)
    t = (np.arange(samples) + 0.5) * period / samples
    local = np.mod(t, edge_time + eps)
    side = np.floor_divide(t, edge_time + eps).astype(int)
    # heading turns by π/2 during the kick with a smooth (cosine) profile
    turn = np.where(local < edge_time, 0.0, 0.5 * (1 - np.cos(np.pi * (local - edge_time) / eps)))
    dturn = np.where(
        local < edge_time, 0.0, 0.5 * np.pi / eps * np.sin(np.pi * (local - edge_time) / eps)
    )
    heading = (side + turn) * np.pi / 2
    rd = np.column_stack([np.cos(heading), np.sin(heading)])
    rdd = (np.pi / 2) * dturn[:, None] * np.column_stack([-np.sin(heading), np.cos(heading)])
    r = np.zeros_like(rd)  # positions do not enter a flat metric's costs
    return gait_trajectory_costs(flat(), np.full(samples, period / samples), r, rd, rdd, period)


def test_pointwise_cost_rewards_coast_and_kick_without_bound_but_mean_effort_does_not():
    """C_i → 0 as the kicks get shorter (its infimum over pacings is zero); C_ii → ∞."""
    eps = np.array([0.2, 0.05, 0.0125])
    results = [coast_and_kick(e) for e in eps]
    ci = np.array([c.cost_pointwise for c in results])
    cii = np.array([c.cost_mean_effort for c in results])
    assert np.all(np.diff(ci) < 0) and ci[-1] < 0.6 * ci[0]
    np.testing.assert_allclose(ci[:-1] / ci[1:], 2.0, rtol=0.05)  # ∝ √ε
    assert np.all(np.diff(cii) > 0)
    # the same square path at constant speed with no kicks is impossible; the smooth circle of
    # the same length sits between: C_ii is bounded below by a positive number there
    circle = gait_costs(flat(), PacedGait.from_gait(CircleGait([0, 0], 2 / np.pi), 64, 4.0))
    assert circle.cost_mean_effort > 0.5


def test_fourier_gait_round_trip_from_an_existing_gait():
    gait = FourierGait([0.1, 0.2], [[0.5, 0.0], [0.1, 0.05]], [[0.0, 0.4], [0.02, 0.0]])
    paced = PacedGait.from_fourier(gait, 9)
    back = paced.to_fourier()
    np.testing.assert_allclose(back.cos[:2], gait.cos, atol=1e-12)
    np.testing.assert_allclose(back.sin[:2], gait.sin, atol=1e-12)
