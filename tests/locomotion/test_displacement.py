"""Reconstruction, Stokes approximation and gaits."""

import numpy as np
import pytest
import sympy as sp
from scipy.integrate import solve_ivp

from geomotion.errors import InvalidParameterError
from geomotion.geometry import FunctionMetric, inverse_dynamics
from geomotion.locomotion import (
    CircleGait,
    EllipseGait,
    FourierGait,
    PolygonGait,
    SplineGait,
    build_connection,
    displacement,
    exact_displacement,
    gait_from_csv,
    se2_compose,
    se2_inverse,
    stokes_displacement,
)
from geomotion.systems.locomotors import get_locomotor


def world_floating_snake() -> FunctionMetric:
    """Kinetic energy of three free links in world coordinates (x, y, θ, α1, α2), from scratch."""
    x, y, th, a1, a2 = q = sp.symbols("x y th a1 a2", real=True)
    angles = [th - a1, th, th + a2]

    def u(phi):
        return sp.Matrix([sp.cos(phi), sp.sin(phi)])

    centres = [
        sp.Matrix([x, y]) - u(th) / 2 - u(angles[0]) / 2,
        sp.Matrix([x, y]),
        sp.Matrix([x, y]) + u(th) / 2 + u(angles[2]) / 2,
    ]
    m = sp.zeros(5, 5)
    for c, phi in zip(centres, angles, strict=True):
        jv = c.jacobian(q)
        jw = sp.Matrix([[phi]]).jacobian(q)
        m += jv.T * jv + jw.T * jw / 12
    dm = sp.derive_by_array(m, q)
    mf = sp.lambdify(q, m, "numpy")
    dmf = sp.lambdify(q, dm, "numpy")
    return FunctionMetric(
        5,
        lambda p: np.array(mf(*p), dtype=float),
        lambda p: np.moveaxis(np.array(dmf(*p), dtype=float), 0, -1),
    )


def test_floating_snake_matches_an_independent_lagrangian_simulation():
    """Prescribed shape, free position from Euler–Lagrange: CoM fixed, pose = reconstruction."""
    metric = world_floating_snake()
    gait = EllipseGait([0.6, -0.4], [0.9, 0.5], angle=0.3)
    omega = 2 * np.pi

    def shape(t):
        return gait.point(t), gait.velocity(t), (-(omega**2) * (gait.point(t) - gait.center))

    def rhs(t, s):
        r, rd, rdd = shape(t)
        q = np.concatenate([s[:3], r])
        qd = np.concatenate([s[3:], rd])
        bias = inverse_dynamics(metric, q, qd, np.concatenate([np.zeros(3), rdd]))[:3]
        mgg = metric.metric(q)[:3, :3]
        return np.concatenate([s[3:], -np.linalg.solve(mgg, bias)])

    # initial position velocity so the total momentum is zero (start at rest in momentum)
    r0, rd0, _ = shape(0.0)
    m0 = metric.metric(np.concatenate([np.zeros(3), r0]))
    gdot0 = -np.linalg.solve(m0[:3, :3], m0[:3, 3:] @ rd0)
    sol = solve_ivp(
        rhs,
        (0, 1),
        np.concatenate([np.zeros(3), gdot0]),
        rtol=1e-11,
        atol=1e-12,
        dense_output=True,
        method="DOP853",
    )
    final = sol.y[:3, -1]
    # centre of mass of the three equal links never moves
    com_path = []
    for t in np.linspace(0, 1, 21):
        x, y, th = sol.sol(t)[:3]
        a1, a2 = gait.point(t)
        c1 = (
            np.array([x, y])
            - np.array([np.cos(th), np.sin(th)]) / 2
            - np.array([np.cos(th - a1), np.sin(th - a1)]) / 2
        )
        c3 = (
            np.array([x, y])
            + np.array([np.cos(th), np.sin(th)]) / 2
            + np.array([np.cos(th + a2), np.sin(th + a2)]) / 2
        )
        com_path.append((c1 + np.array([x, y]) + c3) / 3)
    com_path = np.array(com_path)
    np.testing.assert_allclose(com_path - com_path[0], 0.0, atol=1e-9)
    # the middle-link pose after one cycle equals the reconstruction ξ = −A ṙ
    reconstructed = exact_displacement(build_connection(get_locomotor("floating-snake")), gait)
    np.testing.assert_allclose(final, reconstructed, atol=1e-8)
    assert abs(final[2]) > 1e-3


@pytest.mark.parametrize("name", ["low-re-swimmer", "high-re-swimmer"])
def test_stokes_error_vanishes_like_the_cube_of_the_amplitude(name):
    conn = build_connection(get_locomotor(name))
    centre = np.array([0.5, 0.3])
    errors = []
    for radius in (0.04, 0.02, 0.01):
        gait = CircleGait(centre, radius)
        err = stokes_displacement(conn, gait) - exact_displacement(conn, gait)
        errors.append(np.linalg.norm(err))
    ratios = np.array(errors[:-1]) / np.array(errors[1:])
    assert np.all((ratios > 7.0) & (ratios < 9.0)), ratios  # → 8 for a cubic error
    # while the displacement itself is quadratic in the amplitude
    gait = CircleGait(centre, 0.01)
    assert np.linalg.norm(exact_displacement(conn, gait)) > 20 * errors[-1]


def test_stokes_rotation_is_exact_for_any_gait():
    """θ has no Lie-bracket term on SE(2): its Stokes integral is exact (Green's theorem)."""
    conn = build_connection(get_locomotor("low-re-swimmer"))
    gait = PolygonGait([[-1.0, -0.5], [1.2, -0.8], [0.9, 1.1], [-0.7, 0.9]])
    np.testing.assert_allclose(
        stokes_displacement(conn, gait)[2], exact_displacement(conn, gait)[2], atol=1e-9
    )


def test_reversing_a_gait_inverts_the_displacement():
    conn = build_connection(get_locomotor("high-re-swimmer"))
    forward = exact_displacement(conn, CircleGait([0.2, 0.1], 0.8))
    backward = exact_displacement(conn, CircleGait([0.2, 0.1], 0.8, clockwise=True))
    np.testing.assert_allclose(se2_compose(forward, backward), 0.0, atol=1e-9)


def test_displacement_in_another_body_frame_is_conjugated():
    """g' = h(r₀)⁻¹ g h(r₀), with h the pose of the new frame in the old one."""
    com = get_locomotor("low-re-swimmer", frame="com")
    link1 = get_locomotor("low-re-swimmer", frame="link:1")
    gait = CircleGait([0.3, -0.2], 0.9)
    g_com = exact_displacement(build_connection(com), gait)
    g_link = exact_displacement(build_connection(link1), gait)
    h = com.element_poses(gait.point(0.0))[0]  # type: ignore[attr-defined]
    np.testing.assert_allclose(
        se2_compose(se2_inverse(h), se2_compose(g_com, h)), g_link, atol=1e-9
    )


def test_exact_reconstruction_converges_with_tolerance():
    conn = build_connection(get_locomotor("high-re-swimmer"))
    gait = FourierGait([0.1, 0.0], [[1.0, 0.0], [0.1, 0.2]], [[0.0, 1.0], [0.0, -0.1]])
    loose = exact_displacement(conn, gait, rtol=1e-6, atol=1e-8)
    tight = exact_displacement(conn, gait, rtol=1e-12, atol=1e-14)
    np.testing.assert_allclose(loose, tight, atol=1e-5)
    assert np.linalg.norm(tight) > 1e-2


def test_gait_curves():
    circle = CircleGait([1.0, 2.0], 0.5)
    np.testing.assert_allclose(circle.point(0.0), [1.5, 2.0])
    np.testing.assert_allclose(circle.point(0.25), [1.0, 2.5], atol=1e-15)
    assert circle.signed_area() == pytest.approx(np.pi * 0.25, rel=1e-12)
    assert CircleGait([0, 0], 1, clockwise=True).signed_area() == pytest.approx(-np.pi)
    square = PolygonGait([[0, 0], [1, 0], [1, 1], [0, 1]])
    assert square.signed_area() == pytest.approx(1.0)
    np.testing.assert_allclose(square.point(0.125), [0.5, 0.0])
    t, w = square.quadrature()
    assert w.sum() == pytest.approx(1.0)
    fourier = FourierGait([0, 0], [[1.0, 0.0]], [[0.0, 1.0]])
    np.testing.assert_allclose(fourier.point(0.3), CircleGait([0, 0], 1.0).point(0.3), atol=1e-14)
    spline = SplineGait(circle.point(np.linspace(0, 1, 65)))
    np.testing.assert_allclose(spline.point(0.1), circle.point(0.1), atol=1e-6)
    h = 1e-6
    for gait in (circle, fourier, spline):
        np.testing.assert_allclose(
            (gait.point(0.37 + h) - gait.point(0.37 - h)) / (2 * h), gait.velocity(0.37), atol=1e-5
        )


def test_gait_csv(tmp_path):
    good = tmp_path / "gait.csv"
    t = np.linspace(0, 1, 41)
    pts = np.column_stack([np.cos(2 * np.pi * t), np.sin(2 * np.pi * t)])
    np.savetxt(good, pts, delimiter=",", header="a1,a2", comments="")
    gait = gait_from_csv(good)
    assert gait.signed_area() == pytest.approx(np.pi, rel=1e-3)
    open_file = tmp_path / "open.csv"
    np.savetxt(open_file, pts[:-5], delimiter=",")
    with pytest.raises(InvalidParameterError, match="not closed"):
        gait_from_csv(open_file)
    bad = tmp_path / "bad.csv"
    bad.write_text("a,b\n1,x\n")
    with pytest.raises(InvalidParameterError):
        gait_from_csv(bad)
    with pytest.raises(InvalidParameterError, match="does not exist"):
        gait_from_csv(tmp_path / "missing.csv")


def test_bad_gaits():
    conn = build_connection(get_locomotor("low-re-swimmer"))
    with pytest.raises(InvalidParameterError, match="zero area"):
        stokes_displacement(conn, PolygonGait([[0, 0], [1, 0], [2, 0]]))
    with pytest.raises(InvalidParameterError, match="> 0"):
        CircleGait([0, 0], 0.0)
    with pytest.raises(InvalidParameterError, match="repeated"):
        PolygonGait([[0, 0], [1, 0], [1, 0], [0, 1]])
    with pytest.raises(InvalidParameterError, match="shape variables"):
        displacement(conn, CircleGait([0, 0, 0], 1.0))


def test_stokes_in_three_shape_dimensions():
    """n = 3: one 2-form per shape pair; the cone integral converges on the exact displacement."""
    from geomotion.mechanics.link_chain import ChainLink, LinkChain
    from geomotion.mechanics.media import Medium

    chain = LinkChain("four", [ChainLink(1.0, 1.0, 1 / 12)] * 4, Medium("viscous"), "com")
    conn = build_connection(chain)
    errors = []
    for size in (0.2, 0.1, 0.05):
        tilted = FourierGait([0.3, -0.2, 0.1], [[size, 0.5 * size, 0.0]], [[0.0, size, 0.7 * size]])
        g = exact_displacement(conn, tilted)
        errors.append(np.linalg.norm(stokes_displacement(conn, tilted) - g))
        assert np.linalg.norm(g) > 10 * errors[-1]
    ratios = np.array(errors[:-1]) / np.array(errors[1:])
    assert np.all(ratios > 6.0), ratios
