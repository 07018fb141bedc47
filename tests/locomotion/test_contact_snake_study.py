"""The contact-weighted snake study (app. A.4–A.5): its optima and its figure helpers."""

import pytest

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
