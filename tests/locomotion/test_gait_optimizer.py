"""The geometric gait optimizer: exact gradients, optima, bounds, bad input, CLI contract."""

import json

import numpy as np
import pytest
from click.testing import CliRunner

from geomotion.cli import main
from geomotion.errors import InvalidParameterError
from geomotion.locomotion import (
    CircleGait,
    EllipseGait,
    FourierGait,
    build_connection,
    exact_displacement,
)
from geomotion.locomotion.gait_optimizer import optimize_gait
from geomotion.locomotion.gait_problem import GaitProblem, self_intersects
from geomotion.locomotion.paced_gait import PacedGait
from geomotion.systems.locomotors import get_locomotor


@pytest.fixture(scope="module")
def low_re():
    return build_connection(get_locomotor("low-re-swimmer"))


def initial(radius=1.0, count=16, centre=(0.0, 0.0)):
    return PacedGait.from_gait(CircleGait(list(centre), radius, clockwise=True), count)


def test_vectorised_prefix_and_suffix_products_are_the_sequential_ones():
    from geomotion.locomotion.gait_problem import _products
    from geomotion.locomotion.reconstruction import se2_compose

    poses = np.random.default_rng(4).normal(size=(40, 3)) * [0.3, 0.2, 1.5]
    prefix, suffix = _products(poses)
    expected_prefix, expected_suffix = np.zeros((41, 3)), np.zeros((41, 3))
    for k in range(40):
        expected_prefix[k + 1] = se2_compose(expected_prefix[k], poses[k])
        expected_suffix[39 - k] = se2_compose(poses[39 - k], expected_suffix[40 - k])
    np.testing.assert_allclose(prefix, expected_prefix, atol=1e-13)
    np.testing.assert_allclose(suffix, expected_suffix, atol=1e-13)


@pytest.mark.parametrize("name", ["low-re-swimmer", "floating-snake"])
def test_exact_gradients_against_finite_differences(name):
    conn = build_connection(get_locomotor(name))
    problem = GaitProblem(conn, 12)
    w = initial(0.8, 12, (0.3, -0.2)).waypoints
    d = np.random.default_rng(2).normal(size=w.shape)
    h = 1e-6
    g, dg = problem.displacement(w)
    fd = (problem.displacement(w + h * d)[0] - problem.displacement(w - h * d)[0]) / (2 * h)
    np.testing.assert_allclose(np.einsum("cmk,mk->c", dg, d), fd, rtol=1e-6, atol=1e-9)
    for fn in (problem.path_length, problem.mean_effort):
        value, grad = fn(w)
        fd = (fn(w + h * d)[0] - fn(w - h * d)[0]) / (2 * h)
        assert np.sum(grad * d) == pytest.approx(fd, rel=1e-6)
    cross, jac = problem.star_constraints(w, -1.0)
    fd = (
        problem.star_constraints(w + h * d, -1.0)[0] - problem.star_constraints(w - h * d, -1.0)[0]
    ) / (2 * h)
    np.testing.assert_allclose(np.einsum("cmk,mk->c", jac, d), fd, atol=1e-7)
    # the fixed-step Magnus displacement is the adaptive one to high accuracy
    exact = exact_displacement(conn, PacedGait(w).as_gait())
    np.testing.assert_allclose(g, exact, atol=1e-4 * np.max(np.abs(exact)))


def test_max_efficiency_gait_is_the_same_from_different_starts(low_re):
    a = optimize_gait(low_re, initial(1.0))
    b = optimize_gait(
        low_re, PacedGait.from_gait(EllipseGait([0.1, -0.1], [1.1, 0.7], 0.5, True), 16)
    )
    for res in (a, b):
        assert res.success and not res.self_intersecting
        assert abs(res.displacement[2]) < 1e-8
        assert res.efficiency > 1.05 * res.initial_efficiency
        curve = res.gait.evaluate(np.linspace(0, 1, 200))[0]
        assert np.all(np.abs(curve) <= 2.0 + 1e-6)
    assert a.efficiency == pytest.approx(b.efficiency, rel=1e-4)
    # IPOPT with exact Hessians on the same discrete objective reached 0.064198 (issue note)
    assert a.efficiency == pytest.approx(0.064198, rel=2e-4)


def test_max_displacement_is_larger_but_less_efficient(low_re):
    eff = optimize_gait(low_re, initial(1.0))
    disp = optimize_gait(low_re, initial(1.0), objective="displacement")
    assert np.hypot(*disp.displacement[:2]) > np.hypot(*eff.displacement[:2])
    assert disp.efficiency < eff.efficiency
    assert not disp.self_intersecting


def test_floating_snake_turning_gait_presses_on_the_shape_bounds():
    conn = build_connection(get_locomotor("floating-snake"))
    res = optimize_gait(conn, initial(0.6, 16, (1.2, 1.2)), direction="theta", cost="inertial")
    assert res.success
    assert res.efficiency > 2 * res.initial_efficiency
    assert {b["side"] for b in res.active_bounds} == {"upper"}
    data = res.to_dict()
    assert data["cost_mean_effort"] == pytest.approx(res.cost)
    assert data["cost_pointwise"] > 0


def test_bad_gait_problems(low_re):
    with pytest.raises(InvalidParameterError, match="shape range"):
        optimize_gait(low_re, initial(2.5))
    com_snake = build_connection(get_locomotor("floating-snake", frame="com"))
    with pytest.raises(InvalidParameterError, match="no net x motion"):
        optimize_gait(com_snake, initial(1.0))
    eight = PacedGait.from_fourier(
        FourierGait([0, 0], [[0.8, 0.0], [0.0, 0.0]], [[0.0, 0.0], [0.0, 0.6]]), 16
    )
    assert self_intersects(eight.evaluate(np.linspace(0, 1, 64, endpoint=False))[0])
    with pytest.raises(InvalidParameterError, match="crosses itself"):
        optimize_gait(low_re, eight)
    with pytest.raises(InvalidParameterError, match="objective"):
        optimize_gait(low_re, initial(1.0), objective="speed")


def test_gait_cli_contract(tmp_path):
    png = tmp_path / "gait.png"
    result = CliRunner().invoke(
        main,
        [
            "gait",
            "low-re-swimmer",
            "--objective",
            "efficiency",
            "--direction",
            "x",
            "--cost",
            "inertial",
            "--waypoints",
            "12",
            "--plot",
            str(png),
            "--json",
        ],
    )
    assert result.exit_code == 0, result.output
    data = json.loads(result.output)
    for key in (
        "displacement",
        "cost",
        "efficiency",
        "waypoints",
        "times",
        "active_bounds",
        "iterations",
        "solve_time_s",
        "success",
        "cost_pointwise",
        "cost_mean_effort",
    ):
        assert key in data
    # --waypoints is the first solve's count; the refinement may double it (issue 13)
    assert data["refinement"][0]["waypoints"] == 12 and data["success"] is True
    assert len(data["waypoints"]) == data["waypoint_count"] >= 12
    assert png.stat().st_size > 1000
    bad = CliRunner().invoke(main, ["gait", "low-re-swimmer", "--initial", "square:1"])
    assert bad.exit_code == 2 and bad.output.startswith("error:")


def test_soap_bubble_flow_and_the_nlp_reach_the_same_optimum(low_re):
    """The dissertation's gradient flow (eq. 4.16) and SLSQP on the same discrete objective."""
    from geomotion.locomotion.soap_bubble import soap_bubble_flow, soap_bubble_terms

    start = initial(1.0, 12)
    flow = soap_bubble_flow(low_re, start, tolerance=1e-6)
    flowed, eta, iterations = flow.gait, flow.value, flow.iterations
    assert flow.converged
    nlp = optimize_gait(low_re, start)
    assert iterations > 1
    assert eta == pytest.approx(nlp.efficiency, rel=2e-4)
    # at the equilibrium the pressure and the stiffness balance (eq. 4.17)
    terms = soap_bubble_terms(GaitProblem(low_re, 12), flowed.waypoints)
    assert np.max(np.abs(terms.pressure - terms.stiffness)) < 0.06 * np.max(np.abs(terms.pressure))
    assert terms.displacement / terms.cost == pytest.approx(eta, rel=1e-2)


def test_optimize_gait_by_the_soap_bubble_flow_matches_the_nlp(low_re):
    """method="soap-bubble" returns a full result at the NLP's optimum (efficiency)."""
    start = initial(1.0, 12)
    flow = optimize_gait(low_re, start, method="soap-bubble", max_iterations=3000)
    nlp = optimize_gait(low_re, start)
    assert flow.success and flow.method == "soap-bubble" and not flow.self_intersecting
    assert flow.efficiency == pytest.approx(nlp.efficiency, rel=2e-3)
    assert abs(flow.displacement[2]) < 1e-2 * np.hypot(*flow.displacement[:2])
    assert flow.to_dict()["method"] == "soap-bubble"


def test_soap_bubble_displacement_flow_grows_the_gait_and_reports_an_unsettled_flow(low_re):
    """Pressure alone (ẇ = ∇g) enlarges the gait; a flow cut short is not called an optimum."""
    start = initial(0.5, 8)
    cut = optimize_gait(
        low_re, start, objective="displacement", method="soap-bubble", max_iterations=60
    )
    nlp = optimize_gait(low_re, start, objective="displacement")
    assert not cut.success and "did not settle" in cut.status
    moved = np.hypot(*cut.displacement[:2])
    assert 2 * np.hypot(*cut.initial_displacement[:2]) < moved <= np.hypot(*nlp.displacement[:2])
    assert not cut.self_intersecting


def test_unknown_method_and_no_iterations_are_refused(low_re):
    with pytest.raises(InvalidParameterError, match="method"):
        optimize_gait(low_re, initial(), method="newton")
    with pytest.raises(InvalidParameterError, match="max_iterations"):
        optimize_gait(low_re, initial(), max_iterations=0)


def test_cli_gait_soap_bubble(tmp_path):
    out = CliRunner().invoke(
        main,
        ["gait", "low-re-swimmer", "--method", "soap-bubble", "--waypoints", "12", "--json"],
    )
    assert out.exit_code == 0, out.output
    data = json.loads(out.output)
    assert data["method"] == "soap-bubble" and data["success"] is True
    assert data["efficiency"] > data["initial_efficiency"]
    short = CliRunner().invoke(
        main, ["gait", "low-re-swimmer", "--method", "soap-bubble", "--max-iterations", "3"]
    )
    assert short.exit_code == 2 and "did not converge" in short.output


@pytest.mark.parametrize("method", ["nlp", "soap-bubble"])
def test_progress_reports_every_iteration_of_every_level(low_re, method):
    seen = []
    result = optimize_gait(
        low_re, initial(1.0, 8), method=method, max_iterations=400, progress=seen.append
    )
    levels = sorted({p.level for p in seen})
    assert levels == list(range(len(result.refinement)))
    total = 0
    for index, level in enumerate(result.refinement):
        mine = [p for p in seen if p.level == index]
        assert [p.iteration for p in mine] == list(range(1, len(mine) + 1))
        assert {p.waypoints for p in mine} == {level["waypoints"]}
        total += len(mine)
    assert total == result.iterations
    # the first level's last report is the discrete objective of its optimum over the start's
    first = [p for p in seen if p.level == 0][-1]
    assert first.relative_objective == pytest.approx(
        result.refinement[0]["objective"] / result.initial_efficiency, rel=2e-2
    )
    assert "waypoints" in first.summary()


def test_a_raising_progress_callback_stops_the_optimisation(low_re):
    class Stop(Exception):
        pass

    def stop_at_three(progress):
        if progress.iteration == 3:
            raise Stop

    with pytest.raises(Stop):
        optimize_gait(low_re, initial(1.0, 8), progress=stop_at_three)
    with pytest.raises(InvalidParameterError, match="progress"):
        optimize_gait(low_re, initial(1.0, 8), progress=3)


def test_a_trial_step_outside_the_models_domain_is_penalised_not_raised():
    from geomotion.errors import SingularConfigurationError
    from geomotion.locomotion.gait_nlp import _PENALTY, _outside_domain

    def model(x):
        if x[0] > 1:
            raise InvalidParameterError("shape values must be within ±80")
        if x[0] < -1:
            raise SingularConfigurationError("the locked inertia is singular")
        if x[0] == 0:
            raise ZeroDivisionError("a genuine bug is not hidden")
        return float(x[0]), np.ones_like(x)

    guarded = _outside_domain(lambda x: (_PENALTY, np.zeros_like(x)))(model)
    assert guarded(np.array([0.5]))[0] == 0.5
    assert guarded(np.array([2.0]))[0] == _PENALTY
    assert guarded(np.array([-2.0]))[0] == _PENALTY
    with pytest.raises(ZeroDivisionError):
        guarded(np.array([0.0]))


def test_four_wavelength_serpenoid_whose_line_search_left_the_domain_is_optimised():
    # SLSQP's line search tried a curve at 10⁴ rad/m (the model refuses beyond ±80) and the
    # optimisation raised; the step is now rejected by the penalty and the optimum found
    from geomotion.studies.contact_snake import optimise_contact_case

    case = optimise_contact_case("normal", 4.0, 4.0)
    for objective in ("displacement", "efficiency"):
        assert case[objective]["moved"] > 0.01
        assert np.all(np.abs(np.asarray(case[objective]["waypoints"])) <= 8.0 + 1e-6)
