"""The contact-weighted snake study (app. A.4–A.5): its optima and its figure helpers."""

import numpy as np
import pytest

from geomotion.blas import small_matrix_kernel
from geomotion.studies._contact_runs import OBJECTIVES, _expected_s, _height_field, height_panel
from geomotion.studies.contact_snake import _cases, optimise_contact_case
from geomotion.studies.locomotion._shared import clear_shared_work, shared_calls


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


def _old_case(contact, wavelengths, sharpness, bound):
    """The study's optimisation as it was written before its work was shared (issue 16)."""
    from geomotion.locomotion import CircleGait, PacedGait, build_connection
    from geomotion.locomotion.gait_optimizer import optimize_gait
    from geomotion.systems.locomotors import get_locomotor

    params = {"contact": contact, "wavelengths": wavelengths, "sharpness": sharpness}
    span = (-bound, bound)
    conn = build_connection(get_locomotor("contact-snake", params), shape_range=span)
    start = PacedGait.from_gait(CircleGait([0.0, 0.0], 3.0 * bound / 8.0, clockwise=True), 16)
    return {
        objective: optimize_gait(
            conn, start, objective=objective, shape_range=span, max_waypoints=16
        )
        for objective in ("displacement", "efficiency")
    }


def test_a_shared_case_is_the_direct_optimisation():
    clear_shared_work()
    case = optimise_contact_case("normal", 4.0, 4.0, 32.0)  # both optima side by side
    for objective, res in _old_case("normal", 4.0, 4.0, 32.0).items():
        mine = case[objective]
        assert mine["waypoints"] == res.gait.waypoints.tolist()
        assert mine["moved"] == float(np.hypot(*res.displacement[:2]))
        assert (mine["efficiency"], mine["iterations"]) == (res.efficiency, res.iterations)
        assert mine["path_length"] == res.costs.path_length
        assert mine["bounds"] == bool(res.active_bounds) and mine["success"] == res.success
    assert optimise_contact_case("normal", 4.0, 4.0, 32.0) == case  # kept: the same numbers


def test_pool_height_fields_are_the_direct_ones():
    clear_shared_work()
    panels = [("normal", 2.0), ("elbow-up", 3.0)]
    shared_calls([(_height_field, {"contact": c, "wavelengths": n}) for c, n in panels])
    for contact, n in panels:
        panel = height_panel(contact, n, [[0.0, 0.0], [1.0, 1.0]])
        direct = small_matrix_kernel(_height_field)(contact, n)  # one BLAS thread, as the pool
        np.testing.assert_array_equal(panel["ccf"], direct["ccf"])
        np.testing.assert_array_equal(panel["chart"].positions, direct["chart"].positions)
        assert panel["chart"].distortion_after == direct["chart"].distortion_after
        np.testing.assert_array_equal(panel["gait"], [[0.0, 0.0], [1.0, 1.0]])
    clear_shared_work()


def test_the_slowest_optimisations_start_first():
    cases = _cases(False)[3]
    order = sorted(((c, o) for c in cases for o in OBJECTIVES), key=lambda job: -_expected_s(*job))
    assert all(c[0] == "elbow-down" and o == "efficiency" for c, o in order[:4])
    assert {c for c, _ in order} == set(cases)


def _row(contact, n, moved, eta, converged=True):
    optimum = {"moved": moved, "efficiency": eta, "success": converged}
    return {"contact": contact, "wavelengths": n, "sharpness": 4.0,
            "displacement": dict(optimum), "efficiency": {**optimum, "success": True}}  # fmt: skip


def test_a_trend_resting_on_an_unconverged_optimum_is_not_counted_as_reproduced():
    from geomotion.studies.contact_snake import _contact_claims

    contacts = ("normal", "elbow-up")
    fixed = [_row("normal", 1.0, 0.20, 0.25), _row("normal", 2.0, 0.17, 0.24),
             _row("elbow-up", 1.0, 0.47, 0.76), _row("elbow-up", 2.0, 0.40, 0.70)]  # fmt: skip
    claims, _ = _contact_claims(fixed, fixed, [], contacts)
    trend = next(c for c in claims if c.statement.startswith("more wavelengths"))
    assert trend.verdict == "reproduced" and trend.note == ""
    fixed[3] = _row("elbow-up", 2.0, 0.40, 0.70, converged=False)
    claims, _ = _contact_claims(fixed, fixed, [], contacts)
    trend = next(c for c in claims if c.statement.startswith("more wavelengths"))
    assert trend.verdict == "not reproduced"
    assert "did not converge for elbow-up n = 2" in trend.note
    furthest = next(c for c in claims if "moves furthest" in c.statement)
    assert furthest.verdict == "reproduced"  # it rests on the n = 1 optima only


def _synthetic_optimum(moved: float, success: bool) -> dict:
    from types import SimpleNamespace

    return {"result": SimpleNamespace(displacement=np.array([moved, 0.0, 0.0]), success=success)}


def test_the_furthest_converged_start_is_kept_else_the_first():
    from geomotion.studies._contact_runs import RESTART_RADII, START_RADIUS, _furthest

    first = _synthetic_optimum(0.30, False)  # further, but SLSQP did not converge there
    kept, starts = _furthest([first, _synthetic_optimum(0.12, True), _synthetic_optimum(0.2, True)])
    assert kept["start_radius"] == RESTART_RADII[1] and kept["result"].displacement[0] == 0.2
    assert [s["radius"] for s in starts] == [START_RADIUS, *RESTART_RADII]
    assert [s["success"] for s in starts] == [False, True, True]
    kept, _ = _furthest([first, _synthetic_optimum(0.4, False), _synthetic_optimum(0.5, False)])
    assert kept["start_radius"] == START_RADIUS and kept["result"] is first["result"]
    kept, starts = _furthest([_synthetic_optimum(0.1, True)])
    assert kept["start_radius"] == START_RADIUS and len(starts) == 1


def test_an_unconverged_maximum_displacement_optimisation_starts_again(monkeypatch):
    import geomotion.studies._contact_runs as runs

    calls = []

    def fake_shared_calls(batch):
        out = []
        for _fn, kwargs in batch:
            calls.append((kwargs["objective"], kwargs["radius"]))
            converged = kwargs["objective"] == "efficiency" or kwargs["radius"] != 3.0
            optimum = _synthetic_optimum(kwargs["radius"] / 10, converged)
            res = optimum["result"]
            res.efficiency, res.iterations, res.active_bounds = 1.0, 5, []
            res.costs = type("C", (), {"path_length": 1.0})()
            res.gait = type("G", (), {"waypoints": np.zeros((2, 2))})()
            out.append({**optimum, "wall_s": 0.1})
        return out

    monkeypatch.setattr(runs, "shared_calls", fake_shared_calls)
    case = runs.optimise_contact_case("elbow-down", 1.0, 4.0)
    assert sorted(calls) == sorted(
        [("displacement", 3.0), ("efficiency", 3.0), ("displacement", 2.0), ("displacement", 4.0)]
    )
    assert case["displacement"]["start_radius"] == 4.0 and case["displacement"]["success"]
    assert [s["radius"] for s in case["displacement_starts"]] == [3.0, 2.0, 4.0]
