"""The contact-weighted snake study (app. A.4–A.5): its optima and its figure helpers."""

import numpy as np
import pytest

from geomotion.empirical.cartographic import cartographic_map
from geomotion.plots.contact_snake import chart_points
from geomotion.studies.contact_snake import optimise_contact_case


@pytest.fixture(scope="module")
def one_wave():
    return {c: optimise_contact_case(c, 1.0, 4.0) for c in ("normal", "elbow-up")}


def test_optima_are_converged_and_ordered(one_wave):
    for case in one_wave.values():
        for objective in ("displacement", "efficiency"):
            assert case[objective]["success"]
        # the max-displacement gait moves further, the max-efficiency gait is more efficient
        assert case["displacement"]["moved"] >= case["efficiency"]["moved"]
        assert case["efficiency"]["efficiency"] >= case["displacement"]["efficiency"]
    # app. A.5: elbow-up contact is the more efficient and moves further
    up, normal = one_wave["elbow-up"], one_wave["normal"]
    assert up["efficiency"]["efficiency"] > 1.5 * normal["efficiency"]["efficiency"]
    assert up["displacement"]["moved"] > normal["displacement"]["moved"]


def test_more_wavelengths_move_less_at_the_same_curvature_bound(one_wave):
    two = optimise_contact_case("normal", 2.0, 4.0)
    assert two["displacement"]["moved"] < 0.6 * one_wave["normal"]["displacement"]["moved"]


def test_chart_points_hit_the_relaxed_nodes():
    axes = (np.linspace(-1, 1, 7), np.linspace(-2, 2, 9))
    metric = np.broadcast_to(np.diag([4.0, 1.0]), (7, 9, 2, 2)).copy()
    chart = cartographic_map(axes, metric)
    nodes = np.array([[axes[0][1], axes[1][2]], [axes[0][5], axes[1][7]]])
    expected = chart.normalized_positions[[1, 5], [2, 7]]
    np.testing.assert_allclose(chart_points(chart, nodes), expected, atol=1e-12)
