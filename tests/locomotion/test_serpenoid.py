"""Serpenoid continua: spectral quadrature, independent force balance, contact weighting."""

import numpy as np
import pytest

from geomotion.errors import InvalidParameterError
from geomotion.locomotion import CircleGait, build_connection, constraint_curvature
from geomotion.mechanics.media import Medium
from geomotion.mechanics.serpenoid import Serpenoid, spectral_integration
from geomotion.systems.locomotors import get_locomotor


def test_spectral_integration_is_exact_for_smooth_functions():
    s, q = spectral_integration(33, 2.0)
    np.testing.assert_allclose(q @ np.cos(s), np.sin(s), atol=1e-13)
    assert q[-1].sum() == pytest.approx(2.0, rel=1e-14)


def test_quadrature_converges_exponentially():
    r = np.array([4.0, -2.5])
    values = [
        build_connection(Serpenoid("s", Medium("viscous"), nodes=k)).values(r).connection
        for k in (9, 17, 33)
    ]
    first = np.max(np.abs(values[0] - values[2]))
    second = np.max(np.abs(values[1] - values[2]))
    assert second < 1e-3 * first
    assert second < 1e-8


def _backbone(r, count=4001, length=1.0):
    """Positions and tangents of a serpenoid from scratch (trapezoid rule), com frame."""
    s = np.linspace(0.0, length, count)
    k = 2 * np.pi / length
    theta = r[0] * (1 - np.cos(k * s)) / k + r[1] * np.sin(k * s) / k
    ds = np.diff(s)
    x = np.concatenate([[0.0], np.cumsum(ds * (np.cos(theta[1:]) + np.cos(theta[:-1])) / 2)])
    y = np.concatenate([[0.0], np.cumsum(ds * (np.sin(theta[1:]) + np.sin(theta[:-1])) / 2)])
    w = np.full(count, length / (count - 1))
    w[[0, -1]] /= 2
    cx, cy, phi = w @ x / length, w @ y / length, w @ theta / length
    c, sn = np.cos(phi), np.sin(phi)
    px = c * (x - cx) + sn * (y - cy)
    py = -sn * (x - cx) + c * (y - cy)
    return px, py, theta - phi, w


def test_viscous_serpenoid_matches_an_independent_force_balance():
    """ξ from zero net drag force and moment on a finely sampled backbone equals −A ṙ."""
    conn = build_connection(get_locomotor("serpenoid-low-re"))
    r, rdot, h = np.array([3.0, -4.0]), np.array([1.0, 0.4]), 1e-6
    px, py, th, w = _backbone(r)
    qx, qy, _, _ = _backbone(r + h * rdot)
    shape_vx, shape_vy = (qx - px) / h, (qy - py) / h  # point velocities from the shape change

    def drag(xi):
        vx = xi[0] - xi[2] * py + shape_vx
        vy = xi[1] + xi[2] * px + shape_vy
        tx, ty = np.cos(th), np.sin(th)
        along = vx * tx + vy * ty
        across = -vx * ty + vy * tx
        fx = -(along * tx - 2 * across * ty)
        fy = -(along * ty + 2 * across * tx)
        return np.array([w @ fx, w @ fy, w @ (px * fy - py * fx)])

    columns = np.column_stack([drag(e) - drag(np.zeros(3)) for e in np.eye(3)])
    xi = np.linalg.solve(columns, -drag(np.zeros(3)))
    np.testing.assert_allclose(xi, -conn.values(r).connection @ rdot, rtol=2e-4, atol=1e-7)


@pytest.mark.parametrize(
    ("name", "params"),
    [
        ("serpenoid-low-re", {}),
        ("serpenoid-high-re", {}),
        ("contact-snake", {"contact": "elbow-up"}),
        ("contact-snake", {"contact": "elbow-down"}),
    ],
)
def test_serpenoid_derivatives_match_finite_differences(name, params):
    conn = build_connection(get_locomotor(name, params))
    r, h = np.array([2.5, -3.5]), 1e-6
    values = conn.values(r)
    for k in range(2):
        e = np.zeros(2)
        e[k] = h
        fd = (conn.values(r + e).connection - conn.values(r - e).connection) / (2 * h)
        np.testing.assert_allclose(fd, values.connection_derivative[..., k], atol=1e-7)
        fd = (conn.values(r + e).metric - conn.values(r - e).metric) / (2 * h)
        np.testing.assert_allclose(fd, values.metric_derivative[..., k], atol=1e-7)


def test_serpenoid_frames_share_the_metric_and_vacuum_com_is_still():
    r = np.array([[1.5, -2.0], [-4.0, 0.5]])
    metrics = [
        build_connection(Serpenoid("s", Medium("ideal-fluid"), frame=f)).values(r).metric
        for f in ("com", "middle", "head", "tail")
    ]
    for m in metrics[1:]:
        np.testing.assert_allclose(m, metrics[0], rtol=1e-10)
    still = build_connection(Serpenoid("s", Medium("vacuum"))).values(r)
    np.testing.assert_allclose(still.connection[:, :2], 0.0, atol=1e-12)


def test_contact_weighting_reduces_to_uniform_drag_when_flat():
    r = np.array([[2.0, 3.0], [-1.0, 4.5]])
    uniform = build_connection(get_locomotor("serpenoid-low-re")).values(r).connection
    for mode in ("elbow-up", "elbow-down"):
        flat = (
            build_connection(get_locomotor("contact-snake", {"contact": mode, "sharpness": 1e-9}))
            .values(r)
            .connection
        )
        np.testing.assert_allclose(flat, uniform, rtol=1e-6, atol=1e-10)
    up = build_connection(get_locomotor("contact-snake", {"contact": "elbow-up"})).values(r)
    assert not np.allclose(up.connection, uniform, rtol=1e-2)


def test_serpenoid_ccf_symmetry():
    """A serpenoid with its com frame: D_x is even under r → −r (mirror image gait)."""
    conn = build_connection(get_locomotor("serpenoid-low-re"))
    r = np.array([[1.0, 2.0], [3.0, -1.5], [-2.0, 0.7]])
    d, dm = constraint_curvature(conn.values(r)), constraint_curvature(conn.values(-r))
    np.testing.assert_allclose(dm[:, 0], d[:, 0], atol=1e-12)
    np.testing.assert_allclose(dm[:, 1:], -d[:, 1:], atol=1e-12)


def test_bad_serpenoids():
    with pytest.raises(InvalidParameterError, match="contact must be"):
        get_locomotor("contact-snake", {"contact": "sideways"})
    with pytest.raises(InvalidParameterError, match="odd integer"):
        Serpenoid("s", Medium("viscous"), nodes=10)
    with pytest.raises(InvalidParameterError, match="wavelengths must be > 0"):
        Serpenoid("s", Medium("viscous"), wavelengths=0.0)
    with pytest.raises(InvalidParameterError, match="unknown body frame"):
        get_locomotor("serpenoid-low-re", frame="link:2")


@pytest.mark.parametrize("contact", ["elbow-up", "elbow-down"])
def test_contact_snakes_keep_the_mirror_symmetry(contact):
    """Eq. A.13 as printed (branches swapped) would break D_x(−r) = D_x(r); ours keeps it."""
    conn = build_connection(get_locomotor("contact-snake", {"contact": contact}))
    r = np.array([[2.0, 3.0], [4.0, -1.0], [-1.5, 5.0]])
    d, dm = constraint_curvature(conn.values(r)), constraint_curvature(conn.values(-r))
    np.testing.assert_allclose(dm[:, 0], d[:, 0], atol=1e-12)
    np.testing.assert_allclose(dm[:, 1:], -d[:, 1:], atol=1e-12)


@pytest.mark.parametrize("frame", ["com", "middle", "head", "tail"])
@pytest.mark.parametrize(
    ("medium", "contact"),
    [
        ("viscous", "normal"),
        ("viscous-contact", "elbow-up"),
        ("viscous-contact", "elbow-down"),
        ("ideal-fluid", "normal"),
        ("vacuum", "normal"),
    ],
)
def test_vectorised_pfaffian_equals_automatic_differentiation(frame, medium, contact):
    """The hand-derived NumPy Pfaffian and its derivative against CasADi's AD of the model."""
    body = Serpenoid("s", Medium(medium), frame=frame, contact=contact)
    r = np.random.default_rng(5).uniform(-8, 8, (20, 2))
    m, dm = body.pfaffian(r)
    m_ad, dm_ad = body.pfaffian_ad(r)
    np.testing.assert_allclose(m, m_ad, rtol=1e-12, atol=1e-14 * np.abs(m_ad).max())
    np.testing.assert_allclose(dm, dm_ad, rtol=1e-11, atol=1e-13 * np.abs(dm_ad).max())


def test_elbow_down_smoothing_converges_to_the_sharp_weight_and_restores_fourth_order():
    """|K| ≈ √(K² + ε²): the model tends to eq. A.13 as ε → 0, and the Magnus steps converge
    at 4th order on the smoothed model but not on the cornered one."""
    from geomotion.locomotion.reconstruction import _magnus_piece

    r = np.array([[2.0, 3.0], [-4.0, 1.0]])

    def connection(eps):
        return build_connection(
            get_locomotor("contact-snake", {"contact": "elbow-down", "smoothing": eps})
        )

    sharp = connection(0.0).values(r).connection
    gaps = [np.abs(connection(e).values(r).connection - sharp).max() for e in (0.04, 0.02, 0.01)]
    assert gaps[0] > gaps[1] > gaps[2] and gaps[2] < 2e-3 * np.abs(sharp).max()
    for body in (
        Serpenoid("s", Medium("viscous-contact"), contact="elbow-down", smoothing=0.0),
        Serpenoid("s", Medium("viscous-contact"), contact="elbow-down"),
    ):
        m, dm = body.pfaffian(r)
        m_ad, dm_ad = body.pfaffian_ad(r)
        np.testing.assert_allclose(dm, dm_ad, rtol=1e-11, atol=1e-13 * np.abs(dm_ad).max())
    gait = CircleGait([0.0, 0.0], 3.0)

    def order(eps):
        conn = connection(eps)
        g = [_magnus_piece(conn, gait, 0.0, 1.0, steps)[:2] for steps in (256, 512, 1024, 2048)]
        e1, e2 = np.linalg.norm(g[1] - g[0]), np.linalg.norm(g[3] - g[2])
        return np.log2(e1 / e2) / 2.0  # two doublings apart

    assert order(0.05) > 3.5
    assert order(0.0) < 3.0
    with pytest.raises(InvalidParameterError, match="smoothing"):
        Serpenoid("s", Medium("viscous-contact"), contact="elbow-down", smoothing=-0.1)


@pytest.mark.parametrize("contact", ["normal", "elbow-up", "elbow-down"])
def test_drag_forces_balance_when_the_body_moves_by_its_connection(contact):
    """Eq. A.7: with ξ = −A ṙ the drag along the body has zero net force and moment."""
    body = get_locomotor("contact-snake", {"contact": contact, "wavelengths": 2.0})
    conn = build_connection(body)
    r, rate = np.array([3.0, -2.0]), np.array([1.0, 0.5])
    xi = -conn.values(r[None]).connection[0] @ rate
    _, weights = spectral_integration(body.nodes, body.length)
    poses = body.element_poses(r)

    def net(velocity):
        forces, contact_weight = body.drag_forces(r, velocity)
        moment = poses[:, 0] * forces[:, 1] - poses[:, 1] * forces[:, 0]
        return weights[-1] @ forces, weights[-1] @ moment, forces, contact_weight

    force, moment, forces, contact_weight = net(np.concatenate([xi, rate]))
    scale = np.abs(forces).max()
    assert scale > 1e-3
    assert np.abs(force).max() < 1e-12 * max(scale, 1.0) and abs(moment) < 1e-12
    assert np.all((contact_weight > 0) & (contact_weight <= 1.0 + 1e-12))
    held, _, _, _ = net(np.concatenate([np.zeros(3), rate]))  # body held still: it is pushed
    assert np.abs(held).max() > 1e-3 * scale
    with pytest.raises(InvalidParameterError, match="viscous"):
        get_locomotor("serpenoid-high-re").drag_forces(r, np.zeros(5))
