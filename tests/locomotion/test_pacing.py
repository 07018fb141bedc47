"""Fixed-curve pacing (fig. 4.11): optimality, the flat-metric closed forms, convergence."""

import numpy as np
import pytest

from geomotion.errors import InvalidParameterError
from geomotion.geometry import FunctionMetric
from geomotion.locomotion import CircleGait, EllipseGait, PolygonGait, build_connection
from geomotion.locomotion.pacing import pace_gait
from geomotion.locomotion.reconstruction import gait_path_length
from geomotion.systems.locomotors import get_locomotor

FLAT = FunctionMetric(
    2,
    lambda q: np.broadcast_to(np.eye(2), q.shape[:-1] + (2, 2)).copy(),
    lambda q: np.zeros(q.shape[:-1] + (2, 2, 2)),
)


def test_a_circle_in_a_flat_metric_is_paced_uniformly():
    result = pace_gait(FLAT, CircleGait([0, 0], 1.0), period=2.0)
    np.testing.assert_allclose(result.metric_speed, np.pi, rtol=1e-8)
    assert result.costs.torque_squared == pytest.approx(result.uniform_costs.torque_squared)


def test_an_ellipse_is_run_slowly_through_its_tight_ends():
    """Like the racetrack (§2.2): slow where the curvature is high, fast on the flat sides."""
    gait = EllipseGait([0, 0], [2.0, 0.5])
    result = pace_gait(FLAT, gait)
    ends = result.metric_speed[[0, len(result.phase) // 2]]
    sides = result.metric_speed[[len(result.phase) // 4, 3 * len(result.phase) // 4]]
    assert np.all(ends < 0.5 * sides.min())
    assert result.costs.torque_squared < result.uniform_costs.torque_squared
    constant = pace_gait(FLAT, gait, cost="pathlength")
    assert result.costs.torque_squared < constant.costs.torque_squared
    np.testing.assert_allclose(constant.metric_speed, constant.metric_speed[0], rtol=1e-12)


def _discrete_cost(rate, aa, ab, bb):
    nxt = np.roll(rate, -1)
    ubar, du = 0.5 * (rate + nxt), (nxt - rate) * len(rate)
    return np.sum(ubar * du**2 * aa + 2 * ubar**2 * du * ab + ubar**3 * bb) / len(rate)


def test_the_inertial_pacing_is_a_local_optimum_of_its_discrete_problem():
    from geomotion.locomotion.pacing import _along

    conn = build_connection(get_locomotor("serpenoid-low-re"))
    gait = CircleGait([0, 0], 4.0, clockwise=True)
    result = pace_gait(conn, gait, nodes=64)
    mid = result.phase + 0.5 / 64
    _, aa, ab, bb = _along(conn, gait, mid)
    best = _discrete_cost(result.rate, aa, ab, bb)
    rng = np.random.default_rng(0)
    for _ in range(10):
        bumped = result.rate * (1 + 1e-3 * rng.normal(size=64))
        # keep the period: rescale so that Σ Δφ / ū is unchanged
        period = lambda u: np.sum(1 / (0.5 * (u + np.roll(u, -1)))) / 64  # noqa: E731
        bumped *= period(bumped) / period(result.rate)
        assert _discrete_cost(bumped, aa, ab, bb) >= best - 1e-15 * abs(best)
    # the metric speed varies more under the inertial pacing than under the path-length one
    constant = pace_gait(conn, gait, cost="pathlength")
    assert np.ptp(result.metric_speed) > 10 * np.ptp(constant.metric_speed)


def test_pacing_converges_with_nodes_and_keeps_the_period():
    conn = build_connection(get_locomotor("high-re-swimmer"))
    gait = EllipseGait([0.1, 0.0], [1.2, 0.6], angle=0.4, clockwise=True)
    costs = [pace_gait(conn, gait, nodes=k).costs.torque_squared for k in (32, 64, 128)]
    assert abs(costs[1] - costs[2]) < 0.3 * abs(costs[0] - costs[2])
    result = pace_gait(conn, gait, period=3.0)
    assert result.paced.period == 3.0
    assert result.costs.path_length == pytest.approx(gait_path_length(conn, gait), rel=1e-3)


def test_bad_pacing_input():
    with pytest.raises(InvalidParameterError, match="corners"):
        pace_gait(FLAT, PolygonGait([[0, 0], [1, 0], [1, 1]]))
    with pytest.raises(InvalidParameterError, match="period"):
        pace_gait(FLAT, CircleGait([0, 0], 1.0), period=0.0)
    with pytest.raises(InvalidParameterError, match="cost"):
        pace_gait(FLAT, CircleGait([0, 0], 1.0), cost="joules")
