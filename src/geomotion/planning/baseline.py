"""Independent full-dynamics baseline for the torque-optimal start–stop problem.

Direct collocation of the forward dynamics with the actuator effort as control — Hermite–Simpson
on the state ``(q, q̇)``, controls at knots and midpoints, ``q̈ = M⁻¹(Bᵀu − C q̇)`` from Lagrange's
equations on ``M`` — minimising ``∫‖u‖² dt`` by Simpson's rule. It shares nothing with
:mod:`geomotion.planning.optimal` but the mechanism's ``M``, ``B`` and path constraints, so its
optimum checks the geometric planner's (the biased geodesic).
"""

from __future__ import annotations

import time
from collections.abc import Sized
from dataclasses import dataclass
from typing import Any

import casadi as ca
import numpy as np
from numpy.typing import ArrayLike

from geomotion._typing import FloatArray
from geomotion.errors import InvalidParameterError, SolverError
from geomotion.mechanics import FixedBaseSystem
from geomotion.native_output import captured_native_output
from geomotion.planning._arguments import require_finite_result
from geomotion.planning.optimal import min_jerk_guess, plan, resolve_waypoints
from geomotion.planning.result import (
    DEFAULT_DURATION,
    DEFAULT_KNOTS,
    PlanResult,
    check_duration_and_knots,
)
from geomotion.results import ResultMixin
from geomotion.systems import as_mechanism
from geomotion.validation import bounded_scalar

__all__ = ["BaselineResult", "PlanComparison", "plan_full_dynamics", "plan_with_baseline"]


@dataclass(frozen=True)
class BaselineResult(ResultMixin):
    """Optimum of the full-dynamics transcription.

    Attributes
    ----------
    t : ndarray, shape=(K,)
    q, qdot, u : ndarray, shape=(K, n)
        State and actuator effort at the knots.
    torque_squared : float
        ``∫‖u‖² dt`` (Simpson's rule on knots and midpoints).
    solve_time_s : float
    iterations : int
    success : bool
    message : str
    """

    t: FloatArray
    q: FloatArray
    qdot: FloatArray
    u: FloatArray
    torque_squared: float
    solve_time_s: float
    iterations: int
    success: bool
    message: str

    def summary(self) -> str:
        """One line: the baseline's ``∫‖u‖² dt`` and solve time.

        Returns
        -------
        str
        """
        return (
            f"full-dynamics baseline: ∫‖u‖² dt = {self.torque_squared:.6g} "
            f"({self.iterations} iterations, {self.solve_time_s:.3f} s)"
        )


def _hermite_simpson_interval(
    system: FixedBaseSystem, h: float, big_n: int
) -> tuple[ca.Function, list[tuple[Any, float, float]]]:
    """Cost and defects of one Hermite–Simpson interval of length ``h``, mapped over ``big_n``.

    The mapped function takes ``(x0, u0, um, x1, u1)`` (states ``(q, q̇)`` and efforts at the
    knots and the midpoint) and returns the Simpson cost ``∫‖u‖² dt`` and the stacked defects
    and path constraints; the constraints' ``(g, lower, upper)`` triples come with it.
    """
    n = system.dim
    q, v, u = ca.SX.sym("q", n), ca.SX.sym("v", n), ca.SX.sym("u", n)
    bias = system.casadi_bias(q, v)
    gravity = system.casadi_gravity_torque(q)
    if gravity is not None:
        bias = bias + gravity
    b = system.casadi_actuator(q)
    force = u if isinstance(b, ca.DM) else b.T @ u
    qdd = ca.solve(system.casadi_metric(q), force - bias)
    dynamics = ca.Function("f", [q, v, u], [ca.vertcat(v, qdd)])

    x0s, u0s, ums, x1s, u1s = (
        ca.SX.sym(name, k)
        for name, k in (("x0", 2 * n), ("u0", n), ("um", n), ("x1", 2 * n), ("u1", n))
    )
    f0 = dynamics(x0s[:n], x0s[n:], u0s)
    f1 = dynamics(x1s[:n], x1s[n:], u1s)
    xm = 0.5 * (x0s + x1s) + h / 8 * (f0 - f1)
    fm = dynamics(xm[:n], xm[n:], ums)
    defect = x1s - x0s - h / 6 * (f0 + 4 * fm + f1)
    local_cost = h / 6 * (ca.sumsqr(u0s) + 4 * ca.sumsqr(ums) + ca.sumsqr(u1s))
    qc = ca.SX.sym("qc", n)
    triples = system.casadi_constraints(qc)
    g_mid: list[Any] = []
    if triples:
        g_fn = ca.Function("g", [qc], [ca.vertcat(*[t[0] for t in triples])])
        g_mid = [g_fn(xm[:n]), g_fn(x1s[:n])]
    interval = ca.Function(
        "interval", [x0s, u0s, ums, x1s, u1s], [local_cost, ca.vertcat(defect, *g_mid)]
    ).map(big_n)
    return interval, triples


def plan_full_dynamics(
    system: FixedBaseSystem,
    *,
    start: ArrayLike | None = None,
    goal: ArrayLike | None = None,
    start_q: ArrayLike | None = None,
    goal_q: ArrayLike | None = None,
    duration: float = DEFAULT_DURATION,
    knots: int = DEFAULT_KNOTS,
    tol: float = 1e-10,
) -> BaselineResult:
    """Minimum ``∫‖u‖² dt`` start–stop trajectory by forward-dynamics collocation.

    The same problem as the torque-optimal :func:`geomotion.planning.plan` (the biased geodesic,
    eqs. 3.6, 3.12), by an independent route (Hermite–Simpson on ``M q̈ + C q̇ = Bᵀu``).

    Parameters
    ----------
    system : FixedBaseSystem or str
        The mechanism, or its name (:func:`~geomotion.systems.get_system`).
    start, goal : array_like, shape=(d,), optional
        Task-space endpoints, m; or give ``start_q``/``goal_q``.
    start_q, goal_q : array_like, shape=(n,), optional
        Joint-space endpoints (rad or m per coordinate).
    duration : float
        Total time T, s.
    knots : int
        Collocation knots, ≥ 3.
    tol : float
        IPOPT tolerance.

    Returns
    -------
    BaselineResult
        Knot states and efforts (``shape=(K, n)``) and ``∫‖u‖² dt``.

    Raises
    ------
    InvalidParameterError, SolverError
    """
    system = as_mechanism(system)
    waypoints = resolve_waypoints(system, start, goal, start_q, goal_q)
    duration, knots = check_duration_and_knots(duration, knots)
    tol = bounded_scalar(tol, "tol", 1e-14, 1e-2)
    with captured_native_output():
        result = _solve_baseline(system, waypoints, duration, knots, tol)
    return require_finite_result(result, f"the full-dynamics baseline of {system.name}")


def _solve_baseline(
    system: FixedBaseSystem, waypoints: FloatArray, duration: float, knots: int, tol: float
) -> BaselineResult:
    """Build and solve the Hermite–Simpson NLP of :func:`plan_full_dynamics`."""
    n = system.dim
    big_n = knots - 1
    h = duration / big_n
    interval, triples = _hermite_simpson_interval(system, h, big_n)

    X = ca.MX.sym("X", 2 * n, knots)
    U = ca.MX.sym("U", n, knots)
    Um = ca.MX.sym("Um", n, big_n)
    costs, cons = interval(X[:, :-1], U[:, :-1], Um, X[:, 1:], U[:, 1:])
    per_interval = 2 * n + len(triples) * 2
    lbg = np.zeros((per_interval, big_n))
    ubg = np.zeros((per_interval, big_n))
    for i, t in enumerate(triples):
        for slot in (2 * n + i, 2 * n + len(triples) + i):
            lbg[slot] = t[1]
            ubg[slot] = t[2]
    x = ca.vertcat(ca.vec(X), ca.vec(U), ca.vec(Um))
    lbX = np.full((2 * n, knots), -np.inf)
    ubX = np.full((2 * n, knots), np.inf)
    lbX[:n, 0] = ubX[:n, 0] = waypoints[0]
    lbX[:n, -1] = ubX[:n, -1] = waypoints[-1]
    lbX[n:, 0] = ubX[n:, 0] = 0.0
    lbX[n:, -1] = ubX[n:, -1] = 0.0
    _tg, qg, vg, _ag = min_jerk_guess(waypoints, [big_n], np.array([float(duration)]))
    xg = np.vstack([qg.T, vg.T])
    x0 = np.concatenate([xg.T.ravel(), np.zeros(n * knots + n * big_n)])
    lbx = np.concatenate([lbX.T.ravel(), np.full(n * (knots + big_n), -np.inf)])
    ubx = np.concatenate([ubX.T.ravel(), np.full(n * (knots + big_n), np.inf)])
    objective = ca.sum2(costs)
    scale_fn = ca.Function("J", [x], [objective])
    start_cost = float(scale_fn(x0))
    scale = 1.0 / start_cost if start_cost > 0 else 1.0
    nlp: dict[str, Any] = {"x": x, "f": objective * scale, "g": ca.vec(cons)}
    opts: dict[str, Any] = {
        "print_time": 0,
        "ipopt.print_level": 0,
        "ipopt.sb": "yes",
        "ipopt.tol": tol,
        "ipopt.max_iter": 3000,
    }
    solver = ca.nlpsol("baseline", "ipopt", nlp, opts)
    t0 = time.perf_counter()
    sol = solver(x0=x0, lbx=lbx, ubx=ubx, lbg=lbg.T.ravel(), ubg=ubg.T.ravel())
    elapsed = time.perf_counter() - t0
    stats = solver.stats()
    status = str(stats.get("return_status", "unknown"))
    if status not in ("Solve_Succeeded", "Solved_To_Acceptable_Level"):
        raise SolverError(f"IPOPT did not solve the full-dynamics baseline ({status})")
    xs = np.asarray(sol["x"]).ravel()
    states = xs[: 2 * n * knots].reshape(knots, 2 * n)
    controls = xs[2 * n * knots : 2 * n * knots + n * knots].reshape(knots, n)
    return BaselineResult(
        t=np.linspace(0.0, duration, knots),
        q=states[:, :n],
        qdot=states[:, n:],
        u=controls,
        torque_squared=float(scale_fn(sol["x"])),
        solve_time_s=elapsed,
        iterations=int(stats.get("iter_count", -1)),
        success=True,
        message=status,
    )


@dataclass(frozen=True)
class PlanComparison:
    """A plan and the full-dynamics baseline of the same start–stop problem (``plan --baseline``).

    Attributes
    ----------
    plan : PlanResult
        The geometric planner's result.
    baseline : BaselineResult
        The independent optimum of ``∫‖u‖² dt``.
    """

    plan: PlanResult
    baseline: BaselineResult

    @property
    def ratio(self) -> float:
        """IC_τ of the plan over the baseline's ``∫‖u‖² dt`` (1 when both find the optimum).

        With gravity the plan's ``∫‖u‖² dt`` (IC_τ is the inertial part only).
        """
        costs = self.plan.costs
        mine = costs.torque_squared if self.plan.system.has_gravity else costs.ic_tau
        return mine / self.baseline.torque_squared

    @property
    def success(self) -> bool:
        """Whether both solves succeeded."""
        return bool(self.plan.success and self.baseline.success)

    @property
    def message(self) -> str:
        """Both solvers' status."""
        return f"plan: {self.plan.message}; baseline: {self.baseline.message}"

    def to_dict(self) -> dict[str, Any]:
        """The plan's JSON document with a ``baseline`` block appended.

        Returns
        -------
        dict
            :meth:`PlanResult.to_dict` then ``baseline``: ``torque_squared`` (SI effort² · s),
            ``solve_time_s`` (s) and ``ratio`` (IC_τ / baseline).
        """
        data = self.plan.to_dict()
        data["baseline"] = {
            "torque_squared": self.baseline.torque_squared,
            "solve_time_s": self.baseline.solve_time_s,
            "ratio": self.ratio,
        }
        return data

    def summary(self) -> str:
        """The plan's summary and a line comparing it with the baseline.

        Returns
        -------
        str
        """
        b = self.baseline
        label = "∫‖τ‖²" if self.plan.system.has_gravity else "IC_τ"
        return (
            f"{self.plan.summary()}\n"
            f"  baseline ∫‖τ‖²   {b.torque_squared:.6g} ({label}/baseline {self.ratio:.6f})"
        )


def plan_with_baseline(system: FixedBaseSystem, **options: Any) -> PlanComparison:
    """Plan a start–stop trajectory and solve the full-dynamics baseline of the same problem.

    Parameters
    ----------
    system : FixedBaseSystem or str
        The mechanism, or its name (:func:`~geomotion.systems.get_system`).
    **options
        Keywords of :func:`geomotion.planning.plan` (no via points). The baseline uses the
        plan's endpoints, ``duration`` and ``knots`` (torque cost whatever ``cost`` is).

    Returns
    -------
    PlanComparison

    Raises
    ------
    InvalidParameterError
        Via points were given.
    """
    vias = [options.get(key) for key in ("via", "via_q")]
    if any(isinstance(v, Sized) and not isinstance(v, str) and len(v) > 0 for v in vias):
        raise InvalidParameterError("--baseline handles start–stop plans without via points")
    result = plan(system, **options)
    if result.max_velocity is not None or result.max_effort is not None:
        raise InvalidParameterError(
            "the full-dynamics baseline has no speed or effort limits: plan with "
            "--no-velocity-limits --no-effort-limits (max_velocity=inf, max_effort=inf), or "
            "compare a robot with Drake (geomotion.robots.comparison)"
        )
    base = plan_full_dynamics(
        result.system,
        start_q=result.waypoints[0],
        goal_q=result.waypoints[-1],
        duration=options.get("duration", DEFAULT_DURATION),
        knots=options.get("knots", DEFAULT_KNOTS),
    )
    return PlanComparison(result, base)
