"""The NLP of a fixed-base plan: per-node models, exact Hessians and the two transcriptions.

See :mod:`geomotion.planning.optimal` for the method. Everything here is private to the
planner; :func:`~geomotion.planning.optimal.plan` is the front door.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass
from typing import Any

import casadi as ca
import numpy as np
from numpy.typing import NDArray

from geomotion._typing import FloatArray
from geomotion.planning._jit import compiled
from geomotion.planning._node import NodeModel, _symmetric, _upper
from geomotion.trajectory import gauss_legendre, hermite_basis

__all__ = ["Variables", "Transcription", "fixed_transcription", "free_transcription"]


def _node_coefficients(quad: int, h: Any) -> list[list[list[Any]]]:
    """Hermite coefficients of the node values on an interval of length ``h``.

    ``c[j][d][k]``: the ``d``-th derivative at quadrature node ``j`` is ``Σ_k c[j][d][k] e_k``
    over the end values ``e = (q0, q̇0, q̈0, q1, q̇1, q̈1)``. The quintic Hermite curve is
    ``Σ_k b_k(s) h^(k mod 3) e_k`` in ``s = t/h``; ``h`` may be a number or a CasADi symbol.
    """
    x_nodes, _w = gauss_legendre(quad)
    basis = [hermite_basis(x_nodes, d) for d in range(3)]
    return [
        [[float(basis[d][j, k]) * h ** (k % 3 - d) for k in range(6)] for d in range(3)]
        for j in range(quad)
    ]


class _IntervalModel:
    """Cost, path constraints and the exact Hessian on one knot interval of free length.

    Used when the via passage times (hence the interval lengths ``h``) are decision variables.
    Every function takes the interval's local variables ``z = (q0, v0, a0, q1, v1, a1, h)`` and
    is mapped over all intervals. The node values ``y_j(z)`` depend nonlinearly on ``h``, so the
    Hessian of the interval cost ``Σ_j w_j h L(y_j(z))`` is formed by the chain rule from the
    node derivatives ``∇L(y_j)``, ``∇²L(y_j)`` (inputs, from :class:`NodeModel`)::

        ∇²_z = Σ_j w_j [∇²_z(h ∇L(y_j)ᵀ y_j(z)) + h J_jᵀ ∇²L(y_j) J_j],   J_j = ∂y_j/∂z,

    where ``∇L(y_j)`` is held fixed in the first term: it carries the curvature of ``h y_j(z)``
    (exact, since ``y_j`` is polynomial in ``z``). The path constraints are cheap and
    differentiated directly.
    """

    def __init__(self, node: NodeModel, quad: int) -> None:
        n = node.size // 3
        self.size = 6 * n + 1
        zs = ca.SX.sym("z", self.size)
        ends = [zs[k * n : (k + 1) * n] for k in range(6)]
        h = zs[6 * n]
        coeffs = _node_coefficients(quad, h)
        points = [
            ca.vertcat(*[sum(coeffs[j][d][k] * ends[k] for k in range(6)) for d in range(3)])
            for j in range(quad)
        ]
        _x, w_nodes = gauss_legendre(quad)
        self.points = ca.Function("interval_nodes", [zs], [ca.horzcat(*points)])
        total = sum(float(w_nodes[j]) * h * node.value(points[j]) for j in range(quad))
        self.cost = ca.Function("interval_cost", [zs], [total])
        m3 = node.size
        grads = ca.SX.sym("grad", m3, quad)
        uppers = ca.SX.sym("hess", m3 * (m3 + 1) // 2, quad)
        sigma = ca.SX.sym("sigma")
        linear = sum(float(w_nodes[j]) * h * ca.dot(grads[:, j], points[j]) for j in range(quad))
        hess = ca.hessian(linear, zs)[0]
        for j in range(quad):
            jac = ca.jacobian(points[j], zs)
            hess += float(w_nodes[j]) * h * (jac.T @ _symmetric(uppers[:, j], m3) @ jac)
        hess = sigma * hess
        if node.constraints is not None:
            nodes_q = [p[:n] for p in points] + [ends[3]]  # quadrature nodes and the right knot
            g_local = ca.vertcat(*[node.constraints(qn) for qn in nodes_q])
            self.constraints: ca.Function | None = ca.Function("interval_g", [zs], [g_local])
            lam = ca.SX.sym("lam", g_local.shape[0])
            hess += ca.hessian(ca.dot(lam, g_local), zs)[0]
        else:
            self.constraints = None
            lam = ca.SX.sym("lam", 0)
        self.constraint_count = int(lam.shape[0])
        self.hessian = ca.Function(
            "interval_hessian", [zs, sigma, lam, grads, uppers], ca.cse([_upper(hess, self.size)])
        )


def _local_hessian_map(lmat: FloatArray, weight: FloatArray) -> ca.DM:
    """Constant matrix summing block Hessians into the Hessian of one unit's variables.

    The unit (an interval) has ``r`` local variables ``z`` and ``B`` blocks: block ``b`` has a
    symmetric ``m × m`` Hessian ``H_b`` (its upper triangle, ``np.triu_indices(m)`` order) of
    the variables ``L_b z`` (``lmat.shape=(B, m, r)``). Returns ``C`` with
    ``triu(Σ_b weight_b L_bᵀ H_b L_b) = C @ vertcat(triu H_1, …, triu H_B)`` (the result in
    ``np.triu_indices(r)`` order), structural zeros dropped.
    """
    iu, ju = np.triu_indices(lmat.shape[1])
    ru, cu = np.triu_indices(lmat.shape[2])
    rows_i, rows_j = lmat[:, iu], lmat[:, ju]  # (B, tri_m, r)
    coef = rows_i[:, :, ru] * rows_j[:, :, cu]
    coef += (iu != ju)[None, :, None] * (rows_j[:, :, ru] * rows_i[:, :, cu])
    coef *= weight[:, None, None]
    return ca.sparsify(ca.DM(coef.reshape(-1, ru.size).T))


def _hessian_scatter(cols: NDArray[np.int64], variables: Variables) -> tuple[ca.Sparsity, ca.DM]:
    """Pattern of the NLP Hessian and the 0/1 matrix adding the units' Hessians into it.

    Unit ``i`` (``cols.shape=(N, r)``) has the upper triangle of its local Hessian with respect
    to ``X[cols[i]]`` (``np.triu_indices(r)`` order) in column ``i`` of an ``r(r+1)/2 × N``
    matrix ``U``; the NLP Hessian's upper-triangle nonzeros are ``S @ vec(U)``. Entries of
    fixed elements of ``X`` drop out.
    """
    nx = variables.size
    ru, cu = np.triu_indices(cols.shape[1])
    first, second = variables.index[cols[:, ru]], variables.index[cols[:, cu]]
    row, col = np.minimum(first, second), np.maximum(first, second)
    keep = row >= 0
    unique, position = np.unique((col * nx + row)[keep], return_inverse=True)
    sparsity = ca.Sparsity.triplet(nx, nx, (unique % nx).tolist(), (unique // nx).tolist())
    inputs = (np.arange(cols.shape[0])[:, None] * ru.size + np.arange(ru.size))[keep]
    scatter = ca.DM.triplet(
        position.tolist(), inputs.tolist(), ca.DM.ones(inputs.size), unique.size, keep.size
    )
    return sparsity, scatter


def _segment_columns(values: Any, intervals: Sequence[int], per_interval: int) -> list[Any]:
    """Split ``values`` (``rows × per_interval·N``, interval-major) by segment.

    Returns one ``rows·per_interval × N_s`` matrix per segment, a column per interval.
    """
    out, start = [], 0
    for count in intervals:
        block = values[:, start * per_interval : (start + count) * per_interval]
        out.append(ca.reshape(block, values.shape[0] * per_interval, count))
        start += count
    return out


class Variables:
    """The NLP variables ``x``: the entries of the full vector ``X`` not fixed by their bounds.

    ``X = (q_0 … q_{K−1}, v_0 …, a_0 …[, d_1 … d_S])``. Knot values pinned by equal bounds
    (waypoints, start–stop velocities) are constants: IPOPT would remove them anyway, but its
    interface then re-evaluates the whole gradient and constraint Jacobian at every iteration
    to report their multipliers (10–20 % of the solve time).

    Attributes
    ----------
    x : MX
        The NLP variables.
    size : int
    index : ndarray of int, shape=(len(X),)
        Position of ``X[i]`` in ``x``, −1 where fixed.
    values : ndarray, shape=(len(X),)
        The fixed values (0 where free).
    free : ndarray of bool, shape=(len(X),)
        Which entries of ``X`` are NLP variables.
    """

    def __init__(self, lower: FloatArray, upper: FloatArray) -> None:
        fixed = lower == upper
        self.size = int(np.count_nonzero(~fixed))
        self.index = np.full(lower.size, -1, dtype=np.int64)
        self.index[~fixed] = np.arange(self.size)
        self.values = np.where(fixed, lower, 0.0)
        self.free = ~fixed
        self.x = ca.MX.sym("x", self.size)

    def full(self, x: FloatArray) -> FloatArray:
        """``X`` from values of ``x``.

        Parameters
        ----------
        x : ndarray, shape=(size,)
            Values of the NLP variables.

        Returns
        -------
        ndarray, shape=(len(X),)
            The full vector ``X``, fixed entries included.
        """
        out = self.values.copy()
        out[self.free] = x
        return out

    def linear(self, lmat: FloatArray, cols: NDArray[np.int64]) -> Any:
        """The column ``vertcat(L_1 X[cols_1], …)`` (``lmat.shape=(B, m, r)``) in terms of ``x``.

        A constant sparse matrix times ``x`` plus the fixed entries' constant contribution.

        Parameters
        ----------
        lmat : ndarray, shape=(B, m, r)
            Block maps ``L_b``.
        cols : ndarray of int, shape=(B, r)
            Positions in ``X`` of each block's ``r`` inputs.

        Returns
        -------
        casadi.MX, shape=(B·m, 1)
            ``vertcat(L_b X[cols_b])`` as an affine function of ``x``.
        """
        count, m, _r = lmat.shape
        rows = np.broadcast_to(np.arange(count * m).reshape(count, m, 1), lmat.shape)
        var = np.broadcast_to(self.index[cols][:, None, :], lmat.shape)
        fixed_part = lmat * self.values[cols][:, None, :]
        nonzero = lmat != 0
        free = nonzero & (var >= 0)
        offset = np.zeros(count * m)
        np.add.at(offset, rows[nonzero & (var < 0)], fixed_part[nonzero & (var < 0)])
        matrix = ca.DM.triplet(
            rows[free].tolist(), var[free].tolist(), ca.DM(lmat[free]), count * m, self.size
        )
        return ca.mtimes(matrix, self.x) + ca.DM(offset)


@dataclass
class Transcription:
    """The NLP's objective, constraints and exact derivatives, in terms of the variables ``x``.

    ``hessian(σ, λ_g)`` returns the upper triangle of ``σ ∇²f + Σ λ_g ∇²g`` (``f`` unscaled;
    CasADi differentiates ``objective`` for the gradient); ``linear_constraints`` says ``g`` is
    linear in ``x`` and ``constant_hessian`` that the Hessian does not depend on ``x``.
    """

    objective: Any
    constraints: list[Any]
    lbg: list[float]
    ubg: list[float]
    hessian: Any
    linear_constraints: bool
    constant_hessian: bool


def _node_matrices(quad: int, h: float, n: int) -> FloatArray:
    """The node maps ``L_j`` (``shape=(quad, 3n, 6n)``) of an interval of length ``h``.

    Node ``j``'s ``y_j = (q, q̇, q̈) = L_j e`` from the end values ``e = (q0, v0, a0, q1, v1, a1)``.
    """
    coeffs = np.array(_node_coefficients(quad, h))  # (quad, 3, 6)
    return np.einsum("jdk,ce->jdcke", coeffs, np.eye(n)).reshape(quad, 3 * n, 6 * n)


def fixed_transcription(
    node: NodeModel,
    variables: Variables,
    knot_cols: NDArray[np.int64],
    intervals: list[int],
    lengths: FloatArray,
    quad: int,
    cost: str,
    jit: bool,
    max_velocity: FloatArray | None = None,
    max_effort: FloatArray | None = None,
) -> Transcription:
    """Transcription with fixed interval lengths (``lengths[s]`` on segment ``s``).

    ``knot_cols[i]`` are the positions in ``X`` of interval ``i``'s end values ``e_i = P_i X``.
    Every node value is linear in them, ``y_ij = L_j(h) e_i``: one constant sparse matrix gives
    all node values from ``x``. The objective is ``f = Σ_ij w_j h L(y_ij)`` and its Hessian
    ``Σ_ij w_j h P_iᵀ L_jᵀ ∇²L(y_ij) L_j P_i``: the node Hessians (one mapped function of 3n
    variables) are summed into interval Hessians by one constant matrix per segment
    (:func:`_local_hessian_map`), and those into the NLP Hessian by a 0/1 matrix
    (:func:`_hessian_scatter`). Likewise for the path constraints ``g(q)`` at the quadrature
    nodes and the right knot of every interval.

    Parameters
    ----------
    node : NodeModel
        Integrand and constraints at one node.
    variables : Variables
        The NLP variables.
    knot_cols : ndarray of int, shape=(N, 6n)
        Positions in ``X`` of each interval's end values.
    intervals : list of int
        Intervals per segment.
    lengths : ndarray, shape=(S,)
        Interval length on each segment, s.
    quad : int
        Gauss–Legendre nodes per interval.
    cost : str
        The plan cost (a constant Hessian for ``joint-spline``).
    jit : bool
        Compile the node functions.
    max_velocity : ndarray, shape=(n,), optional
        Speed limits, also enforced at the quadrature nodes (linear constraints; the knots'
        velocities are bounded as variables).
    max_effort : ndarray, shape=(n,), optional
        Bounds on ``|u_i|`` at the quadrature nodes (nonlinear constraints with their exact
        Hessian); None for none.

    Returns
    -------
    Transcription
        Objective, constraints and exact Hessian.
    """
    count, width = knot_cols.shape
    n3 = node.size
    n = n3 // 3
    _x_nodes, w_nodes = gauss_legendre(quad)
    per_segment = [_node_matrices(quad, float(h), n) for h in lengths]
    seg_of = np.repeat(np.arange(len(intervals)), intervals)
    lnode = np.concatenate([per_segment[s] for s in seg_of])  # (N·quad, 3n, 6n)
    nodes = count * quad
    y = ca.reshape(variables.linear(lnode, np.repeat(knot_cols, quad, axis=0)), n3, nodes)
    weights = ca.DM((lengths[seg_of][:, None] * w_nodes[None, :]).ravel())
    objective = ca.mtimes(node.compiled("value", jit).map(nodes)(y), weights)
    f_maps = [
        _local_hessian_map(lm, w_nodes * h) for lm, h in zip(per_segment, lengths, strict=True)
    ]

    constraints, lbg, ubg = [], [], []
    qn: Any = None
    g_maps: list[ca.DM] = []
    c_nodes = count * (quad + 1)
    if node.constraints is not None:
        # q at the quadrature nodes and at the right knot (end value 3)
        right = np.zeros((1, n, width))
        right[0, :, 3 * n : 4 * n] = np.eye(n)
        per_segment_q = [np.concatenate([lm[:, :n], right]) for lm in per_segment]
        lq = np.concatenate([per_segment_q[s] for s in seg_of])
        qn = ca.reshape(variables.linear(lq, np.repeat(knot_cols, quad + 1, axis=0)), n, c_nodes)
        constraints.append(ca.vec(node.constraints.map(c_nodes)(qn)))
        lbg += node.lower * c_nodes
        ubg += node.upper * c_nodes
        if node.constraint_hessian is not None:
            g_maps = [_local_hessian_map(lm, np.ones(quad + 1)) for lm in per_segment_q]
    if max_velocity is not None and np.any(np.isfinite(max_velocity)):
        rows, lower, upper = _speed_rows(max_velocity, per_segment, seg_of, variables, knot_cols)
        constraints.append(rows)
        lbg += lower
        ubg += upper
    effort_terms = _effort_constraints(node, y, max_effort, jit, len(lbg), nodes)
    if effort_terms is not None:
        constraints.append(effort_terms[0])
        lbg += effort_terms[1]
        ubg += effort_terms[2]
    e_maps = [_local_hessian_map(lm, np.ones(quad)) for lm in per_segment]
    sparsity, scatter = _hessian_scatter(knot_cols, variables)
    node_hessian = node.compiled("hessian", jit).map(nodes)
    g_hessian = (
        None
        if node.constraint_hessian is None
        else compiled(node.constraint_hessian, jit).map(c_nodes)
    )

    def hessian(sigma: Any, lam_g: Any) -> Any:
        pieces = _segment_columns(node_hessian(y), intervals, quad)
        local = sigma * ca.horzcat(*[ca.mtimes(c, p) for c, p in zip(f_maps, pieces, strict=True)])
        if g_hessian is not None:
            mu = ca.reshape(lam_g[: len(node.lower) * c_nodes], len(node.lower), c_nodes)
            pieces = _segment_columns(g_hessian(qn, mu), intervals, quad + 1)
            local += ca.horzcat(*[ca.mtimes(c, p) for c, p in zip(g_maps, pieces, strict=True)])
        if effort_terms is not None:
            pieces = _segment_columns(effort_terms[3](lam_g), intervals, quad)
            local += ca.horzcat(*[ca.mtimes(c, p) for c, p in zip(e_maps, pieces, strict=True)])
        return ca.MX(sparsity, ca.mtimes(scatter, ca.vec(local)))

    linear = node.constraint_hessian is None and effort_terms is None
    return Transcription(
        objective, constraints, lbg, ubg, hessian, linear, linear and cost == "joint-spline"
    )


def _speed_rows(
    max_velocity: FloatArray,
    per_segment: list[FloatArray],
    seg_of: NDArray[np.int64],
    variables: Variables,
    knot_cols: NDArray[np.int64],
) -> tuple[Any, list[float], list[float]]:
    """``|q̇_i| ≤ max_velocity_i`` at every quadrature node: linear rows and their bounds."""
    n = max_velocity.size
    quad = per_segment[0].shape[0]
    limited = np.flatnonzero(np.isfinite(max_velocity))
    rows = n + limited  # q̇ at the nodes: rows n … 2n−1 of y
    lv = np.concatenate([per_segment[s][:, rows] for s in seg_of])
    nodes = lv.shape[0]
    bound = max_velocity[limited]
    rows_x = variables.linear(lv, np.repeat(knot_cols, quad, axis=0))
    return rows_x, (-bound).tolist() * nodes, bound.tolist() * nodes


def _effort_constraints(
    node: NodeModel, y: Any, max_effort: FloatArray | None, jit: bool, offset: int, nodes: int
) -> tuple[Any, list[float], list[float], Any] | None:
    """``|u_i| ≤ max_effort_i`` at every quadrature node: rows, bounds and their Hessian.

    The rows follow the ``offset`` constraints before them; the returned function maps the
    multipliers ``λ_g`` to the node Hessians ``triu ∇²(μ_jᵀ u)(y_j)`` (one column per node).
    """
    if max_effort is None or not np.any(np.isfinite(max_effort)):
        return None
    n = node.size // 3
    limited = np.flatnonzero(np.isfinite(max_effort)).tolist()
    effort = node.compiled("effort", jit).map(nodes)(y)  # (n, nodes)
    rows = ca.vec(effort[limited, :])
    hessian = node.compiled("effort_hessian", jit).map(nodes)
    count = len(limited) * nodes

    def node_hessians(lam_g: Any) -> Any:
        mu = ca.MX.zeros(n, nodes)
        mu[limited, :] = ca.reshape(lam_g[offset : offset + count], len(limited), nodes)
        return hessian(y, mu)

    bound = max_effort[limited]
    return rows, (-bound).tolist() * nodes, bound.tolist() * nodes, node_hessians


def free_transcription(
    node: NodeModel,
    variables: Variables,
    knot_cols: NDArray[np.int64],
    intervals: list[int],
    quad: int,
    duration: float,
    jit: bool,
) -> Transcription:
    """Transcription with free segment durations ``d_s`` (``h = d_s / intervals_s``).

    The functions of :class:`_IntervalModel` act on ``z_i = P_i x`` (end values and ``h``);
    their Hessian blocks ``P_iᵀ ∇²_z P_i`` are summed into the NLP Hessian as in the fixed case.
    CasADi differentiates the objective.

    Parameters
    ----------
    node : NodeModel
        Integrand and constraints at one node.
    variables : Variables
        The NLP variables.
    knot_cols : ndarray of int, shape=(N, 6n)
        Positions in ``X`` of each interval's end values.
    intervals : list of int
        Intervals per segment.
    quad : int
        Gauss–Legendre nodes per interval.
    duration : float
        Total time T, s (the durations sum to it).
    jit : bool
        Compile the node functions.

    Returns
    -------
    Transcription
        Objective, constraints and exact Hessian.
    """
    count, width = knot_cols.shape
    segments = len(intervals)
    model = _IntervalModel(node, quad)
    seg_of = np.repeat(np.arange(segments), intervals)
    lz = np.zeros((count, width + 1, width + 1))
    lz[:, np.arange(width), np.arange(width)] = 1.0
    lz[:, width, width] = 1.0 / np.asarray(intervals, dtype=float)[seg_of]
    durations = variables.index.size - segments + np.arange(segments)  # last in X
    z_cols = np.hstack([knot_cols, durations[seg_of][:, None]])
    z = ca.reshape(variables.linear(lz, z_cols), width + 1, count)
    objective = ca.sum2(model.cost.map(count)(z))
    constraints, lbg, ubg = [], [], []
    if model.constraints is not None:
        constraints.append(ca.vec(model.constraints.map(count)(z)))
        lbg += node.lower * (count * (quad + 1))
        ubg += node.upper * (count * (quad + 1))
    constraints.append(variables.linear(np.ones((1, 1, segments)), durations[None, :]))
    lbg.append(duration)
    ubg.append(duration)
    # ∂z/∂(e, d_s) = diag(1, …, 1, 1/intervals_s)
    z_maps = [
        _local_hessian_map(np.diag(np.append(np.ones(width), 1.0 / c))[None], np.ones(1))
        for c in intervals
    ]
    sparsity, scatter = _hessian_scatter(z_cols, variables)
    points = model.points.map(count)
    derivatives = node.compiled("derivatives", jit).map(count * quad)
    blocks = compiled(model.hessian, jit).map(count)
    m_local = model.constraint_count

    def hessian(sigma: Any, lam_g: Any) -> Any:
        grads, uppers = derivatives(points(z))
        lam_local = (
            ca.reshape(lam_g[: m_local * count], m_local, count) if m_local else ca.MX(0, count)
        )
        local = blocks(z, ca.repmat(sigma, 1, count), lam_local, grads, uppers)
        pieces = _segment_columns(local, intervals, 1)
        local = ca.horzcat(*[ca.mtimes(c, p) for c, p in zip(z_maps, pieces, strict=True)])
        return ca.MX(sparsity, ca.mtimes(scatter, ca.vec(local)))

    return Transcription(objective, constraints, lbg, ubg, hessian, False, False)
