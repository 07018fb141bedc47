"""Minimum-perturbation body coordinates: frame changes, gauge recovery, optimality, n = 3."""

from __future__ import annotations

import json

import numpy as np
import pytest

from geomotion.errors import InvalidParameterError
from geomotion.locomotion.min_perturbation import (
    FrameShift,
    minimum_perturbation_frame,
    transform_connection,
)

# --- SE(2) helpers (independent of the package) ---------------------------------------------


def rot(phi):
    c, s = np.cos(phi), np.sin(phi)
    return np.stack([np.stack([c, -s], -1), np.stack([s, c], -1)], -2)


def compose(a, b):
    """a · b for poses (..., 3)."""
    p = a[..., :2] + np.einsum("...ij,...j->...i", rot(a[..., 2]), b[..., :2])
    return np.concatenate([p, (a[..., 2] + b[..., 2])[..., None]], -1)


def inverse(a):
    p = -np.einsum("...ji,...j->...i", rot(a[..., 2]), a[..., :2])
    return np.concatenate([p, -a[..., 2:]], -1)


def compose_jacobian(a, ja, b, jb):
    """∂(a · b)/∂r by the chain rule; a, b (..., 3), ja, jb (..., 3, n)."""
    r = rot(a[..., 2])
    perp_rb = np.stack([-b[..., 1], b[..., 0]], -1)  # J R(φa) b_p = R(φa) perp(b_p)
    jp = (
        ja[..., :2, :]
        + np.einsum("...ij,...jk->...ik", r, jb[..., :2, :])
        + np.einsum("...ij,...j->...i", r, perp_rb)[..., :, None] * ja[..., 2:3, :]
    )
    return np.concatenate([jp, ja[..., 2:3, :] + jb[..., 2:3, :]], -2)


# --- grids, quadrature, test fields -----------------------------------------------------------


def grid(m, n=2, lo=-1.0, hi=1.0):
    axes = [np.linspace(lo, hi, m) for _ in range(n)]
    return axes, np.stack(np.meshgrid(*axes, indexing="ij"), -1)


def trapezoid(axes):
    w = np.ones(())
    for a in axes:
        t = np.full(a.size, a[1] - a[0])
        t[[0, -1]] /= 2
        w = np.multiply.outer(w, t)
    return w


def energy(axes, conn):
    """∫ ‖A‖² by the trapezoid rule."""
    return float(np.sum(trapezoid(axes) * np.sum(conn**2, axis=(-2, -1))))


def gauge2(r):
    """Pose h0(r) of the brief and its exact Jacobian (n = 2)."""
    r1, r2 = r[..., 0], r[..., 1]
    pose = np.stack(
        [0.3 * np.sin(r1) * np.cos(r2), 0.2 * r1 * r2, 0.4 * np.sin(r1) + 0.1 * r2**2], -1
    )
    jac = np.zeros(r.shape[:-1] + (3, 2))
    jac[..., 0, 0] = 0.3 * np.cos(r1) * np.cos(r2)
    jac[..., 0, 1] = -0.3 * np.sin(r1) * np.sin(r2)
    jac[..., 1, 0] = 0.2 * r2
    jac[..., 1, 1] = 0.2 * r1
    jac[..., 2, 0] = 0.4 * np.cos(r1)
    jac[..., 2, 1] = 0.2 * r2
    return pose, jac


def gauge2_mixed(r):
    """A gauge whose rotation is not separable (no exact discrete gradient on the grid)."""
    pose, jac = gauge2(r)
    r1, r2 = r[..., 0], r[..., 1]
    pose[..., 2] += 0.3 * np.sin(r1) * np.sin(0.8 * r2)
    jac[..., 2, 0] += 0.3 * np.cos(r1) * np.sin(0.8 * r2)
    jac[..., 2, 1] += 0.24 * np.sin(r1) * np.cos(0.8 * r2)
    return pose, jac


def gauge3(r):
    r1, r2, r3 = r[..., 0], r[..., 1], r[..., 2]
    pose = np.stack(
        [
            0.3 * np.sin(r1) * np.cos(r2) + 0.1 * r3,
            0.2 * r1 * r2 - 0.15 * np.sin(r3),
            0.4 * np.sin(r1) + 0.1 * r2**2 + 0.2 * r1 * r3,
        ],
        -1,
    )
    jac = np.zeros(r.shape[:-1] + (3, 3))
    jac[..., 0, 0] = 0.3 * np.cos(r1) * np.cos(r2)
    jac[..., 0, 1] = -0.3 * np.sin(r1) * np.sin(r2)
    jac[..., 0, 2] = 0.1
    jac[..., 1, 0] = 0.2 * r2
    jac[..., 1, 1] = 0.2 * r1
    jac[..., 1, 2] = -0.15 * np.cos(r3)
    jac[..., 2, 0] = 0.4 * np.cos(r1) + 0.2 * r3
    jac[..., 2, 1] = 0.2 * r2
    jac[..., 2, 2] = 0.2 * r1
    return pose, jac


def smooth_connection(r, seed, modes=3):
    """A random smooth connection (..., 3, n): low-order Fourier series in each entry."""
    rng = np.random.default_rng(seed)
    n = r.shape[-1]
    out = np.zeros(r.shape[:-1] + (3, n))
    for i in range(3):
        for k in range(n):
            for _ in range(modes):
                freq = rng.uniform(-1.5, 1.5, n)
                out[..., i, k] += rng.normal() * np.cos(r @ freq + rng.uniform(0, 2 * np.pi))
    return out


def analytic_connection(r):
    """A smooth connection with curl in every row, for the ODE test (..., 3, 2)."""
    r1, r2 = r[..., 0], r[..., 1]
    out = np.zeros(r.shape[:-1] + (3, 2))
    out[..., 0, 0] = 1.0 + 0.3 * r2
    out[..., 0, 1] = 0.5 * np.sin(r1)
    out[..., 1, 0] = 0.2 * r1 * r2
    out[..., 1, 1] = -0.7 + 0.1 * r1
    out[..., 2, 0] = 0.4 * np.cos(r2)
    out[..., 2, 1] = -0.6 * r1
    return out


def gauge_defect(fs, r, gauge):
    """Max deviation of h0(r) · h(r) from its value at the centre node (0 for an exact gauge)."""
    h0, _ = gauge(r)
    total = compose(h0, fs.pose)
    centre = tuple(a.size // 2 for a in fs.axes)
    return float(np.max(np.abs(total - total[centre])))


# --- 1. pure gauge -----------------------------------------------------------------------------


def test_pure_gauge_is_removed_at_second_order():
    errors, defects = [], []
    for m in (21, 41):
        axes, r = grid(m)
        pose, jac = gauge2(r)
        fs = minimum_perturbation_frame(axes, transform_connection(0.0, pose, jac))
        centre = (m // 2, m // 2)
        assert fs.pose[centre][2] == 0.0
        errors.append(np.max(np.abs(fs.connection)))
        # the rotation of this gauge is a discrete gradient too, so the tie-break is exact:
        # the recovered frame is h0⁻¹ h0(r_c), i.e. it agrees with the old one at the centre
        expected = compose(inverse(pose), pose[centre])
        defects.append(np.max(np.abs(fs.pose - expected)))
    assert errors[-1] < 5e-4
    assert 3.5 < errors[0] / errors[1] < 4.5
    assert defects[-1] < 1e-4
    assert 3.5 < defects[0] / defects[1] < 4.5
    # finer: the free translation must not pick up round-off (iterative refinement)
    axes, r = grid(161)
    pose, jac = gauge2(r)
    fs = minimum_perturbation_frame(axes, transform_connection(0.0, pose, jac))
    assert np.max(np.abs(fs.pose - compose(inverse(pose), pose[80, 80]))) < 6e-6


def test_pure_gauge_with_mixed_rotation():
    errors, defects = [], []
    for m in (21, 41, 81):
        axes, r = grid(m)
        pose, jac = gauge2_mixed(r)
        fs = minimum_perturbation_frame(axes, transform_connection(0.0, pose, jac))
        errors.append(np.max(np.abs(fs.connection)))
        defects.append(gauge_defect(fs, r, gauge2_mixed))
    assert errors[-1] < 2e-4
    assert 3.5 < errors[0] / errors[1] < 4.5 and 3.5 < errors[1] / errors[2] < 4.5
    # h is recovered up to the constant SE(2) offset left free by an exact A^θ
    assert defects[-1] < 5e-5
    assert defects[0] / defects[1] > 3.5 and defects[1] / defects[2] > 3.5


# --- 2. rotational part and optimality -------------------------------------------------------


def test_rotation_residual_is_discretely_divergence_free():
    axes, r = grid(31)
    conn = smooth_connection(r, seed=3)
    fs = minimum_perturbation_frame(axes, conn)
    phi, a = fs.pose[..., 2], conn[..., 2, :]
    hx, hy = axes[0][1] - axes[0][0], axes[1][1] - axes[1][0]
    wx = np.outer(np.full(30, hx), trapezoid([axes[1]]))  # edges along r1
    wy = np.outer(trapezoid([axes[0]]), np.full(30, hy))  # edges along r2
    rho_x = 0.5 * (a[1:, :, 0] + a[:-1, :, 0]) - np.diff(phi, axis=0) / hx
    rho_y = 0.5 * (a[:, 1:, 1] + a[:, :-1, 1]) - np.diff(phi, axis=1) / hy
    scale = np.sqrt(np.sum(wx * rho_x**2) + np.sum(wy * rho_y**2))
    assert scale > 1e-2  # a has genuine curl, the residual is not trivially zero
    rng = np.random.default_rng(0)
    for psi in [rng.normal(size=phi.shape), np.sin(r[..., 0] * r[..., 1]), r[..., 0]]:
        gx, gy = np.diff(psi, axis=0) / hx, np.diff(psi, axis=1) / hy
        inner = np.sum(wx * rho_x * gx) + np.sum(wy * rho_y * gy)
        norm = np.sqrt(np.sum(wx * gx**2) + np.sum(wy * gy**2))
        # weak form of ∇·ρ = 0 in Ω and n·ρ = 0 on ∂Ω
        assert abs(inner) < 1e-10 * scale * norm


def test_rotation_residual_divergence_and_flux_shrink():
    # Nodal checks away from the corners: where curl A^θ ≠ 0 at a corner, the Neumann problem has
    # a weak corner singularity (∇φ = A^θ there, so ∂²φ is log-singular) and A_new is O(h) there.
    found = []
    for m in (21, 41, 81):
        axes, r = grid(m)
        conn = smooth_connection(r, seed=5)
        fs = minimum_perturbation_frame(axes, conn)
        anew = fs.connection[..., 2, :]
        div = np.gradient(anew[..., 0], axes[0], axis=0, edge_order=2) + np.gradient(
            anew[..., 1], axes[1], axis=1, edge_order=2
        )
        mid = slice(m // 4, m - m // 4)
        flux = np.concatenate([anew[[0, -1], mid, 0].ravel(), anew[mid, [0, -1], 1].ravel()])
        div_old = np.gradient(conn[..., 2, 0], axes[0], axis=0) + np.gradient(
            conn[..., 2, 1], axes[1], axis=1
        )
        found.append((np.max(np.abs(div[mid, mid])), np.max(np.abs(flux))))
        assert found[-1][0] < 0.02 * np.max(np.abs(div_old[mid, mid]))
        assert found[-1][1] < 0.02 * np.max(np.abs(conn[..., 2, :]))
    for coarse, fine in zip(found, found[1:], strict=False):
        assert coarse[0] / fine[0] > 3.5 and coarse[1] / fine[1] > 3.5


@pytest.mark.parametrize("seed", [0, 1, 2, 3])
def test_minimum_is_below_the_identity_frame(seed):
    axes, r = grid(25)
    conn = smooth_connection(r, seed)
    fs = minimum_perturbation_frame(axes, conn)
    assert energy(axes, fs.connection) <= energy(axes, conn)
    assert energy(axes, fs.connection[..., 2:, :]) <= energy(axes, conn[..., 2:, :])


@pytest.mark.parametrize("seed", [0, 1])
def test_perturbed_frames_cost_more(seed):
    axes, r = grid(41)
    conn = smooth_connection(r, seed)
    fs = minimum_perturbation_frame(axes, conn)
    best = energy(axes, fs.connection)
    centre = np.array([0.3, -0.2])
    bump = np.exp(-np.sum((r - centre) ** 2, -1) / 0.3**2)
    dbump = -2 * (r - centre) / 0.3**2 * bump[..., None]
    for direction in ([1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0], [0.4, -0.3, 0.6]):
        v = np.array(direction)
        for eps in (-0.1, -0.03, 0.03, 0.1):
            pose = fs.pose + eps * bump[..., None] * v
            jac = fs.pose_jacobian + eps * v[:, None] * dbump[..., None, :]
            assert energy(axes, transform_connection(conn, pose, jac)) > best
    # a constant translation is not free when A^θ has curl
    for shift in ([0.2, 0.0, 0.0], [0.0, -0.2, 0.0]):
        pose = fs.pose + np.array(shift)
        assert energy(axes, transform_connection(conn, pose, fs.pose_jacobian)) > best


# --- 3. group composition --------------------------------------------------------------------


def frame_a(r):
    r1, r2 = r[..., 0], r[..., 1]
    pose = np.stack([0.5 * r1 - 0.2 * r2**2, np.sin(r2), 0.7 * r1 * r2], -1)
    jac = np.zeros(r.shape[:-1] + (3, 2))
    jac[..., 0, 0], jac[..., 0, 1] = 0.5, -0.4 * r2
    jac[..., 1, 1] = np.cos(r2)
    jac[..., 2, 0], jac[..., 2, 1] = 0.7 * r2, 0.7 * r1
    return pose, jac


def test_two_frame_changes_equal_the_composed_one():
    rng = np.random.default_rng(7)
    r = rng.uniform(-1, 1, (50, 2))
    conn = analytic_connection(r)
    a, ja = frame_a(r)
    b, jb = gauge2(r)
    both = transform_connection(transform_connection(conn, a, ja), b, jb)
    ab = compose(a, b)
    jab = compose_jacobian(a, ja, b, jb)
    np.testing.assert_allclose(transform_connection(conn, ab, jab), both, atol=1e-13)
    # the chain-rule Jacobian itself, against central differences
    d = 1e-6
    for k in range(2):
        e = np.zeros(2)
        e[k] = d
        fd = (
            compose(frame_a(r + e)[0], gauge2(r + e)[0])
            - compose(frame_a(r - e)[0], gauge2(r - e)[0])
        ) / (2 * d)
        np.testing.assert_allclose(jab[..., k], fd, atol=1e-8)
    # and the inverse frame undoes the change
    inv = inverse(a)
    jinv = np.zeros_like(ja)
    for k in range(2):
        e = np.zeros(2)
        e[k] = d
        jinv[..., k] = (inverse(frame_a(r + e)[0]) - inverse(frame_a(r - e)[0])) / (2 * d)
    back = transform_connection(transform_connection(conn, a, ja), inv, jinv)
    np.testing.assert_allclose(back, conn, atol=1e-8)


def test_transform_broadcasts_and_checks_shapes():
    r = np.zeros((4, 5, 2))
    pose, jac = gauge2(r)
    out = transform_connection(np.zeros((3, 2)), pose, jac)
    assert out.shape == (4, 5, 3, 2)
    np.testing.assert_allclose(out, transform_connection(0, pose, jac))
    with pytest.raises(InvalidParameterError):
        transform_connection(np.zeros((3, 2)), pose[..., :2], jac)
    with pytest.raises(InvalidParameterError):
        transform_connection(np.zeros((3, 2)), pose, jac[..., :2, :])
    with pytest.raises(InvalidParameterError, match="broadcast"):
        transform_connection(np.zeros((3, 3)), pose, jac)
    with pytest.raises(InvalidParameterError, match="broadcast"):
        transform_connection(0, pose[:3], jac)


# --- 4. against integrating the motion -------------------------------------------------------


def se2_rate(g, xi):
    c, s = np.cos(g[2]), np.sin(g[2])
    return np.array([c * xi[0] - s * xi[1], s * xi[0] + c * xi[1], xi[2]])


def test_transform_matches_integrated_motion():
    r0 = np.array([0.2, -0.3])

    def shape(t):
        return r0 + np.array([0.4 * np.sin(2 * t), 0.3 * (1 - np.cos(3 * t))])

    def shape_rate(t):
        return np.array([0.8 * np.cos(2 * t), 0.9 * np.sin(3 * t)])

    def rhs(t, g):
        return se2_rate(g, -analytic_connection(shape(t)) @ shape_rate(t))

    dt, steps = 1e-3, 1000
    g = np.array([0.1, -0.2, 0.3])
    ts = np.arange(steps + 1) * dt
    traj = [g]
    for t in ts[:-1]:
        k1 = rhs(t, g)
        k2 = rhs(t + dt / 2, g + dt / 2 * k1)
        k3 = rhs(t + dt / 2, g + dt / 2 * k2)
        k4 = rhs(t + dt, g + dt * k3)
        g = g + dt / 6 * (k1 + 2 * k2 + 2 * k3 + k4)
        traj.append(g)
    g_old = np.array(traj)
    rs = np.array([shape(t) for t in ts])
    h, jh = gauge2(rs)
    g_new = compose(compose(inverse(gauge2(r0)[0]), g_old), h)
    g_new[:, 2] = np.unwrap(g_new[:, 2])
    rate = (g_new[2:] - g_new[:-2]) / (2 * dt)
    th = g_new[1:-1, 2]
    body = np.stack(
        [
            np.cos(th) * rate[:, 0] + np.sin(th) * rate[:, 1],
            -np.sin(th) * rate[:, 0] + np.cos(th) * rate[:, 1],
            rate[:, 2],
        ],
        -1,
    )
    new = transform_connection(analytic_connection(rs), h, jh)[1:-1]
    rdot = np.array([shape_rate(t) for t in ts[1:-1]])
    predicted = -np.einsum("tij,tj->ti", new, rdot)
    assert np.max(np.abs(body)) > 0.1
    np.testing.assert_allclose(body, predicted, atol=1e-5)
    # and the old frame really differs (the test could fail)
    old = -np.einsum("tij,tj->ti", analytic_connection(rs)[1:-1], rdot)
    assert np.max(np.abs(old - predicted)) > 0.1


# --- 5. three shape variables ----------------------------------------------------------------


def test_pure_gauge_in_three_shape_variables():
    errors, defects = [], []
    for m in (9, 17):
        axes, r = grid(m, n=3, lo=-0.8, hi=0.8)
        pose, jac = gauge3(r)
        fs = minimum_perturbation_frame(axes, transform_connection(0.0, pose, jac))
        assert fs.pose.shape == (m, m, m, 3) and fs.connection.shape == (m, m, m, 3, 3)
        errors.append(np.max(np.abs(fs.connection)))
        defects.append(gauge_defect(fs, r, gauge3))
    assert errors[-1] < 2e-3
    assert 3.5 < errors[0] / errors[1] < 4.5
    assert defects[-1] < 5e-4
    assert defects[0] / defects[1] > 3.5


def test_one_shape_variable_is_always_pure_gauge():
    errors = []
    for m in (21, 41):
        axes, r = grid(m, n=1)
        conn = smooth_connection(r, seed=4)
        fs = minimum_perturbation_frame(axes, conn)
        assert fs.pose_jacobian.shape == (m, 3, 1)
        assert fs.pose[m // 2, 2] == 0.0
        np.testing.assert_allclose(fs.pose[m // 2, :2], 0.0, atol=1e-9)
        errors.append(np.max(np.abs(fs.connection)))
    assert errors[-1] < 1e-2  # |A| ≈ 2.5 here
    assert 3.5 < errors[0] / errors[1] < 4.5


def test_three_shape_variables_reduce_the_energy():
    axes, r = grid(9, n=3)
    conn = smooth_connection(r, seed=11, modes=2)
    fs = minimum_perturbation_frame(axes, conn)
    assert energy(axes, fs.connection) < energy(axes, conn)
    assert fs.pose[4, 4, 4, 2] == 0.0


# --- results and bad input -------------------------------------------------------------------


def test_result_fields_and_to_dict():
    axes, r = grid(5)
    conn = smooth_connection(r, seed=1)
    fs = minimum_perturbation_frame(axes, conn)
    assert isinstance(fs, FrameShift)
    assert fs.pose.shape == (5, 5, 3) and fs.pose_jacobian.shape == (5, 5, 3, 2)
    np.testing.assert_allclose(fs.connection, transform_connection(conn, fs.pose, fs.pose_jacobian))
    d = fs.to_dict()
    assert set(d) == {"axes", "pose", "pose_jacobian", "connection"}
    json.dumps(d)
    assert np.asarray(d["connection"]).shape == (5, 5, 3, 2)


def test_non_square_grids_and_uneven_extents():
    axes = [np.linspace(-1, 1, 21), np.linspace(0, 3, 31)]
    r = np.stack(np.meshgrid(*axes, indexing="ij"), -1)
    pose, jac = gauge2(r)
    fs = minimum_perturbation_frame(axes, transform_connection(0.0, pose, jac))
    assert np.max(np.abs(fs.connection)) < 5e-3
    assert fs.pose[10, 15, 2] == 0.0


@pytest.mark.parametrize(
    ("axes", "shape", "match"),
    [
        ([np.linspace(0, 1, 2), np.linspace(0, 1, 5)], (2, 5, 3, 2), "at least 3"),
        ([np.linspace(1, 0, 5), np.linspace(0, 1, 5)], (5, 5, 3, 2), "increasing"),
        ([np.array([0, 0.1, 0.3, 0.4]), np.linspace(0, 1, 5)], (4, 5, 3, 2), "uniformly"),
        ([np.array([0, 0.5, 0.5, 1]), np.linspace(0, 1, 5)], (4, 5, 3, 2), "increasing"),
        ([np.linspace(0, 1, 5), np.linspace(0, 1, 5)], (5, 4, 3, 2), "shape"),
        ([np.linspace(0, 1, 5), np.linspace(0, 1, 5)], (5, 5, 3, 3), "shape"),
        ([np.linspace(0, 1, 5), np.linspace(0, 1, 5)], (5, 5, 2, 2), "shape"),
        ([np.array([0, 1, np.nan]), np.linspace(0, 1, 5)], (3, 5, 3, 2), "non-finite"),
        ([np.ones((3, 3)), np.linspace(0, 1, 5)], (3, 5, 3, 2), "1-D"),
        ([], (3, 2), "at least one"),
    ],
)
def test_bad_grids(axes, shape, match):
    with pytest.raises(InvalidParameterError, match=match):
        minimum_perturbation_frame(axes, np.zeros(shape))


def test_non_finite_connection():
    axes, _ = grid(5)
    conn = np.zeros((5, 5, 3, 2))
    conn[2, 3, 1, 0] = np.inf
    with pytest.raises(InvalidParameterError, match="non-finite"):
        minimum_perturbation_frame(axes, conn)
    with pytest.raises(InvalidParameterError, match="sequence"):
        minimum_perturbation_frame(np.linspace(0, 1, 5), np.zeros((5, 3, 1)))
