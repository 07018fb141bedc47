"""Drake's start–stop peer: feasibility, a closed form, and agreement with Pinocchio's RNEA."""

import sys

import numpy as np
import pytest

from geomotion.errors import InvalidParameterError

pytest.importorskip("pydrake")
pytest.importorskip("pinocchio")

from geomotion.robots.drake_peer import drake_start_stop  # noqa: E402
from geomotion.robots.rescoring import PinocchioScorer, score_trajectory  # noqa: E402

from ._peer_urdfs import pendulum, rotor, two_link  # noqa: E402

NAMES = ["elbow", "shoulder"]  # not the tree order, on purpose
START, GOAL = np.array([0.0, 0.0]), np.array([1.0, 0.5])
VMAX = np.array([2.0, 1.0])


@pytest.fixture(scope="module")
def two_link_solution():
    return drake_start_stop(two_link(), NAMES, START, GOAL, 1.0, velocity_limits=VMAX)


def test_rest_to_rest_rotor_matches_the_closed_form():
    inertia, theta, duration = 0.3, 1.2, 0.8
    exact = 12 * inertia**2 * theta**2 / duration**3
    sol = drake_start_stop(rotor(inertia), ["spin"], [0.0], [theta], duration, knots=50)
    assert sol.success, sol.message
    assert sol.reported_cost == pytest.approx(exact, rel=0.01)
    scorer = PinocchioScorer(rotor(inertia), ["spin"])
    assert score_trajectory(scorer, sol.trajectory, duration).torque_squared == pytest.approx(
        exact, rel=0.01
    )
    # the optimum is the cubic θ(3s² − 2s³): a constant jerk, a linear torque
    s = sol.t / duration
    np.testing.assert_allclose(sol.q[:, 0], theta * (3 * s**2 - 2 * s**3), atol=1e-3)


def test_two_link_solution_is_feasible(two_link_solution):
    sol = two_link_solution
    assert sol.success, sol.message
    assert sol.iterations > 0
    assert sol.t.shape == (50,) and sol.q.shape == sol.qdot.shape == sol.u.shape == (50, 2)
    np.testing.assert_allclose(sol.t[[0, -1]], [0.0, 1.0])
    np.testing.assert_allclose(sol.q[0], START, atol=1e-9)
    np.testing.assert_allclose(sol.q[-1], GOAL, atol=1e-9)
    np.testing.assert_allclose(sol.qdot[[0, -1]], 0.0, atol=1e-9)
    assert np.all(np.abs(sol.qdot) <= VMAX + 1e-6)
    assert np.max(np.abs(sol.qdot[:, 0])) > 0.99 * VMAX[0]  # the elbow limit is active
    assert "state_spline" not in sol.to_dict() and "Drake" in sol.summary()


def test_drake_efforts_are_pinocchio_inverse_dynamics_and_the_costs_agree(two_link_solution):
    sol = two_link_solution
    scorer = PinocchioScorer(two_link(), NAMES)
    q, qd, qdd = sol.trajectory(sol.t)
    np.testing.assert_allclose(q, sol.q, atol=1e-12)
    np.testing.assert_allclose(qd, sol.qdot, atol=1e-12)
    # at the knots the Hermite spline's slope is Drake's forward dynamics of (x_k, u_k)
    np.testing.assert_allclose(scorer.inverse_dynamics(q, qd, qdd), sol.u, atol=1e-6)
    rescored = score_trajectory(scorer, sol.trajectory, 1.0).torque_squared
    assert rescored == pytest.approx(sol.reported_cost, rel=0.01)


def test_a_locked_joint_gives_the_plain_double_pendulum(two_link_solution):
    locked = drake_start_stop(two_link(middle=True), NAMES, START, GOAL, 1.0, velocity_limits=VMAX)
    assert locked.reported_cost == pytest.approx(two_link_solution.reported_cost, rel=1e-6)
    np.testing.assert_allclose(locked.q, two_link_solution.q, atol=1e-5)


def test_weight_scales_the_cost_and_a_stay_beats_holding_against_gravity():
    common = dict(q_start=[0.0], q_goal=[0.6], duration=1.0, knots=21)
    free = drake_start_stop(pendulum(), ["swing"], gravity=0.0, **common)
    weighted = drake_start_stop(pendulum(), ["swing"], gravity=0.0, effort_weight=[4.0], **common)
    assert weighted.reported_cost == pytest.approx(4 * free.reported_cost, rel=1e-6)
    # staying at q0 for T: holding still costs T (m g l sin q0)²; dipping toward the bottom and
    # back costs less, symmetrically in time, and never lifts the arm above q0
    mass, length, q0, duration = 1.5, 0.7, 0.8, 1.3
    stay = drake_start_stop(pendulum(mass, length), ["swing"], [q0], [q0], duration, knots=31)
    hold = mass * 9.81 * length * np.sin(q0)
    assert stay.success
    assert 0.2 * duration * hold**2 < stay.reported_cost < duration * hold**2
    np.testing.assert_allclose(stay.u[:, 0], stay.u[::-1, 0], atol=1e-6)
    assert np.all(stay.q[:, 0] <= q0 + 1e-9) and stay.q[15, 0] < q0 - 0.05
    scorer = PinocchioScorer(pendulum(mass, length), ["swing"])
    rescored = score_trajectory(scorer, stay.trajectory, duration).torque_squared
    assert rescored == pytest.approx(stay.reported_cost, rel=0.01)


@pytest.mark.parametrize(
    ("kwargs", "match"),
    [
        ({"joint_names": ["knee", "elbow"]}, "'knee' is not a movable joint"),
        ({"joint_names": ["elbow", "elbow"]}, "repeats"),
        ({"joint_names": []}, "non-empty"),
        ({"q_goal": [1.0]}, "q_goal"),
        ({"q_goal": [3.5, 0.0]}, "outside the URDF's joint limits"),
        ({"velocity_limits": [1.0, -1.0]}, "velocity_limits"),
        ({"velocity_limits": [1.0, 1.0, 1.0]}, "velocity_limits"),
        ({"joint_names": ["tip_joint"], "q_start": [0.0], "q_goal": [0.0]}, "not a movable"),
        ({"effort_weight": [[1.0, 2.0], [0.0, 1.0]]}, "effort_weight"),
        ({"knots": 2}, "knots"),
        ({"duration": 0.0}, "duration"),
        ({"urdf_text": "<robot"}, "urdf_text"),
    ],
)
def test_refusals_name_the_argument(kwargs, match):
    arguments = dict(
        urdf_text=two_link(), joint_names=NAMES, q_start=START, q_goal=GOAL, duration=1.0
    )
    arguments.update(kwargs)
    with pytest.raises(InvalidParameterError, match=match):
        drake_start_stop(**arguments)


def test_missing_drake_names_the_extra(monkeypatch):
    monkeypatch.setitem(sys.modules, "pydrake.planning", None)
    with pytest.raises(InvalidParameterError, match=r"pip install geomotion\[peers\]"):
        drake_start_stop(two_link(), NAMES, START, GOAL, 1.0)


def test_the_effort_weight_follows_the_callers_joint_order():
    common = dict(duration=1.0, knots=15)
    w = np.array([1.0, 2.0])
    mine = drake_start_stop(two_link(), NAMES, START, GOAL, effort_weight=w, **common)
    tree = drake_start_stop(
        two_link(), NAMES[::-1], START[::-1], GOAL[::-1], effort_weight=w[::-1], **common
    )
    assert mine.reported_cost == pytest.approx(tree.reported_cost, rel=1e-6)
    np.testing.assert_allclose(mine.u, tree.u[:, ::-1], atol=1e-4)
    # Drake's objective is the trapezoidal rule on uᵀWu at the knots, W in the caller's order
    integrand = np.einsum("ki,i,ki->k", mine.u, w, mine.u)
    trapezoid = float(np.sum(np.diff(mine.t) * (integrand[1:] + integrand[:-1]) / 2))
    assert trapezoid == pytest.approx(mine.reported_cost, rel=1e-9)


def test_drake_and_pinocchio_read_the_panda_alike():
    # two independent URDF parsers; the prismatic fingers are locked at 0 by each in its own way
    from importlib import metadata
    from pathlib import Path

    from geomotion.robots.drake_peer import _build_plant, _import_pydrake, _prepared_urdf

    try:
        robots = metadata.distribution("example-robot-data").locate_file(
            "cmeel.prefix/share/example-robot-data/robots"
        )
    except metadata.PackageNotFoundError:
        pytest.skip("example-robot-data is not installed")
    text = Path(str(robots), "panda_description/urdf/panda.urdf").read_text(encoding="utf-8")
    names = [f"panda_joint{i}" for i in (3, 1, 2, 7, 4, 6, 5)]  # shuffled on purpose
    scorer = PinocchioScorer(text, names)
    prepared, root = _prepared_urdf(text, names)
    plant, iq, iv, _ia = _build_plant(_import_pydrake(), prepared, root, names, 9.81)
    context = plant.CreateDefaultContext()
    rng = np.random.default_rng(3)
    for q in rng.uniform(-1.5, -0.1, (3, 7)):
        x = np.zeros(7)
        x[iq] = q
        plant.SetPositions(context, x)
        m_drake = plant.CalcMassMatrix(context)[np.ix_(iv, iv)]
        np.testing.assert_allclose(scorer.mass_matrix(q), m_drake, atol=1e-10)
        g_drake = -plant.CalcGravityGeneralizedForces(context)[iv]
        np.testing.assert_allclose(scorer.gravity_torque(q), g_drake, atol=1e-9)
