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
as a function of one node (:class:`NodeModel`, some 3k operations for the Minitaur instead of
90k for a whole interval), and constant sparse matrices sum the mapped node Hessians into the
NLP Hessian (:func:`_local_hessian_map`, :func:`_hessian_scatter`). With free via passage
times the node values depend on the interval lengths too and the chain rule is applied per
interval (:class:`_IntervalModel`). Knot values fixed by their bounds are constants, not NLP
variables (:class:`Variables`). ``jit=True`` compiles the node functions to machine code
(:mod:`geomotion.planning._jit`, cached on disk), several times faster again.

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

import dataclasses
import time
from collections.abc import Sequence
from typing import Any

import casadi as ca
import numpy as np
from numpy.typing import ArrayLike, NDArray

from geomotion._typing import FloatArray
from geomotion.costs import trajectory_costs
from geomotion.errors import InvalidParameterError, SolverError
from geomotion.mechanics import FixedBaseSystem
from geomotion.native_output import captured_native_output
from geomotion.planning._arguments import (
    joint_limits,
    joint_point,
    per_joint_limits,
    point_list,
    require_finite_result,
)
from geomotion.planning._jit import jit_wanted
from geomotion.planning._node import NodeModel
from geomotion.planning._transcription import (
    Transcription,
    Variables,
    fixed_transcription,
    free_transcription,
)
from geomotion.planning.attainment import singular_contact
from geomotion.planning.pathlength_plan import check_paced_limits, pathlength_plan, validate_path
from geomotion.planning.result import (
    DEFAULT_DURATION,
    DEFAULT_KNOTS,
    DEFAULT_PLAN_COST,
    PLAN_COSTS,
    PlanResult,
    check_duration_and_knots,
)
from geomotion.systems import as_mechanism
from geomotion.trajectory import Trajectory
from geomotion.validation import as_float_array, bounded_scalar, whole_number

__all__ = ["PLAN_COSTS", "PlanResult", "plan", "resolve_waypoints"]


_OK = ("Solve_Succeeded", "Solved_To_Acceptable_Level")


def resolve_waypoints(
    system: FixedBaseSystem,
    start: ArrayLike | None,
    goal: ArrayLike | None,
    start_q: ArrayLike | None,
    goal_q: ArrayLike | None,
    via: Sequence[ArrayLike] = (),
    via_q: Sequence[ArrayLike] = (),
) -> FloatArray:
    """Joint-space waypoints ``(S+1, n)`` from task-space or joint-space specifications.

    Parameters
    ----------
    system : FixedBaseSystem or str
        The mechanism, or its name.
    start, goal : array_like, shape=(d,) or None
        Task-space endpoints, m (solved by inverse kinematics).
    start_q, goal_q : array_like, shape=(n,) or None
        Joint-space endpoints; give each endpoint in one space only.
    via : sequence of array_like, shape=(d,)
        Task-space via points, in order.
    via_q : sequence of array_like, shape=(n,)
        Joint-space via points (not with ``via``).

    Returns
    -------
    ndarray, shape=(S+1, n)
        Start, via points and goal in joint coordinates.
    """
    system = as_mechanism(system)
    task_size = system.task_dim or 2

    def one(task: Any, joint: Any, what: str, names: tuple[str, str]) -> FloatArray:
        if (task is None) == (joint is None):
            raise InvalidParameterError(f"give the {what} either in task space or in joint space")
        if joint is not None:
            qv = joint_point(joint, names[1], system.dim)
            system.validate(qv, what=f"the {what}")
            return qv
        point = joint_point(task, names[0], task_size)
        q = system.solve_inverse_kinematics(point)
        return joint_point(q, f"{names[0]} (its inverse kinematics)", system.dim)

    via_task = point_list(via, "via", task_size)
    via_joint = point_list(via_q, "via_q", system.dim)
    if via_task and via_joint:
        raise InvalidParameterError("give via points either in task space or in joint space")
    points = [one(start, start_q, "start", ("start", "start_q"))]
    for i, v in enumerate(via_task):
        points.append(one(v, None, f"via point {i + 1}", (f"via[{i}]", "")))
    for i, v in enumerate(via_joint):
        points.append(one(None, v, f"via point {i + 1}", ("", f"via_q[{i}]")))
    points.append(one(goal, goal_q, "goal", ("goal", "goal_q")))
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


def min_jerk_guess(
    waypoints: FloatArray, intervals: list[int], seg_durations: FloatArray
) -> tuple[FloatArray, FloatArray, FloatArray, FloatArray]:
    """Minimum-jerk rest-to-rest motion through the waypoints: the planners' start guess.

    Parameters
    ----------
    waypoints : ndarray, shape=(S+1, n)
        Start, via points and goal.
    intervals : list of int
        Knot intervals of each of the ``S`` segments.
    seg_durations : ndarray, shape=(S,)
        Duration of each segment, s.

    Returns
    -------
    t : ndarray, shape=(K,)
        Knot times, s (``K = 1 + Σ intervals``).
    q, qdot, qddot : ndarray, shape=(K, n)
        The quintic ``10τ³ − 15τ⁴ + 6τ⁵`` on each segment and its derivatives.
    """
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
    if not isinstance(cost, str) or cost not in PLAN_COSTS:
        raise InvalidParameterError(f"unknown cost {cost!r}; choose one of {', '.join(PLAN_COSTS)}")
    duration, knots = check_duration_and_knots(duration, knots)
    if via_times is not None and (
        isinstance(via_times, str | bytes) or not isinstance(via_times, Sequence | np.ndarray)
    ):
        raise InvalidParameterError(
            f"`via_times` must be a sequence of passage times (s), got {type(via_times).__name__}"
        )
    if via_times is None or len(via_times) == 0:
        if segments > 1 and via_times is not None and len(via_times) == 0:
            return None
        return None if segments > 1 else np.array([duration])
    times = as_float_array(via_times, "via_times").reshape(-1)
    if times.size != segments - 1:
        raise InvalidParameterError(
            f"`via_times`: {times.size} via time(s) given for {segments - 1} via point(s) "
            "(one passage time per via point)"
        )
    full = np.concatenate([[0.0], times, [duration]])
    if not np.all(np.isfinite(full)) or np.any(np.diff(full) <= 0):
        raise InvalidParameterError(
            f"via times must increase strictly inside (0, {duration:g}) s: via points out of order"
        )
    return np.diff(full)


def plan(
    system: FixedBaseSystem,
    *,
    start: ArrayLike | None = None,
    goal: ArrayLike | None = None,
    start_q: ArrayLike | None = None,
    goal_q: ArrayLike | None = None,
    via: Sequence[ArrayLike] = (),
    via_q: Sequence[ArrayLike] = (),
    via_times: Sequence[float] | None = None,
    duration: float = DEFAULT_DURATION,
    cost: str = DEFAULT_PLAN_COST,
    knots: int = DEFAULT_KNOTS,
    lower: ArrayLike | None = None,
    upper: ArrayLike | None = None,
    max_velocity: ArrayLike | None = None,
    max_effort: ArrayLike | None = None,
    quadrature_points: int = 4,
    tol: float = 1e-10,
    max_iter: int = 1000,
    jit: bool | None = None,
) -> PlanResult:
    """Optimal start–stop (or via-point) trajectory of a mechanism in time ``duration``.

    Parameters
    ----------
    system : FixedBaseSystem or str
        The mechanism, or its name (:func:`~geomotion.systems.get_system`).
    start, goal : array_like, shape=(d,), optional
        Task-space endpoints, m (solved by inverse kinematics); or give ``start_q``/``goal_q``.
    start_q, goal_q : array_like, shape=(n,), optional
        Joint-space endpoints (rad or m per coordinate).
    via, via_q : sequence of array_like
        Via points in task space or in joint space (not both), in order.
    via_times : sequence of float, optional
        Passage times of the via points, s; free (optimised) when omitted.
    duration : float
        Total time T, s.
    cost : {'torque', 'geodesic', 'joint-spline', 'pathlength'}
    knots : int
        Number of time knots (≥ 2 intervals per segment; at most ``GEOMOTION_MAX_KNOTS``,
        default 2000).
    lower, upper : array_like, shape=(n,), optional
        Joint bounds enforced at every knot.
    max_velocity : float or array_like, shape=(n,), optional
        Joint speed limits ``|q̇_i| ≤ max_velocity_i`` (rad/s or m/s) enforced at every knot
        and quadrature node; default the system's own (a URDF's velocity limits; none for the
        dissertation's mechanisms). ``inf`` lifts a limit.
    max_effort : float or array_like, shape=(n,), optional
        Limits ``|u_i| ≤ max_effort_i`` on the actuator inputs (N·m or N; a fraction of the
        limit when effort-weighted), enforced at every quadrature node when the unconstrained
        optimum exceeds them; default the system's own (a URDF's effort limits).
    quadrature_points : int
        Gauss–Legendre nodes per interval in the objective (≥ 4: integrates ‖q̈‖² of a quintic
        exactly; 3 nodes cannot see one alternating acceleration mode).
    tol : float
        IPOPT tolerance.
    max_iter : int
        IPOPT iteration limit.
    jit : bool, optional
        Compile the per-node cost functions to machine code with a C compiler (``$CC``, default
        ``gcc``), cached on disk (``$GEOMOTION_JIT_CACHE``, default ``~/.cache/geomotion/jit``):
        the same result, several times faster to solve, at the price of a compilation the first
        time a system/cost pair is planned (about a second for the dissertation's mechanisms,
        ≈ 25 s for a 7-joint arm; a robot's cache is keyed by its model, so a warm process
        skips the symbolic build too). Default: ``GEOMOTION_JIT`` (``1``/``0``) when set, else
        on for URDF robots (when a compiler exists) and off for the others.

    Returns
    -------
    PlanResult

    Raises
    ------
    InvalidParameterError, UnreachableError, SingularConfigurationError, SolverError
    """
    system = as_mechanism(system)
    waypoints = resolve_waypoints(system, start, goal, start_q, goal_q, via, via_q)
    segments = len(waypoints) - 1
    seg_fixed = _check_inputs(duration, knots, cost, segments, via_times)
    duration, knots = check_duration_and_knots(duration, knots)
    quadrature_points, tol, max_iter, jit = _solver_options(quadrature_points, tol, max_iter, jit)
    n = system.dim
    lo = joint_limits(lower, "lower", n, -np.inf)
    hi = joint_limits(upper, "upper", n, np.inf)
    if np.any(lo >= hi):
        raise InvalidParameterError("every lower joint bound must be below its upper bound")
    if np.any(waypoints < lo - 1e-12) or np.any(waypoints > hi + 1e-12):
        raise InvalidParameterError("a waypoint lies outside the joint bounds")
    if system.joint_bounds is not None:  # both apply: the user's bounds and the system's limits
        lo, hi = np.maximum(lo, system.joint_bounds[0]), np.minimum(hi, system.joint_bounds[1])
    vmax = per_joint_limits(max_velocity, system)
    emax = per_joint_limits(max_effort, system, "max_effort", system.input_limit)
    if cost == "pathlength":
        result = pathlength_plan(system, waypoints, duration, knots, seg_fixed)
        check_paced_limits(result, vmax, emax)
    else:
        if jit is None:
            jit = _default_jit(system)
        arguments = (system, waypoints, duration, knots, cost, seg_fixed, (lo, hi, vmax),
                     quadrature_points, tol, max_iter, bool(jit))  # fmt: skip
        with captured_native_output():
            if system.joint_bounds is None and not np.any(np.isfinite(emax)):
                result = _optimal_plan(*arguments)
            else:
                result = _bounded_plan(arguments, emax)
    return require_finite_result(result, f"the {cost} plan of {system.name}")


def _default_jit(system: FixedBaseSystem) -> bool:
    """``$GEOMOTION_JIT`` when set (1/true/yes/on), else the system's preference."""
    return jit_wanted(system.prefers_compiled)


def _solver_options(
    quadrature_points: Any, tol: Any, max_iter: Any, jit: Any
) -> tuple[int, float, int, bool | None]:
    """The transcription's and IPOPT's settings, checked (each message names its argument)."""
    points = whole_number(quadrature_points, "quadrature_points", 1)
    if points > 20:
        raise InvalidParameterError(f"`quadrature_points` must be at most 20, got {points}")
    tolerance = bounded_scalar(tol, "tol", 1e-14, 1e-2)
    iterations = whole_number(max_iter, "max_iter", 1)
    if jit is not None and not isinstance(jit, bool | np.bool_):
        raise InvalidParameterError(f"`jit` must be True, False or None, got {jit!r:.40}")
    return points, tolerance, iterations, None if jit is None else bool(jit)


def _bounds_and_guess(
    waypoints: FloatArray,
    duration: float,
    knots: int,
    seg_fixed: FloatArray | None,
    bounds: tuple[FloatArray, FloatArray, FloatArray],
    intervals: list[int],
) -> tuple[FloatArray, FloatArray, FloatArray, NDArray[np.int64]]:
    """Bounds ``lbx, ubx`` and start ``x_guess`` of ``X``, and the knots of the waypoints.

    Waypoints are pinned by equal bounds, and so are the start–stop velocities; with free via
    times the segment durations ``d_s`` follow the knot values in ``X``. ``bounds`` are the
    joint bounds and speed limits.
    """
    lo, hi, vmax = bounds
    n = lo.size
    segments = len(waypoints) - 1
    lbQ = np.tile(lo[:, None], (1, knots))
    ubQ = np.tile(hi[:, None], (1, knots))
    lbV = np.tile(-vmax[:, None], (1, knots))
    ubV = np.tile(vmax[:, None], (1, knots))
    fixed_knots = np.concatenate([[0], np.cumsum(intervals)])
    for kn, wp in zip(fixed_knots, waypoints, strict=True):
        lbQ[:, kn] = ubQ[:, kn] = wp
    for kn in (0, knots - 1):
        lbV[:, kn] = ubV[:, kn] = 0.0
    unbounded = np.full(n * knots, np.inf)
    lbx = np.concatenate([lbQ.T.ravel(), lbV.T.ravel(), -unbounded])
    ubx = np.concatenate([ubQ.T.ravel(), ubV.T.ravel(), unbounded])
    if seg_fixed is None:
        dist = np.sqrt(np.linalg.norm(np.diff(waypoints, axis=0), axis=1))
        guess_d = duration * dist / dist.sum()
        lbx = np.concatenate([lbx, np.full(segments, 1e-3 * duration)])
        ubx = np.concatenate([ubx, np.full(segments, duration)])
    else:
        guess_d = seg_fixed
    _tg, qg, vg, ag = min_jerk_guess(waypoints, intervals, guess_d)
    parts = [qg.ravel(), vg.ravel(), ag.ravel()] + ([guess_d] if seg_fixed is None else [])
    return lbx, ubx, np.concatenate(parts), fixed_knots.astype(np.int64)


def _ipopt_solver(
    nlp: Transcription,
    variables: Variables,
    x0: FloatArray,
    tol: float,
    max_iter: int,
    barrier: str = "adaptive",
) -> tuple[Any, float]:
    """IPOPT on the scaled NLP, with the exact Hessian of :class:`Transcription`.

    Returns the solver and the objective scale (``1 / f(x0)``).
    """
    x = variables.x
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
        "ipopt.mu_strategy": barrier,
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
    return solver, scale


def _optimal_plan(
    system: FixedBaseSystem,
    waypoints: FloatArray,
    duration: float,
    knots: int,
    cost: str,
    seg_fixed: FloatArray | None,
    bounds: tuple[FloatArray, FloatArray, FloatArray],
    quad: int,
    tol: float,
    max_iter: int,
    jit: bool = False,
    *,
    path_constraints: bool = True,
    max_effort: FloatArray | None = None,
) -> PlanResult:
    t_build = time.perf_counter()
    n = system.dim
    intervals = _allocate_intervals(knots - 1, seg_fixed, len(waypoints) - 1)
    big_n = knots - 1
    lbx, ubx, x_guess, fixed_knots = _bounds_and_guess(
        waypoints, duration, knots, seg_fixed, bounds, intervals
    )
    # X = (q_0 … q_{K−1}, v_0 …, a_0 …[, d_1 … d_S]); the end values of interval i:
    variables = Variables(lbx, ubx)
    k = np.arange(6)
    knot_cols = (
        ((k % 3) * n * knots)[None, :, None]
        + ((np.arange(big_n)[:, None] + k // 3) * n)[:, :, None]
        + np.arange(n)[None, None, :]
    ).reshape(big_n, 6 * n)
    node = NodeModel(system, cost, path_constraints)
    if seg_fixed is None:
        nlp = free_transcription(node, variables, knot_cols, intervals, quad, duration, jit)
    else:
        lengths = seg_fixed / np.array(intervals)
        nlp = fixed_transcription(
            node, variables, knot_cols, intervals, lengths, quad, cost, jit, bounds[2], max_effort
        )
    x0 = x_guess[variables.free]
    solver, scale = _ipopt_solver(nlp, variables, x0, tol, max_iter, system.barrier_strategy)
    build_time = time.perf_counter() - t_build
    args: dict[str, Any] = {"x0": x0, "lbx": lbx[variables.free], "ubx": ubx[variables.free]}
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
    seg_d = xs[3 * size :] if seg_fixed is None else seg_fixed
    h_sol = np.repeat(seg_d / np.array(intervals), intervals)
    t_knots = np.concatenate([[0.0], np.cumsum(h_sol)])
    traj = Trajectory(t_knots, q_sol, v_sol, a_sol)
    unattained = singular_contact(system, traj)
    if unattained is None and path_constraints:  # else the caller checks (_bounded_plan)
        validate_path(system, traj)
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
        max_velocity=None if np.all(np.isinf(bounds[2])) else bounds[2],
        success=unattained is None,
        message=status if unattained is None else f"not attained: {unattained} (IPOPT: {status})",
        attained=unattained is None,
    )


def _bounded_plan(arguments: tuple[Any, ...], max_effort: FloatArray) -> PlanResult:
    """A plan of a system with joint bounds or effort limits: constraints added where crossed.

    The joint bounds at the knots are variable bounds (free for IPOPT); as path constraints at
    every quadrature node, and the effort limits as nonlinear constraints there, they would
    double the solve time of a 7-joint arm while rarely active. So the plan is solved with knot
    bounds only, and only if it crosses a joint bound (on 801 samples, beyond 1e-9 of the
    bound's scale) or an effort limit (beyond 1e-6 relative) is it solved again with those
    constraints at every node (warm-started at the same guess); times and iterations of all
    solves are summed. With free via times the effort limits are checked, not enforced.
    """
    system = arguments[0]
    nodes, efforts = False, False
    solves: list[PlanResult] = []
    while True:
        result = _optimal_plan(
            *arguments, path_constraints=nodes, max_effort=max_effort if efforts else None
        )
        solves.append(result)
        q, qd, qdd = result.trajectory.evaluate(result.trajectory.sample(801))
        over_bounds = system.joint_bounds is not None and not _bounds_hold(system, q)
        peak = np.abs(system.actuator_effort(q, qd, qdd)).max(axis=0)
        over_effort = bool(np.any(peak > max_effort * (1 + 1e-6)))
        if (over_bounds and not nodes) or (
            over_effort and not efforts and arguments[5] is not None
        ):
            nodes, efforts = nodes or over_bounds, efforts or over_effort
            continue
        break
    if over_effort and arguments[5] is None:
        worst = int(np.argmax(peak / max_effort))
        raise InvalidParameterError(
            f"the plan needs {peak[worst]:.4g} on {system.coordinate_names[worst]}, above its "
            f"effort limit {max_effort[worst]:.4g}; effort limits are enforced with fixed via "
            "times (give --via-time), or lift them (max_effort=inf, --no-effort-limits)"
        )
    return dataclasses.replace(
        result,
        solve_time_s=sum(r.solve_time_s for r in solves),
        build_time_s=sum(r.build_time_s for r in solves),
        iterations=sum(r.iterations for r in solves),
        max_effort=None if not np.any(np.isfinite(max_effort)) else max_effort,
    )


def _bounds_hold(system: FixedBaseSystem, q: FloatArray) -> bool:
    for constraint, value in system.constraint_values(q):
        span = max(1.0, abs(constraint.lower), abs(constraint.upper)) * 1e-9
        if np.any(value < constraint.lower - span) or np.any(value > constraint.upper + span):
            return False
    return True
