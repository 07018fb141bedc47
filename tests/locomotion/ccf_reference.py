"""The CCF pipeline as it was before issue 16, kept verbatim as the reference of the fast path.

``serpenoid_pfaffian`` and ``chain_pfaffian`` are the former ``Serpenoid.pfaffian`` and
``LinkChain.pfaffian`` (methods turned into functions of the body), ``connection_from_pfaffian``
and ``constraint_curvature`` the former library functions. The tests compare the library with
them to round-off; ``benchmarks/locomotion.py`` times them beside the library.
"""

from __future__ import annotations

import weakref
from functools import cache
from typing import Any

import numpy as np
from numpy.typing import ArrayLike

from geomotion._typing import FloatArray
from geomotion.errors import SingularConfigurationError
from geomotion.locomotion.connection import ConnectionValues
from geomotion.locomotion.curvature import lie_bracket, shape_pairs
from geomotion.mechanics.serpenoid import spectral_integration

__all__ = [
    "chain_pfaffian",
    "connection_from_pfaffian",
    "constraint_curvature",
    "reference_values",
    "serpenoid_pfaffian",
]


@cache
def _cached_tables(nodes: int, length: float, wavelengths: float) -> dict[str, FloatArray]:
    s, q = spectral_integration(nodes, length)
    k = 2.0 * np.pi * wavelengths / length
    modes = np.column_stack([(1.0 - np.cos(k * s)) / k, np.sin(k * s) / k])  # ∂θ/∂α
    curvature = np.column_stack([np.sin(k * s), np.cos(k * s)])  # ∂κ/∂α
    return {"q": q, "w": q[-1], "S": modes, "K": curvature}


def _tables(body: Any) -> dict[str, FloatArray]:
    return _cached_tables(body.nodes, body.length, body.wavelengths)


_DERIVATIVES: weakref.WeakKeyDictionary[Any, Any] = weakref.WeakKeyDictionary()


def _jacobian_derivative(chain: Any) -> Any:
    """The former ``LinkChain._stacked_jacobian_derivative`` (cached per chain, as it was)."""
    if chain not in _DERIVATIVES:
        _DERIVATIVES[chain] = chain._stacked_jacobian.jacobian()
    return _DERIVATIVES[chain]


def _frame(body: Any, values: FloatArray, first: FloatArray, second: FloatArray) -> tuple:
    """Frame value and derivatives of a nodal field (com: arc-length mean; else a node)."""
    if body.frame == "com":
        w = _tables(body)["w"] / body.length
        return values @ w, first @ w, second @ w
    index = {"tail": 0, "head": body.nodes - 1, "middle": body.nodes // 2}[body.frame]
    return values[..., index], first[..., index], second[..., index]


def _contact_weights(body: Any, pts: FloatArray) -> tuple[FloatArray, FloatArray]:
    """Contact weight G (N, K) and ∂G/∂α (N, K, 2) (eqs. A.12–A.14)."""
    modes = _tables(body)["K"]
    count = pts.shape[0]
    if body.contact == "normal":
        return np.ones((count, body.nodes)), np.zeros((count, body.nodes, 2))
    kappa = pts @ modes.T
    norm = np.sqrt(np.sum(pts**2, axis=1) + body.contact_scale**2)[:, None]
    big = kappa / norm
    dbig = modes[None, :, :] / norm[..., None] - (kappa / norm**3)[..., None] * pts[:, None, :]
    if body.contact == "elbow-up":
        weight = np.exp(-body.sharpness * big**2)
        return weight, (-2.0 * body.sharpness * big * weight)[..., None] * dbig
    if body.smoothing:
        size = np.sqrt(big**2 + body.smoothing**2)
        dsize = big / size
    else:
        size, dsize = np.abs(big), np.sign(big)
    weight = np.exp(-body.sharpness * (size - 1.0) ** 2)
    slope = -2.0 * body.sharpness * (size - 1.0) * dsize * weight
    return weight, slope[..., None] * dbig


def serpenoid_pfaffian(body: Any, r: ArrayLike) -> tuple[FloatArray, FloatArray]:
    """``Serpenoid.pfaffian`` before issue 16 (vectorised NumPy over (N, 2, K, …) arrays)."""
    pts = body.points(r)
    batch = pts.shape[:-1]
    a = pts.reshape(-1, 2)
    t = _tables(body)
    q, modes = t["q"].T, t["S"]
    theta = a @ modes.T  # (N, K)
    c, s = np.cos(theta), np.sin(theta)
    pos = np.stack([c @ q, s @ q], axis=1)  # (N, 2, K)
    d1 = np.stack(
        [np.stack([(-s * modes[:, j]) @ q, (c * modes[:, j]) @ q], axis=1) for j in range(2)],
        axis=-1,
    )  # (N, 2, K, j)
    d2 = np.empty(pos.shape + (2, 2))
    for j in range(2):
        for k in range(2):
            mm = modes[:, j] * modes[:, k]
            d2[..., j, k] = np.stack([(-c * mm) @ q, (-s * mm) @ q], axis=1)
    centre, dcentre, d2centre = _frame(
        body, pos, d1.swapaxes(-1, -2), d2.reshape(d2.shape[:3] + (4,)).swapaxes(-1, -2)
    )
    phi, _, _ = _frame(body, theta, theta, theta)
    dphi = _frame(body, modes.T, modes.T, modes.T)[0]  # (2,) constant
    rel = pos - centre[..., None]
    drel = d1 - dcentre[:, :, None, :]
    d2rel = d2 - d2centre.reshape(-1, 2, 1, 2, 2)
    cp, sp_ = np.cos(phi)[:, None], np.sin(phi)[:, None]

    def rot(v: FloatArray) -> FloatArray:
        """R(−φ) applied to (N, 2, K, ...) vectors."""
        extra = (None,) * (v.ndim - 3)
        cc, ss = cp[(..., *extra)], sp_[(..., *extra)]
        return np.stack([cc * v[:, 0] + ss * v[:, 1], -ss * v[:, 0] + cc * v[:, 1]], axis=1)

    qq = rot(rel)  # (N, 2, K)
    perp_q = np.stack([-qq[:, 1], qq[:, 0]], axis=1)
    dq = rot(drel) - perp_q[..., None] * dphi  # (N, 2, K, j)
    rot_drel = rot(drel)
    d2q = rot(d2rel)
    for j in range(2):
        for k in range(2):
            turned = np.stack([-rot_drel[:, 1, :, j], rot_drel[:, 0, :, j]], axis=1)
            dq_perp = np.stack([-dq[:, 1, :, k], dq[:, 0, :, k]], axis=1)
            d2q[..., j, k] -= dphi[k] * turned + dphi[j] * dq_perp
    rel_angle = theta - phi[:, None]
    tilt = modes - dphi  # ∂θ_rel/∂α, (K, 2)
    ct, st = np.cos(rel_angle), np.sin(rel_angle)
    qx, qy = qq[:, 0], qq[:, 1]
    row1 = np.concatenate(
        [
            np.stack([ct, st, -ct * qy + st * qx], axis=-1),
            ct[..., None] * dq[:, 0] + st[..., None] * dq[:, 1],
        ],
        axis=-1,
    )  # (N, K, 5)
    row2 = np.concatenate(
        [
            np.stack([-st, ct, st * qy + ct * qx], axis=-1),
            -st[..., None] * dq[:, 0] + ct[..., None] * dq[:, 1],
        ],
        axis=-1,
    )
    drow1 = np.empty(row1.shape + (2,))
    drow2 = np.empty(row2.shape + (2,))
    for k in range(2):
        tk = tilt[:, k]
        dqx, dqy = dq[:, 0, :, k], dq[:, 1, :, k]
        drow1[..., 0, k] = -st * tk
        drow1[..., 1, k] = ct * tk
        drow1[..., 2, k] = st * tk * qy - ct * dqy + ct * tk * qx + st * dqx
        drow2[..., 0, k] = -ct * tk
        drow2[..., 1, k] = -st * tk
        drow2[..., 2, k] = ct * tk * qy + st * dqy - st * tk * qx + ct * dqx
        for j in range(2):
            ax, ay = dq[:, 0, :, j], dq[:, 1, :, j]
            bx, by = d2q[:, 0, :, j, k], d2q[:, 1, :, j, k]
            drow1[..., 3 + j, k] = -st * tk * ax + ct * bx + ct * tk * ay + st * by
            drow2[..., 3 + j, k] = -ct * tk * ax - st * bx - st * tk * ay + ct * by
    medium = body.medium
    w = t["w"]
    if medium.kind == "viscous":
        weight, dweight = _contact_weights(body, a)
        c1 = medium.drag * weight
        c2 = medium.drag * medium.drag_ratio * weight
        dc1 = medium.drag * dweight
        dc2 = medium.drag * medium.drag_ratio * dweight
    else:
        added = np.pi * medium.density * body.half_depth**2 if medium.name == "ideal-fluid" else 0.0
        c1 = np.full(theta.shape, body.line_density)
        c2 = np.full(theta.shape, body.line_density + added)
        dc1 = dc2 = np.zeros(theta.shape + (2,))
    w1, w2 = w * c1, w * c2
    r1t, r2t = row1.swapaxes(1, 2), row2.swapaxes(1, 2)  # (N, 5, K)
    t1, t2 = w1[..., None] * row1, w2[..., None] * row2  # (N, K, 5)
    m = r1t @ t1 + r2t @ t2
    half = np.moveaxis(drow1, -1, 1).swapaxes(-1, -2) @ t1[:, None]  # (N, l, 5, 5)
    half += np.moveaxis(drow2, -1, 1).swapaxes(-1, -2) @ t2[:, None]
    dm = half + half.swapaxes(-1, -2)
    for k in range(2):
        dm[:, k] += r1t @ ((w * dc1[..., k])[..., None] * row1)
        dm[:, k] += r2t @ ((w * dc2[..., k])[..., None] * row2)
    dm = np.moveaxis(dm, 1, -1)
    return m.reshape(batch + (5, 5)), dm.reshape(batch + (5, 5, 2))


def chain_pfaffian(chain: Any, r: ArrayLike) -> tuple[FloatArray, FloatArray]:
    """``LinkChain.pfaffian`` before issue 16 (generated link Jacobians, stacked matmuls)."""
    pts = chain.points(r)
    jac = chain._stacked_jacobian(pts)  # (..., 3N, m)
    djac = np.moveaxis(_jacobian_derivative(chain)(pts), -1, -3)  # (..., k, 3N, m)
    tj = chain._block_tensor @ jac
    pfaffian = np.swapaxes(jac, -1, -2) @ tj
    half = np.moveaxis(np.swapaxes(djac, -1, -2) @ tj[..., None, :, :], -3, -1)
    return pfaffian, half + np.swapaxes(half, -2, -3)


def connection_from_pfaffian(m: FloatArray, dm: FloatArray) -> ConnectionValues:
    """``connection_from_pfaffian`` before issue 16 (np.linalg.det / inv, stacked matmuls)."""
    mgg, mgr, mrr = m[..., :3, :3], m[..., :3, 3:], m[..., 3:, 3:]
    if not np.all(np.isfinite(m)):
        raise SingularConfigurationError("the model is not defined at this shape (non-finite)")
    det = np.linalg.det(mgg)
    scale = np.abs(np.diagonal(mgg, axis1=-2, axis2=-1)).prod(axis=-1)
    if np.any(~(np.abs(det) > 1e-12 * np.maximum(scale, 1e-300))):
        raise SingularConfigurationError(
            "the locked inertia (or drag) of the body frame is singular at this shape"
        )
    inverse = np.linalg.inv(mgg)
    a = inverse @ mgr
    dmgg = np.moveaxis(dm[..., :3, :3, :], -1, -3)  # (..., n, 3, 3)
    dmgr = np.moveaxis(dm[..., :3, 3:, :], -1, -3)  # (..., n, 3, n)
    dmrr = np.moveaxis(dm[..., 3:, 3:, :], -1, -3)  # (..., n, n, n)
    da = inverse[..., None, :, :] @ (dmgr - dmgg @ a[..., None, :, :])  # (..., k, 3, n)
    metric = mrr - np.swapaxes(mgr, -1, -2) @ a
    metric = 0.5 * (metric + np.swapaxes(metric, -1, -2))
    dmetric = (
        dmrr
        - np.swapaxes(dmgr, -1, -2) @ a[..., None, :, :]
        - np.swapaxes(mgr, -1, -2)[..., None, :, :] @ da
    )
    dmetric = 0.5 * (dmetric + np.swapaxes(dmetric, -1, -2))
    return ConnectionValues(
        connection=a,
        connection_derivative=np.moveaxis(da, -3, -1),
        metric=metric,
        metric_derivative=np.moveaxis(dmetric, -3, -1),
    )


def constraint_curvature(values: ConnectionValues) -> FloatArray:
    """``constraint_curvature`` before issue 16."""
    a = values.connection
    da = values.connection_derivative  # [..., c, i, k] = ∂A^c_i/∂r_k
    n = a.shape[-1]
    out = []
    for i, j in shape_pairs(n):
        curl = da[..., :, j, i] - da[..., :, i, j]
        out.append(-curl + lie_bracket(a[..., :, i], a[..., :, j]))
    return np.stack(out, axis=-1)


def reference_values(locomotor: Any, r: ArrayLike) -> ConnectionValues:
    """``LocalConnection.values`` before issue 16: A, ∂A, M, ∂M of a serpenoid or a chain.

    Parameters
    ----------
    locomotor : Serpenoid or LinkChain
        The body.
    r : array_like, shape=(..., n)
        Shapes.

    Returns
    -------
    ConnectionValues
    """
    pts = locomotor.points(r)
    kind = serpenoid_pfaffian if hasattr(locomotor, "wavelengths") else chain_pfaffian
    return connection_from_pfaffian(*kind(locomotor, pts))
