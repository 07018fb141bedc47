"""The Pinocchio re-scorer against closed forms: pendulum RNEA, double-pendulum M, Simpson."""

import numpy as np
import pytest

from geomotion.errors import InvalidParameterError

pytest.importorskip("pinocchio")

from geomotion.robots.rescoring import PinocchioScorer, score_trajectory  # noqa: E402

from ._peer_urdfs import pendulum, rotor, two_link, two_link_mass_matrix  # noqa: E402

M, L, J, G = 1.5, 0.7, 0.02, 9.81


def _pendulum_torque(q, qdd):
    return (M * L**2 + J) * qdd + M * G * L * np.sin(q)


@pytest.mark.parametrize("joint_type", ["revolute", "continuous"])
def test_pendulum_inverse_dynamics_is_the_closed_form(joint_type):
    scorer = PinocchioScorer(pendulum(M, L, J, joint_type), ["swing"], gravity=G)
    rng = np.random.default_rng(0)
    q, qd, qdd = rng.uniform(-2.5, 2.5, (3, 4, 5, 1))
    tau = scorer.inverse_dynamics(q, qd, qdd)
    assert tau.shape == (4, 5, 1)
    np.testing.assert_allclose(tau, _pendulum_torque(q, qdd), rtol=0, atol=1e-10)
    np.testing.assert_allclose(scorer.gravity_torque(q), M * G * L * np.sin(q), atol=1e-10)
    np.testing.assert_allclose(scorer.mass_matrix(q), np.full((4, 5, 1, 1), M * L**2 + J))
    # the centre of mass frame is not a URDF frame, but the arm link origin sits at the joint
    np.testing.assert_allclose(scorer.frame_position(q[0, 0], "arm"), [0.0, 0.0, 1.0], atol=1e-12)


def test_simpson_is_exact_on_the_pendulum_closed_form():
    # q = a t² / 2 + b t³ / 6 with no gravity: τ = I (a + b t), τ² quadratic -> Simpson exact
    inertia = M * L**2 + J
    scorer = PinocchioScorer(pendulum(M, L, J), ["swing"], gravity=0.0)
    a, b, duration = 0.4, -0.3, 1.7
    t = np.linspace(0.0, duration, 5)
    q = (a * t**2 / 2 + b * t**3 / 6)[:, None]
    qd = (a * t + b * t**2 / 2)[:, None]
    qdd = (a + b * t)[:, None]
    exact = inertia**2 * (a**2 * duration + a * b * duration**2 + b**2 * duration**3 / 3)
    assert scorer.torque_cost(t, q, qd, qdd) == pytest.approx(exact, rel=1e-12)
    assert scorer.torque_cost(t, q, qd, qdd, weight=[3.0]) == pytest.approx(3 * exact, rel=1e-12)
    # non-uniform pairs still integrate the parabola exactly
    tn = np.array([0.0, 0.2, 0.9, 1.1, duration])
    qn = (a * tn**2 / 2 + b * tn**3 / 6)[:, None]
    qdn = (a * tn + b * tn**2 / 2)[:, None]
    qddn = (a + b * tn)[:, None]
    assert scorer.torque_cost(tn, qn, qdn, qddn) == pytest.approx(exact, rel=1e-12)
    # holding still at q0 against gravity: ∫ (m g l sin q0)² dt
    held = PinocchioScorer(pendulum(M, L, J), ["swing"], gravity=G)
    q0 = np.full((3, 1), 0.8)
    zero = np.zeros((3, 1))
    cost = held.torque_cost([0.0, 1.0, 2.0], q0, zero, zero)
    assert cost == pytest.approx(2.0 * (M * G * L * np.sin(0.8)) ** 2, rel=1e-12)


def test_score_trajectory_of_a_rest_to_rest_quintic_rotor():
    # τ = I θ s̈(t/T)/T², ∫τ² = I² θ² ∫ s''(σ)² dσ / T³ = I² θ² (120/7) / T³ for the quintic
    inertia, theta, duration = 0.3, 1.2, 0.8
    scorer = PinocchioScorer(rotor(inertia), ["spin"], gravity=G)

    def quintic(t):
        s = t / duration
        q = theta * (10 * s**3 - 15 * s**4 + 6 * s**5)
        qd = theta * (30 * s**2 - 60 * s**3 + 30 * s**4) / duration
        qdd = theta * (60 * s - 180 * s**2 + 120 * s**3) / duration**2
        return q[:, None], qd[:, None], qdd[:, None]

    score = score_trajectory(scorer, quintic, duration, samples=2001)
    exact = inertia**2 * theta**2 * (120 / 7) / duration**3
    assert score.torque_squared == pytest.approx(exact, rel=1e-10)
    assert score.peak_velocity == pytest.approx([1.875 * theta / duration], rel=1e-6)
    peak_acc = theta * 10 / np.sqrt(3) / duration**2  # |s''| peaks at 10/√3
    assert score.peak_torque == pytest.approx([inertia * peak_acc], rel=1e-5)
    assert score.success and score.samples == 2001
    assert "torque_squared" in score.to_dict()


def test_mass_matrix_is_the_double_pendulum_closed_form_in_either_order():
    q = np.array([[0.3, -1.1], [2.0, 0.4], [-0.5, 2.9]])
    forward = PinocchioScorer(two_link(), ["shoulder", "elbow"])
    expected = np.array([two_link_mass_matrix(*row) for row in q])
    np.testing.assert_allclose(forward.mass_matrix(q), expected, atol=1e-12)

    reverse = PinocchioScorer(two_link(), ["elbow", "shoulder"])
    flipped = reverse.mass_matrix(q[:, ::-1])
    np.testing.assert_allclose(flipped, expected[:, ::-1, ::-1], atol=1e-12)
    qd, qdd = np.array([0.7, -0.2]), np.array([-1.0, 0.5])
    np.testing.assert_allclose(
        reverse.inverse_dynamics(q[0, ::-1], qd[::-1], qdd[::-1]),
        forward.inverse_dynamics(q[0], qd, qdd)[::-1],
        atol=1e-12,
    )
    np.testing.assert_allclose(
        reverse.frame_position(q[:, ::-1], "tip"), forward.frame_position(q, "tip"), atol=1e-12
    )


def test_a_locked_middle_joint_leaves_the_double_pendulum_and_the_tip_where_expected():
    scorer = PinocchioScorer(two_link(middle=True), ["elbow", "shoulder"])
    q = np.array([0.4, -0.9])  # elbow, shoulder
    np.testing.assert_allclose(
        scorer.mass_matrix(q), two_link_mass_matrix(-0.9, 0.4)[::-1, ::-1], atol=1e-12
    )
    # tip: shoulder at z = 2, angle about y rotates -z toward -x: p = R_y(q) (0, 0, -l)
    q1, q12 = -0.9, -0.9 + 0.4
    tip = np.array(
        [-0.6 * np.sin(q1) - 0.5 * np.sin(q12), 0.0, 2.0 - 0.6 * np.cos(q1) - 0.5 * np.cos(q12)]
    )
    np.testing.assert_allclose(scorer.frame_position(q, "tip"), tip, atol=1e-12)


@pytest.mark.parametrize(
    ("kwargs", "match"),
    [
        ({"joint_names": ["knee"]}, "'knee' is not a movable joint"),
        ({"joint_names": ["tip_joint"]}, "'tip_joint' is not a movable joint"),
        ({"joint_names": ["elbow", "elbow"]}, "repeats"),
        ({"joint_names": []}, "non-empty"),
        ({"joint_names": "elbow"}, "non-empty"),
        ({"joint_names": ["elbow"], "gravity": -1.0}, "gravity"),
        ({"joint_names": ["elbow"], "urdf_text": "<robot"}, "urdf_text"),
    ],
)
def test_refusals_name_the_argument(kwargs, match):
    arguments = {"urdf_text": two_link(), **kwargs}
    with pytest.raises(InvalidParameterError, match=match):
        PinocchioScorer(**arguments)


def test_bad_samples_are_refused():
    scorer = PinocchioScorer(two_link(), ["shoulder", "elbow"])
    zero = np.zeros((4, 2))
    with pytest.raises(InvalidParameterError, match="odd number"):
        scorer.torque_cost(np.arange(4.0), zero, zero, zero)
    with pytest.raises(InvalidParameterError, match="increasing"):
        scorer.torque_cost([0.0, 2.0, 1.0], zero[:3], zero[:3], zero[:3])
    with pytest.raises(InvalidParameterError, match=r"shape \(\.\.\., 2\)"):
        scorer.mass_matrix(np.zeros(3))
    with pytest.raises(InvalidParameterError, match="frame"):
        scorer.frame_position(np.zeros(2), "nowhere")
    with pytest.raises(InvalidParameterError, match="weight"):
        scorer.torque_cost(np.arange(3.0), zero[:3], zero[:3], zero[:3], weight=[[1, 2], [0, 1]])
    with pytest.raises(InvalidParameterError, match="samples"):
        score_trajectory(scorer, lambda t: (zero, zero, zero), 1.0, samples=2.5)
