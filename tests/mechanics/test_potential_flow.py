"""Tests of the 2-D potential-flow added mass (boundary-element method)."""

from __future__ import annotations

import numpy as np
import pytest

from geomotion.errors import InvalidParameterError, SingularConfigurationError
from geomotion.mechanics import potential_flow as pf
from geomotion.mechanics.potential_flow import (
    check_separated,
    ellipse_added_mass,
    ellipse_chain_added_mass,
    ellipse_polygon,
    fluid_mass_matrix,
    rigid_vertex_velocity,
)

RHO = 1.3


def _rel_error(m: np.ndarray, ref: np.ndarray) -> float:
    return float(np.abs(m - ref).max() / np.abs(ref).max())


def _rigid_chain_inputs(centers, angles, semi_axes, panels):
    count = len(centers)
    polys, vels = [], []
    for i, (c, ang, (a, b)) in enumerate(zip(centers, angles, semi_axes, strict=True)):
        p = ellipse_polygon(c, ang, a, b, panels)
        v = np.zeros((panels, 2, 3 * count))
        v[:, :, 3 * i : 3 * i + 3] = rigid_vertex_velocity(p, c, ang)
        polys.append(p)
        vels.append(v)
    return polys, vels


# Three slender ellipses in a loose chain, gaps of order one b.
CHAIN = (
    [[0.0, 0.0], [2.3, 0.4], [4.5, -0.2]],
    [0.1, 0.5, -0.3],
    [[1.0, 0.2], [1.0, 0.3], [1.0, 0.15]],
)


# --------------------------------------------------------------------------- geometry helpers


def test_ellipse_polygon_is_ccw_on_the_ellipse():
    c, ang, a, b = np.array([0.4, -1.0]), 0.8, 3.0, 0.5
    p = ellipse_polygon(c, ang, a, b, 40)
    assert p.shape == (40, 2)
    rot = np.array([[np.cos(ang), -np.sin(ang)], [np.sin(ang), np.cos(ang)]])
    local = (p - c) @ rot
    np.testing.assert_allclose((local[:, 0] / a) ** 2 + (local[:, 1] / b) ** 2, 1.0)
    np.testing.assert_allclose(local[0], [a, 0.0], atol=1e-12)
    x, y = p[:, 0], p[:, 1]
    assert np.sum(x * np.roll(y, -1) - np.roll(x, -1) * y) > 0.0


def test_rigid_vertex_velocity_matches_definition():
    c, ang = np.array([1.0, 2.0]), 0.6
    p = ellipse_polygon(c, ang, 2.0, 1.0, 12)
    v = rigid_vertex_velocity(p, c, ang)
    rot = np.array([[np.cos(ang), -np.sin(ang)], [np.sin(ang), np.cos(ang)]])
    zeta = np.array([0.3, -0.7, 1.9])
    for k, point in enumerate(p):
        r_body = rot.T @ (point - c)
        expected = rot @ (zeta[:2] + zeta[2] * np.array([-r_body[1], r_body[0]]))
        np.testing.assert_allclose(v[k] @ zeta, expected, atol=1e-14)


def test_analytic_ellipse_added_mass():
    m = ellipse_added_mass(2.0, 0.5, 3.0)
    np.testing.assert_allclose(
        np.diag(m), [3 * np.pi * 0.25, 3 * np.pi * 4, 3 * np.pi * 3.75**2 / 8]
    )
    assert np.count_nonzero(m - np.diag(np.diag(m))) == 0


# --------------------------------------------------------------------------- single bodies


def test_circle_translation_and_rotation():
    a = 0.7
    m = ellipse_chain_added_mass([[0.2, -0.3]], [0.4], [[a, a]], RHO)
    ref = RHO * np.pi * a**2
    np.testing.assert_allclose(m[:2, :2], ref * np.eye(2), rtol=1e-3, atol=1e-3 * ref)
    assert abs(m[2, 2]) < 1e-3 * ref
    assert np.abs(m[2, :2]).max() < 1e-3 * ref


@pytest.mark.parametrize(
    ("a", "b", "center", "angle"),
    [
        (2.0, 1.0, (0.0, 0.0), 0.0),
        (1.0, 2.0, (3.0, -1.0), 1.1),
        (5.0, 1.0, (-2.0, 4.0), -0.4),
        (10.0, 1.0, (0.3, -0.2), 0.7),
        (1.0, 0.05, (1.0, 1.0), 2.5),
    ],
)
def test_single_ellipse_matches_analytic(a, b, center, angle):
    m = ellipse_chain_added_mass([center], [angle], [[a, b]], RHO)
    assert _rel_error(m, ellipse_added_mass(a, b, RHO)) < 5e-3


@pytest.mark.parametrize(("a", "b"), [(2.0, 1.0), (10.0, 1.0)])
def test_single_ellipse_converges(a, b):
    ref = ellipse_added_mass(a, b, RHO)
    errors = [
        _rel_error(ellipse_chain_added_mass([[0.5, 0.1]], [0.3], [[a, b]], RHO, panels=n), ref)
        for n in (48, 96, 192, 384)
    ]
    for coarse, fine in zip(errors, errors[1:], strict=False):
        assert coarse / fine > 2.0


def test_wrong_sign_or_scale_would_fail():
    # The circle's added mass is the displaced fluid mass, not its negative or half.
    m = ellipse_chain_added_mass([[0.0, 0.0]], [0.0], [[1.0, 1.0]], 1.0)
    assert m[0, 0] == pytest.approx(np.pi, rel=1e-4)


# --------------------------------------------------------------------------- structure


def test_symmetric_positive_semidefinite():
    m = ellipse_chain_added_mass(*CHAIN, RHO)
    assert m.shape == (9, 9)
    np.testing.assert_array_equal(m, m.T)
    eig = np.linalg.eigvalsh(m)
    assert eig.min() > -1e-12 * eig.max()


def test_asymmetry_before_symmetrisation_shrinks():
    asym = []
    for n in (48, 96, 192):
        raw = pf._raw_fluid_mass_matrix(*_rigid_chain_inputs(*CHAIN, n), RHO)
        asym.append(np.abs(raw - raw.T).max() / np.abs(raw).max())
    assert asym[1] < 1e-3
    assert asym[0] / asym[1] > 2.0
    assert asym[1] / asym[2] > 2.0


def test_far_apart_ellipses_decouple():
    axes = [[1.0, 0.4], [0.8, 0.3]]
    m = ellipse_chain_added_mass([[0.0, 0.0], [50.0, 30.0]], [0.2, -1.0], axes, RHO)
    for i, (a, b) in enumerate(axes):
        block = m[3 * i : 3 * i + 3, 3 * i : 3 * i + 3]
        assert _rel_error(block, ellipse_added_mass(a, b, RHO)) < 2e-3
    off = m[:3, 3:]
    assert np.abs(off).max() < 2e-3 * np.abs(m).max()


def test_close_ellipses_interact():
    axes = [[1.0, 0.3], [1.0, 0.3]]
    centers = [[0.0, 0.0], [0.0, 0.9]]  # side by side, gap 0.3
    m = ellipse_chain_added_mass(centers, [0.0, 0.0], axes, RHO)
    single = ellipse_added_mass(1.0, 0.3, RHO)
    decoupled = np.kron(np.eye(2), single)
    off = m[:3, 3:]
    assert np.abs(off).max() > 0.05 * np.abs(single).max()
    assert _rel_error(m, decoupled) > 0.05
    # Moving both together in surge (along the gap) differs from the sum of the parts.
    u = np.array([1.0, 0.0, 0.0, 1.0, 0.0, 0.0])
    assert abs(u @ m @ u - u @ decoupled @ u) > 0.01 * (u @ decoupled @ u)


@pytest.mark.parametrize(
    ("shift", "turn"), [((3.0, -2.0), 0.0), ((0.0, 0.0), 1.3), ((-5.0, 7.0), -2.2)]
)
def test_frame_invariance(shift, turn):
    centers, angles, axes = CHAIN
    rot = np.array([[np.cos(turn), -np.sin(turn)], [np.sin(turn), np.cos(turn)]])
    moved = np.asarray(centers) @ rot.T + np.asarray(shift)
    m0 = ellipse_chain_added_mass(centers, angles, axes, RHO)
    m1 = ellipse_chain_added_mass(moved, np.asarray(angles) + turn, axes, RHO)
    np.testing.assert_allclose(m1, m0, rtol=0, atol=1e-10 * np.abs(m0).max())


# --------------------------------------------------------------------------- generic path


def test_generic_path_matches_rigid_chain():
    polys, vels = _rigid_chain_inputs(*CHAIN, 96)
    np.testing.assert_allclose(
        fluid_mass_matrix(polys, vels, RHO),
        ellipse_chain_added_mass(*CHAIN, RHO),
        rtol=0,
        atol=1e-12,
    )


def test_linearity_in_velocities():
    polys, vels = _rigid_chain_inputs(*CHAIN, 64)
    m = fluid_mass_matrix(polys, vels, RHO)
    t = np.random.default_rng(1).normal(size=(9, 4))
    mixed = fluid_mass_matrix(polys, [v @ t for v in vels], RHO)
    np.testing.assert_allclose(mixed, t.T @ m @ t, rtol=1e-10, atol=1e-10 * np.abs(m).max())
    np.testing.assert_allclose(fluid_mass_matrix(polys, vels, 2 * RHO), 2 * m, rtol=1e-13)


def test_hinged_body_rotation_is_consistent_with_body_velocities():
    # Body 2 turns about a hinge point at rate u (a rigid rotation of part of the boundary).
    centers, angles, axes = [[0.0, 0.0], [2.4, 0.0]], [0.0, 0.4], [[1.0, 0.2], [1.0, 0.2]]
    hinge = np.array([1.2, 0.0])
    polys, _ = _rigid_chain_inputs(centers, angles, axes, 96)
    d = polys[1] - hinge
    v2 = np.stack([-d[:, 1], d[:, 0]], axis=1)[:, :, None]
    m_joint = fluid_mass_matrix(polys, [np.zeros((96, 2, 1)), v2], RHO)
    # The same motion in body velocities: ω = u, v = Rᵀ ẑ × (c − hinge) u.
    ang = angles[1]
    rot = np.array([[np.cos(ang), -np.sin(ang)], [np.sin(ang), np.cos(ang)]])
    r = np.asarray(centers[1]) - hinge
    jac = np.zeros(6)
    jac[3:5] = rot.T @ np.array([-r[1], r[0]])
    jac[5] = 1.0
    m = ellipse_chain_added_mass(centers, angles, axes, RHO)
    assert m_joint[0, 0] == pytest.approx(jac @ m @ jac, rel=1e-10)


def test_area_preserving_circle_deformation():
    # Radial boundary velocity cos(nθ) on a circle: φ = −(a/n)(a/r)ⁿ cos nθ, M = ρπa²/n,
    # different modes are orthogonal.
    a, c = 1.3, np.array([0.5, 0.2])
    errors = []
    for k in (48, 96, 192):
        p = ellipse_polygon(c, 0.0, a, a, k)
        th = np.arctan2(p[:, 1] - c[1], p[:, 0] - c[0])
        radial = np.stack([np.cos(th), np.sin(th)], axis=1)
        modes = [np.cos(2 * th), np.cos(3 * th), np.sin(2 * th)]
        v = np.stack([f[:, None] * radial for f in modes], axis=-1)
        m = fluid_mass_matrix([p], [v], RHO)
        ref = RHO * np.pi * a**2 * np.diag([1 / 2, 1 / 3, 1 / 2])
        errors.append(_rel_error(m, ref))
    assert errors[-1] < 5e-3
    assert errors[0] / errors[1] > 2.0 and errors[1] / errors[2] > 2.0


def test_net_source_is_rejected():
    p = ellipse_polygon([0.0, 0.0], 0.0, 1.0, 1.0, 32)
    with pytest.raises(InvalidParameterError, match="area"):
        fluid_mass_matrix([p], [p[:, :, None]], RHO)  # pulsating circle: infinite 2-D energy


# --------------------------------------------------------------------------- bad input


def _one_line(exc: pytest.ExceptionInfo[BaseException]) -> str:
    msg = str(exc.value)
    assert "\n" not in msg
    return msg


def test_overlapping_ellipses_raise():
    with pytest.raises(SingularConfigurationError) as exc:
        ellipse_chain_added_mass([[0.0, 0.0], [1.5, 0.0]], [0.0, 0.0], [[1.0, 0.5]] * 2, RHO)
    assert _one_line(exc).startswith("bodies 1 and 2 overlap")


def test_crossing_ellipses_without_vertex_contact_raise():
    # A cross: every vertex is far from the other outline's segments, only edges cross.
    polys = [
        ellipse_polygon([0, 0], 0.0, 2.0, 0.1, 8),
        ellipse_polygon([0, 0], np.pi / 2, 2.0, 0.1, 8),
    ]
    with pytest.raises(SingularConfigurationError, match="bodies 1 and 2 overlap"):
        check_separated(polys)


def test_nested_bodies_raise():
    polys = [
        ellipse_polygon([0, 0], 0.0, 3.0, 3.0, 16),
        ellipse_polygon([0.5, 0], 0.0, 1.0, 1.0, 16),
    ]
    with pytest.raises(SingularConfigurationError, match="inside"):
        check_separated(polys)


def test_touching_and_too_close_raise():
    tangent = ([[0.0, 0.0], [2.0, 0.0]], [0.0, 0.0], [[1.0, 0.5]] * 2)
    with pytest.raises(SingularConfigurationError) as exc:
        ellipse_chain_added_mass(*tangent, RHO)
    assert "bodies 1 and 2" in _one_line(exc)
    # Exactly touching polygons, zero clearance.
    square = np.array([[0, 0], [1, 0], [1, 1], [0, 1]], dtype=float)
    with pytest.raises(SingularConfigurationError, match="touch"):
        check_separated([square, square + [1.0, 0.0]])
    # A gap of 0.1 passes at clearance 0.05 and fails at 0.2.
    check_separated([square, square + [1.1, 0.3]], clearance=0.05)
    with pytest.raises(SingularConfigurationError, match="bodies 1 and 2"):
        check_separated([square, square + [1.1, 0.3]], clearance=0.2)


def test_third_body_is_named():
    centers = [[0.0, 0.0], [5.0, 0.0], [5.5, 0.0]]
    with pytest.raises(SingularConfigurationError, match="bodies 2 and 3"):
        ellipse_chain_added_mass(centers, [0.0] * 3, [[1.0, 0.5]] * 3, RHO)


def test_self_intersecting_polygon_raises():
    bow_tie = np.array([[0, 0], [1, 1], [1, 0], [0, 1]], dtype=float)
    with pytest.raises(SingularConfigurationError, match="body 1 is self-intersecting"):
        check_separated([bow_tie])


def test_clockwise_polygon_raises():
    p = ellipse_polygon([0, 0], 0.0, 1.0, 0.5, 16)[::-1]
    with pytest.raises(InvalidParameterError, match="counter-clockwise"):
        fluid_mass_matrix([p], [rigid_vertex_velocity(p, [0, 0], 0.0)], RHO)


@pytest.mark.parametrize("density", [0.0, -1.0, np.nan, np.inf])
def test_bad_density_raises(density):
    with pytest.raises(InvalidParameterError, match="density"):
        ellipse_chain_added_mass([[0.0, 0.0]], [0.0], [[1.0, 0.5]], density)
    with pytest.raises(InvalidParameterError, match="density"):
        ellipse_added_mass(1.0, 0.5, density)


@pytest.mark.parametrize(
    "kwargs",
    [
        {"semi_axes": [[1.0, 0.0]]},
        {"semi_axes": [[-1.0, 0.5]]},
        {"semi_axes": [[1.0, 0.5, 0.2]]},
        {"centers": [[0.0, np.nan]]},
        {"centers": [0.0, 0.0]},
        {"angles": [0.0, 1.0]},
        {"angles": [np.inf]},
        {"panels": 7},
        {"panels": 12.0},
    ],
)
def test_bad_chain_arguments_raise(kwargs):
    args = {"centers": [[0.0, 0.0]], "angles": [0.0], "semi_axes": [[1.0, 0.5]], "density": RHO}
    args.update(kwargs)
    with pytest.raises(InvalidParameterError):
        ellipse_chain_added_mass(**args)


def test_bad_generic_arguments_raise():
    p = ellipse_polygon([0, 0], 0.0, 1.0, 0.5, 16)
    v = rigid_vertex_velocity(p, [0, 0], 0.0)
    with pytest.raises(InvalidParameterError):
        fluid_mass_matrix([p], [v[:, :, 0]], RHO)  # missing the m axis
    with pytest.raises(InvalidParameterError):
        fluid_mass_matrix([p], [v[:-1]], RHO)  # one vertex short
    with pytest.raises(InvalidParameterError):
        fluid_mass_matrix([p], [v, v], RHO)  # one body, two velocity arrays
    bad = v.copy()
    bad[3, 0, 1] = np.nan
    with pytest.raises(InvalidParameterError, match="non-finite"):
        fluid_mass_matrix([p], [bad], RHO)
    with pytest.raises(InvalidParameterError):
        # A repeated vertex (zero-length edge).
        fluid_mass_matrix([np.vstack([p, p[-1:]])], [np.vstack([v, v[-1:]])], RHO)
    with pytest.raises(InvalidParameterError):
        ellipse_polygon([0, 0], 0.0, 1.0, 0.5, 4)
    with pytest.raises(InvalidParameterError):
        check_separated([p], clearance=-1.0)
