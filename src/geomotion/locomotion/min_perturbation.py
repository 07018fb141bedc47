"""Minimum-perturbation body coordinates (Hatton & Choset 2011, IJRR 30(8)).

A locomotor has position ``g = (x, y, θ) ∈ SE(2)`` and shape ``r ∈ ℝⁿ``; its body velocity is
``ξ = −A(r) ṙ`` with the local connection ``A`` (3×n, rows x, y, θ). Moving the body frame to the
pose ``h(r) = (p_x, p_y, φ)`` in the old body frame (``g_new = g_old · h``) changes the connection
to (:func:`transform_connection`)::

    A_new^θ  = A^θ − ∂φ/∂r
    A_new^xy = R(−φ) (A^xy + perp(p) A^θ − ∂p/∂r),    perp(p) = (−p_y, p_x)ᵀ.

The minimum-perturbation frame (:func:`minimum_perturbation_frame`) minimises ``∫ ‖A_new‖² dr``
over the grid domain. Rotations preserve norms, so the problem splits into

1. ``φ = argmin ∫ ‖A^θ − ∇φ‖²``: the Helmholtz projection of ``A^θ`` (Poisson equation
   ``Δφ = ∇·A^θ`` with natural Neumann condition ``n·∇φ = n·A^θ``), anchored by ``φ = 0`` at the
   grid point nearest the domain centre; ``A_new^θ`` is then divergence-free with zero normal
   component on the boundary;
2. ``p = argmin ∫ ‖A^xy + perp(p) A^θ − ∇p‖²``, an affine least-squares problem in ``p``, solved
   exactly here. Hatton & Choset linearise it (they drop the ``perp(p) A^θ`` term and solve a
   second Poisson problem); this module keeps the term.

Discretisation: values live on the nodes of a uniform tensor grid; gradients are forward
differences on the grid edges (second order at the edge midpoints), node fields are averaged onto
the edges, and each edge carries the weight ``h_k × (trapezoid weights across)`` so every
discrete functional is a second-order quadrature of its integral. Both problems are sparse linear
least-squares problems (operators assembled by Kronecker products, so any ``n`` works) solved
through their normal equations (sparse LU, two steps of iterative refinement); for ``φ`` the
normal matrix is the usual vertex-centred Neumann Laplacian. The pose, its Jacobian and ``A_new``
converge at second order in the grid spacing (where the minimiser is unique, see below), ``A_new``
in the mean and away from the corners: where ``curl A^θ ≠ 0`` at a corner of the domain the
Neumann problem has a weak corner singularity (``∇φ = A^θ`` there, ``∂²φ`` log-singular) and
``A_new`` converges at first order at the nodes next to that corner.

The translational problem has a unique minimiser only when ``A^θ`` has curl. Where ``A^θ`` is a
gradient (a pure-gauge connection, any ``n = 1`` one; then ``A^θ = ∇φ``) ``p ↦ p + R(φ) c``
leaves the functional unchanged for every constant ``c ∈ ℝ²``: the minimisers form a family
(the new frame is then fixed only up to a constant SE(2) offset). A tie-break
``μ ‖p(r_c)‖²`` with ``μ = 10⁻⁹ |Ω| Σ_k ℓ_k⁻²`` (``ℓ_k`` the extent of axis ``k``, ``r_c`` the
anchor node) picks ``p(r_c) = 0`` (new frame = old frame at the centre shape) when the family is
exact on the grid and is negligible otherwise. When ``A^θ`` is a gradient only up to
discretisation error, the member chosen is set by that error: ``A_new`` still converges, the pose
only up to the family. When the curl is genuine but weak the minimiser is unique yet ill
conditioned and may lie far away (``|p| ~ 1/‖A_new^θ‖``).
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass
from typing import Any

import numpy as np
import scipy.sparse as sp
from numpy.typing import ArrayLike
from scipy.sparse.linalg import splu

from geomotion._typing import FloatArray
from geomotion.errors import InvalidParameterError
from geomotion.results import ClosedForm, ResultMixin

__all__ = ["FrameShift", "transform_connection", "minimum_perturbation_frame"]


_UNIFORM_RTOL = 1e-8
_ANCHOR = 1e-9  # relative weight of the tie-break ‖p(r_c)‖² of the translation problem


@dataclass(frozen=True)
class FrameShift(ClosedForm, ResultMixin):
    """A change of body frame over a shape grid and the connection it produces.

    Attributes
    ----------
    axes : tuple of ndarray
        The grid axes (uniformly spaced, ``indexing='ij'``).
    pose : ndarray
        ``grid_shape + (3,)``: ``(p_x, p_y, φ)`` of the new frame in the old one.
    pose_jacobian : ndarray
        ``grid_shape + (3, n)``: ``∂pose/∂r``, by second-order central differences inside and
        second-order one-sided differences at the edges (:func:`numpy.gradient`, ``edge_order=2``).
    connection : ndarray
        ``grid_shape + (3, n)``: ``A_new`` from :func:`transform_connection` with the above.
    """

    axes: tuple[FloatArray, ...]
    pose: FloatArray
    pose_jacobian: FloatArray
    connection: FloatArray

    @property
    def message(self) -> str:
        """How the frame was found.

        Returns
        -------
        str
        """
        return "weighted least squares for min ∫‖A‖² over the grid (Hodge–Helmholtz, app. A.3)"

    def summary(self) -> str:
        """Grid and the size of the frame shift.

        Returns
        -------
        str
        """
        grid = "×".join(str(a.size) for a in self.axes)
        shift = np.hypot(self.pose[..., 0], self.pose[..., 1])
        return (
            f"minimum-perturbation frame on a {grid} grid: |p| ≤ {float(np.max(shift)):.4g} m, "
            f"|φ| ≤ {float(np.max(np.abs(self.pose[..., 2]))):.4g} rad"
        )


def transform_connection(A: ArrayLike, pose: ArrayLike, pose_jacobian: ArrayLike) -> FloatArray:
    """Connection seen from the body frame moved to ``pose`` (``g_new = g_old · pose``).

    Parameters
    ----------
    A : array_like
        Old connection, ``shape=(..., 3, n)`` (rows x, y, θ); anything broadcastable, e.g. ``0``.
    pose : array_like
        ``(p_x, p_y, φ)`` of the new frame in the old one, ``shape=(..., 3)``.
    pose_jacobian : array_like
        ``∂pose/∂r``, ``shape=(..., 3, n)``.

    Returns
    -------
    ndarray
        ``A_new``, ``shape=(..., 3, n)`` (leading axes broadcast):
        ``A_new^θ = A^θ − ∂φ``, ``A_new^xy = R(−φ)(A^xy + perp(p) A^θ − ∂p)``.
    """
    conn = np.asarray(A, dtype=float)
    jac = np.asarray(pose_jacobian, dtype=float)
    h = np.asarray(pose, dtype=float)
    if jac.ndim < 2 or jac.shape[-2] != 3:
        raise InvalidParameterError(f"pose_jacobian must have shape (..., 3, n), got {jac.shape}")
    if h.ndim < 1 or h.shape[-1] != 3:
        raise InvalidParameterError(f"pose must have shape (..., 3), got {h.shape}")
    try:
        shape = np.broadcast_shapes(conn.shape, jac.shape, h.shape[:-1] + (1, 1))
    except ValueError:
        shape = ()
    if shape[-2:] != jac.shape[-2:]:
        raise InvalidParameterError(
            f"A {conn.shape}, pose {h.shape} and pose_jacobian {jac.shape} do not broadcast "
            f"to (..., 3, {jac.shape[-1]})"
        )
    conn, jac = np.broadcast_to(conn, shape), np.broadcast_to(jac, shape)
    h = np.broadcast_to(h, shape[:-2] + (3,))
    a_th = conn[..., 2, :]
    perp = np.stack([-h[..., 1], h[..., 0]], axis=-1)
    m = conn[..., :2, :] + perp[..., :, None] * a_th[..., None, :] - jac[..., :2, :]
    c = np.cos(h[..., 2])[..., None]
    s = np.sin(h[..., 2])[..., None]
    mx, my = m[..., 0, :], m[..., 1, :]
    return np.stack([c * mx + s * my, c * my - s * mx, a_th - jac[..., 2, :]], axis=-2)


def _check_axes(axes: Sequence[ArrayLike]) -> tuple[FloatArray, ...]:
    if isinstance(axes, np.ndarray) and axes.ndim == 1:
        raise InvalidParameterError("axes must be a sequence of 1-D arrays, one per shape variable")
    out = []
    for k, ax in enumerate(axes):
        a = np.asarray(ax, dtype=float)
        if a.ndim != 1:
            raise InvalidParameterError(f"axis {k} must be 1-D, got shape {a.shape}")
        if a.size < 3:
            raise InvalidParameterError(f"axis {k} needs at least 3 points, got {a.size}")
        if not np.all(np.isfinite(a)):
            raise InvalidParameterError(f"axis {k} has non-finite values")
        d = np.diff(a)
        if np.any(d <= 0):
            raise InvalidParameterError(f"axis {k} must be strictly increasing")
        if np.max(np.abs(d - d.mean())) > _UNIFORM_RTOL * d.mean():
            raise InvalidParameterError(
                f"axis {k} must be uniformly spaced (the finite differences assume it); "
                f"spacings range {d.min():.6g}..{d.max():.6g}"
            )
        out.append(a)
    if not out:
        raise InvalidParameterError("axes must name at least one shape variable")
    return tuple(out)


def _kron_chain(factors: Sequence[sp.spmatrix | sp.sparray]) -> sp.csr_array:
    op: Any = sp.identity(1, format="csr")
    for f in factors:
        op = sp.kron(op, f, format="csr")
    return sp.csr_array(op)


def _edge_operators(
    axes: tuple[FloatArray, ...],
) -> tuple[list[sp.csr_array], list[sp.csr_array], list[FloatArray]]:
    """Per axis ``k``: forward difference ``D_k``, edge average ``S_k``, edge weights ``w_k``."""
    sizes = [ax.size for ax in axes]
    steps = [float(ax[1] - ax[0]) for ax in axes]
    trap = []
    for m, h in zip(sizes, steps, strict=True):
        t = np.full(m, h)
        t[[0, -1]] = h / 2
        trap.append(t)
    diffs, avgs, weights = [], [], []
    for k, (m, h) in enumerate(zip(sizes, steps, strict=True)):
        d1 = sp.diags_array([-np.ones(m - 1), np.ones(m - 1)], offsets=[0, 1], shape=(m - 1, m))
        s1 = sp.diags_array(
            [np.full(m - 1, 0.5), np.full(m - 1, 0.5)], offsets=[0, 1], shape=(m - 1, m)
        )
        eye = [sp.identity(mj, format="csr") for mj in sizes]
        diffs.append(_kron_chain([d1 / h if j == k else e for j, e in enumerate(eye)]))
        avgs.append(_kron_chain([s1 if j == k else e for j, e in enumerate(eye)]))
        w = np.ones(1)
        for j in range(len(sizes)):
            w = np.multiply.outer(w, np.full(m - 1, h) if j == k else trap[j]).ravel()
        weights.append(w)
    return diffs, avgs, weights


def _anchor(axes: tuple[FloatArray, ...]) -> int:
    idx = tuple(int(np.argmin(np.abs(ax - 0.5 * (ax[0] + ax[-1])))) for ax in axes)
    return int(np.ravel_multi_index(idx, tuple(ax.size for ax in axes)))


def _weighted_lstsq(
    op: Any, weights: FloatArray, rhs: FloatArray, ridge: FloatArray | None = None
) -> FloatArray:
    """Minimise ``Σ w (op x − rhs)² + Σ ridge x²`` through the normal equations.

    Sparse LU without pivoting (the matrix is SPD) on a minimum-degree ordering of ``Mᵀ + M``,
    then two steps of iterative refinement with the gradient evaluated in least-squares form
    ``opᵀ w (rhs − op x)``, which removes the round-off a weakly determined direction picks up.
    """
    op = sp.csr_array(op)
    opw = sp.csr_array(op.T.multiply(weights))
    normal = opw @ op
    extra = np.zeros(op.shape[1]) if ridge is None else ridge
    if ridge is not None:
        normal = normal + sp.diags_array(ridge)
    lu = splu(
        sp.csc_matrix(normal),
        permc_spec="MMD_AT_PLUS_A",
        diag_pivot_thresh=0.0,
        options={"SymmetricMode": True},
    )
    x = np.asarray(lu.solve(opw @ rhs), dtype=float)
    for _ in range(2):
        x = x + lu.solve(opw @ (rhs - op @ x) - extra * x)
    return x


def minimum_perturbation_frame(axes: Sequence[ArrayLike], A: ArrayLike) -> FrameShift:
    """Body frame that minimises ``∫ ‖A_new‖² dr`` over a uniform shape grid.

    Parameters
    ----------
    axes : sequence of array_like
        ``n`` strictly increasing, uniformly spaced 1-D axes with at least 3 points each.
    A : array_like
        Connection on the grid, ``shape=grid_shape + (3, n)`` with ``indexing='ij'``.

    Returns
    -------
    FrameShift
        The optimal pose ``(p_x, p_y, φ)`` (``φ = 0`` at the node nearest the centre), its
        Jacobian and the new connection. ``p`` solves the affine problem with the
        ``perp(p) A^θ`` term exactly (Hatton & Choset linearise it); see the module docstring
        for the discretisation and the tie-break of an otherwise free translation.

    Raises
    ------
    InvalidParameterError
        Fewer than 3 points, non-increasing or non-uniform axes, a shape mismatch, non-finite
        values.
    """
    ax = _check_axes(axes)
    n = len(ax)
    grid_shape = tuple(a.size for a in ax)
    conn = np.asarray(A, dtype=float)
    if conn.shape != grid_shape + (3, n):
        raise InvalidParameterError(
            f"A must have shape grid_shape + (3, n) = {grid_shape + (3, n)}, got {conn.shape}"
        )
    if not np.all(np.isfinite(conn)):
        raise InvalidParameterError("A has non-finite values")

    size = int(np.prod(grid_shape))
    flat = conn.reshape(size, 3, n)
    diffs, avgs, weights = _edge_operators(ax)
    w = np.concatenate(weights)
    grad = sp.vstack(diffs, format="csr")
    edge = [
        np.concatenate([avgs[k] @ flat[:, row, k] for k in range(n)]) for row in range(3)
    ]  # edge averages of A^x, A^y, A^θ along each edge's own direction

    # Rotation: weighted least squares for φ with φ = 0 at the anchor node (column removed).
    anchor = _anchor(ax)
    keep = np.delete(np.arange(size), anchor)
    g_red = sp.csc_array(grad)[:, keep]
    phi = np.zeros(size)
    phi[keep] = _weighted_lstsq(g_red, w, edge[2])

    # Translation: r = ∇p − perp(p) a − A^xy on the edges, affine in p = (p_x, p_y).
    a_op = sp.diags_array(edge[2]) @ sp.vstack(avgs, format="csr")
    lin = sp.bmat([[grad, a_op], [-a_op, grad]], format="csr")
    lengths = np.array([a[-1] - a[0] for a in ax])
    mu = _ANCHOR * float(np.prod(lengths) * np.sum(1.0 / lengths**2))
    pin = np.zeros(2 * size)
    pin[[anchor, size + anchor]] = mu
    p = _weighted_lstsq(lin, np.concatenate([w, w]), np.concatenate([edge[0], edge[1]]), pin)

    pose = np.stack([p[:size], p[size:], phi], axis=-1).reshape(grid_shape + (3,))
    if n == 1:
        jac = np.gradient(pose, ax[0], axis=0, edge_order=2)[..., None]
    else:
        jac = np.stack(np.gradient(pose, *ax, axis=tuple(range(n)), edge_order=2), axis=-1)
    return FrameShift(
        axes=ax,
        pose=pose,
        pose_jacobian=jac,
        connection=transform_connection(conn, pose, jac),
    )
