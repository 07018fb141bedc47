"""Start–stop and via-point trajectory optimisation for fixed-base mechanisms (§2.2, §3.3).

Transcription
-------------
The trajectory is a C² piecewise-quintic Hermite curve whose knot values ``q_k, q̇_k, q̈_k`` are
the decision variables (a flat, fully actuated system: the curve determines the effort). The cost
integral is evaluated by Gauss–Legendre quadrature on every interval, vectorised over all
quadrature nodes with one CasADi ``map``; IPOPT solves the NLP with the exact Hessian.

Exact Hessian, cheaply
----------------------
The integrand ``L(q, q̇, q̈)`` is a function of ``3n`` numbers at each quadrature node, and with
fixed interval lengths those are linear in the knot values: the NLP Hessian is
``Σ w h Lᵀ ∇²L L`` over the nodes, with constant maps ``L``. CasADi differentiates ``L`` once,
as a function of one node (:class:`_NodeModel`, some 3k operations for the Minitaur instead of
90k for a whole interval), and constant sparse matrices sum the mapped node Hessians into the
NLP Hessian (:func:`_local_hessian_map`, :func:`_hessian_scatter`). With free via passage
times the node values depend on the interval lengths too and the chain rule is applied per
interval (:class:`_IntervalModel`). Knot values fixed by their bounds are constants, not NLP
variables (:class:`_Variables`). ``jit=True`` compiles the node functions to machine code
(:func:`_compiled`, cached on disk), several times faster again.

Costs (integrands)
------------------
``torque``       ``‖u‖²`` with ``Bᵀu = M A``: the biased geodesic (eqs. 3.6, 3.12). Written in the
                 frame-free form ``‖B⁻ᵀ M A‖²``, identical to
                 ``[a_t, κ_g v²] J W Jᵀ [a_t, κ_g v²]ᵀ`` (the Gram–Schmidt frame is singular at
                 rest, i.e. at every start–stop endpoint).
``geodesic``     IC_F ``= Aᵀ M A = a_t² + (κ_g v²)²`` (eqs. 2.18, 3.11).
``joint-spline`` ``‖q̈‖²`` (eq. 3.10).
``pathlength``   the shortest path (geodesic boundary-value problem, eq. 3.9) between consecutive
                 waypoints, paced with minimum ``∫ a_t² dt`` (a cubic in arc length), stopping at
                 every waypoint (the path has corners there).
where ``A = q̈ + Γ(q̇, q̇)`` is the covariant acceleration.
"""

from __future__ import annotations

import hashlib
import os
import subprocess
import tempfile
import time
import warnings
from collections.abc import Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import casadi as ca
import numpy as np
from numpy.typing import ArrayLike, NDArray

from geomotion._typing import FloatArray
from geomotion.costs import TrajectoryCosts, trajectory_costs
from geomotion.errors import InvalidParameterError, SolverError
from geomotion.geometry import christoffel, geodesic_bvp
from geomotion.mechanics import Mechanism
from geomotion.trajectory import (
    AnyTrajectory,
    PiecewiseTrajectory,
    Trajectory,
    gauss_legendre,
    hermite_basis,
)

__all__ = ["COSTS", "PlanResult", "plan", "resolve_waypoints"]


COSTS = ("torque", "geodesic", "joint-spline", "pathlength")
_OK = ("Solve_Succeeded", "Solved_To_Acceptable_Level")


@dataclass(frozen=True)
class PlanResult:
    """An optimised trajectory and its costs.

    Attributes
    ----------
    system, cost : str
    duration : float
        Total time T, s.
    knots : int
        Number of time knots of the transcription.
    trajectory : Trajectory or PiecewiseTrajectory
    waypoints : ndarray, shape=(S+1, n)
        Start, via points and goal in joint coordinates.
    passage_times : ndarray, shape=(S+1,)
        Times at which the waypoints are passed, s.
    costs : TrajectoryCosts
        ∫‖u‖² dt (inverse dynamics), IC_τ (everted-metric route), IC_F, path length, ∫‖q̈‖² dt.
    objective : float
        The optimiser's own value of the cost it minimised.
    solve_time_s, build_time_s : float
    iterations : int
    success : bool
    message : str
    """

    system: Mechanism
    cost: str
    duration: float
    knots: int
    trajectory: AnyTrajectory
    waypoints: FloatArray
    passage_times: FloatArray
    costs: TrajectoryCosts
    objective: float
    solve_time_s: float
    build_time_s: float
    iterations: int
    success: bool
    message: str

    @property
    def t(self) -> FloatArray:
        """Knot times, s."""
        return self.trajectory.t

    @property
    def q(self) -> FloatArray:
        """Joint coordinates at the knots, ``shape=(K, n)``."""
        return self.trajectory.q

    @property
    def tau(self) -> FloatArray:
        """Actuator efforts at the knots, ``shape=(K, n)``."""
        return self.system.actuator_effort(self.q, self.trajectory.qdot, self.trajectory.qddot)

    @property
    def task(self) -> FloatArray | None:
        """End-effector positions at the knots, ``shape=(K, d)``, or None."""
        return self.system.forward_kinematics(self.q) if self.system.has_task_space else None

    def dense(self, count: int = 401) -> tuple[FloatArray, FloatArray, FloatArray, FloatArray]:
        """``t, q, q̇, q̈`` at ``count`` equally spaced times."""
        t = self.trajectory.sample(count)
        q, qd, qdd = self.trajectory.evaluate(t)
        return t, q, qd, qdd

    @property
    def max_elevation(self) -> float | None:
        """Largest height of the end effector or mass along the path, m (None if undefined)."""
        _t, q, _qd, _qdd = self.dense()
        z = self.system.elevation_of(q)
        return None if z is None else float(np.max(z))

    def task_extent(self) -> dict[str, float] | None:
        """Bounding box of the end-effector path, m."""
        if not self.system.has_task_space:
            return None
        _t, q, _qd, _qdd = self.dense()
        x = self.system.forward_kinematics(q)
        names = ("x", "y", "z")[: x.shape[1]]
        out: dict[str, float] = {}
        for i, name in enumerate(names):
            out[f"{name}_min"] = float(x[:, i].min())
            out[f"{name}_max"] = float(x[:, i].max())
        return out

    def to_dict(self) -> dict[str, Any]:
        """The JSON document of ``geomotion plan --json``."""
        task = self.task
        elev = self.max_elevation
        return {
            "system": self.system.name,
            "cost": self.cost,
            "duration": float(self.duration),
            "knots": int(self.knots),
            "torque_squared": self.costs.torque_squared,
            "ic_tau": self.costs.ic_tau,
            "inertial_cost": self.costs.inertial_cost,
            "path_length": self.costs.path_length,
            "joint_spline_energy": self.costs.joint_spline_energy,
            "objective": float(self.objective),
            "max_elevation": None if elev is None else float(elev),
            "task_extent": self.task_extent(),
            "passage_times": self.passage_times.tolist(),
            "waypoints_q": self.waypoints.tolist(),
            "t": self.t.tolist(),
            "q": self.q.tolist(),
            "qdot": self.trajectory.qdot.tolist(),
            "task": None if task is None else task.tolist(),
            "tau": self.tau.tolist(),
            "solve_time_s": float(self.solve_time_s),
            "build_time_s": float(self.build_time_s),
            "iterations": int(self.iterations),
            "success": bool(self.success),
            "message": self.message,
            "parameters": {k: float(v) for k, v in self.system.params.items()},
        }


def _integrand(system: Mechanism, cost: str) -> ca.Function:
    """The cost integrand ``L(y)`` at one instant, ``y = (q, q̇, q̈)``.

    Common subexpressions (the trigonometry shared by ``J`` and ``J̇ q̇``, …) are merged with
    ``ca.cse`` before anything is differentiated, which roughly halves the expression and every
    derivative of it.
    """
    n = system.dim
    y = ca.SX.sym("y", 3 * n)
    q, qd, qdd = y[:n], y[n : 2 * n], y[2 * n :]
    if cost == "joint-spline":
        value = ca.sumsqr(qdd)
    else:
        tau = system.casadi_generalized_force(q, qd, qdd)
        if cost == "torque":
            b = system.casadi_actuator(q)
            u = tau if isinstance(b, ca.DM) else ca.solve(b.T, tau)
            value = ca.sumsqr(u)
        else:  # geodesic: Aᵀ M A = τᵀ M⁻¹ τ
            value = ca.dot(tau, ca.solve(system.casadi_metric(q), tau))
    return ca.Function("integrand", [y], [ca.cse(value)])


def _upper(matrix: Any, size: int) -> Any:
    """The upper triangle of a symmetric ``size × size`` matrix, in ``np.triu_indices`` order."""
    rows, cols = np.triu_indices(size)
    return ca.vertcat(*[matrix[int(r), int(c)] for r, c in zip(rows, cols, strict=True)])


def _symmetric(upper: Any, size: int) -> Any:
    """The symmetric matrix whose upper triangle is ``upper`` (``np.triu_indices`` order)."""
    rows, cols = np.triu_indices(size)
    entries: list[list[Any]] = [[0] * size for _ in range(size)]
    for index, (r, c) in enumerate(zip(rows, cols, strict=True)):
        entries[r][c] = entries[c][r] = upper[index]
    return ca.vertcat(*[ca.horzcat(*row) for row in entries])


class _NodeModel:
    """The integrand, path constraints and their exact derivatives at one quadrature node.

    Every NLP function is assembled from these small functions of ``y = (q, q̇, q̈)`` (3n
    variables) mapped over all quadrature nodes: the integrand's Hessian costs CasADi 3n
    directional sweeps of one node instead of ``6n + 1`` sweeps of a whole interval (four
    nodes), an order of magnitude fewer operations. All are SX functions (CasADi's
    interpreter); :func:`_compiled` turns one into machine code.

    Attributes
    ----------
    size : int
        ``3n``.
    value : Function
        ``y ↦ L(y)``.
    hessian : Function
        ``y ↦ triu ∇²L(y)`` (``np.triu_indices(3n)`` order).
    derivatives : Function
        ``y ↦ (∇L(y), triu ∇²L(y))``.
    constraints : Function or None
        ``q ↦ g(q)``, the mechanism's path constraints; ``lower, upper`` are their bounds.
    constraint_hessian : Function or None
        ``(q, μ) ↦ triu ∇²(μᵀ g)(q)``; None when every constraint is linear in ``q``.
    """

    def __init__(self, system: Mechanism, cost: str) -> None:
        n = system.dim
        self.size = 3 * n
        self.value = _integrand(system, cost)
        y = ca.SX.sym("y", self.size)
        value = self.value(y)
        hess, grad = ca.hessian(value, y)
        upper = _upper(hess, self.size)
        self.hessian = ca.Function("node_hessian", [y], ca.cse([upper]))
        self.derivatives = ca.Function("node_derivatives", [y], ca.cse([grad, upper]))
        qc = ca.SX.sym("q", n)
        triples = system.casadi_constraints(qc)
        self.constraints: ca.Function | None = None
        self.constraint_hessian: ca.Function | None = None
        self.lower: list[float] = [t[1] for t in triples]
        self.upper: list[float] = [t[2] for t in triples]
        if triples:
            g = ca.vertcat(*[t[0] for t in triples])
            self.constraints = ca.Function("node_g", [qc], [g])
            mu = ca.SX.sym("mu", g.shape[0])
            g_hess = ca.hessian(ca.dot(mu, g), qc)[0]
            if g_hess.nnz():
                self.constraint_hessian = ca.Function(
                    "node_g_hessian", [qc, mu], ca.cse([_upper(g_hess, n)])
                )


def _jit_folder() -> Path:
    """Where compiled functions are cached: ``$GEOMOTION_JIT_CACHE`` or the user cache."""
    folder = os.environ.get("GEOMOTION_JIT_CACHE")
    if folder:
        return Path(folder)
    base = os.environ.get("XDG_CACHE_HOME") or str(Path.home() / ".cache")
    return Path(base) / "geomotion" / "jit"


def _compiled(fn: ca.Function, jit: bool, differentiable: bool = False) -> ca.Function:
    """``fn`` itself, or with ``jit`` the same function compiled to machine code.

    The C source CasADi generates for ``fn`` is compiled once (``$CC``, default ``gcc``,
    ``-O2``: 0.3–1 s for a node Hessian) into a shared library named after the SHA-256 of the
    source and flags, cached under :func:`_jit_folder`; later plans of the same system and cost
    load it at once. The compiled function evaluates bit-for-bit like the interpreted one, some
    10–20× faster. CasADi cannot differentiate compiled code: ``differentiable`` compiles the
    first-order forward and reverse derivatives along (CasADi finds them by name), otherwise the
    function must not be differentiated. If compiling fails the interpreted function is used,
    with a warning.
    """
    if not jit:
        return fn
    generator = ca.CodeGenerator(f"{fn.name()}.c")
    generator.add(fn)
    if differentiable:
        generator.add(fn.forward(1))
        generator.add(fn.reverse(1))
    source = generator.dump()
    compiler = os.environ.get("CC", "gcc")
    flags = ["-O2", "-shared", "-fPIC"]
    key = hashlib.sha256("\0".join([source, compiler, *flags]).encode()).hexdigest()[:24]
    folder = _jit_folder()
    library = folder / f"{fn.name()}_{key}.so"
    if not library.exists():
        try:
            folder.mkdir(parents=True, exist_ok=True)
            with tempfile.TemporaryDirectory(dir=folder) as tmp:
                c_file = Path(tmp) / f"{fn.name()}.c"
                c_file.write_text(source)
                built = Path(tmp) / "library.so"
                subprocess.run(
                    [compiler, *flags, str(c_file), "-o", str(built), "-lm"],
                    check=True,
                    capture_output=True,
                    timeout=600,
                )
                os.replace(built, library)  # atomic: concurrent plans never see a partial file
        except (OSError, subprocess.SubprocessError) as error:
            warnings.warn(
                f"could not compile {fn.name()} ({error}); interpreting it instead",
                RuntimeWarning,
                stacklevel=2,
            )
            return fn
    return ca.external(fn.name(), str(library))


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
    node derivatives ``∇L(y_j)``, ``∇²L(y_j)`` (inputs, from :class:`_NodeModel`)::

        ∇²_z = Σ_j w_j [∇²_z(h ∇L(y_j)ᵀ y_j(z)) + h J_jᵀ ∇²L(y_j) J_j],   J_j = ∂y_j/∂z,

    where ``∇L(y_j)`` is held fixed in the first term: it carries the curvature of ``h y_j(z)``
    (exact, since ``y_j`` is polynomial in ``z``). The path constraints are cheap and
    differentiated directly.
    """

    def __init__(self, node: _NodeModel, quad: int) -> None:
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


def _hessian_scatter(cols: NDArray[np.int64], variables: _Variables) -> tuple[ca.Sparsity, ca.DM]:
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


def resolve_waypoints(
    system: Mechanism,
    start: ArrayLike | None,
    goal: ArrayLike | None,
    start_q: ArrayLike | None,
    goal_q: ArrayLike | None,
    via: Sequence[ArrayLike] = (),
    via_q: Sequence[ArrayLike] = (),
) -> FloatArray:
    """Joint-space waypoints ``(S+1, n)`` from task-space or joint-space specifications."""

    def one(task: ArrayLike | None, joint: ArrayLike | None, what: str) -> FloatArray:
        if (task is None) == (joint is None):
            raise InvalidParameterError(f"give the {what} either in task space or in joint space")
        if joint is not None:
            qv = np.asarray(joint, dtype=float).reshape(-1)
            if qv.shape != (system.dim,) or not np.all(np.isfinite(qv)):
                raise InvalidParameterError(
                    f"{what} needs {system.dim} finite joint coordinates, got {qv.tolist()}"
                )
            system.validate(qv, what=f"the {what}")
            return qv
        return system.solve_inverse_kinematics(np.asarray(task, dtype=float))

    if via and via_q:
        raise InvalidParameterError("give via points either in task space or in joint space")
    points = [one(start, start_q, "start")]
    points += [one(v, None, f"via point {i + 1}") for i, v in enumerate(via)]
    points += [one(None, v, f"via point {i + 1}") for i, v in enumerate(via_q)]
    points.append(one(goal, goal_q, "goal"))
    wp = np.array(points)
    steps = np.linalg.norm(np.diff(wp, axis=0), axis=1)
    if np.any(steps < 1e-9):
        k = int(np.argmin(steps))
        what = "start equals goal" if len(wp) == 2 else f"waypoints {k} and {k + 1} coincide"
        raise InvalidParameterError(f"{what}: nothing to plan")
    return wp


def _allocate_intervals(total: int, durations: FloatArray | None, segments: int) -> list[int]:
    if durations is None:
        base = [total // segments + (1 if s < total % segments else 0) for s in range(segments)]
    else:
        share = durations / durations.sum()
        base = [max(2, round(total * f)) for f in share]
        while sum(base) > total:
            base[int(np.argmax(base))] -= 1
        while sum(base) < total:
            base[int(np.argmin(base))] += 1
    if min(base) < 2:
        raise InvalidParameterError(
            f"{total + 1} knots are too few for {segments} segment(s): every segment needs "
            f"at least 2 intervals (at least {2 * segments + 1} knots)"
        )
    return base


def _min_jerk_guess(
    waypoints: FloatArray, intervals: list[int], seg_durations: FloatArray
) -> tuple[FloatArray, FloatArray, FloatArray, FloatArray]:
    ts, qs, vs, acs = [np.zeros(1)], [waypoints[:1]], [np.zeros((1, waypoints.shape[1]))], []
    acs.append(np.zeros((1, waypoints.shape[1])))
    t0 = 0.0
    for s, count in enumerate(intervals):
        d = seg_durations[s]
        tau = np.linspace(0.0, 1.0, count + 1)[1:]
        shape = 10 * tau**3 - 15 * tau**4 + 6 * tau**5
        dshape = (30 * tau**2 - 60 * tau**3 + 30 * tau**4) / d
        ddshape = (60 * tau - 180 * tau**2 + 120 * tau**3) / d**2
        delta = waypoints[s + 1] - waypoints[s]
        ts.append(t0 + d * tau)
        qs.append(waypoints[s] + shape[:, None] * delta)
        vs.append(dshape[:, None] * delta)
        acs.append(ddshape[:, None] * delta)
        t0 += d
    return np.concatenate(ts), np.concatenate(qs), np.concatenate(vs), np.concatenate(acs)


def _check_inputs(
    duration: float, knots: int, cost: str, segments: int, via_times: Sequence[float] | None
) -> FloatArray | None:
    if cost not in COSTS:
        raise InvalidParameterError(f"unknown cost {cost!r}; choose one of {', '.join(COSTS)}")
    if not (np.isfinite(duration) and duration > 0):
        raise InvalidParameterError(
            f"duration must be a positive number of seconds, got {duration}"
        )
    if int(knots) != knots or knots < 3:
        raise InvalidParameterError(f"knots must be an integer ≥ 3, got {knots}")
    if via_times is None or len(via_times) == 0:
        if segments > 1 and via_times is not None and len(via_times) == 0:
            return None
        return None if segments > 1 else np.array([duration])
    times = np.asarray(via_times, dtype=float)
    if times.size != segments - 1:
        raise InvalidParameterError(
            f"{times.size} via time(s) given for {segments - 1} via point(s)"
        )
    full = np.concatenate([[0.0], times, [duration]])
    if not np.all(np.isfinite(full)) or np.any(np.diff(full) <= 0):
        raise InvalidParameterError(
            f"via times must increase strictly inside (0, {duration:g}) s: via points out of order"
        )
    return np.diff(full)


def plan(
    system: Mechanism,
    *,
    start: ArrayLike | None = None,
    goal: ArrayLike | None = None,
    start_q: ArrayLike | None = None,
    goal_q: ArrayLike | None = None,
    via: Sequence[ArrayLike] = (),
    via_q: Sequence[ArrayLike] = (),
    via_times: Sequence[float] | None = None,
    duration: float = 1.0,
    cost: str = "torque",
    knots: int = 100,
    lower: ArrayLike | None = None,
    upper: ArrayLike | None = None,
    quadrature_points: int = 4,
    tol: float = 1e-10,
    max_iter: int = 1000,
    jit: bool | None = None,
) -> PlanResult:
    """Optimal start–stop (or via-point) trajectory of a mechanism in time ``duration``.

    Parameters
    ----------
    system : Mechanism
    start, goal : array_like, shape=(d,), optional
        Task-space endpoints, m (solved by inverse kinematics); or give ``start_q``/``goal_q``.
    via, via_q : sequence of array_like
        Via points in task space or in joint space (not both), in order.
    via_times : sequence of float, optional
        Passage times of the via points, s; free (optimised) when omitted.
    duration : float
        Total time T, s.
    cost : {'torque', 'geodesic', 'joint-spline', 'pathlength'}
    knots : int
        Number of time knots (≥ 2 intervals per segment).
    lower, upper : array_like, shape=(n,), optional
        Joint bounds enforced at every knot.
    quadrature_points : int
        Gauss–Legendre nodes per interval in the objective (≥ 4: integrates ‖q̈‖² of a quintic
        exactly; 3 nodes cannot see one alternating acceleration mode).
    tol : float
        IPOPT tolerance.
    jit : bool, optional
        Compile the per-node cost functions to machine code with a C compiler (``$CC``, default
        ``gcc``), cached on disk (``$GEOMOTION_JIT_CACHE``, default ``~/.cache/geomotion/jit``):
        the same result, several times faster to solve, at the price of a compilation of about a
        second per function the first time a system/cost pair is planned. Default: on when the
        environment variable ``GEOMOTION_JIT`` is ``1``, else off.

    Returns
    -------
    PlanResult

    Raises
    ------
    InvalidParameterError, UnreachableError, SingularConfigurationError, SolverError
    """
    waypoints = resolve_waypoints(system, start, goal, start_q, goal_q, via, via_q)
    segments = len(waypoints) - 1
    seg_fixed = _check_inputs(float(duration), knots, cost, segments, via_times)
    n = system.dim
    lo = np.full(n, -np.inf) if lower is None else np.asarray(lower, dtype=float).reshape(n)
    hi = np.full(n, np.inf) if upper is None else np.asarray(upper, dtype=float).reshape(n)
    if np.any(lo >= hi):
        raise InvalidParameterError("every lower joint bound must be below its upper bound")
    if np.any(waypoints < lo - 1e-12) or np.any(waypoints > hi + 1e-12):
        raise InvalidParameterError("a waypoint lies outside the joint bounds")
    if cost == "pathlength":
        return _pathlength_plan(system, waypoints, float(duration), int(knots), seg_fixed)
    if jit is None:
        jit = os.environ.get("GEOMOTION_JIT", "").strip().lower() in ("1", "true", "yes", "on")
    return _optimal_plan(
        system,
        waypoints,
        float(duration),
        int(knots),
        cost,
        seg_fixed,
        lo,
        hi,
        quadrature_points,
        tol,
        max_iter,
        bool(jit),
    )


class _Variables:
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
        """``X`` from values of ``x``."""
        out = self.values.copy()
        out[self.free] = x
        return out

    def linear(self, lmat: FloatArray, cols: NDArray[np.int64]) -> Any:
        """The column ``vertcat(L_1 X[cols_1], …)`` (``lmat.shape=(B, m, r)``) in terms of ``x``.

        A constant sparse matrix times ``x`` plus the fixed entries' constant contribution.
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
class _Transcription:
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


def _fixed_transcription(
    node: _NodeModel,
    variables: _Variables,
    knot_cols: NDArray[np.int64],
    intervals: list[int],
    lengths: FloatArray,
    quad: int,
    cost: str,
    jit: bool,
) -> _Transcription:
    """Transcription with fixed interval lengths (``lengths[s]`` on segment ``s``).

    ``knot_cols[i]`` are the positions in ``X`` of interval ``i``'s end values ``e_i = P_i X``.
    Every node value is linear in them, ``y_ij = L_j(h) e_i``: one constant sparse matrix gives
    all node values from ``x``. The objective is ``f = Σ_ij w_j h L(y_ij)`` and its Hessian
    ``Σ_ij w_j h P_iᵀ L_jᵀ ∇²L(y_ij) L_j P_i``: the node Hessians (one mapped function of 3n
    variables) are summed into interval Hessians by one constant matrix per segment
    (:func:`_local_hessian_map`), and those into the NLP Hessian by a 0/1 matrix
    (:func:`_hessian_scatter`). Likewise for the path constraints ``g(q)`` at the quadrature
    nodes and the right knot of every interval.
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
    objective = ca.mtimes(_compiled(node.value, jit, differentiable=True).map(nodes)(y), weights)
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
    sparsity, scatter = _hessian_scatter(knot_cols, variables)
    node_hessian = _compiled(node.hessian, jit).map(nodes)
    g_hessian = (
        None
        if node.constraint_hessian is None
        else _compiled(node.constraint_hessian, jit).map(c_nodes)
    )

    def hessian(sigma: Any, lam_g: Any) -> Any:
        pieces = _segment_columns(node_hessian(y), intervals, quad)
        local = sigma * ca.horzcat(*[ca.mtimes(c, p) for c, p in zip(f_maps, pieces, strict=True)])
        if g_hessian is not None:
            mu = ca.reshape(lam_g[: len(node.lower) * c_nodes], len(node.lower), c_nodes)
            pieces = _segment_columns(g_hessian(qn, mu), intervals, quad + 1)
            local += ca.horzcat(*[ca.mtimes(c, p) for c, p in zip(g_maps, pieces, strict=True)])
        return ca.MX(sparsity, ca.mtimes(scatter, ca.vec(local)))

    linear = node.constraint_hessian is None
    return _Transcription(
        objective, constraints, lbg, ubg, hessian, linear, linear and cost == "joint-spline"
    )


def _free_transcription(
    node: _NodeModel,
    variables: _Variables,
    knot_cols: NDArray[np.int64],
    intervals: list[int],
    quad: int,
    duration: float,
    jit: bool,
) -> _Transcription:
    """Transcription with free segment durations ``d_s`` (``h = d_s / intervals_s``).

    The functions of :class:`_IntervalModel` act on ``z_i = P_i x`` (end values and ``h``);
    their Hessian blocks ``P_iᵀ ∇²_z P_i`` are summed into the NLP Hessian as in the fixed case.
    CasADi differentiates the objective.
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
    derivatives = _compiled(node.derivatives, jit).map(count * quad)
    blocks = _compiled(model.hessian, jit).map(count)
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

    return _Transcription(objective, constraints, lbg, ubg, hessian, False, False)


def _optimal_plan(
    system: Mechanism,
    waypoints: FloatArray,
    duration: float,
    knots: int,
    cost: str,
    seg_fixed: FloatArray | None,
    lo: FloatArray,
    hi: FloatArray,
    quad: int,
    tol: float,
    max_iter: int,
    jit: bool = False,
) -> PlanResult:
    t_build = time.perf_counter()
    n = system.dim
    segments = len(waypoints) - 1
    intervals = _allocate_intervals(knots - 1, seg_fixed, segments)
    big_n = knots - 1
    free = seg_fixed is None

    # bounds, fixed waypoints and start-stop velocities
    lbQ = np.tile(lo[:, None], (1, knots))
    ubQ = np.tile(hi[:, None], (1, knots))
    lbV = np.full((n, knots), -np.inf)
    ubV = np.full((n, knots), np.inf)
    fixed_knots = np.concatenate([[0], np.cumsum(intervals)])
    for kn, wp in zip(fixed_knots, waypoints, strict=True):
        lbQ[:, kn] = ubQ[:, kn] = wp
    for kn in (0, knots - 1):
        lbV[:, kn] = ubV[:, kn] = 0.0
    unbounded = np.full(n * knots, np.inf)
    lbx = np.concatenate([lbQ.T.ravel(), lbV.T.ravel(), -unbounded])
    ubx = np.concatenate([ubQ.T.ravel(), ubV.T.ravel(), unbounded])
    if free:
        dist = np.sqrt(np.linalg.norm(np.diff(waypoints, axis=0), axis=1))
        guess_d = duration * dist / dist.sum()
        lbx = np.concatenate([lbx, np.full(segments, 1e-3 * duration)])
        ubx = np.concatenate([ubx, np.full(segments, duration)])
    else:
        assert seg_fixed is not None
        guess_d = seg_fixed
    _tg, qg, vg, ag = _min_jerk_guess(waypoints, intervals, guess_d)
    x_guess = np.concatenate([qg.ravel(), vg.ravel(), ag.ravel()] + ([guess_d] if free else []))

    # X = (q_0 … q_{K−1}, v_0 …, a_0 …[, d_1 … d_S]); the end values of interval i:
    variables = _Variables(lbx, ubx)
    x = variables.x
    k = np.arange(6)
    knot_cols = (
        ((k % 3) * n * knots)[None, :, None]
        + ((np.arange(big_n)[:, None] + k // 3) * n)[:, :, None]
        + np.arange(n)[None, None, :]
    ).reshape(big_n, 6 * n)
    node = _NodeModel(system, cost)
    if free:
        nlp = _free_transcription(node, variables, knot_cols, intervals, quad, duration, jit)
    else:
        assert seg_fixed is not None
        lengths = seg_fixed / np.array(intervals)
        nlp = _fixed_transcription(node, variables, knot_cols, intervals, lengths, quad, cost, jit)
    x0 = x_guess[variables.free]
    lbx, ubx = lbx[variables.free], ubx[variables.free]

    scale_value = float(ca.Function("J", [x], [nlp.objective])(x0))
    scale = 1.0 / scale_value if np.isfinite(scale_value) and scale_value > 0 else 1.0
    g = ca.vertcat(*nlp.constraints) if nlp.constraints else ca.MX(0, 1)
    lam_f = ca.MX.sym("lam_f")
    lam_g = ca.MX.sym("lam_g", g.shape[0])
    hess_fn = ca.Function(
        "nlp_hess_l",
        [x, ca.MX.sym("p", 0), lam_f, lam_g],
        [nlp.hessian(lam_f * scale, lam_g)],
        ["x", "p", "lam_f", "lam_g"],
        ["triu_hess_gamma_x_x"],
    )
    opts: dict[str, Any] = {
        "print_time": 0,
        "ipopt.print_level": 0,
        "ipopt.sb": "yes",
        "ipopt.tol": tol,
        "ipopt.max_iter": max_iter,
        "hess_lag": hess_fn,
        # The dual infeasibility stalls at its round-off floor (≈ 2e-10 at 100 knots, 3e-8 at 384)
        # above the default tol, so IPOPT ends on its "acceptable" test; by default that waits
        # 15 stalled iterations (about half of all) for an error of 1e-6 with any barrier
        # parameter. Stop after 3 instead, but only once the objective has settled to
        # tol/100 and complementarity is down to 10·tol (the final barrier parameter).
        "ipopt.mu_strategy": "adaptive",
        "ipopt.acceptable_iter": 3,
        "ipopt.acceptable_obj_change_tol": 1e-2 * tol,
        "ipopt.acceptable_compl_inf_tol": 10 * tol,
        "ipopt.acceptable_constr_viol_tol": 1e-4,
    }
    if nlp.linear_constraints:
        opts["ipopt.jac_c_constant"] = opts["ipopt.jac_d_constant"] = "yes"
    if nlp.constant_hessian:
        opts["ipopt.hessian_constant"] = "yes"
    solver = ca.nlpsol("plan", "ipopt", {"x": x, "f": scale * nlp.objective, "g": g}, opts)
    build_time = time.perf_counter() - t_build
    args: dict[str, Any] = {"x0": x0, "lbx": lbx, "ubx": ubx}
    if nlp.lbg:
        args["lbg"] = nlp.lbg
        args["ubg"] = nlp.ubg
    t_solve = time.perf_counter()
    sol = solver(**args)
    solve_time = time.perf_counter() - t_solve
    stats = solver.stats()
    status = str(stats.get("return_status", "unknown"))
    if status not in _OK:
        raise SolverError(
            f"IPOPT did not solve the {cost} plan of {system.name} ({status}); "
            "try more knots, a longer duration or other waypoints"
        )
    xs = variables.full(np.asarray(sol["x"]).ravel())
    size = n * knots
    q_sol = xs[:size].reshape(knots, n)
    v_sol = xs[size : 2 * size].reshape(knots, n)
    a_sol = xs[2 * size : 3 * size].reshape(knots, n)
    if free:
        seg_d = xs[3 * size :]
    else:
        assert seg_fixed is not None
        seg_d = seg_fixed
    h_sol = np.repeat(seg_d / np.array(intervals), intervals)
    t_knots = np.concatenate([[0.0], np.cumsum(h_sol)])
    traj = Trajectory(t_knots, q_sol, v_sol, a_sol)
    _validate_path(system, traj)
    return PlanResult(
        system=system,
        cost=cost,
        duration=duration,
        knots=knots,
        trajectory=traj,
        waypoints=waypoints,
        passage_times=t_knots[fixed_knots],
        costs=trajectory_costs(system, traj),
        objective=float(sol["f"]) / scale,
        solve_time_s=solve_time,
        build_time_s=build_time,
        iterations=int(stats.get("iter_count", -1)),
        success=True,
        message=status,
    )


def _validate_path(system: Mechanism, traj: AnyTrajectory) -> None:
    t = traj.sample(801)
    q, _qd, _qdd = traj.evaluate(t)
    system.validate(q, what="the planned path", tol=1e-3)


def _pathlength_plan(
    system: Mechanism,
    waypoints: FloatArray,
    duration: float,
    knots: int,
    seg_fixed: FloatArray | None,
) -> PlanResult:
    t_solve = time.perf_counter()
    segments = len(waypoints) - 1
    lengths = np.array(
        [geodesic_bvp(system, waypoints[s], waypoints[s + 1]).length for s in range(segments)]
    )
    # minimum Σ ∫ a_t² = Σ 12 Lᵢ² / Tᵢ³ under Σ Tᵢ = T gives Tᵢ ∝ √Lᵢ
    seg_d = duration * np.sqrt(lengths) / np.sqrt(lengths).sum() if seg_fixed is None else seg_fixed
    intervals = _allocate_intervals(knots - 1, seg_d, segments)
    pieces = []
    t0 = 0.0
    for s in range(segments):
        d = float(seg_d[s])
        tau = np.linspace(0.0, 1.0, intervals[s] + 1)
        sigma = 3 * tau**2 - 2 * tau**3
        dsigma = (6 * tau - 6 * tau**2) / d
        ddsigma = (6 - 12 * tau) / d**2
        # the geodesic at the paced parameters; q'' from the geodesic equation itself
        path = geodesic_bvp(system, waypoints[s], waypoints[s + 1], nodes=61, tol=1e-10, at=sigma)
        q, qprime = path.q, path.qdot
        gamma = christoffel(system.metric(q), system.metric_derivative(q))
        qsecond = -np.einsum("kijl,kj,kl->ki", gamma, qprime, qprime)
        qd = qprime * dsigma[:, None]
        qdd = qsecond * dsigma[:, None] ** 2 + qprime * ddsigma[:, None]
        pieces.append(Trajectory(t0 + d * tau, q, qd, qdd))
        t0 += d
    traj: AnyTrajectory = pieces[0] if segments == 1 else PiecewiseTrajectory(tuple(pieces))
    solve_time = time.perf_counter() - t_solve
    _validate_path(system, traj)
    passage = np.concatenate([[0.0], np.cumsum(seg_d)])
    costs = trajectory_costs(system, traj)
    return PlanResult(
        system=system,
        cost="pathlength",
        duration=duration,
        knots=knots,
        trajectory=traj,
        waypoints=waypoints,
        passage_times=passage,
        costs=costs,
        objective=float(lengths.sum()),
        solve_time_s=solve_time,
        build_time_s=0.0,
        iterations=0,
        success=True,
        message="geodesic boundary-value problems solved",
    )
