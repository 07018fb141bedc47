"""Maximum-displacement and maximum-efficiency gaits from the geometry (§4.6).

The gait is a :class:`~geomotion.locomotion.paced_gait.PacedGait`: ``N`` waypoints evenly spaced
in time, joined by the trigonometric interpolant. For it this module evaluates, with exact
gradients with respect to the waypoints,

* the net displacement ``g`` of one cycle by the 4th-order Magnus scheme of
  :func:`~geomotion.locomotion.exact_displacement` at fixed steps (its gradient by the chain rule
  through ``ξ = −A(r)ṙ``, the Magnus terms, the SE(2) exponentials and the ordered product);
* the cost: the metric path length (drag-dominated systems, §4.3.3) or the mean-effort inertial
  cost ``C_ii = (∫₀¹‖τ‖²dt)^¼`` for a unit period, ``τ = M r̈ + C ṙ`` (its node gradients by
  CasADi automatic differentiation of the same reduced metric);

and maximises ``|g| / cost`` (efficiency) or ``|g|`` (displacement), eq. 4.16–4.17, with SciPy's
SLSQP. ``direction`` ``x`` / ``y`` maximises the norm of the net translation subject to zero net
rotation (invariant to the gait's start point and to rotations of the body frame); ``theta``
maximises the net rotation in the sign of the initial gait. The gait is kept inside the shape
range at every quadrature node, and simple: star-shaped about its centroid and winding once.
The optimum is re-evaluated with the adaptive integrator (relative tolerance 1e-8).
"""

from __future__ import annotations

import time
from dataclasses import dataclass
from typing import Any
from weakref import WeakKeyDictionary

import casadi as ca
import numpy as np
from numpy.typing import ArrayLike
from scipy.optimize import minimize

from geomotion._typing import FloatArray
from geomotion.errors import InvalidParameterError, SolverError
from geomotion.locomotion.connection import Connection, LocalConnection, TabulatedConnection
from geomotion.locomotion.gait_costs import GaitCosts, gait_costs
from geomotion.locomotion.paced_gait import PacedGait, trig_matrices
from geomotion.locomotion.reconstruction import (
    exact_displacement,
    magnus_nodes,
    magnus_twists,
    se2_compose,
    se2_exp,
)
from geomotion.mechanics.potential_flow import crosses_itself

__all__ = [
    "FlowResult",
    "GaitProblem",
    "GaitResult",
    "SoapBubbleTerms",
    "optimize_gait",
    "self_intersects",
    "soap_bubble_flow",
    "soap_bubble_terms",
]


GAIT_OBJECTIVES = ("displacement", "efficiency")
GAIT_DIRECTIONS = ("x", "y", "theta")
GAIT_COSTS = ("pathlength", "inertial")
GAIT_METHODS = ("nlp", "soap-bubble")
# Relative tolerance of the adaptive re-evaluation of a gait's displacement: well below the
# optimiser's own accuracy, and reachable where the connection is only piecewise smooth (the
# elbow-down snake's |K| makes step doubling converge slowly below ~1e-9).
REPORT_RTOL = 1e-8
_C = np.sqrt(3.0) / 12.0


def self_intersects(points: ArrayLike) -> bool:
    """Whether a closed planar polyline ``(k, 2)`` crosses itself (non-adjacent edges)."""
    return crosses_itself(points)


def _torque_function(connection: Connection) -> ca.Function:
    """CasADi ``(r, ṙ, r̈) ↦ (‖τ‖², ∂/∂r, ∂/∂ṙ, ∂/∂r̈)`` of the reduced metric."""
    n = connection.dim
    if isinstance(connection, LocalConnection) and connection.locomotor.casadi_form:
        sym: Any = ca.SX
        r = sym.sym("r", n)
        m_full = connection.locomotor.pfaffian_casadi(r)
        metric = m_full[3:, 3:] - m_full[:3, 3:].T @ ca.solve(m_full[:3, :3], m_full[:3, 3:])
    elif isinstance(connection, TabulatedConnection):
        sym = ca.MX
        r = sym.sym("r", n)
        axes = [list(map(float, x)) for x in connection.axes]
        grid: FloatArray = np.asarray(connection.grid_metric).reshape(
            tuple(connection.grid_metric.shape[:n]) + (n * n,)
        )
        flat = grid.reshape((-1, n * n), order="F")
        spline = ca.interpolant("M", "bspline", axes, flat.T.ravel(order="F"))
        metric = ca.reshape(spline(r), n, n).T
    else:
        raise InvalidParameterError(f"{connection.name} has no CasADi form for the inertial cost")
    metric = 0.5 * (metric + metric.T)
    rd, rdd = sym.sym("rd", n), sym.sym("rdd", n)
    mrd = metric @ rd
    tau = metric @ rdd + ca.jtimes(mrd, r, rd) - 0.5 * ca.gradient(ca.dot(rd, mrd), r)
    tau2 = ca.dot(tau, tau)
    grads = [ca.gradient(tau2, v) for v in (r, rd, rdd)]
    return ca.Function("torque", [r, rd, rdd], [tau2, *grads])


_TORQUE_FUNCTIONS: WeakKeyDictionary[Connection, dict[int, ca.Function]] = WeakKeyDictionary()


def _mapped_torque_function(connection: Connection, count: int) -> ca.Function:
    """:func:`_torque_function` mapped over ``count`` nodes, built once per connection."""
    built = _TORQUE_FUNCTIONS.setdefault(connection, {})
    if count not in built:
        built[count] = _torque_function(connection).map(count)
    return built[count]


def _exp_jacobian(v: FloatArray) -> FloatArray:
    """``∂ exp(v) / ∂v`` for twists ``(..., 3)``, shape ``(..., 3, 3)`` (pose coordinates)."""
    w = v[..., 2]
    small = np.abs(w) < 1e-4
    safe = np.where(small, 1.0, w)
    s, c = np.sin(safe), np.cos(safe)
    a = np.where(small, 1 - w**2 / 6, s / safe)
    b = np.where(small, w / 2 - w**3 / 24, (1 - c) / safe)
    da = np.where(small, -w / 3 + w**3 / 30, (safe * c - s) / safe**2)
    db = np.where(small, 0.5 - w**2 / 8, (safe * s - (1 - c)) / safe**2)
    out = np.zeros(v.shape + (3,))
    out[..., 0, 0], out[..., 0, 1], out[..., 0, 2] = a, -b, da * v[..., 0] - db * v[..., 1]
    out[..., 1, 0], out[..., 1, 1], out[..., 1, 2] = b, a, db * v[..., 0] + da * v[..., 1]
    out[..., 2, 2] = 1.0
    return out


def _bracket_jacobians(a: FloatArray, b: FloatArray) -> tuple[FloatArray, FloatArray]:
    """``∂[a, b]/∂a`` and ``∂[a, b]/∂b`` (se(2) bracket of eq. 4.5), ``(..., 3, 3)``."""
    za = np.zeros(a.shape + (3,))
    zb = np.zeros(a.shape + (3,))
    za[..., 0, 1], za[..., 0, 2] = b[..., 2], -b[..., 1]
    za[..., 1, 0], za[..., 1, 2] = -b[..., 2], b[..., 0]
    zb[..., 0, 1], zb[..., 0, 2] = -a[..., 2], a[..., 1]
    zb[..., 1, 0], zb[..., 1, 2] = a[..., 2], -a[..., 0]
    return za, zb


class GaitProblem:
    """The discrete gait problem: displacement, costs and constraints with exact gradients."""

    def __init__(
        self,
        connection: Connection,
        count: int,
        *,
        steps_per_waypoint: int = 4,
        quadrature_per_waypoint: int = 4,
        shape_range: tuple[float, float] | None = None,
    ) -> None:
        if connection.dim != 2:
            raise InvalidParameterError("gait optimisation is implemented for two shape variables")
        self.connection = connection
        self.count = int(count)
        self.n = connection.dim
        lo, hi = connection.shape_range
        self._domain = (lo, hi)
        if shape_range is None and isinstance(connection, TabulatedConnection):
            # keep the gait strictly inside the table: iterates may step slightly outside
            inset = 0.01 * (hi - lo)
            shape_range = (lo + inset, hi - inset)
        self.bounds = shape_range or (lo, hi)
        steps = steps_per_waypoint * self.count
        self.steps = steps
        self.h = 1.0 / steps
        left, right = magnus_nodes(0.0, 1.0, steps)
        gl, gr = trig_matrices(self.count, left), trig_matrices(self.count, right)
        self._g0 = np.vstack([gl[0], gr[0]])  # (2S, N)
        self._g1 = np.vstack([gl[1], gr[1]])
        quad = quadrature_per_waypoint * self.count
        self.quad = quad
        self._q0, self._q1, self._q2 = trig_matrices(self.count, np.arange(quad) / quad)
        self._torque: ca.Function | None = None
        self._last_displacement: tuple[bytes, tuple[FloatArray, FloatArray]] | None = None
        #: ∂(curve at the quadrature nodes, flattened)/∂(waypoints, flattened): constant
        self.curve_jacobian = np.kron(self._q0, np.eye(self.n))

    def _values(self, r: FloatArray) -> Any:
        """Connection values; a tabulated field is read at the nearest point of its table.

        Only infeasible iterates of the solver ever reach outside it.
        """
        if isinstance(self.connection, TabulatedConnection):
            r = np.clip(r, *self._domain)
        return self.connection.values(r)

    # --- displacement -------------------------------------------------------------------

    def displacement(self, w: FloatArray) -> tuple[FloatArray, FloatArray]:
        """Net ``g`` of the fixed-step Magnus scheme and ``∂g/∂W`` ``(3, N, n)``.

        The last result is kept: the solver asks for it from the objective, the zero-rotation
        constraint and that constraint's Jacobian at the same point.
        """
        key = np.asarray(w, dtype=float).tobytes()
        if self._last_displacement is not None and self._last_displacement[0] == key:
            return self._last_displacement[1]
        result = self._displacement(w)
        self._last_displacement = (key, result)
        return result

    def _displacement(self, w: FloatArray) -> tuple[FloatArray, FloatArray]:
        r, rd = self._g0 @ w, self._g1 @ w
        values = self._values(r)
        a, da = values.connection, values.connection_derivative  # (2S,3,n), (2S,3,n,n)
        xi = -np.einsum("qci,qi->qc", a, rd)
        jr = -np.einsum("qcik,qi->qck", da, rd)  # ∂ξ/∂r
        jd = -a  # ∂ξ/∂ṙ
        s, h = self.steps, self.h
        xl, xr = xi[:s], xi[s:]
        bl, br = _bracket_jacobians(xl, xr)
        omega = magnus_twists(xl, xr, h)
        eye = np.eye(3)
        d_left = 0.5 * h * eye + _C * h**2 * bl
        d_right = 0.5 * h * eye + _C * h**2 * br
        poses = se2_exp(omega)
        dexp = _exp_jacobian(omega)
        prefix = np.zeros((s + 1, 3))
        for k in range(s):
            prefix[k + 1] = se2_compose(prefix[k], poses[k])
        suffix = np.zeros((s + 1, 3))
        for k in range(s - 1, -1, -1):
            suffix[k] = se2_compose(poses[k], suffix[k + 1])
        g = prefix[s]
        # ∂g/∂P_k for g = L_k · P_k · R_k (pose coordinates)
        lt = prefix[:s, 2]
        rot_l = np.zeros((s, 3, 3))
        rot_l[:, 0, 0], rot_l[:, 0, 1] = np.cos(lt), -np.sin(lt)
        rot_l[:, 1, 0], rot_l[:, 1, 1] = np.sin(lt), np.cos(lt)
        rot_l[:, 2, 2] = 1.0
        pt = poses[:, 2]
        rx, ry = suffix[1:, 0], suffix[1:, 1]
        inner = np.tile(eye, (s, 1, 1))
        inner[:, 0, 2] = -np.sin(pt) * rx - np.cos(pt) * ry
        inner[:, 1, 2] = np.cos(pt) * rx - np.sin(pt) * ry
        dg_domega = rot_l @ inner @ dexp  # (S, 3, 3)
        dg_dxi = np.concatenate([dg_domega @ d_left, dg_domega @ d_right])  # (2S, 3, 3)
        dg_dr = dg_dxi @ jr  # (2S, 3, n)
        dg_drd = dg_dxi @ jd
        grad = np.einsum("qck,qm->cmk", dg_dr, self._g0) + np.einsum(
            "qck,qm->cmk", dg_drd, self._g1
        )
        return g, grad

    # --- costs --------------------------------------------------------------------------

    def path_length(self, w: FloatArray) -> tuple[float, FloatArray]:
        """``∫√(ṙᵀMṙ)dt`` and its gradient ``(N, n)``."""
        r, rd = self._q0 @ w, self._q1 @ w
        values = self._values(r)
        m, dm = values.metric, values.metric_derivative
        mrd = np.einsum("qij,qj->qi", m, rd)
        speed = np.sqrt(np.maximum(np.einsum("qi,qi->q", rd, mrd), 1e-24))
        d_rd = mrd / speed[:, None]
        d_r = 0.5 * np.einsum("qi,qijk,qj->qk", rd, dm, rd) / speed[:, None]
        weight = 1.0 / self.quad
        grad = (self._q1.T @ d_rd + self._q0.T @ d_r) * weight
        return float(np.sum(speed) * weight), grad

    def cost(self, name: str, w: FloatArray) -> tuple[float, FloatArray]:
        """The cost ``name`` (``pathlength`` or ``inertial``) and its gradient ``(N, n)``."""
        return self.path_length(w) if name == "pathlength" else self.mean_effort(w)

    def mean_effort(self, w: FloatArray) -> tuple[float, FloatArray]:
        """``C_ii = (∫₀¹‖τ‖²dt)^¼`` (unit period) and its gradient ``(N, n)``."""
        if self._torque is None:
            self._torque = _mapped_torque_function(self.connection, self.quad)
        r, rd, rdd = self._q0 @ w, self._q1 @ w, self._q2 @ w
        tau2, gr, grd, grdd = (np.asarray(v) for v in self._torque(r.T, rd.T, rdd.T))
        weight = 1.0 / self.quad
        energy = float(np.sum(tau2) * weight)
        d_energy = (self._q0.T @ gr.T + self._q1.T @ grd.T + self._q2.T @ grdd.T) * weight
        value = max(energy, 1e-300) ** 0.25
        return value, 0.25 * value / max(energy, 1e-300) * d_energy

    # --- simplicity and bounds ------------------------------------------------------------

    def star_constraints(self, w: FloatArray, orientation: float) -> tuple[FloatArray, FloatArray]:
        """Signed cross products about the centroid (≥ 0 keeps the gait star-shaped)."""
        r = self._q0 @ w
        q = self.quad
        centre = r.mean(axis=0)
        rel = r - centre
        nxt = np.roll(rel, -1, axis=0)
        cross = orientation * (rel[:, 0] * nxt[:, 1] - rel[:, 1] * nxt[:, 0])
        # ∂cross/∂r at node j and j+1; the centroid's share is −1/q per node on both
        d_rel = orientation * np.stack([nxt[:, 1], -nxt[:, 0]], axis=1)
        d_nxt = orientation * np.stack([-rel[:, 1], rel[:, 0]], axis=1)
        jac = np.zeros((q, q, 2))
        idx = np.arange(q)
        jac[idx, idx] += d_rel
        jac[idx, (idx + 1) % q] += d_nxt
        jac -= (d_rel + d_nxt)[:, None, :] / q
        return cross, np.einsum("cqk,qm->cmk", jac, self._q0)

    def curve(self, w: FloatArray) -> FloatArray:
        """The gait at the quadrature nodes ``(Q, n)``."""
        return self._q0 @ w


@dataclass(frozen=True)
class GaitResult:
    """An optimised gait with its exact displacement, costs and solver report."""

    system: str
    frame: str
    objective: str
    direction: str
    cost_name: str
    gait: PacedGait
    displacement: FloatArray
    costs: GaitCosts
    cost: float
    efficiency: float
    active_bounds: list[dict[str, Any]]
    iterations: int
    solve_time_s: float
    success: bool
    status: str
    self_intersecting: bool
    initial_efficiency: float
    initial_displacement: FloatArray
    method: str = "nlp"

    def to_dict(self) -> dict[str, Any]:
        """Plain numbers for ``--json``."""
        out = {
            "system": self.system,
            "frame": self.frame,
            "objective": self.objective,
            "direction": self.direction,
            "cost_name": self.cost_name,
            "displacement": [float(v) for v in self.displacement],
            "cost": self.cost,
            "efficiency": self.efficiency,
            "waypoints": self.gait.waypoints.tolist(),
            "times": self.gait.times.tolist(),
            "period": self.gait.period,
            "active_bounds": self.active_bounds,
            "iterations": self.iterations,
            "solve_time_s": self.solve_time_s,
            "success": self.success,
            "status": self.status,
            "self_intersecting": self.self_intersecting,
            "initial_efficiency": self.initial_efficiency,
            "initial_displacement": [float(v) for v in self.initial_displacement],
            "path_length": self.costs.path_length,
            "method": self.method,
        }
        if self.cost_name == "inertial":
            out["cost_pointwise"] = self.costs.cost_pointwise
            out["cost_mean_effort"] = self.costs.cost_mean_effort
        return out


def _magnitude(g: FloatArray, direction: str) -> float:
    return float(np.hypot(g[0], g[1]) if direction in ("x", "y") else abs(g[2]))


def optimize_gait(
    connection: Connection,
    initial: PacedGait,
    *,
    objective: str = "efficiency",
    direction: str = "x",
    cost: str = "pathlength",
    shape_range: tuple[float, float] | None = None,
    max_iterations: int | None = None,
    method: str = "nlp",
) -> GaitResult:
    """Optimise the waypoints of ``initial`` (module docstring).

    ``method="nlp"`` solves the constrained problem with SLSQP; ``method="soap-bubble"`` runs the
    dissertation's gradient flow (eq. 4.16, :func:`soap_bubble_flow`) on the same discrete
    objective, with the shape bounds enforced by projection and zero net rotation by a penalty;
    its ``success`` is false when the flow did not settle or the gait crossed itself.
    ``max_iterations`` defaults to 500 SLSQP iterations or 3000 flow steps.
    """
    if objective not in GAIT_OBJECTIVES:
        raise InvalidParameterError(f"objective must be one of {', '.join(GAIT_OBJECTIVES)}")
    if direction not in GAIT_DIRECTIONS:
        raise InvalidParameterError(f"direction must be one of {', '.join(GAIT_DIRECTIONS)}")
    if cost not in GAIT_COSTS:
        raise InvalidParameterError(f"cost must be one of {', '.join(GAIT_COSTS)}")
    if method not in GAIT_METHODS:
        raise InvalidParameterError(f"method must be one of {', '.join(GAIT_METHODS)}")
    if initial.dim != connection.dim:
        raise InvalidParameterError(
            f"initial gait has {initial.dim} shape variables, {connection.name} has "
            f"{connection.dim}"
        )
    problem = GaitProblem(connection, initial.count, shape_range=shape_range)
    lo, hi = problem.bounds
    w0 = initial.waypoints
    start_curve = problem.curve(w0)
    if np.any(start_curve < lo - 1e-12) or np.any(start_curve > hi + 1e-12):
        raise InvalidParameterError(
            f"the initial gait leaves the valid shape range [{lo:g}, {hi:g}] of {connection.name}"
        )
    if self_intersects(start_curve):
        raise InvalidParameterError("the initial gait crosses itself; start from a simple curve")
    initial_g = exact_displacement(connection, initial.as_gait(), rtol=REPORT_RTOL)
    scale = _magnitude(initial_g, direction)
    if scale < 1e-9:
        raise InvalidParameterError(
            f"the initial gait produces no net {direction} motion; efficiency is undefined "
            "(move or enlarge it)"
        )
    cost0, _ = problem.cost(cost, w0)
    if max_iterations is None:
        max_iterations = 500 if method == "nlp" else 3000
    if max_iterations < 1:
        raise InvalidParameterError(f"max_iterations must be at least 1, got {max_iterations}")
    t0 = time.perf_counter()
    if method == "nlp":
        waypoints, iterations, success, status = _solve_nlp(
            problem, w0, initial_g, cost0, objective, direction, cost, max_iterations
        )
    else:
        flowed = soap_bubble_flow(
            connection,
            initial,
            objective=objective,
            direction=direction,
            cost=cost,
            max_iterations=max_iterations,
            shape_range=shape_range,
        )
        waypoints, iterations = flowed.gait.waypoints, flowed.iterations
        success = flowed.converged
        status = (
            "the flow reached equilibrium"
            if success
            else f"the flow did not settle in {max_iterations} steps"
        )
    solve_time = time.perf_counter() - t0
    if not np.all(np.isfinite(waypoints)):
        raise SolverError(f"gait optimisation failed: {status}")
    final = PacedGait(waypoints, 1.0)
    exact = exact_displacement(connection, final.as_gait(), rtol=REPORT_RTOL)
    costs = gait_costs(connection, final)
    value = costs.optimised(cost)
    curve = problem.curve(final.waypoints)
    crossing = self_intersects(curve)
    if crossing and success:
        success, status = False, "the optimised gait crosses itself"
    tol = 1e-6 * (hi - lo)
    active = [
        {"shape": var + 1, "side": side, "bound": float(bound)}
        for var in range(problem.n)
        for side, bound in (("lower", lo), ("upper", hi))
        if np.any(np.abs(curve[:, var] - bound) < tol)
    ]
    return GaitResult(
        system=connection.name,
        frame=connection.frame,
        objective=objective,
        direction=direction,
        cost_name=cost,
        gait=final,
        displacement=exact,
        costs=costs,
        cost=float(value),
        efficiency=_magnitude(exact, direction) / float(value),
        active_bounds=active,
        iterations=int(iterations),
        solve_time_s=solve_time,
        success=bool(success),
        status=status,
        self_intersecting=crossing,
        initial_efficiency=scale / cost0,
        initial_displacement=initial_g,
        method=method,
    )


def _solve_nlp(
    problem: GaitProblem,
    w0: FloatArray,
    initial_g: FloatArray,
    cost0: float,
    objective: str,
    direction: str,
    cost: str,
    max_iterations: int,
) -> tuple[FloatArray, int, bool, str]:
    """SLSQP on the discrete problem: simple, inside the bounds, no net rotation for x/y.

    ``initial_g`` and ``cost0`` are the start's displacement and cost (they scale the objective).
    """
    lo, hi = problem.bounds
    scale = _magnitude(initial_g, direction)
    sign = float(np.sign(initial_g[2])) if direction == "theta" else 1.0
    orientation = float(np.sign(PacedGait(w0, 1.0).as_gait().signed_area()) or 1.0)
    shape = w0.shape

    def moved(w: FloatArray) -> tuple[float, FloatArray]:
        g, dg = problem.displacement(w)
        if direction == "theta":
            return sign * g[2], sign * dg[2]
        norm = float(np.hypot(g[0], g[1]))
        return norm, (g[0] * dg[0] + g[1] * dg[1]) / max(norm, 1e-300)

    def fun(x: FloatArray) -> tuple[float, FloatArray]:
        w = x.reshape(shape)
        d, dd = moved(w)
        if objective == "displacement":
            return -d / scale, -dd.ravel() / scale
        c, dc = problem.cost(cost, w)
        eta = d / c
        deta = dd / c - d / c**2 * dc
        norm = scale / cost0
        return -eta / norm, -deta.ravel() / norm

    bound_jacobian = np.vstack([problem.curve_jacobian, -problem.curve_jacobian])
    constraints: list[dict[str, Any]] = [
        {
            "type": "ineq",
            "fun": lambda x: problem.star_constraints(x.reshape(shape), orientation)[0],
            "jac": lambda x: problem.star_constraints(x.reshape(shape), orientation)[1].reshape(
                problem.quad, -1
            ),
        },
        {
            "type": "ineq",
            "fun": lambda x: np.concatenate(
                [
                    (problem.curve(x.reshape(shape)) - lo).ravel(),
                    (hi - problem.curve(x.reshape(shape))).ravel(),
                ]
            ),
            "jac": lambda x: bound_jacobian,
        },
    ]
    if direction != "theta":
        constraints.append(
            {
                "type": "eq",
                "fun": lambda x: np.array([problem.displacement(x.reshape(shape))[0][2]]),
                "jac": lambda x: problem.displacement(x.reshape(shape))[1][2].reshape(1, -1),
            }
        )
    sol = minimize(
        fun,
        w0.ravel(),
        jac=True,
        method="SLSQP",
        constraints=constraints,
        options={"maxiter": int(max_iterations), "ftol": 1e-10},
    )
    return sol.x.reshape(shape), int(sol.nit), bool(sol.success), str(sol.message)


@dataclass(frozen=True)
class SoapBubbleTerms:
    """The two forces of eq. 4.17 on the waypoints, ``(N, n)`` each.

    ``pressure = ∇g`` pushes the gait out over the sign-definite region of the curvature (the
    boundary integral of D, eqs. 4.18–4.21); ``stiffness = (g/C)∇C`` holds it back (bending and
    tension from the cost, eqs. 4.22–4.37). ``∇(g/C) = (pressure − stiffness)/C``, so at an
    optimum they balance (eq. 4.17 with its normalisation corrected: after factoring out 1/C the
    second term is (g/C)∇C, not (g/C²)∇C).
    """

    displacement: float
    cost: float
    pressure: FloatArray
    stiffness: FloatArray

    @property
    def flow(self) -> FloatArray:
        """``∇(g/C) = (pressure − stiffness)/C`` (eq. 4.16)."""
        return (self.pressure - self.stiffness) / self.cost


def soap_bubble_terms(
    problem: GaitProblem, w: FloatArray, direction: str = "x", cost: str = "pathlength"
) -> SoapBubbleTerms:
    """Pressure and stiffness of eq. 4.17 at the waypoints ``w`` (exact gradients)."""
    g, dg = problem.displacement(w)
    if direction == "theta":
        moved, grad = float(g[2]), dg[2]
    else:
        moved = float(np.hypot(g[0], g[1]))
        grad = (g[0] * dg[0] + g[1] * dg[1]) / max(moved, 1e-300)
    value, dcost = problem.cost(cost, w)
    return SoapBubbleTerms(moved, value, grad, moved / value * dcost)


@dataclass(frozen=True)
class FlowResult:
    """Where :func:`soap_bubble_flow` stopped: gait, objective value, steps, whether settled."""

    gait: PacedGait
    value: float
    iterations: int
    converged: bool


def soap_bubble_flow(
    connection: Connection,
    initial: PacedGait,
    *,
    objective: str = "efficiency",
    direction: str = "x",
    cost: str = "pathlength",
    max_iterations: int = 3000,
    tolerance: float = 1e-7,
    rotation_penalty: float = 100.0,
    shape_range: tuple[float, float] | None = None,
) -> FlowResult:
    """Integrate the soap-bubble gradient flow ``ẇ = ∇η`` (eq. 4.16) to its equilibrium.

    Steepest ascent on ``η − μθ²`` (translations; ``θ`` itself for turning) with Barzilai–Borwein
    steps and Armijo backtracking, waypoints held inside the shape range. ``objective=
    "displacement"`` flows on the pressure alone (``ẇ = ∇g``, the gait grows out to the zero
    contour of the curvature or to the shape bounds). ``value`` is the flowed objective (the
    efficiency, or the displacement, less the rotation penalty). This is the dissertation's
    optimizer; :func:`optimize_gait` solves the same discrete problem as a constrained NLP.
    """
    problem = GaitProblem(connection, initial.count, shape_range=shape_range)
    lo, hi = problem.bounds
    sign = 1.0
    if direction == "theta":
        sign = float(np.sign(problem.displacement(initial.waypoints)[0][2]) or 1.0)

    def value(w: FloatArray) -> tuple[float, FloatArray]:
        terms = soap_bubble_terms(problem, w, direction, cost)
        if objective == "displacement":
            eta, grad = sign * terms.displacement, sign * terms.pressure
        else:
            eta, grad = sign * terms.displacement / terms.cost, sign * terms.flow
        if direction != "theta":
            g, dg = problem.displacement(w)
            eta -= rotation_penalty * g[2] ** 2
            grad = grad - 2 * rotation_penalty * g[2] * dg[2]
        return eta, grad

    w = np.clip(initial.waypoints, lo, hi)
    f, grad = value(w)
    step = 1e-2 / max(float(np.max(np.abs(grad))), 1e-12)
    iterations = 0
    converged = False
    while iterations < max_iterations:
        iterations += 1
        while True:
            trial = np.clip(w + step * grad, lo, hi)
            f_trial, grad_trial = value(trial)
            if f_trial >= f + 1e-4 * np.sum(grad * (trial - w)) or step < 1e-14:
                break
            step *= 0.5
        s, y = trial - w, grad_trial - grad
        converged = np.max(np.abs(s)) < tolerance * max(1.0, float(np.max(np.abs(w))))
        w, f, grad = trial, f_trial, grad_trial
        if converged:
            break
        curvature = -float(np.sum(s * y))
        step = float(np.sum(s * s)) / curvature if curvature > 0 else 2 * step
    return FlowResult(PacedGait(w, 1.0), float(f), iterations, bool(converged))
