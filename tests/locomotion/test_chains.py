"""Link-chain locomotors: the link Jacobians of eqs. 4.38–4.40, media tensors, frames."""

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from geomotion.errors import InvalidParameterError, SpecificationError
from geomotion.locomotion import build_connection, constraint_curvature
from geomotion.mechanics.link_chain import ChainLink, LinkChain
from geomotion.mechanics.media import Medium
from geomotion.systems.locomotors import get_locomotor

L = 1.0


def printed_438(a1: float) -> np.ndarray:
    c, s = np.cos(a1), np.sin(a1)
    return np.array(
        [[c, -s, L / 2 * s, 0, 0], [s, c, -L / 2 * (c + 1), L / 2, 0], [0, 0, 1, -1, 0]]
    )


def printed_440(a2: float) -> np.ndarray:
    c, s = np.cos(a2), np.sin(a2)
    return np.array([[c, s, L / 2 * s, 0, 0], [-s, c, L / 2 * (c + 1), L / 2, 0], [0, 0, 1, 0, 1]])


def middle_snake() -> LinkChain:
    return get_locomotor("floating-snake", frame="middle")  # type: ignore[return-value]


@pytest.mark.parametrize("shape", [(0.3, -0.7), (1.2, 0.4), (-1.5, -0.2)])
def test_link_jacobians_match_eqs_438_439_and_corrected_440(shape):
    jac = middle_snake().element_jacobians(np.array(shape)).reshape(3, 3, 5)
    np.testing.assert_allclose(jac[0], printed_438(shape[0]), atol=1e-12)
    np.testing.assert_allclose(jac[1], np.hstack([np.eye(3), np.zeros((3, 2))]), atol=1e-12)
    corrected = printed_440(shape[1])
    corrected[1, 3], corrected[1, 4] = 0.0, L / 2  # erratum: L/2 belongs to α̇2, not α̇1
    np.testing.assert_allclose(jac[2], corrected, atol=1e-12)
    # the printed eq. 4.40 is wrong (its misprinted entry)
    assert not np.allclose(jac[2], printed_440(shape[1]))


def test_link_jacobian_against_finite_differences_of_world_velocities():
    """Body velocity of link 3 from moving the chain numerically, not from the formula."""
    snake = middle_snake()
    r = np.array([0.4, -0.9])
    poses = snake.element_poses
    rdot = np.array([0.3, -1.1])
    xi = np.array([0.2, -0.5, 0.7])
    h = 1e-6
    # world pose of the middle frame after h: exp of the body velocity (first order)
    frame = np.array([xi[0] * h, xi[1] * h, xi[2] * h])
    before = poses(r)
    after = poses(r + h * rdot)
    for link in range(3):
        c, s = np.cos(frame[2]), np.sin(frame[2])
        world = np.array(
            [
                frame[0] + c * after[link, 0] - s * after[link, 1],
                frame[1] + s * after[link, 0] + c * after[link, 1],
                frame[2] + after[link, 2],
            ]
        )
        th = before[link, 2]
        delta = world - before[link]
        body = (
            np.array(
                [
                    np.cos(th) * delta[0] + np.sin(th) * delta[1],
                    -np.sin(th) * delta[0] + np.cos(th) * delta[1],
                    delta[2],
                ]
            )
            / h
        )
        jac = snake.element_jacobians(r).reshape(3, 3, 5)[link]
        np.testing.assert_allclose(body, jac @ np.concatenate([xi, rdot]), atol=1e-5)


def test_viscous_link_tensor_from_resistive_force_theory():
    """Drag of a link found by integrating per-length drag on many points (eqs. A.3–A.5)."""
    chain = get_locomotor("low-re-swimmer")
    tensor = chain.body_tensors()[0]  # type: ignore[attr-defined]
    zeta = np.array([0.3, -0.8, 1.7])
    ell = np.linspace(-L / 2, L / 2, 20001)
    lateral = 2.0 * (zeta[1] + ell * zeta[2])
    longitudinal = np.full_like(ell, zeta[0])
    force = np.array(
        [
            np.trapezoid(longitudinal, ell),
            np.trapezoid(lateral, ell),
            np.trapezoid(ell * lateral, ell),
        ]
    )
    np.testing.assert_allclose(tensor @ zeta, force, rtol=1e-7)


def test_low_re_connection_is_zero_net_force_of_independent_drag():
    """ξ = −A ṙ makes the total drag force and moment on the body vanish."""
    chain = get_locomotor("low-re-swimmer")
    conn = build_connection(chain)
    r, rdot = np.array([0.8, -0.4]), np.array([0.5, 1.3])
    xi = -conn.values(r).connection @ rdot
    jac = chain.element_jacobians(r).reshape(3, 3, 5)  # type: ignore[attr-defined]
    poses = chain.element_poses(r)  # type: ignore[attr-defined]
    total = np.zeros(3)
    for link in range(3):
        zeta = jac[link] @ np.concatenate([xi, rdot])
        ell = np.linspace(-L / 2, L / 2, 4001)
        lat = -2.0 * (zeta[1] + ell * zeta[2])
        lon = -zeta[0] * np.ones_like(ell)
        th = poses[link, 2]
        u, n = np.array([np.cos(th), np.sin(th)]), np.array([-np.sin(th), np.cos(th)])
        points = poses[link, :2] + np.outer(ell, u)
        forces = np.outer(lon, u) + np.outer(lat, n)
        total[:2] += np.trapezoid(forces, ell, axis=0)
        total[2] += np.trapezoid(points[:, 0] * forces[:, 1] - points[:, 1] * forces[:, 0], ell)
    np.testing.assert_allclose(total, 0.0, atol=1e-7)


FRAMES = ["com", "middle", "head", "tail", "link:1", "link:3:end", "link:2:start"]


@settings(max_examples=20, deadline=None)
@given(
    st.floats(-1.9, 1.9),
    st.floats(-1.9, 1.9),
    st.sampled_from(["floating-snake", "high-re-swimmer", "low-re-swimmer"]),
)
def test_frame_changes_leave_the_metric_unchanged(a1, a2, name):
    r = np.array([a1, a2])
    reference = build_connection(get_locomotor(name, frame="com")).values(r).metric
    for frame in FRAMES[1:]:
        metric = build_connection(get_locomotor(name, frame=frame)).values(r).metric
        np.testing.assert_allclose(metric, reference, rtol=1e-10, atol=1e-14)


def test_floating_snake_com_frame_has_no_translation():
    conn = build_connection(get_locomotor("floating-snake", frame="com"))
    rng = np.random.default_rng(3)
    values = conn.values(rng.uniform(-2, 2, (50, 2)))
    np.testing.assert_allclose(values.connection[:, :2], 0.0, atol=1e-13)
    np.testing.assert_allclose(constraint_curvature(values)[:, :2], 0.0, atol=1e-12)
    assert np.max(np.abs(constraint_curvature(values)[:, 2])) > 1e-3


@pytest.mark.parametrize("name", ["floating-snake", "high-re-swimmer", "low-re-swimmer"])
def test_ccf_symmetries_of_symmetric_three_link_chains(name):
    """Mirror (r → −r) and head–tail (α1 ↔ α2) symmetry of a symmetric chain in its com frame."""
    conn = build_connection(get_locomotor(name, frame="com"))
    rng = np.random.default_rng(7)
    r = rng.uniform(-1.9, 1.9, (40, 2))

    def ccf(points):
        return constraint_curvature(conn.values(points))[..., 0]

    base, mirrored, swapped = ccf(r), ccf(-r), ccf(r[:, ::-1])
    np.testing.assert_allclose(mirrored * [1, -1, -1], base, atol=1e-12)
    np.testing.assert_allclose(swapped * [1, -1, 1], base, atol=1e-12)


@pytest.mark.parametrize("name", ["floating-snake", "high-re-swimmer", "low-re-swimmer"])
def test_exact_derivatives_match_finite_differences(name):
    conn = build_connection(get_locomotor(name, frame="head"))
    r, h = np.array([0.6, -1.1]), 1e-6
    values = conn.values(r)
    for k in range(2):
        e = np.zeros(2)
        e[k] = h
        plus, minus = conn.values(r + e), conn.values(r - e)
        np.testing.assert_allclose(
            (plus.connection - minus.connection) / (2 * h),
            values.connection_derivative[..., k],
            atol=1e-8,
        )
        np.testing.assert_allclose(
            (plus.metric - minus.metric) / (2 * h), values.metric_derivative[..., k], atol=1e-8
        )


def test_general_n_link_chain():
    links = [ChainLink(0.5 + 0.1 * k, 1.0, 0.02) for k in range(5)]
    chain = LinkChain("five", links, Medium("vacuum"), "com")
    conn = build_connection(chain)
    values = conn.values(np.array([0.2, -0.3, 0.5, 0.1]))
    assert values.connection.shape == (3, 4)
    assert constraint_curvature(values).shape == (3, 6)
    np.testing.assert_allclose(values.connection[:2], 0.0, atol=1e-13)  # com of a free chain


def test_bad_chains():
    with pytest.raises(SpecificationError, match="at least two"):
        LinkChain("one", [ChainLink(1.0)], Medium("vacuum"))
    with pytest.raises(SpecificationError, match="semi_axes or added_mass"):
        LinkChain("x", [ChainLink(1.0)] * 3, Medium("ideal-fluid"))
    with pytest.raises(InvalidParameterError, match="unknown body frame"):
        get_locomotor("floating-snake", frame="tip")
    with pytest.raises(SpecificationError, match="length must be > 0"):
        LinkChain("x", [ChainLink(-1.0)] * 3, Medium("vacuum"))
    with pytest.raises(InvalidParameterError, match="unknown medium"):
        Medium("honey")
    with pytest.raises(InvalidParameterError, match="drag must be > 0"):
        Medium("viscous", drag=-1.0)
    with pytest.raises(InvalidParameterError, match="no parameter"):
        get_locomotor("low-re-swimmer", {"mass": 2.0})
    with pytest.raises(InvalidParameterError, match="must be > 0"):
        get_locomotor("floating-snake", {"m": -1.0})
