"""NLP speed of the trajectory optimiser: the previous formulation against the current one.

Run:  .venv/bin/python benchmarks/nlp_speed.py [--repeats 2] [--no-jit]

Prints, for the Minitaur (torque and geodesic costs, 100 and 384 knots) and the two-link arm
(100 knots), the IPOPT solve time (best of ``--repeats``) of

* ``old``: a frozen copy of the formulation before the per-node rewrite (below): the Hessian
  of whole intervals (``6n + 1`` variables, ~90k SX operations for the Minitaur) assembled by
  MX sparse products, IPOPT defaults for termination and the barrier parameter, and the
  fixed knot values passed to IPOPT as variables;
* ``new``: ``gm.plan`` as it is (per-node Hessians, constant assembly matrices, fixed values
  eliminated, adaptive barrier parameter, acceptable-level stop after 3 settled iterations);
* ``jit``: ``gm.plan(..., jit=True)`` with a warm on-disk cache; ``1st build`` is the build
  time of the first compiled plan of that system and cost, compilation included (a fresh
  cache per run; the node functions do not depend on the knot count, so 384 knots reuse them);

with the speed-up ratios, build times, iteration counts and the IC_τ of the old and new
solutions. Their relative difference stays below 1e-7 except for the Minitaur geodesic at 384
knots, where the old formulation stops with its barrier parameter stuck at 2.5e-9 (IC_τ off by
1.8e-7; with ``mu_strategy='adaptive'`` it too gives the new value, 0.1997156617).
"""

from __future__ import annotations

import argparse
import os
import platform
import shutil
import tempfile
import time
from typing import Any

import casadi as ca
import numpy as np
from numpy.typing import NDArray

import geomotion as gm
from geomotion.costs import trajectory_costs
from geomotion.errors import SolverError
from geomotion.mechanics import Mechanism
from geomotion.planning.optimal import (
    _OK,
    PlanResult,
    _allocate_intervals,
    _validate_path,
    min_jerk_guess,
    resolve_waypoints,
)
from geomotion.trajectory import Trajectory, gauss_legendre, hermite_basis

FloatArray = NDArray[np.float64]

CASES = [
    ("minitaur", "torque", 100, dict(start=[0.14, -0.24], goal=[-0.14, -0.24], duration=0.42)),
    ("minitaur", "geodesic", 100, dict(start=[0.14, -0.24], goal=[-0.14, -0.24], duration=0.42)),
    ("minitaur", "torque", 384, dict(start=[0.14, -0.24], goal=[-0.14, -0.24], duration=0.42)),
    ("minitaur", "geodesic", 384, dict(start=[0.14, -0.24], goal=[-0.14, -0.24], duration=0.42)),
    ("two-link-arm", "torque", 100, dict(start_q=[-0.3, 0.6], goal_q=[1.2, 1.4], duration=1.0)),
    ("two-link-arm", "geodesic", 100, dict(start_q=[-0.3, 0.6], goal_q=[1.2, 1.4], duration=1.0)),
]


# --- the previous formulation, frozen ------------------------------------------------------


class _LegacyIntervalModel:
    """Cost, path constraints and their exact Hessian on one knot interval.

    Every function takes the interval's local variables ``z = (q0, v0, a0, q1, v1, a1, h)`` —
    knot values at both ends and the interval length — and is mapped over all intervals, so
    CasADi differentiates one small expression and the NLP's Hessian is assembled from
    ``(6n+1)²`` blocks.
    """

    def __init__(self, system: Mechanism, cost: str, quad: int) -> None:
        n = system.dim
        self.size = 6 * n + 1
        zs = ca.SX.sym("z", self.size)
        ends = [zs[k * n : (k + 1) * n] for k in range(6)]
        h = zs[6 * n]
        coeffs = [ends[0], h * ends[1], h**2 * ends[2], ends[3], h * ends[4], h**2 * ends[5]]
        x_nodes, w_nodes = gauss_legendre(quad)
        basis = [hermite_basis(x_nodes, d) for d in range(3)]
        integrand = _legacy_integrand(system, cost)
        total: Any = 0
        nodes = []
        for j in range(quad):
            q, qd, qdd = (
                sum(float(basis[d][j, k]) * coeffs[k] for k in range(6)) / h**d for d in range(3)
            )
            total += float(w_nodes[j]) * h * integrand(q, qd, qdd)
            nodes.append(q)
        nodes.append(ends[3])  # the right knot
        self.cost = ca.Function("interval_cost", [zs], [total])
        qc = ca.SX.sym("qc", n)
        triples = system.casadi_constraints(qc)
        sigma = ca.SX.sym("sigma")
        lagrangian = sigma * total
        if triples:
            g_fn = ca.Function("g", [qc], [ca.vertcat(*[t[0] for t in triples])])
            g_local = ca.vertcat(*[g_fn(node) for node in nodes])
            self.constraints: ca.Function | None = ca.Function("interval_g", [zs], [g_local])
            self.lower = [t[1] for t in triples] * len(nodes)
            self.upper = [t[2] for t in triples] * len(nodes)
            lam = ca.SX.sym("lam", g_local.shape[0])
            lagrangian += ca.dot(lam, g_local)
        else:
            self.constraints = None
            self.lower, self.upper = [], []
            lam = ca.SX.sym("lam", 0)
        self.constraint_count = int(lam.shape[0])
        hess = ca.hessian(lagrangian, zs)[0]
        self.hessian = ca.Function("interval_hessian", [zs, sigma, lam], [ca.densify(hess)])


def _legacy_integrand(system: Mechanism, cost: str) -> ca.Function:
    n = system.dim
    q, qd, qdd = ca.SX.sym("q", n), ca.SX.sym("qd", n), ca.SX.sym("qdd", n)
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
    return ca.Function("integrand", [q, qd, qdd], [value])


def _legacy_optimal_plan(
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
) -> PlanResult:
    t_build = time.perf_counter()
    n = system.dim
    segments = len(waypoints) - 1
    intervals = _allocate_intervals(knots - 1, seg_fixed, segments)
    big_n = knots - 1
    free = seg_fixed is None
    nx = 3 * n * knots + (segments if free else 0)
    model = _LegacyIntervalModel(system, cost, quad)
    nz = model.size

    # z_i = P_i x + c_i: the local variables (q, v, a at both ends, h) of every interval
    rows, cols, vals = [], [], []
    offset_const = np.zeros((big_n, nz))
    seg_of = np.repeat(np.arange(segments), intervals)
    for i in range(big_n):
        local = 0
        for knot in (i, i + 1):
            for block in range(3):
                for c in range(n):
                    rows.append(i * nz + local)
                    cols.append(block * n * knots + knot * n + c)
                    vals.append(1.0)
                    local += 1
        s = seg_of[i]
        if free:
            rows.append(i * nz + local)
            cols.append(3 * n * knots + s)
            vals.append(1.0 / intervals[s])
        else:
            assert seg_fixed is not None
            offset_const[i, local] = seg_fixed[s] / intervals[s]
    select = ca.DM.triplet(rows, cols, vals, big_n * nz, nx)
    x = ca.MX.sym("x", nx)
    z = ca.reshape(select @ x + ca.DM(offset_const.ravel()), nz, big_n)
    objective_raw = ca.sum2(model.cost.map(big_n)(z))
    g_parts, lbg, ubg = [], [], []
    if model.constraints is not None:
        g_parts.append(ca.vec(model.constraints.map(big_n)(z)))
        lbg += model.lower * big_n
        ubg += model.upper * big_n
    if free:
        g_parts.append(ca.sum1(x[3 * n * knots :]))
        lbg.append(duration)
        ubg.append(duration)

    # bounds, fixed waypoints and start-stop velocities
    lbQ = np.tile(lo[:, None], (1, knots))
    ubQ = np.tile(hi[:, None], (1, knots))
    lbV = np.full((n, knots), -np.inf)
    ubV = np.full((n, knots), np.inf)
    fixed_knots = np.concatenate([[0], np.cumsum(intervals)])
    for k, wp in zip(fixed_knots, waypoints, strict=True):
        lbQ[:, k] = ubQ[:, k] = wp
    for k in (0, knots - 1):
        lbV[:, k] = ubV[:, k] = 0.0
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
    _tg, qg, vg, ag = min_jerk_guess(waypoints, intervals, guess_d)
    x0 = np.concatenate([qg.ravel(), vg.ravel(), ag.ravel()] + ([guess_d] if free else []))

    scale_value = float(ca.Function("J", [x], [objective_raw])(x0))
    scale = 1.0 / scale_value if np.isfinite(scale_value) and scale_value > 0 else 1.0
    g = ca.vertcat(*g_parts) if g_parts else ca.MX(0, 1)

    # exact Hessian of the Lagrangian, assembled from the per-interval blocks
    lam_f = ca.MX.sym("lam_f")
    lam_g = ca.MX.sym("lam_g", g.shape[0])
    m_local = model.constraint_count
    lam_local = ca.reshape(lam_g[: m_local * big_n], m_local, big_n) if m_local else ca.MX(0, big_n)
    blocks = model.hessian.map(big_n)(z, ca.repmat(lam_f * scale, 1, big_n), lam_local)
    diag = ca.diagcat(*ca.horzsplit(blocks, nz))
    hessian = ca.triu(select.T @ diag @ select)
    hess_fn = ca.Function(
        "nlp_hess_l",
        [x, ca.MX.sym("p", 0), lam_f, lam_g],
        [hessian],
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
    }
    problem: dict[str, Any] = {"x": x, "f": scale * objective_raw, "g": g}
    solver = ca.nlpsol("plan", "ipopt", problem, opts)
    build_time = time.perf_counter() - t_build
    args: dict[str, Any] = {"x0": x0, "lbx": lbx, "ubx": ubx}
    if lbg:
        args["lbg"] = lbg
        args["ubg"] = ubg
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
    xs = np.asarray(sol["x"]).ravel()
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


def legacy_plan(
    system: Mechanism, *, cost: str, knots: int, duration: float, **endpoints: Any
) -> PlanResult:
    """``gm.plan`` of a start–stop motion with the previous formulation."""
    waypoints = resolve_waypoints(
        system,
        endpoints.get("start"),
        endpoints.get("goal"),
        endpoints.get("start_q"),
        endpoints.get("goal_q"),
    )
    n = system.dim
    return _legacy_optimal_plan(
        system,
        waypoints,
        float(duration),
        knots,
        cost,
        np.array([duration]),
        np.full(n, -np.inf),
        np.full(n, np.inf),
        4,
        1e-10,
        1000,
    )


# --- the benchmark -------------------------------------------------------------------------


def solve(
    variant: str, system: Mechanism, cost: str, knots: int, endpoints: dict[str, Any], repeats: int
) -> PlanResult:
    """The run with the shortest solve time of ``variant`` ('old', 'new' or 'jit')."""
    runs = []
    for _ in range(repeats):
        if variant == "old":
            runs.append(legacy_plan(system, cost=cost, knots=knots, **endpoints))
        else:
            runs.append(gm.plan(system, cost=cost, knots=knots, jit=variant == "jit", **endpoints))
    return min(runs, key=lambda r: r.solve_time_s)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("--repeats", type=int, default=2)
    parser.add_argument("--no-jit", action="store_true", help="skip the compiled variant")
    args = parser.parse_args()
    jit = not args.no_jit and shutil.which(os.environ.get("CC", "gcc")) is not None
    print(
        f"machine: {platform.processor() or platform.machine()}, {os.cpu_count()} cores, "
        f"python {platform.python_version()}, casadi {getattr(ca, '__version__', '?')}"
    )
    cache = tempfile.mkdtemp(prefix="geomotion-jit-")
    os.environ["GEOMOTION_JIT_CACHE"] = cache  # a cold cache: compile times are shown
    print(
        f"{'system':>12} {'cost':>8} {'knots':>5} | {'old s':>7} {'new s':>7} {'old/new':>7}"
        f" | {'jit s':>7} {'old/jit':>7} {'1st build':>9} | {'build old':>9} {'new':>6}"
        f" | {'iter':>7} | {'IC_tau old':>12} {'IC_tau new':>12} {'rel diff':>8}"
    )
    for name, cost, knots, endpoints in CASES:
        system = gm.get_system(name)
        old = solve("old", system, cost, knots, endpoints, args.repeats)
        new = solve("new", system, cost, knots, endpoints, args.repeats)
        jit_text = f"{'-':>7} {'-':>7} {'-':>9}"
        if jit:
            start = time.perf_counter()
            first = solve("jit", system, cost, knots, endpoints, 1)
            compile_s = time.perf_counter() - start - first.solve_time_s
            fast = solve("jit", system, cost, knots, endpoints, args.repeats)
            jit_text = (
                f"{fast.solve_time_s:>7.4f} {old.solve_time_s / fast.solve_time_s:>7.1f}"
                f" {compile_s:>9.2f}"
            )
        rel = abs(new.costs.ic_tau - old.costs.ic_tau) / abs(old.costs.ic_tau)
        print(
            f"{name:>12} {cost:>8} {knots:>5} | {old.solve_time_s:>7.4f} "
            f"{new.solve_time_s:>7.4f} {old.solve_time_s / new.solve_time_s:>7.1f} | "
            f"{jit_text} | {old.build_time_s:>9.3f} {new.build_time_s:>6.3f} | "
            f"{old.iterations:>3}>{new.iterations:<3} | {old.costs.ic_tau:>12.9f} "
            f"{new.costs.ic_tau:>12.9f} {rel:>8.1e}"
        )
    shutil.rmtree(cache, ignore_errors=True)


if __name__ == "__main__":
    main()
